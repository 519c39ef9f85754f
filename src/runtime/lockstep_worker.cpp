#include "runtime/lockstep_worker.hpp"

#include <sched.h>

#include <algorithm>
#include <cstdlib>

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
  int cpus = CPU_COUNT(&set);
  // A Slurm job whose cluster sets no affinity (TaskPlugin=task/none) sees the whole node in its
  // mask; its allocation is in the environment.
  for (const char* name : {"SLURM_CPUS_PER_TASK", "SLURM_CPUS_ON_NODE"}) {
    const char* text = std::getenv(name);
    if (text == nullptr) continue;
    char* end = nullptr;
    const long allocated = std::strtol(text, &end, 10);
    if (end != text && *end == '\0' && allocated >= 1) {
      cpus = std::min(cpus, static_cast<int>(std::min<long>(allocated, CPU_SETSIZE)));
      break;
    }
  }
  return cpus;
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
