#include "runtime/lockstep_worker.hpp"

#include <sched.h>

namespace aerowrench::runtime {

HandoffMode parse_handoff_mode(const std::string& name) {
  if (name == "spin") return HandoffMode::kSpin;
  if (name == "futex") return HandoffMode::kFutex;
  if (name == "hybrid") return HandoffMode::kHybrid;
  throw std::invalid_argument("handoff mode '" + name + "': expected one of spin, futex, hybrid");
}

int cpus_of_this_process() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  return CPU_COUNT(&set);
}

const char* to_string(HandoffMode mode) {
  switch (mode) {
    case HandoffMode::kSpin:
      return "spin";
    case HandoffMode::kFutex:
      return "futex";
    case HandoffMode::kHybrid:
      return "hybrid";
  }
  return "?";
}

}  // namespace aerowrench::runtime
