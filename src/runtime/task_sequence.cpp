#include "runtime/task_sequence.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "check/parameter_check.hpp"

namespace aerowrench::runtime {
namespace {

constexpr std::array<std::pair<TaskKind, std::string_view>, 11> kKindNames{{
    {TaskKind::take_off, "take_off"},
    {TaskKind::go_to, "go_to"},
    {TaskKind::reach, "reach"},
    {TaskKind::grasp, "grasp"},
    {TaskKind::lift, "lift"},
    {TaskKind::carry, "carry"},
    {TaskKind::place, "place"},
    {TaskKind::release, "release"},
    {TaskKind::retract, "retract"},
    {TaskKind::land, "land"},
    {TaskKind::hold, "hold"},
}};

// The checks check/parameter_check.hpp has no form for.
void require(bool ok, std::string_view prefix, std::string_view field, double value,
             std::string_view expected) {
  if (!ok) check::fail(check::field(prefix, field), value, expected);
}

bool needs_grasp(TaskKind kind) {
  return kind == TaskKind::lift || kind == TaskKind::carry || kind == TaskKind::place;
}

bool is_tool_task(TaskKind kind) { return kind == TaskKind::reach || kind == TaskKind::place; }

}  // namespace

std::string_view to_string(TaskKind kind) {
  for (const auto& [k, name] : kKindNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

TaskKind task_kind_from_string(std::string_view name) {
  std::string known;
  for (const auto& [k, n] : kKindNames) {
    if (n == name) return k;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw std::invalid_argument("task kind '" + std::string(name) + "': expected one of " + known);
}

std::string_view to_string(TaskStatus status) {
  switch (status) {
    case TaskStatus::pending:
      return "pending";
    case TaskStatus::running:
      return "running";
    case TaskStatus::ok:
      return "ok";
    case TaskStatus::failed:
      return "failed";
    case TaskStatus::timeout:
      return "timeout";
    case TaskStatus::skipped:
      return "skipped";
  }
  return "unknown";
}

void TaskSpec::validate(std::string_view prefix) const {
  require(position_m.allFinite(), prefix, "position_m", position_m.norm(), "finite values [m]");
  require(!std::isinf(yaw_rad), prefix, "yaw_rad", yaw_rad, "a finite value or NaN (keep)");
  check::require_positive(check::field(prefix, "timeout_s"), timeout_s, "s");
  check::require_positive(check::field(prefix, "tolerance_m"), tolerance_m, "m");
  check::require_non_negative(check::field(prefix, "duration_s"), duration_s, "s");
  check::require_positive(check::field(prefix, "grip_force_N"), grip_force_N, "N");
}

void SequencerConfig::validate(int arm_joints) const {
  const std::string_view p = "sequencer";
  if (arm_home_rad.size() != 0 && arm_home_rad.size() != arm_joints) {
    require(false, p, "arm_home_rad.size", static_cast<double>(arm_home_rad.size()),
            "one entry per arm joint (" + std::to_string(arm_joints) + ")");
  }
  require(arm_home_rad.allFinite(), p, "arm_home_rad", arm_home_rad.norm(), "finite values");
  arm_limits.validate("sequencer.arm_limits");
  require(arm_limits.velocity_max.size() == arm_joints, p, "arm_limits.size",
          static_cast<double>(arm_limits.velocity_max.size()),
          "one entry per arm joint (" + std::to_string(arm_joints) + ")");
  check::require_positive(check::field(p, "control_period_s"), control_period_s, "s");
  check::require_finite(check::field(p, "open_m"), open_m, "m");
  check::require_finite(check::field(p, "closed_m"), closed_m, "m");
  check::require_positive(check::field(p, "speed_tolerance_mps"), speed_tolerance_mps, "m/s");
  check::require_positive(check::field(p, "yaw_tolerance_rad"), yaw_tolerance_rad, "rad");
  check::require_positive(check::field(p, "joint_tolerance_rad"), joint_tolerance_rad, "rad");
  check::require_non_negative(check::field(p, "settle_s"), settle_s, "s");
  check::require_positive(check::field(p, "slip_tolerance_m"), slip_tolerance_m, "m");
  check::require_non_negative(check::field(p, "grasp_loss_s"), grasp_loss_s, "s");
}

TaskSequencer::TaskSequencer(std::vector<TaskSpec> tasks, const sim::ArmKinematics& arm,
                             SequencerConfig config)
    : tasks_(std::move(tasks)), arm_(arm), config_(std::move(config)) {
  config_.validate(arm_.size());
  if (config_.arm_home_rad.size() == 0) config_.arm_home_rad = Eigen::VectorXd::Zero(arm_.size());
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    TaskSpec& task = tasks_[i];
    if (task.name.empty()) task.name = std::string(to_string(task.kind));
    const std::string prefix = "tasks[" + std::to_string(i) + "] (" + task.name + ")";
    task.validate(prefix);
    TaskRecord record;
    record.name = task.name;
    record.kind = task.kind;
    records_.push_back(record);
  }
}

bool TaskSequencer::succeeded() const {
  if (!finished()) return false;
  for (const TaskRecord& r : records_) {
    if (r.status != TaskStatus::ok) return false;
  }
  return true;
}

Eigen::Vector3d TaskSequencer::tool_position_W(const TaskObservation& obs) const {
  return obs.X_WB * arm_.tool_position_B(obs.q_arm);
}

bool TaskSequencer::vehicle_at_goal(const TaskObservation& obs, double tolerance_m) const {
  const Eigen::Matrix3d R = obs.X_WB.linear();
  const double yaw_error = std::remainder(std::atan2(R(1, 0), R(0, 0)) - command_.vehicle_yaw_rad,
                                          2.0 * std::numbers::pi);
  return (obs.X_WB.translation() - command_.vehicle_goal_W).norm() <= tolerance_m &&
         obs.v_WB_mps.norm() <= config_.speed_tolerance_mps &&
         std::abs(yaw_error) <= config_.yaw_tolerance_rad;
}

bool TaskSequencer::plan_tool_goal(const TaskObservation& obs) {
  const TaskSpec& task = tasks_[static_cast<std::size_t>(current_)];
  tool_goal_B_ =
      task.frame == GoalFrame::vehicle ? tool_goal_B_ : obs.X_WB.inverse() * tool_goal_W_;
  const sim::IkResult ik = arm_.inverse_kinematics(tool_goal_B_, command_.arm_targets_rad);
  if (!ik.ok()) {
    finish(TaskStatus::failed, obs.t_s, "inverse kinematics: " + ik.reason);
    return false;
  }
  arm_trajectory_ = JointTrajectory::rest_to_rest(
      command_.arm_targets_rad, ik.q, config_.arm_limits, obs.t_s, config_.control_period_s);
  return true;
}

void TaskSequencer::start(const TaskObservation& obs) {
  const TaskSpec& task = tasks_[static_cast<std::size_t>(current_)];
  TaskRecord& record = records_[static_cast<std::size_t>(current_)];
  record.status = TaskStatus::running;
  record.start_s = obs.t_s;
  condition_since_s_ = std::numeric_limits<double>::quiet_NaN();
  tool_error_m_ = std::numeric_limits<double>::quiet_NaN();
  last_grasped_s_ = obs.t_s;
  const Eigen::Vector3d p = obs.X_WB.translation();
  switch (task.kind) {
    case TaskKind::take_off:
    case TaskKind::land:
      command_.vehicle_goal_W = Eigen::Vector3d(p.x(), p.y(), task.position_m.z());
      command_.vehicle_goal_changed = true;
      break;
    case TaskKind::go_to:
    case TaskKind::carry:
      command_.vehicle_goal_W = task.position_m;
      if (!std::isnan(task.yaw_rad)) command_.vehicle_yaw_rad = task.yaw_rad;
      command_.vehicle_goal_changed = true;
      break;
    case TaskKind::lift:
      command_.vehicle_goal_W += Eigen::Vector3d(0.0, 0.0, task.position_m.z());
      command_.vehicle_goal_changed = true;
      break;
    case TaskKind::reach:
    case TaskKind::place:
      if (task.frame == GoalFrame::vehicle) {
        tool_goal_B_ = task.position_m;
        tool_goal_W_ = obs.X_WB * tool_goal_B_;
      } else {
        tool_goal_W_ = task.position_m;
      }
      plan_tool_goal(obs);
      break;
    case TaskKind::grasp:
      command_.finger_target_m = config_.closed_m;
      command_.grip_force_N = task.grip_force_N;
      break;
    case TaskKind::release:
      command_.finger_target_m = config_.open_m;
      command_.grip_force_N = 0.0;
      command_.release_request = true;
      break;
    case TaskKind::retract:
      arm_trajectory_ =
          JointTrajectory::rest_to_rest(command_.arm_targets_rad, config_.arm_home_rad,
                                        config_.arm_limits, obs.t_s, config_.control_period_s);
      break;
    case TaskKind::hold:
      break;
  }
}

void TaskSequencer::finish(TaskStatus status, double t_s, std::string message) {
  TaskRecord& record = records_[static_cast<std::size_t>(current_)];
  record.status = status;
  record.end_s = t_s;
  record.message = std::move(message);
  ++current_;
  if (status != TaskStatus::ok && config_.stop_on_failure) {
    for (; current_ < static_cast<int>(tasks_.size()); ++current_) {
      records_[static_cast<std::size_t>(current_)].status = TaskStatus::skipped;
    }
  }
}

bool TaskSequencer::evaluate(const TaskObservation& obs) {
  const TaskSpec& task = tasks_[static_cast<std::size_t>(current_)];
  const double t = obs.t_s;
  if (obs.grasped) last_grasped_s_ = t;
  if (needs_grasp(task.kind) && t - last_grasped_s_ > config_.grasp_loss_s) {
    std::ostringstream out;
    out << "grasp lost at t = " << last_grasped_s_ << " s";
    finish(TaskStatus::failed, t, out.str());
    return true;
  }
  if (needs_grasp(task.kind) && obs.grasp_drift_m > config_.slip_tolerance_m) {
    std::ostringstream out;
    out << "the object slipped " << 100.0 * obs.grasp_drift_m << " cm in the gripper (tolerance "
        << 100.0 * config_.slip_tolerance_m << " cm) at t = " << t << " s";
    finish(TaskStatus::failed, t, out.str());
    return true;
  }
  // A condition that must hold continuously for settle_s.
  auto settled = [&](bool condition) {
    if (!condition) {
      condition_since_s_ = std::numeric_limits<double>::quiet_NaN();
      return false;
    }
    if (std::isnan(condition_since_s_)) condition_since_s_ = t;
    return t - condition_since_s_ >= config_.settle_s - 1e-9;
  };
  bool ok = false;
  switch (task.kind) {
    case TaskKind::take_off:
    case TaskKind::go_to:
    case TaskKind::carry:
    case TaskKind::lift:
      ok = vehicle_at_goal(obs, task.tolerance_m);
      break;
    case TaskKind::land:
      ok = obs.landed || vehicle_at_goal(obs, task.tolerance_m);
      break;
    case TaskKind::reach:
    case TaskKind::place:
      if (arm_trajectory_.finished(t)) {
        const Eigen::Vector3d goal_W = task.frame == GoalFrame::vehicle
                                           ? Eigen::Vector3d(obs.X_WB * tool_goal_B_)
                                           : tool_goal_W_;
        tool_error_m_ = (tool_position_W(obs) - goal_W).norm();
        ok = tool_error_m_ <= task.tolerance_m;
        if (!ok && task.frame == GoalFrame::world && !plan_tool_goal(obs)) return true;
      }
      break;
    case TaskKind::grasp:
      ok = settled(obs.grasped);
      if (ok) command_.attach_request = true;
      break;
    case TaskKind::release:
      ok = settled(!obs.object_contact);
      break;
    case TaskKind::retract:
      ok = arm_trajectory_.finished(t) &&
           (obs.q_arm - config_.arm_home_rad).cwiseAbs().maxCoeff() <= config_.joint_tolerance_rad;
      break;
    case TaskKind::hold:
      ok = t - records_[static_cast<std::size_t>(current_)].start_s >= task.duration_s - 1e-9;
      break;
  }
  if (ok) {
    finish(TaskStatus::ok, t);
    return true;
  }
  if (t - records_[static_cast<std::size_t>(current_)].start_s >= task.timeout_s - 1e-9) {
    std::ostringstream out;
    out << "not done after " << task.timeout_s << " s";
    if (is_tool_task(task.kind) && !std::isnan(tool_error_m_)) {
      out << " (tool " << tool_error_m_ << " m from its goal)";
    }
    finish(TaskStatus::timeout, t, out.str());
    return true;
  }
  return false;
}

TaskCommand TaskSequencer::step(const TaskObservation& obs) {
  if (obs.q_arm.size() != arm_.size()) {
    throw std::invalid_argument("TaskSequencer::step: q_arm has " +
                                std::to_string(obs.q_arm.size()) + " entries: expected " +
                                std::to_string(arm_.size()));
  }
  if (!initialized_) {
    command_.vehicle_goal_W = obs.X_WB.translation();
    const Eigen::Matrix3d R = obs.X_WB.linear();
    command_.vehicle_yaw_rad = std::atan2(R(1, 0), R(0, 0));
    command_.arm_targets_rad = obs.q_arm;
    command_.finger_target_m = config_.open_m;
    arm_trajectory_ = JointTrajectory::hold(obs.q_arm, obs.t_s);
    initialized_ = true;
  }
  command_.arm_targets_rad = arm_trajectory_.position(obs.t_s);
  command_.vehicle_goal_changed = false;
  command_.attach_request = false;
  command_.release_request = false;
  // Start tasks and evaluate them; a task that ends at once lets the next one start in the same
  // period (at most once per task).
  while (!finished()) {
    TaskRecord& record = records_[static_cast<std::size_t>(current_)];
    if (record.status == TaskStatus::pending) {
      start(obs);
      if (record.status != TaskStatus::running) continue;  // failed at start
    }
    if (!evaluate(obs)) break;
  }
  command_.arm_targets_rad = arm_trajectory_.position(obs.t_s);
  command_.finished = finished();
  return command_;
}

}  // namespace aerowrench::runtime
