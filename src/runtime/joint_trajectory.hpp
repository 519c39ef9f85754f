#pragma once
// Smooth rest-to-rest joint-space motions for servo targets: a quintic blend
//   q(t) = q0 + (q1 − q0) · s(τ),  τ = (t − t0)/T ∈ [0, 1],  s(τ) = 10τ³ − 15τ⁴ + 6τ⁵,
// with zero velocity and acceleration at both ends (continuous position, velocity and
// acceleration when joined to rest). All joints share the duration T, so the path in joint
// space is a straight line. Peaks: max s' = 15/8 (at τ = 1/2), max |s''| = 10/√3 (at
// τ = 1/2 ∓ √3/6), so joint i stays within v_max,i and a_max,i when
//   T ≥ 15/8 · |Δq_i| / v_max,i   and   T ≥ √(10/√3 · |Δq_i| / a_max,i).
// T is the largest of these, of min_duration_s, and, when a control period is given, rounded
// up to a whole number of periods so the goal is a sample.
//
// Servo velocity limits are no-load speeds: the servo has no torque left at that speed, so plan
// with a fraction of it (motion_limits_from_servos()).

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "sim/actuators/servo_model.hpp"

namespace aerowrench::runtime {

struct JointMotionLimits {
  Eigen::VectorXd velocity_max;      // per joint [rad/s] or [m/s], > 0
  Eigen::VectorXd acceleration_max;  // per joint [rad/s²] or [m/s²], > 0

  // Throws std::invalid_argument naming `prefix`.field[i], its value and what was expected.
  void validate(std::string_view prefix = "motion_limits") const;
};

// velocity_max = velocity_fraction · servo velocity_limit (fraction in (0, 1]),
// acceleration_max = acceleration_max for every joint (> 0). Throws std::invalid_argument.
JointMotionLimits motion_limits_from_servos(const std::vector<sim::ServoParams>& servos,
                                            double velocity_fraction, double acceleration_max);

struct JointTrajectorySample {
  Eigen::VectorXd q;    // [rad] or [m]
  Eigen::VectorXd qd;   // [rad/s] or [m/s]
  Eigen::VectorXd qdd;  // [rad/s²] or [m/s²]
};

class JointTrajectory {
 public:
  // The quintic rest-to-rest motion from q_start to q_goal starting at t_start_s [s].
  // control_period_s [s] >= 0 (0: no rounding); min_duration_s [s] >= 0. Sizes must agree with
  // the limits. Throws std::invalid_argument naming the bad argument.
  static JointTrajectory rest_to_rest(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                                      const JointMotionLimits& limits, double t_start_s,
                                      double control_period_s = 0.0, double min_duration_s = 0.0);

  // Holding q at rest from t_start_s on (zero duration).
  static JointTrajectory hold(const Eigen::VectorXd& q, double t_start_s);

  int size() const { return static_cast<int>(q_start_.size()); }
  double start_time_s() const { return t_start_s_; }
  double duration_s() const { return duration_s_; }
  double end_time_s() const { return t_start_s_ + duration_s_; }
  bool finished(double t_s) const { return t_s >= end_time_s(); }
  const Eigen::VectorXd& start() const { return q_start_; }
  const Eigen::VectorXd& goal() const { return q_goal_; }

  // State at time t_s [s]: q_start before the start, q_goal exactly from the end on.
  JointTrajectorySample sample(double t_s) const;
  Eigen::VectorXd position(double t_s) const { return sample(t_s).q; }

 private:
  Eigen::VectorXd q_start_, q_goal_;
  double t_start_s_ = 0.0;
  double duration_s_ = 0.0;
};

// Peaks of the normalized quintic s(τ): max s' and max |s''|.
inline constexpr double kQuinticPeakVelocity = 15.0 / 8.0;
inline constexpr double kQuinticPeakAcceleration = 5.773502691896258;  // 10/√3

}  // namespace aerowrench::runtime
