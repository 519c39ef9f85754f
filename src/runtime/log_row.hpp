#pragma once
// One row of a run's log, one per control period, in the simulation world frame W (z up) and
// the URDF body frame (x forward, y left, z up). Euler angles are ZYX roll, pitch, yaw of the
// URDF body in W (the paper's η with θ and ψ negated, see frame_adapter.hpp).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "control/passivity_accounting.hpp"
#include "runtime/wrench_source.hpp"

namespace aerowrench::runtime {

struct LogRow {
  double t_s = 0.0;                                        // t_k [s]
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();         // measured-truth base position
  Eigen::Vector3d p_d_W_m = Eigen::Vector3d::Zero();       // reference position
  Eigen::Vector3d eta_W_rad = Eigen::Vector3d::Zero();     // roll, pitch, yaw
  Eigen::Vector3d eta_d_W_rad = Eigen::Vector3d::Zero();   // filtered desired roll, pitch, yaw
  double e_p_norm_m = 0.0;                                 // ‖p − p_d‖
  double e_eta_norm_rad = 0.0;                             // ‖η − η_d‖ (yaw error wrapped)
  Eigen::Vector3d f_hat_W_N = Eigen::Vector3d::Zero();     // estimated unknown force
  Eigen::Vector3d tau_hat_W_Nm = Eigen::Vector3d::Zero();  // estimated unknown moment
  Eigen::Vector3d f_true_W_N = Eigen::Vector3d::Zero();    // ground truth, period average
  Eigen::Vector3d tau_true_W_Nm = Eigen::Vector3d::Zero();
  Eigen::VectorXd rotor_cmd_radps;      // commanded speeds, one per rotor (vehicle file order)
  Eigen::VectorXd rotor_applied_radps;  // after lag and limits
  double thrust_cmd_N = 0.0;            // u
  bool mixer_saturated = false;
  std::vector<double> joint_q;    // arm/gripper joint positions [rad or m]
  std::vector<double> joint_tau;  // servo torques applied [N m or N]
  // The target each servo tracks at t_k [rad or m] (set by the tasks, the trajectory or a
  // command; held by a servo stall), after its position-limit clamp.
  std::vector<double> joint_target;
  // Tool point of the arm chain (sim/model/arm_kinematics.hpp) in W [m]: X_WB · FK(q), true state;
  // only with tasks (an arm chain).
  std::optional<Eigen::Vector3d> p_tool_W_m;
  // In the estimator's own coordinates, for the fidelity metric (paper frames: f in Σi z down,
  // τ in Euler coordinates).
  Eigen::Matrix<double, 6, 1> estimate_paper = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> truth_paper = Eigen::Matrix<double, 6, 1>::Zero();
  // The energy balance of (20) (docs/passivity.md): its terms at t_k, and its residual over
  // [t_{k−1}, t_k] (NaN in row 0).
  // The physical wrench on the base by source (physical_wrench.hpp), W, the mean over
  // [t_{k−1}, t_k] like f_true/tau_true (zero in row 0); filled with
  // CoSimulationConfig::physical_wrench only. Indexed by WrenchSource; they add up to the truth.
  struct SourceWrench {
    Eigen::Vector3d f_W_N = Eigen::Vector3d::Zero();
    Eigen::Vector3d tau_W_Nm = Eigen::Vector3d::Zero();
  };
  std::array<SourceWrench, kWrenchSourceCount> physical_W{};
  control::PassivityTerms passivity;
  control::PassivityBalance passivity_balance;
};

}  // namespace aerowrench::runtime
