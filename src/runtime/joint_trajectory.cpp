#include "runtime/joint_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::runtime {
namespace {

void check_vector(std::string_view prefix, std::string_view field, const Eigen::VectorXd& v,
                  bool positive) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (positive && !(v[i] > 0.0))) {
      std::ostringstream out;
      out << prefix << "." << field << "[" << i << "] = " << v[i] << ": expected a finite value"
          << (positive ? " > 0" : "");
      throw std::invalid_argument(out.str());
    }
  }
}

}  // namespace

void JointMotionLimits::validate(std::string_view prefix) const {
  if (velocity_max.size() != acceleration_max.size()) {
    std::ostringstream out;
    out << prefix << ": " << velocity_max.size() << " velocity limits but "
        << acceleration_max.size() << " acceleration limits: expected one of each per joint";
    throw std::invalid_argument(out.str());
  }
  check_vector(prefix, "velocity_max", velocity_max, true);
  check_vector(prefix, "acceleration_max", acceleration_max, true);
}

JointMotionLimits motion_limits_from_servos(const std::vector<sim::ServoParams>& servos,
                                            double velocity_fraction, double acceleration_max) {
  if (!(velocity_fraction > 0.0 && velocity_fraction <= 1.0)) {
    throw std::invalid_argument("motion_limits_from_servos: velocity_fraction = " +
                                std::to_string(velocity_fraction) + ": expected (0, 1]");
  }
  check::require_positive("motion_limits_from_servos: acceleration_max", acceleration_max);
  JointMotionLimits limits;
  const auto n = static_cast<Eigen::Index>(servos.size());
  limits.velocity_max.resize(n);
  limits.acceleration_max = Eigen::VectorXd::Constant(n, acceleration_max);
  for (Eigen::Index i = 0; i < n; ++i) {
    limits.velocity_max[i] = velocity_fraction * servos[static_cast<std::size_t>(i)].velocity_limit;
  }
  limits.validate("motion_limits_from_servos");
  return limits;
}

JointTrajectory JointTrajectory::rest_to_rest(const Eigen::VectorXd& q_start,
                                              const Eigen::VectorXd& q_goal,
                                              const JointMotionLimits& limits, double t_start_s,
                                              double control_period_s, double min_duration_s) {
  limits.validate();
  if (q_start.size() != q_goal.size() || q_start.size() != limits.velocity_max.size()) {
    std::ostringstream out;
    out << "JointTrajectory::rest_to_rest: sizes disagree: start " << q_start.size() << ", goal "
        << q_goal.size() << ", limits " << limits.velocity_max.size();
    throw std::invalid_argument(out.str());
  }
  check_vector("JointTrajectory::rest_to_rest", "q_start", q_start, false);
  check_vector("JointTrajectory::rest_to_rest", "q_goal", q_goal, false);
  if (!std::isfinite(t_start_s) || !(control_period_s >= 0.0) || !std::isfinite(control_period_s) ||
      !(min_duration_s >= 0.0) || !std::isfinite(min_duration_s)) {
    std::ostringstream out;
    out << "JointTrajectory::rest_to_rest: t_start_s = " << t_start_s
        << ", control_period_s = " << control_period_s << ", min_duration_s = " << min_duration_s
        << ": expected finite values, the last two >= 0";
    throw std::invalid_argument(out.str());
  }
  double T = min_duration_s;
  for (Eigen::Index i = 0; i < q_start.size(); ++i) {
    const double delta = std::abs(q_goal[i] - q_start[i]);
    T = std::max(T, kQuinticPeakVelocity * delta / limits.velocity_max[i]);
    T = std::max(T, std::sqrt(kQuinticPeakAcceleration * delta / limits.acceleration_max[i]));
  }
  if (control_period_s > 0.0 && T > 0.0) {
    // Whole periods; a relative slack of 1e-12 keeps an exact multiple from growing a period.
    T = std::ceil(T / control_period_s * (1.0 - 1e-12)) * control_period_s;
  }
  JointTrajectory trajectory;
  trajectory.q_start_ = q_start;
  trajectory.q_goal_ = q_goal;
  trajectory.t_start_s_ = t_start_s;
  trajectory.duration_s_ = T;
  return trajectory;
}

JointTrajectory JointTrajectory::hold(const Eigen::VectorXd& q, double t_start_s) {
  JointTrajectory trajectory;
  trajectory.q_start_ = q;
  trajectory.q_goal_ = q;
  trajectory.t_start_s_ = t_start_s;
  return trajectory;
}

JointTrajectorySample JointTrajectory::sample(double t_s) const {
  const Eigen::Index n = q_start_.size();
  JointTrajectorySample out{q_goal_, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  if (t_s >= end_time_s()) return out;
  if (t_s <= t_start_s_) {
    out.q = q_start_;
    return out;
  }
  const double T = duration_s_;
  const double tau = (t_s - t_start_s_) / T;
  const double tau2 = tau * tau;
  const double s = tau2 * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
  const double ds = 30.0 * tau2 * (1.0 - tau) * (1.0 - tau) / T;
  const double dds = tau * (60.0 + tau * (-180.0 + 120.0 * tau)) / (T * T);
  const Eigen::VectorXd delta = q_goal_ - q_start_;
  out.q = q_start_ + s * delta;
  out.qd = ds * delta;
  out.qdd = dds * delta;
  return out;
}

}  // namespace aerowrench::runtime
