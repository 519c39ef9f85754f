#pragma once
// The actuation both engines of bench/engine_bench.cpp apply to a vehicle: a hover law that
// reads only the base state (pose, velocity, whole-body centre of mass), so that it can be
// evaluated from either engine's own state, and turns it into one thrust per rotor applied as
// a force at the rotor's hub along its axis, plus the rotor's reaction torque about that axis.
//
// Law (URDF body frame, z up): thrust u = m (g − ω_z² e_z − 2 ω_z v_z) / R_zz, ω_z = 4 rad/s;
// torque τ = −I (ω_a² e_R + 2 ω_a ω_B) + c_B × (0, 0, u), ω_a = 10 rad/s, with I the body-frame
// inertia about the centre of mass at the start (so that the same law hovers the 27 g
// small_quad and the 2.5 kg hexa_arm) and the last term placing the thrust through the centre
// of mass. Rotor thrusts f = B⁺ [u τ] (f ≥ 0), with B the 4×N map from thrusts to body z force
// and the moments about the base origin (r_i × a_i − σ_i (c_i/ρ_i) a_i).

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

namespace aerowrench::bench {

// One rotor fixed to the base, in the base (root link) frame.
struct HoverRotor {
  Eigen::Vector3d hub_B_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();  // unit thrust direction
  double reaction_m = 0.0;  // reaction torque per newton of thrust about −axis [N m/N]
};

// The base as an engine reports it (world frame W, z up).
struct HoverState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // root link frame
  Eigen::Vector3d v_WB_mps = Eigen::Vector3d::Zero();      // of the root link frame origin
  Eigen::Vector3d w_WB_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_W_m = Eigen::Vector3d::Zero();  // whole-body centre of mass
};

// A rotor's load in W: force at a world point and a pure torque.
struct RotorLoad {
  Eigen::Vector3d force_W_N;
  Eigen::Vector3d point_W_m;
  Eigen::Vector3d torque_W_Nm;
};

class HoverLaw {
 public:
  // mass [kg], body-frame inertia about the COM [kg m²], hover height of the root link [m].
  HoverLaw(std::vector<HoverRotor> rotors, double mass_kg, const Eigen::Matrix3d& inertia_B,
           double height_m)
      : rotors_(std::move(rotors)), mass_kg_(mass_kg), inertia_B_(inertia_B), height_m_(height_m) {
    Eigen::MatrixXd B(4, static_cast<Eigen::Index>(rotors_.size()));
    for (std::size_t i = 0; i < rotors_.size(); ++i) {
      const HoverRotor& r = rotors_[i];
      B(0, static_cast<Eigen::Index>(i)) = r.axis_B.z();
      B.block<3, 1>(1, static_cast<Eigen::Index>(i)) =
          r.hub_B_m.cross(r.axis_B) - r.reaction_m * r.axis_B;
    }
    allocation_ = B.completeOrthogonalDecomposition().pseudoInverse();
  }

  std::vector<RotorLoad> loads(const HoverState& s) const {
    constexpr double kGravity_mps2 = 9.80665, kHeight_radps = 4.0, kAttitude_radps = 10.0;
    const Eigen::Matrix3d R = s.X_WB.linear();
    const Eigen::Vector3d w_B = R.transpose() * s.w_WB_radps;
    const Eigen::Matrix3d skew = R - R.transpose();
    const Eigen::Vector3d e_R(0.5 * skew(2, 1), 0.5 * skew(0, 2), 0.5 * skew(1, 0));
    const double e_z = s.X_WB.translation().z() - height_m_;
    const double u = mass_kg_ *
                     (kGravity_mps2 - kHeight_radps * kHeight_radps * e_z -
                      2.0 * kHeight_radps * s.v_WB_mps.z()) /
                     std::max(R(2, 2), 0.5);
    const Eigen::Vector3d c_B = R.transpose() * (s.com_W_m - s.X_WB.translation());
    const Eigen::Vector3d tau_B =
        -inertia_B_ * (kAttitude_radps * kAttitude_radps * e_R + 2.0 * kAttitude_radps * w_B) +
        c_B.cross(Eigen::Vector3d(0.0, 0.0, u));
    Eigen::Vector4d request;
    request << u, tau_B;
    const Eigen::VectorXd thrusts_N = (allocation_ * request).cwiseMax(0.0);
    std::vector<RotorLoad> out;
    out.reserve(rotors_.size());
    for (std::size_t i = 0; i < rotors_.size(); ++i) {
      const HoverRotor& r = rotors_[i];
      const double f = thrusts_N(static_cast<Eigen::Index>(i));
      const Eigen::Vector3d a_W = R * r.axis_B;
      out.push_back({f * a_W, s.X_WB * r.hub_B_m, -r.reaction_m * f * a_W});
    }
    return out;
  }

 private:
  std::vector<HoverRotor> rotors_;
  double mass_kg_;
  Eigen::Matrix3d inertia_B_;
  double height_m_;
  Eigen::MatrixXd allocation_;  // N×4
};

}  // namespace aerowrench::bench
