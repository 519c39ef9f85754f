#pragma once
// Deterministic wrench profiles: constant, step and sinusoidal. Force and torque are given in
// the world frame W; the force acts at a body-fixed point r_B (B axes, from the COM; 0 = at the
// COM), which adds r_W × f to the torque about the COM (r_W = R_WB r_B at the current attitude).

#include <limits>
#include <span>
#include <string_view>

#include "sim/aero/disturbance.hpp"

namespace aerowrench::sim {

struct ConstantWrenchParams {
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();    // [N]
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();  // [N m], added to r × f
  Eigen::Vector3d point_B_m = Eigen::Vector3d::Zero();    // where the force acts [m]

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "constant") const;
};

// Active on start_s <= t < end_s (end_s = +inf: never switches off), zero otherwise.
struct StepWrenchParams {
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();     // [N] while active
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();   // [N m] while active
  Eigen::Vector3d point_B_m = Eigen::Vector3d::Zero();     // [m]
  double start_s = 0.0;                                    // t₀ [s], finite
  double end_s = std::numeric_limits<double>::infinity();  // [s], > start_s

  void validate(std::string_view prefix = "step") const;
};

// f(t) = offset + amplitude · sin(2π·frequency·t + phase), componentwise; the same for τ.
struct SinusoidalWrenchParams {
  Eigen::Vector3d force_offset_W_N = Eigen::Vector3d::Zero();       // [N]
  Eigen::Vector3d force_amplitude_W_N = Eigen::Vector3d::Zero();    // [N]
  Eigen::Vector3d torque_offset_W_Nm = Eigen::Vector3d::Zero();     // [N m]
  Eigen::Vector3d torque_amplitude_W_Nm = Eigen::Vector3d::Zero();  // [N m]
  double frequency_hz = 1.0;                                        // [Hz], >= 0
  double phase_rad = 0.0;                                           // [rad], finite
  Eigen::Vector3d point_B_m = Eigen::Vector3d::Zero();              // [m]

  void validate(std::string_view prefix = "sinusoid") const;
};

// The profiles as pure functions of time and attitude (the position does not matter).
Wrench constant_wrench(const ConstantWrenchParams& p, const Eigen::Quaterniond& q_W_B);
Wrench step_wrench(const StepWrenchParams& p, double t_s, const Eigen::Quaterniond& q_W_B);
Wrench sinusoidal_wrench(const SinusoidalWrenchParams& p, double t_s,
                         const Eigen::Quaterniond& q_W_B);

// The same as Disturbance objects. Constructors validate the parameters.
class ConstantWrench final : public Disturbance {
 public:
  explicit ConstantWrench(const ConstantWrenchParams& params);
  Wrench wrench(double t_s, const VehicleState& state, std::span<const double>) override;

 private:
  ConstantWrenchParams params_;
};

class StepWrench final : public Disturbance {
 public:
  explicit StepWrench(const StepWrenchParams& params);
  Wrench wrench(double t_s, const VehicleState& state, std::span<const double>) override;

 private:
  StepWrenchParams params_;
};

class SinusoidalWrench final : public Disturbance {
 public:
  explicit SinusoidalWrench(const SinusoidalWrenchParams& params);
  Wrench wrench(double t_s, const VehicleState& state, std::span<const double>) override;

 private:
  SinusoidalWrenchParams params_;
};

}  // namespace aerowrench::sim
