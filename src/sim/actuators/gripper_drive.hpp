#pragma once
// A current-limited two-finger gripper drive: the fingers move at a set speed while free and
// press with a set force once blocked by an object. It replaces the position servos of the
// finger joints (sim::ServoSet) while grasping.
//
// Why not ServoSet. Its implicit_velocity discretization predicts the end-of-step velocity of a
// *free* joint (v⁺ = v + dt·τ/I, I = 8 g for a finger); a finger blocked by an object does not
// move, but the prediction says it would exceed the no-load speed, so the DC-motor envelope cuts
// the torque: measured with pelican_arm.yaml's finger servo (kp 300 N/m, T = 10 N,
// V = 0.119 m/s) closing on a 4 cm box, the squeeze was 0.87 N per finger instead of
// kp·0.019 m = 5.7 N, which is T/(1 + T·dt/(I·V)) = 10/(1 + 10.5): too little to hold a 0.2 kg
// box (μ·2F = 1.4 N < m g = 1.96 N). The explicit form is unstable for the 8 g fingers at 1 ms.
//
// The drive models the shipped gripper: one current-limited motor driving both racks through a
// pinion. Two finger joints x₀, x₁ (positive opens); explicit from the start-of-step state.
// Common mode (the motor), on the mean x = (x₀ + x₁)/2, v = (v₀ + v₁)/2:
//   v* = −closing_speed (closing), or clamp(k_open·(x_open − x), ±opening_speed) (opening)
//   s  ← clamp(s + k_i·dt·(v* − v), −F, F)                 (integral, clamped: anti-windup)
//   f_c = clamp(b·(v* − v) + s, −F, F)
// with F = the grip force while closing (<= max_force_N), max_force_N while opening. That is a
// PD on a moving reference (stiffness k_i, damping b): free, the fingers track v*; blocked, the
// integral saturates and each finger presses with exactly F. Differential mode (the gear, not
// current-limited), d = x₀ − x₁:  f_d = k_g·d + b_g·ḋ;  f₀ = f_c − f_d, f₁ = f_c + f_d. Without
// it two force-controlled fingers and a held object could drift sideways together (a neutral
// mode). Explicit stability of the common mode needs b·dt < 2m, k_i·dt² < 4m (m the finger's
// effective mass): the defaults hold for m > 4 g at dt = 1 ms, with ζ = b/(2√(k_i m)) = 1 at
// m = 8 g. The differential mode obeys d̈ = −(2/m_d)(k_g·d + b_g·ḋ), m_d its effective mass:
// 8 g for free fingers; on pelican_arm 8.0 g with the arm straight down and 5.1 g at the fold
// of pick_and_place, the lightest pose found on a grid of arm poses (the fingers' reactions
// turn the light wrist). Bullet's step (velocity first, then position with the new
// velocity) is stable iff m_d > dt·b_g + dt²·k_g/2 — 3 g with the defaults, ζ = b_g/√(2 k_g m_d)
// = 0.35 at 8 g, 0.44 at 5.1 g. (b_g = 4 N s/m needed m_d > 5 g: in flight the open fingers'
// differential mode grew ×1.1 per step whenever they were off their joint limit.)

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "sim/model/robot.hpp"

namespace aerowrench::sim {

struct GripperDriveParams {
  // Exactly two prismatic joints, positive opening (from the vehicle file:
  // sim/model/arm_setup.hpp).
  std::vector<std::string> finger_joints;
  double max_force_N = 10.0;        // current limit per finger [N], > 0
  double closing_speed_mps = 0.05;  // free closing speed [m/s], > 0
  double opening_speed_mps = 0.1;   // free opening speed [m/s], > 0
  // Finger position when open [m] (sim/model/arm_setup.hpp: 1 mm inside the upper limit by
  // default).
  double open_position_m = 0.029;
  double open_gain_per_s = 20.0;       // k_open [1/s], > 0
  double velocity_gain_Nspm = 8.0;     // b [N s/m], > 0
  double integral_gain_Npm = 2000.0;   // k_i [N/m], > 0
  double gear_stiffness_Npm = 2000.0;  // k_g [N/m], > 0
  double gear_damping_Nspm = 2.0;      // b_g [N s/m], > 0 (see the stability bound above)

  void validate(std::string_view prefix = "gripper") const;  // throws std::invalid_argument
};

class GripperDrive {
 public:
  // Resolves the joints (ModelError) and checks that they are two prismatic joints
  // (std::invalid_argument).
  // Starts open.
  GripperDrive(const Robot& robot, const GripperDriveParams& params);

  // Close pressing with force_N per finger (clamped to (0, max_force_N]); open.
  void close(double force_N);
  void open();
  bool closing() const { return closing_; }
  double grip_force_N() const { return grip_force_N_; }

  // Adds the finger forces for the coming step of dt_s [s] (call before World::step()).
  void apply(Robot& robot, double dt_s);
  const Eigen::VectorXd& applied_forces() const { return applied_; }  // per finger [N]

 private:
  GripperDriveParams params_;
  std::vector<int> joints_;
  bool closing_ = false;
  double grip_force_N_ = 0.0;
  double integral_ = 0.0;
  Eigen::VectorXd applied_;
};

}  // namespace aerowrench::sim
