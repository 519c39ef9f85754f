#include "runtime/passivity_sample.hpp"

namespace aerowrench::runtime {

control::PassivitySample passivity_sample(const BodyStatePaper& truth,
                                          const control::FlatReference& reference,
                                          const control::ControllerOutput& controller,
                                          const control::Vec6& estimate,
                                          const control::Vec6& unknown) {
  control::PassivitySample s;
  s.p_I_m = truth.p_I_m;
  s.p_dot_I_mps = truth.p_dot_I_mps;
  s.eta_rad = truth.eta_rad;
  s.eta_dot_radps = truth.eta_dot_radps;
  s.p_d_I_m = reference.p_d_I_m;
  s.p_dot_d_I_mps = reference.p_dot_d_I_mps;
  s.eta_d_rad = controller.eta_d_rad;
  s.eta_dot_d_radps = controller.eta_dot_d_radps;
  s.eta_inverted_d_rad = controller.eta_raw_d_rad;
  s.thrust_N = controller.thrust_N;
  s.f_u_I_N = unknown.head<3>();
  s.tau_u_Nm = unknown.tail<3>();
  if (controller.compensated) {
    s.f_hat_used_I_N = estimate.head<3>();
    s.tau_hat_used_Nm = estimate.tail<3>();
  }
  return s;
}

}  // namespace aerowrench::runtime
