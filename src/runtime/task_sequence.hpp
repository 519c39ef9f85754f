#pragma once
// A manipulation task sequence (take off, go to, reach, grasp, lift, carry, place, release,
// retract, land, hold) and its sequencer. Pure data in and out, no Bullet: the co-simulation
// steps it once per control period with what it observes (vehicle pose, arm joint positions,
// grasp state, time) and applies what it returns (vehicle position goal, arm servo targets,
// gripper command); each task's record (name, status, start and end time, message) is what
// summary.json `tasks` lists.
//
// Tasks, their commands and success conditions (tolerances from TaskSpec/SequencerConfig):
//   take_off  vehicle goal (x₀, y₀, position.z) from its position at the start; ok when within
//             tolerance_m of it, slower than the speed tolerance and with its yaw within the
//             yaw tolerance of the yaw goal (a go_to that turns ends after the turn, so that a
//             reach after it is planned for the vehicle's final heading).
//   go_to     vehicle goal `position` (world) [and yaw]; ok as take_off.
//   carry     as go_to, but fails when the grasp is lost (longer than grasp_loss_s) or slips.
//   lift      vehicle goal = the current goal + (0, 0, position.z); ok as take_off; fails when the
//             grasp is lost or slips.
//   reach     tool goal `position` in `frame` (vehicle base B, or world W converted with the
//             vehicle pose at the start); arm joint targets follow a quintic joint trajectory
//             (joint_trajectory.hpp) to the inverse-kinematics solution (ArmKinematics, any
//             serial chain, seeded with the current arm targets); ok when the trajectory has ended
//             and the tool point (X_WB · FK(q)) is within tolerance_m of the goal. A world goal
//             missed at the trajectory's end (the vehicle drifted) is re-solved from the current
//             pose. Fails at once when the goal is unreachable (reason from the IK).
//   place     as reach, but fails when the grasp is lost or slips.
// A grasp slips when the object has moved more than slip_tolerance_m in the gripper since it was
// first grasped (TaskObservation::grasp_drift_m): a friction grasp that lets the object slide is
// a failed carry, not a success with a moved object.
//   grasp     gripper closes (finger target closed_m, force limit grip_force_N); ok when the
//             grasp has been reported continuously for settle_s; then an attachment request.
//   release   gripper opens (finger target open_m), a request to remove an attachment; ok when
//             no finger has touched the object for settle_s.
//   retract   arm to SequencerConfig::arm_home_rad along a joint trajectory; ok at its end with
//             every joint within joint_tolerance_rad.
//   land      vehicle goal (x₀, y₀, position.z); ok when the observation says landed, or within
//             tolerance_m and slower than the speed tolerance.
//   hold      nothing changes; ok after duration_s.
// Every task also ends with status timeout after timeout_s. After a failure or timeout the
// remaining tasks are skipped (stop_on_failure) or run on.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/joint_trajectory.hpp"
#include "sim/model/arm_kinematics.hpp"

namespace aerowrench::runtime {

enum class TaskKind {
  take_off,
  go_to,
  reach,
  grasp,
  lift,
  carry,
  place,
  release,
  retract,
  land,
  hold
};
std::string_view to_string(TaskKind kind);
// Parses the names above; throws std::invalid_argument listing them.
TaskKind task_kind_from_string(std::string_view name);

enum class GoalFrame { vehicle, world };

enum class TaskStatus { pending, running, ok, failed, timeout, skipped };
std::string_view to_string(TaskStatus status);

struct TaskSpec {
  TaskKind kind = TaskKind::hold;
  std::string name;  // in the records; empty: the kind's name
  // take_off/land: z = altitude [m] (W); go_to/carry: goal [m] (W); lift: z = climb [m];
  // reach/place: tool goal [m] in `frame`.
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double yaw_rad = std::numeric_limits<double>::quiet_NaN();  // go_to/carry; NaN: keep
  GoalFrame frame = GoalFrame::world;                         // reach/place
  double timeout_s = 10.0;                                    // > 0
  double tolerance_m = 0.03;  // position tolerance of the success condition [m], > 0
  double duration_s = 0.0;    // hold: how long [s], >= 0
  double grip_force_N = 5.0;  // grasp: force limit per finger [N], > 0

