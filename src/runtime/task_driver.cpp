#include "runtime/task_driver.hpp"

#include <algorithm>
#include <cmath>

#include "control/angle_wrap.hpp"
#include "sim/world/ground_contact.hpp"

namespace aerowrench::runtime {

TaskDriver::TaskDriver(Plant& plant, const CoSimulationConfig& config, ReferenceFunction reference)
    : plant_(plant), config_(config), fallback_(std::move(reference)) {
  const double v = config.vehicle_speed_mps, a = config.vehicle_accel_mps2;
  goal_limits_.velocity_max = Eigen::Vector4d(v, v, v, config.vehicle_yaw_rate_radps);
  goal_limits_.acceleration_max = Eigen::Vector4d(a, a, a, config.vehicle_yaw_rate_radps);
}

ReferenceWorld TaskDriver::reference(double t_s) {
  ReferenceWorld r;
  if (!goal_move_) {
    r = fallback_(t_s);
  } else {
    const JointTrajectorySample g = goal_move_->sample(t_s);
    r.p_W_m = g.q.head<3>();
    r.v_W_mps = g.qd.head<3>();
    r.a_W_mps2 = g.qdd.head<3>();
    r.yaw_rad = g.q[3];
    r.yaw_rate_radps = g.qd[3];
    r.yaw_accel_radps2 = g.qdd[3];
  }
  last_reference_ = r;
  return r;
}

void TaskDriver::step(double t_s) {
  sim::Robot& robot = plant_.robot();
  sim::GraspMonitor* monitor = plant_.monitor();
  TaskObservation obs;
  obs.t_s = t_s;
  obs.X_WB = robot.base_pose_W();
  obs.v_WB_mps = robot.base_linear_velocity_W();
  obs.q_arm = plant_.arm_joint_positions();
  if (monitor) {
    obs.grasped = monitor->status().grasped;
    obs.object_contact = monitor->status().any_contact;
    if (obs.grasped) {
      const Eigen::Vector3d p_T = monitor->status().p_object_T_m;
      if (!grasp_offset_T_) {
        grasp_offset_T_ = p_T;
        max_grasp_drift_m_ = 0.0;
      }
      obs.grasp_drift_m = (p_T - *grasp_offset_T_).norm();
      max_grasp_drift_m_ = std::max(max_grasp_drift_m_, obs.grasp_drift_m);
      if (obs.grasp_drift_m > config_.sequencer.slip_tolerance_m && std::isnan(slip_s_)) {
        slip_s_ = t_s;
      }
    }
  }
  obs.landed = t_s > 0 && !sim::links_touching_ground(plant_.world(), robot).empty();
  const TaskCommand cmd = plant_.sequencer()->step(obs);

  sim::ServoSet& servos = *plant_.servos();
  Eigen::VectorXd targets = servos.targets();
  for (int i = 0; i < plant_.arm()->size(); ++i) {
    targets[plant_.arm_servo(i)] = cmd.arm_targets_rad[i];
  }
  servos.set_targets(targets);
  if (sim::GripperDrive* gripper = plant_.gripper()) {
    if (cmd.grip_force_N > 0.0) {
      gripper->close(cmd.grip_force_N);
    } else {
      gripper->open();
    }
  }
  if (monitor && cmd.attach_request && config_.use_attachment) {
    monitor->attach(config_.physics_dt_s);
  }
  if (monitor && cmd.release_request) monitor->release();
  if (cmd.vehicle_goal_changed) {
    const ReferenceWorld from = last_reference_ ? *last_reference_ : fallback_(t_s);
    Eigen::Vector4d q0, q1;
    q0 << from.p_W_m, from.yaw_rad;
    q1 << cmd.vehicle_goal_W,
        from.yaw_rad + control::wrap_to_pi(cmd.vehicle_yaw_rad - from.yaw_rad);
    goal_move_ =
        JointTrajectory::rest_to_rest(q0, q1, goal_limits_, t_s, config_.controller.period_s);
  }
}

}  // namespace aerowrench::runtime
