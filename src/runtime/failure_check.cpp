#include "runtime/failure_check.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/ground_contact.hpp"

namespace aerowrench::runtime {
namespace {

bool finite(const BodyStateWorld& s) {
  return s.p_W_m.allFinite() && s.v_W_mps.allFinite() && s.q_W_B.coeffs().allFinite() &&
         s.omega_W_radps.allFinite();
}

std::string at(double t_s) { return " at t = " + std::to_string(t_s) + " s"; }

}  // namespace

std::optional<Failure> check_failure(const FailureLimits& limits, double t_s,
                                     const BodyStateWorld& truth, const ReferenceWorld& reference,
                                     double saturated_since_s, sim::World& world,
                                     const sim::Robot& robot) {
  const double position_error = (truth.p_W_m - reference.p_W_m).norm();
  const double tilt = std::acos(std::clamp(truth.q_W_B.toRotationMatrix()(2, 2), -1.0, 1.0));
  const double below_reference_m = reference.p_W_m.z() - truth.p_W_m.z();
  if (!finite(truth)) return Failure{"nan", "non-finite vehicle state" + at(t_s)};
  if (position_error > limits.max_position_error_m) {
    return Failure{"diverged", "position error " + std::to_string(position_error) + " m exceeds " +
                                   std::to_string(limits.max_position_error_m) + " m" + at(t_s)};
  }
  if (tilt > limits.max_tilt_rad) {
    return Failure{"diverged", "tilt " + std::to_string(tilt) + " rad exceeds " +
                                   std::to_string(limits.max_tilt_rad) + " rad" + at(t_s)};
  }
  if (below_reference_m > limits.airborne_reference_height_m) {
    const std::vector<int> touching = sim::links_touching_ground(world, robot);
    if (!touching.empty()) {
      return Failure{"crashed", "link '" + robot.model().links[touching.front()].name +
                                    "' hit the ground" + at(t_s) + ", " +
                                    std::to_string(below_reference_m) + " m below the reference"};
    }
  }
  if (saturated_since_s >= 0 && t_s - saturated_since_s > limits.max_saturation_s) {
    return Failure{"saturated", "rotors saturated without a break since t = " +
                                    std::to_string(saturated_since_s) + " s"};
  }
  return std::nullopt;
}

}  // namespace aerowrench::runtime
