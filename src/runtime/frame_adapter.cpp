#include "runtime/frame_adapter.hpp"

#include "control/euler_kinematics.hpp"

namespace aerowrench::runtime {

Mat3 rotation_paper_from_world(const Eigen::Quaterniond& q_W_B) {
  const Mat3 P = Vec3(1.0, -1.0, -1.0).asDiagonal();
  return P * q_W_B.normalized().toRotationMatrix() * P;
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

}  // namespace aerowrench::runtime
