#pragma once
// The sample of the energy balance (control/passivity_accounting.hpp) of one control period:
// the true state at t_k, the planner's reference at t_k, what the controller computed from
// sample k (η_d, η̇_d, u, and the estimate when it fed it forward) and the true unknown wrench.
// docs/passivity.md.

#include "control/passivity_accounting.hpp"
#include "control/passivity_controller.hpp"
#include "control/types.hpp"
#include "runtime/frame_adapter.hpp"

namespace aerowrench::runtime {

// truth: the true state (paper frames). reference: the planner's p_d, ṗ_d (paper frames).
// controller: the controller's output of sample k. estimate: r = [f̂_u Σi [N]; τ̂_u Euler [N m]]
// of sample k (used only when controller.compensated). unknown: the true unknown wrench
// [f_u Σi [N]; τ_u Euler coordinates [N m]].
control::PassivitySample passivity_sample(const BodyStatePaper& truth,
                                          const control::FlatReference& reference,
                                          const control::ControllerOutput& controller,
                                          const control::Vec6& estimate,
                                          const control::Vec6& unknown);

}  // namespace aerowrench::runtime
