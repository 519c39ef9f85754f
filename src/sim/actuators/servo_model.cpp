#include "sim/actuators/servo_model.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"
#include "sim/model/robot.hpp"

namespace aerowrench::sim {

void ServoParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  if (joint.empty()) {
    throw std::invalid_argument(p + ".joint is empty: expected the name of a URDF joint");
  }
  check::require_non_negative(p + ".kp", kp);
  check::require_non_negative(p + ".kd", kd);
  check::require_positive(p + ".effort_limit", effort_limit);
  check::require_positive(p + ".velocity_limit", velocity_limit);
}

void ServoSetOptions::validate() const {
  check::require_in_closed_range("servo_options.inertia_refresh_steps", inertia_refresh_steps, 1.0,
                                 std::numeric_limits<int>::max());
}

double servo_torque_upper_limit(const ServoParams& p, double velocity) {
  const double t = p.effort_limit;
  return std::clamp(t * (1.0 - velocity / p.velocity_limit), -t, t);
}

double servo_torque_lower_limit(const ServoParams& p, double velocity) {
  const double t = p.effort_limit;
  return std::clamp(-t * (1.0 + velocity / p.velocity_limit), -t, t);
}

double servo_torque_explicit(const ServoParams& p, double position, double velocity,
                             double target) {
  const double pd = p.kp * (target - position) - p.kd * velocity;
  return std::clamp(pd, servo_torque_lower_limit(p, velocity),
                    servo_torque_upper_limit(p, velocity));
}

double servo_torque_implicit(const ServoParams& p, double position, double velocity, double target,
                             double effective_inertia, double dt_s) {
  // v⁺ = v + c·τ with c = dt/I. Each of the three branches τ = f(v⁺) with f linear and
  // non-increasing in v⁺ has one root; the root of τ = clamp(pd(v⁺), lo(v⁺), hi(v⁺)) is the
  // root of the pd branch clamped between the roots of the lo and hi branches (each of those
  // clamped to ±T), because all three are non-increasing in τ and lo ≤ hi.
  const double c = dt_s / effective_inertia;
  const double t = p.effort_limit;
  const double v = p.velocity_limit;
  const double k = p.kd + p.kp * dt_s;  // damping of τ_pd in v⁺, position predicted q + dt·v⁺
  const double pd_root = (p.kp * (target - position) - k * velocity) / (1.0 + k * c);
  const double envelope_gain = 1.0 + t * c / v;
  const double hi_root = std::clamp(t * (1.0 - velocity / v) / envelope_gain, -t, t);
  const double lo_root = std::clamp(-t * (1.0 + velocity / v) / envelope_gain, -t, t);
  return std::clamp(pd_root, lo_root, hi_root);
}

ServoSet::ServoSet(std::vector<ServoParams> params, Robot& robot, const ServoSetOptions& options)
    : params_(std::move(params)), options_(options) {
  options_.validate();
  const int n = size();
  targets_.resize(n);
  lower_.resize(n);
  upper_.resize(n);
  applied_ = Eigen::VectorXd::Zero(n);
  inertias_ = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  const btMultiBody& mb = robot.multibody();
  for (int i = 0; i < n; ++i) {
    const ServoParams& s = params_[static_cast<std::size_t>(i)];
    s.validate("servo '" + s.joint + "'");
    const int j = robot.joint_index(s.joint);
    const Joint& joint = robot.model().joints[static_cast<std::size_t>(j)];
    if (!joint.moving()) {
      throw std::invalid_argument(robot.model().source_path.string() + ": servo joint '" + s.joint +
                                  "' is fixed: expected revolute, continuous or "
                                  "prismatic");
    }
    joints_.push_back(j);
    dof_.push_back(6 + mb.getLink(robot.bullet_joint_index(j)).m_dofOffset);
    const bool limited = joint.limits.has_position_limits;
    lower_[i] = limited ? joint.limits.lower : -std::numeric_limits<double>::infinity();
    upper_[i] = limited ? joint.limits.upper : std::numeric_limits<double>::infinity();
    targets_[i] = std::clamp(robot.joint_position(j), lower_[i], upper_[i]);
  }
  if (options_.discretization == ServoDiscretization::implicit_velocity) {
    compute_effective_inertias(robot, true);
  }
}

void ServoSet::set_target(int i, double target) {
  if (i < 0 || i >= size()) {
    throw std::invalid_argument("ServoSet::set_target: servo " + std::to_string(i) +
                                " out of range [0, " + std::to_string(size()) + ")");
  }
  if (!std::isfinite(target)) {
    throw std::invalid_argument("servo '" + params_[static_cast<std::size_t>(i)].joint +
                                "': target is not finite");
  }
  targets_[i] = std::clamp(target, lower_[i], upper_[i]);
}

void ServoSet::set_targets(const Eigen::VectorXd& targets) {
  if (targets.size() != size()) {
    throw std::invalid_argument("ServoSet::set_targets: " + std::to_string(targets.size()) +
                                " values for " + std::to_string(size()) + " servos");
  }
  for (int i = 0; i < size(); ++i) set_target(i, targets[i]);
}

void ServoSet::apply(Robot& robot, double dt_s) {
  check::require_positive("ServoSet::apply: dt_s", dt_s, "s");
  const bool implicit = options_.discretization == ServoDiscretization::implicit_velocity;
  if (implicit && ++steps_since_refresh_ >= options_.inertia_refresh_steps) {
    compute_effective_inertias(robot, false);
  }
  for (int i = 0; i < size(); ++i) {
    const ServoParams& s = params_[static_cast<std::size_t>(i)];
    const int j = joints_[static_cast<std::size_t>(i)];
    const double q = robot.joint_position(j);
    const double qd = robot.joint_velocity(j);
    applied_[i] = implicit ? servo_torque_implicit(s, q, qd, targets_[i], inertias_[i], dt_s)
                           : servo_torque_explicit(s, q, qd, targets_[i]);
    robot.apply_joint_torque(j, applied_[i]);
  }
}

void ServoSet::refresh_effective_inertias(Robot& robot) { compute_effective_inertias(robot, true); }

void ServoSet::compute_effective_inertias(Robot& robot, bool recompute_dynamics) {
  steps_since_refresh_ = 0;
  btMultiBody& mb = robot.multibody();
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  if (recompute_dynamics) {
    // Fills Bullet's articulated-inertia caches for the current state (dt = 0 integrates
    // nothing; Bullet's own world does the same between constraint passes).
    btAlignedObjectArray<btMatrix3x3> scratch_m;
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r, scratch_v, scratch_m,
                                                            false, false, false);
  }
  // Otherwise the caches are those of the last World::step(), i.e. of the start of that step.
  const int n_dof = 6 + mb.getNumDofs();
  btAlignedObjectArray<btScalar> force;
  btAlignedObjectArray<btScalar> accel;
  force.resize(n_dof, 0.0);
  accel.resize(n_dof, 0.0);
  for (int i = 0; i < size(); ++i) {
    const int dof = dof_[static_cast<std::size_t>(i)];
    force[dof] = 1.0;
    mb.calcAccelerationDeltasMultiDof(&force[0], &accel[0], scratch_r, scratch_v);
    force[dof] = 0.0;
    // (M⁻¹)_jj > 0 for a body with mass; guard against a degenerate cache.
    inertias_[i] = accel[dof] > 0.0 ? 1.0 / accel[dof] : std::numeric_limits<double>::infinity();
  }
}

}  // namespace aerowrench::sim
