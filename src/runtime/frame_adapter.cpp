#include "runtime/frame_adapter.hpp"

#include "control/euler_kinematics.hpp"

namespace aerowrench::runtime {

Mat3 rotation_paper_from_world(const Eigen::Quaterniond& q_W_B) {
  return flip_yz(Mat3(q_W_B.normalized().toRotationMatrix()));
}

BodyStatePaper to_paper(const BodyStateWorld& world) { return to_paper_with_trig(world).state; }

PaperStateTrig to_paper_with_trig(const BodyStateWorld& world) {
  BodyStatePaper paper;
  paper.p_I_m = world_to_inertial(world.p_W_m);
  paper.p_dot_I_mps = world_to_inertial(world.v_W_mps);
  const Mat3 R_I_B = rotation_paper_from_world(world.q_W_B);
  paper.eta_rad = control::euler_from_rotation(R_I_B);
  // ω_Bp = P ω_Bu = P R_W_Buᵀ ω_W = R_I_Bpᵀ P ω_W.
  paper.omega_B_radps = R_I_B.transpose() * world_to_inertial(world.omega_W_radps);
  const control::EulerTrig trig(R_I_B);
  paper.eta_dot_radps = control::body_rate_to_euler_rate(trig) * paper.omega_B_radps;  // (1c)
  return {paper, trig};
}

StepStatePaper to_paper_step(const BodyStatePaper& state, const control::EulerTrig& trig) {
  StepStatePaper step;
  step.p_I_m = state.p_I_m;
  step.p_dot_I_mps = state.p_dot_I_mps;
  step.eta_dot_radps = state.eta_dot_radps;
  step.omega_B_radps = state.omega_B_radps;
  step.trig = trig;
  step.R_I_B = control::rotation_from_euler(trig);
  step.Q = control::euler_rate_to_body_rate(trig);
  return step;
}

StepStatePaper to_paper_step(const Vec3& p_W_m, const Vec3& v_W_mps, const Mat3& R_W_B,
                             const Vec3& omega_W_radps) {
  StepStatePaper step;
  step.p_I_m = world_to_inertial(p_W_m);
  step.p_dot_I_mps = world_to_inertial(v_W_mps);
  step.R_I_B = flip_yz(R_W_B);
  step.trig = control::EulerTrig(step.R_I_B);
  step.omega_B_radps = step.R_I_B.transpose() * world_to_inertial(omega_W_radps);
  step.eta_dot_radps = control::body_rate_to_euler_rate(step.trig) * step.omega_B_radps;  // (1c)
  step.Q = control::euler_rate_to_body_rate(step.trig);
  return step;
}

}  // namespace aerowrench::runtime
