#pragma once
// The one place where the simulation's frames meet the paper's.
//
// Simulation world W: z up (ENU-style); URDF body frame B_u: x forward, y left, z up (REP 103).
// Paper (src/control): inertial Σi with z down, g = [0 0 g]ᵀ; body Σb x forward, y right, z down.
// Both pairs are related by the same rotation P = Rx(π) = diag(1, −1, −1):
//   v_I = P v_W,   v_Bp = P v_Bu,   R_I_Bp = P R_W_Bu P.
// For ZYX Euler angles this means φ keeps its sign while θ and ψ flip: η_paper = (φ, −θ, −ψ).

#include <Eigen/Geometry>

#include "control/euler_kinematics.hpp"
#include "control/types.hpp"

namespace aerowrench::runtime {

using control::Mat3;
using control::Vec3;

// Applies P = diag(1, −1, −1) to a vector (either direction: P is its own inverse).
inline Vec3 flip_yz(const Vec3& v) { return {v.x(), -v.y(), -v.z()}; }
// P R P of a rotation between W and B_u (R_I_Bp = P R_W_Bu P): the signs of rows and columns y, z.
inline Mat3 flip_yz(const Mat3& R) {
  Mat3 out = R;
  out.block<1, 2>(0, 1) = -R.block<1, 2>(0, 1);
  out.block<2, 1>(1, 0) = -R.block<2, 1>(1, 0);
  return out;
}

// Rigid-body state of the vehicle as the simulation reports it.
struct BodyStateWorld {
  Vec3 p_W_m = Vec3::Zero();                                  // COM position
  Vec3 v_W_mps = Vec3::Zero();                                // COM velocity
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();  // URDF body orientation
  Vec3 omega_W_radps = Vec3::Zero();                          // angular velocity, world frame
};

// The same state in the paper's coordinates (what the controller and estimator consume).
struct BodyStatePaper {
  Vec3 p_I_m = Vec3::Zero();
  Vec3 p_dot_I_mps = Vec3::Zero();
  Vec3 eta_rad = Vec3::Zero();  // [φ θ ψ]
  Vec3 eta_dot_radps = Vec3::Zero();
  Vec3 omega_B_radps = Vec3::Zero();  // paper body frame
};

Mat3 rotation_paper_from_world(const Eigen::Quaterniond& q_W_B);
BodyStatePaper to_paper(const BodyStateWorld& world);
// to_paper's state with the trig of its η, which it computes anyway (read from the rotation:
// control::EulerTrig(R_I_B), equal to control::EulerTrig(state.eta_rad) to rounding): for a
// caller that needs both every physics step.
struct PaperStateTrig {
  BodyStatePaper state;
  control::EulerTrig trig;
};
PaperStateTrig to_paper_with_trig(const BodyStateWorld& world);

// The base at the start of one physics step in the paper's coordinates, as the per-step ground
// truth and physical wrench split read it: no Euler angles (their trig instead, which spares
// three atan2 a step), and R(η) and Q(η) of (1) formed once for both.
struct StepStatePaper {
  Vec3 p_I_m = Vec3::Zero();
  Vec3 p_dot_I_mps = Vec3::Zero();
  Vec3 eta_dot_radps = Vec3::Zero();
  Vec3 omega_B_radps = Vec3::Zero();  // paper body frame; Q η̇ to rounding
  control::EulerTrig trig;
  Mat3 R_I_B = Mat3::Identity();  // control::rotation_from_euler(trig)
  Mat3 Q = Mat3::Identity();      // control::euler_rate_to_body_rate(trig), (1c)
};
// From a state in the paper's coordinates and the trig of its η.
StepStatePaper to_paper_step(const BodyStatePaper& state, const control::EulerTrig& trig);
// From the simulation's state with the orientation as a rotation matrix R_W_B (no quaternion):
// to_paper_with_trig without the angles, R_I_B = P R_W_B P itself rather than rebuilt from the
// trig.
StepStatePaper to_paper_step(const Vec3& p_W_m, const Vec3& v_W_mps, const Mat3& R_W_B,
                             const Vec3& omega_W_radps);

// Paper body-frame torque → URDF body-frame torque (and the same for forces).
inline Vec3 body_paper_to_urdf(const Vec3& v_Bp) { return flip_yz(v_Bp); }
// Inertial (z down) → world (z up) vectors.
inline Vec3 inertial_to_world(const Vec3& v_I) { return flip_yz(v_I); }
inline Vec3 world_to_inertial(const Vec3& v_W) { return flip_yz(v_W); }
// Yaw about +z_W ↔ yaw about +z_I (down): opposite sign.
inline double yaw_world_to_paper(double yaw_W_rad) { return -yaw_W_rad; }

}  // namespace aerowrench::runtime
