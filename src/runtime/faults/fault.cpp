#include "runtime/faults/fault.hpp"

#include <stdexcept>

#include "check/parameter_check.hpp"

namespace aerowrench::runtime {

std::string_view to_string(DetectorKind kind) {
  switch (kind) {
    case DetectorKind::rotor_thrust_loss:
      return "rotor_thrust_loss";
    case DetectorKind::sensor_dropout:
      return "sensor_dropout";
    case DetectorKind::sensor_freeze:
      return "sensor_freeze";
    case DetectorKind::noise_burst:
      return "noise_burst";
    case DetectorKind::servo_stall:
      return "servo_stall";
  }
  return "unknown";
}

void Fault::validate(std::string_view prefix) const {
  check::require_non_negative(check::field(prefix, "start_s"), start_s);
  if (!(end_s > start_s)) {
    throw std::invalid_argument(check::field(prefix, "end_s") + " = " + std::to_string(end_s) +
                                ": expected a time after start_s = " + std::to_string(start_s) +
                                " s (for duration_s: a value > 0)");
  }
  check_params(prefix);
}

}  // namespace aerowrench::runtime
