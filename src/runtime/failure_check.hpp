#pragma once
// When a run stops early, checked on the true state at every t_k (FailureLimits): a non-finite
// state ("nan"), a position error or tilt beyond the limits ("diverged"), a link on the ground
// while the base is well below its reference ("crashed"), rotors saturated without a break for
// too long ("saturated").

#include <optional>
#include <string>

#include "runtime/co_simulation_config.hpp"
#include "runtime/frame_adapter.hpp"
#include "runtime/reference.hpp"
#include "sim/model/robot.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::runtime {

struct Failure {
  std::string status;  // nan | diverged | crashed | saturated
  std::string reason;  // with the numbers and the time
};

// The first failure at t_s [s], if any. saturated_since_s: start of the current run of
// saturated periods (< 0: none).
std::optional<Failure> check_failure(const FailureLimits& limits, double t_s,
                                     const BodyStateWorld& truth, const ReferenceWorld& reference,
                                     double saturated_since_s, sim::World& world,
                                     const sim::Robot& robot);

}  // namespace aerowrench::runtime