  // Throws std::invalid_argument naming `prefix`.field, its value and what was expected.
  void validate(std::string_view prefix = "task") const;
};

struct SequencerConfig {
  Eigen::VectorXd arm_home_rad;       // chain joint positions of retract (empty: all zero)
  JointMotionLimits arm_limits;       // of the chain joints (arm trajectories)
  double control_period_s = 0.01;     // > 0; trajectories end on a period
  double open_m = 0.03;               // finger target when open [m]
  double closed_m = 0.0;              // finger target when closing [m]
  double speed_tolerance_mps = 0.1;   // vehicle "at rest" [m/s], > 0
  double yaw_tolerance_rad = 0.05;    // vehicle yaw "at its goal" [rad], > 0
  double joint_tolerance_rad = 0.02;  // retract [rad], > 0
  double settle_s = 0.2;              // grasp/release must hold this long [s], >= 0
  double grasp_loss_s = 0.1;          // a grasp gap shorter than this is not a loss [s], >= 0
  double slip_tolerance_m = 0.01;     // object drift in the gripper that fails a task [m], > 0
  bool stop_on_failure = true;

  void validate(int arm_joints) const;  // throws std::invalid_argument
};

struct TaskObservation {
  double t_s = 0.0;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // vehicle base pose
  Eigen::Vector3d v_WB_mps = Eigen::Vector3d::Zero();      // vehicle velocity
  Eigen::VectorXd q_arm;  // arm chain joint positions (ArmKinematics order)
  bool grasped = false;   // GraspStatus::grasped
  // Distance of the object from where it sat in the gripper (tool frame) when first grasped [m];
  // NaN while not grasped.
  double grasp_drift_m = std::numeric_limits<double>::quiet_NaN();
  bool object_contact = false;  // GraspStatus::any_contact
  bool landed = false;          // e.g. feet touching the ground
};

struct TaskCommand {
  Eigen::Vector3d vehicle_goal_W = Eigen::Vector3d::Zero();  // position goal [m]
  double vehicle_yaw_rad = 0.0;                              // yaw goal [rad]
  bool vehicle_goal_changed = false;                         // true in the period the goal changed
  Eigen::VectorXd arm_targets_rad;  // servo targets of the chain joints this period
  double finger_target_m = 0.0;     // servo target of each finger [m]
  double grip_force_N = 0.0;        // finger force limit while closing; 0 when open
  bool attach_request = false;      // a grasp succeeded: attach now if attachments are used
  bool release_request = false;     // release started: remove any attachment now
  bool finished = false;            // every task has ended
};

struct TaskRecord {
  std::string name;
  TaskKind kind = TaskKind::hold;
  TaskStatus status = TaskStatus::pending;
  double start_s = std::numeric_limits<double>::quiet_NaN();
  double end_s = std::numeric_limits<double>::quiet_NaN();
  std::string message;  // why it failed, or empty
};

class TaskSequencer {
 public:
  // Validates the tasks and config; `arm` (any serial chain: ArmKinematics solves reach/place
  // goals in closed form for the shipped arm, numerically otherwise) must outlive the sequencer.
  TaskSequencer(std::vector<TaskSpec> tasks, const sim::ArmKinematics& arm, SequencerConfig config);

  // One control period. The first call takes the vehicle position and arm joints as the hold
  // command. Observations must come in increasing time.
  TaskCommand step(const TaskObservation& observation);

  const std::vector<TaskRecord>& records() const { return records_; }
  bool finished() const { return current_ >= static_cast<int>(tasks_.size()); }
  bool succeeded() const;                        // finished and every task ok
  int current_task() const { return current_; }  // index of the running task (or size())

 private:
  void start(const TaskObservation& obs);
  void finish(TaskStatus status, double t_s, std::string message = {});
  // Returns true when the task ended (records_ updated).
  bool evaluate(const TaskObservation& obs);
  bool plan_tool_goal(const TaskObservation& obs);
  Eigen::Vector3d tool_position_W(const TaskObservation& obs) const;
  bool vehicle_at_goal(const TaskObservation& obs, double tolerance_m) const;

  std::vector<TaskSpec> tasks_;
  const sim::ArmKinematics& arm_;
  SequencerConfig config_;
  std::vector<TaskRecord> records_;
  int current_ = 0;
  bool initialized_ = false;
  TaskCommand command_;
  JointTrajectory arm_trajectory_;
  Eigen::Vector3d tool_goal_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tool_goal_B_ = Eigen::Vector3d::Zero();
  double condition_since_s_ = std::numeric_limits<double>::quiet_NaN();
  double last_grasped_s_ = 0.0;
  double tool_error_m_ = std::numeric_limits<double>::quiet_NaN();  // reach/place, last checked
};

}  // namespace aerowrench::runtime
