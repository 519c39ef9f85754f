// Tests of the task sequencer against a fake plant: a vehicle that moves to its goal at a
// bounded speed, arm servos that follow their targets one period late, fingers that close at a
// bounded speed and stop on a 4 cm box, and a box that rides with the gripper while grasped.
// A whole pick-and-place succeeds with every record ok, in time order, the box ends where it was
// placed and the arm targets never move faster than the planned limits; an unreachable goal
// fails at once and skips the rest; a grasp of nothing times out; a box lost while carrying
// fails the carry. Last, the sequencer drives the real arm, gripper and grasp monitor in Bullet.

#include "runtime/task_sequence.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "sim/actuators/gripper_drive.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/objects/grasp_monitor.hpp"
#include "sim/objects/scene_objects.hpp"
#include "sim/world/world.hpp"
#include "support/pelican_arm_chain.hpp"
#include "support/pelican_arm_gripper.hpp"

namespace aerowrench::runtime {
namespace {

constexpr double kPeriod = 0.01;
constexpr double kLandedZ = 0.19;  // base height with the feet on the ground [m]

const sim::ArmKinematics& arm() {
  static const sim::UrdfModel model =
      sim::parse_urdf_file(std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican_arm.urdf");
  static const sim::ArmKinematics kinematics(model, test::pelican_arm_chain_spec());
  return kinematics;
}

SequencerConfig config() {
  SequencerConfig c;
  c.arm_limits.velocity_max = Eigen::Vector3d(3.0, 2.25, 3.0);
  c.arm_limits.acceleration_max = Eigen::Vector3d::Constant(20.0);
  c.control_period_s = kPeriod;
  return c;
}

struct FakePlant {
  double t = 0.0;
  Eigen::Vector3d p_W{0.0, 0.0, kLandedZ};
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::VectorXd q = Eigen::Vector3d::Zero();
  double finger = 0.03;
  Eigen::Vector3d box_W{1.0, 0.0, 0.52};
  bool holding = false;
  bool box_present = true;
  double contact_finger_m = 0.019;  // fingers stop here on the 4 cm box

  TaskObservation observe() const {
    TaskObservation obs;
    obs.t_s = t;
    obs.X_WB.translation() = p_W;
    obs.v_WB_mps = v_W;
    obs.q_arm = q;
    const bool contact = touching();
    obs.object_contact = contact;
    obs.grasped = contact && finger <= contact_finger_m + 1e-9;
    obs.landed = p_W.z() <= kLandedZ + 1e-9;
    return obs;
  }
  Eigen::Vector3d tool_W() const { return p_W + arm().tool_position_B(q); }
  bool touching() const {
    return box_present && (tool_W() - box_W).norm() < 0.01 && finger <= contact_finger_m + 1e-3;
  }
  void apply(const TaskCommand& cmd) {
    const Eigen::Vector3d step = cmd.vehicle_goal_W - p_W;
    const double max_step = 0.5 * kPeriod;  // 0.5 m/s
    const Eigen::Vector3d move =
        step.norm() > max_step ? Eigen::Vector3d(step.normalized() * max_step) : step;
    p_W = (p_W + move).cwiseMax(Eigen::Vector3d(-1e9, -1e9, kLandedZ));
    v_W = move / kPeriod;
    q = cmd.arm_targets_rad;  // reached at the next observation: one period late
    const double finger_step = 0.1 * kPeriod;
    finger += std::clamp(cmd.finger_target_m - finger, -finger_step, finger_step);
    const bool near = box_present && (tool_W() - box_W).norm() < 0.01;
    if (near && !holding) finger = std::max(finger, contact_finger_m);
    holding = near && finger <= contact_finger_m + 1e-9 && cmd.grip_force_N > 0.0;
    if (holding) box_W = tool_W();
    t += kPeriod;
  }
};

std::vector<TaskRecord> run(TaskSequencer& seq, FakePlant& plant, double t_end,
                            double drop_at_s = -1.0) {
  Eigen::VectorXd previous_targets;
  while (plant.t < t_end && !seq.finished()) {
    if (drop_at_s >= 0.0 && plant.t >= drop_at_s) plant.box_present = false;
    const TaskCommand cmd = seq.step(plant.observe());
    if (previous_targets.size() == 3) {
      const Eigen::VectorXd dq = (cmd.arm_targets_rad - previous_targets).cwiseAbs();
      EXPECT_LE((dq - config().arm_limits.velocity_max * kPeriod).maxCoeff(), 1e-12)
          << "t " << plant.t;
    }
    previous_targets = cmd.arm_targets_rad;
    plant.apply(cmd);
  }
  return seq.records();
}

TaskSpec task(TaskKind kind, const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) {
  TaskSpec spec;
  spec.kind = kind;
  spec.position_m = p;
  return spec;
}

TEST(TaskSequencer, PickAndPlaceSucceeds) {
  std::vector<TaskSpec> tasks = {
      task(TaskKind::take_off, {0, 0, 1.0}),
      task(TaskKind::go_to, {0.9, 0.0, 0.75}),
      task(TaskKind::reach, {1.0, 0.0, 0.52}),
      task(TaskKind::grasp),
      task(TaskKind::lift, {0, 0, 0.2}),
      task(TaskKind::carry, {-0.5, 0.4, 0.95}),
      task(TaskKind::place, {-0.4, 0.4, 0.72}),
      task(TaskKind::release),
      task(TaskKind::retract),
      task(TaskKind::land, {0, 0, kLandedZ}),
  };
  tasks[2].tolerance_m = 0.005;
  tasks[6].tolerance_m = 0.005;
  TaskSequencer seq(tasks, arm(), config());
  FakePlant plant;
  const auto records = run(seq, plant, 60.0);
  ASSERT_TRUE(seq.succeeded());
  ASSERT_EQ(records.size(), tasks.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].status, TaskStatus::ok) << records[i].name << ": " << records[i].message;
    EXPECT_EQ(records[i].name, std::string(to_string(tasks[i].kind)));
    EXPECT_LE(records[i].start_s, records[i].end_s);
    if (i > 0) {
      EXPECT_LE(records[i - 1].end_s, records[i].start_s);
    }
  }
  // The box was carried and put down where place put the tool.
  EXPECT_LT((plant.box_W - Eigen::Vector3d(-0.4, 0.4, 0.72)).norm(), 0.005 + 1e-9);
  EXPECT_FALSE(plant.holding);
  EXPECT_NEAR(plant.p_W.z(), kLandedZ, 1e-9);
  EXPECT_LT(plant.q.cwiseAbs().maxCoeff(), config().joint_tolerance_rad);
  // Take-off ended at 1 m climbed at 0.5 m/s: about 1.6 s.
  EXPECT_NEAR(records[0].end_s, (1.0 - kLandedZ) / 0.5, 0.05);
}

TEST(TaskSequencer, VehicleFrameReach) {
  TaskSpec reach = task(TaskKind::reach, {0.1, 0.05, -0.25});
  reach.frame = GoalFrame::vehicle;
  reach.tolerance_m = 1e-6;
  TaskSequencer seq({task(TaskKind::take_off, {0, 0, 1.0}), reach}, arm(), config());
  FakePlant plant;
  run(seq, plant, 20.0);
  ASSERT_TRUE(seq.succeeded()) << seq.records()[1].message;
  EXPECT_LT((arm().tool_position_B(plant.q) - reach.position_m).norm(), 1e-6);
}

// A vehicle that turns: its yaw follows the yaw goal at 0.5 rad/s, the position is held, the arm
// servos follow their targets one period late.
struct TurningPlant {
  double t = 0.0;
  Eigen::Vector3d p_W{0.0, 0.0, 1.0};
  double yaw_rad = 0.0;
  Eigen::VectorXd q = Eigen::Vector3d::Zero();

  Eigen::Isometry3d X_WB() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = p_W;
    X.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return X;
  }
  TaskObservation observe() const {
    TaskObservation obs;
    obs.t_s = t;
    obs.X_WB = X_WB();
    obs.q_arm = q;
    return obs;
  }
  Eigen::Vector3d tool_W() const { return X_WB() * arm().tool_position_B(q); }
  void apply(const TaskCommand& cmd) {
    const double step = 0.5 * kPeriod;
    yaw_rad += std::clamp(cmd.vehicle_yaw_rad - yaw_rad, -step, step);
    q = cmd.arm_targets_rad;
    t += kPeriod;
  }
};

// Issue 5: a go_to that turns the vehicle ended as soon as the position was reached, before the
// turn; the world-frame reach after it was planned and judged against a vehicle still turning,
// and the turn then swept the tool off its goal. Turned by 90°, the world goal 0.18 m ahead of
// the vehicle in W (+x) is on its right (−y of B).
TEST(TaskSequencer, WorldReachAfterATurnEndsAtTheGoal) {
  TaskSpec turn = task(TaskKind::go_to, {0.0, 0.0, 1.0});
  turn.yaw_rad = std::numbers::pi / 2.0;
  TaskSpec reach = task(TaskKind::reach, {0.18, 0.0, 0.85});
  reach.frame = GoalFrame::world;
  reach.tolerance_m = 0.03;  // as in arm_swing
  TaskSpec hold = task(TaskKind::hold);
  hold.duration_s = 2.0;
  TaskSequencer seq({turn, reach, hold}, arm(), config());
  TurningPlant plant;
  while (plant.t < 20.0 && !seq.finished()) plant.apply(seq.step(plant.observe()));
  ASSERT_TRUE(seq.succeeded()) << seq.records()[1].message;
  // The turn takes (π/2) / (0.5 rad/s) = 3.14 s; go_to ends once the yaw is within tolerance.
  EXPECT_NEAR(seq.records()[0].end_s, (std::numbers::pi / 2.0 - config().yaw_tolerance_rad) / 0.5,
              0.02);
  EXPECT_NEAR(plant.yaw_rad, std::numbers::pi / 2.0, 1e-9);
  // Reached after the turn, the tool stays at the goal (in the plant the servos follow exactly;
  // only the yaw tolerance is left: 0.05 rad at 0.18 m from the yaw axis).
  EXPECT_LT((plant.tool_W() - reach.position_m).norm(), 0.01)
      << "tool at " << plant.tool_W().transpose();
}

TEST(TaskSequencer, UnreachableGoalFailsAndSkipsTheRest) {
  TaskSequencer seq({task(TaskKind::take_off, {0, 0, 1.5}), task(TaskKind::reach, {1.0, 0.0, 0.52}),
                     task(TaskKind::grasp), task(TaskKind::land, {0, 0, kLandedZ})},
                    arm(), config());
  FakePlant plant;
  const auto records = run(seq, plant, 20.0);
  ASSERT_TRUE(seq.finished());
  EXPECT_FALSE(seq.succeeded());
  EXPECT_EQ(records[0].status, TaskStatus::ok);
  EXPECT_EQ(records[1].status, TaskStatus::failed);
  EXPECT_NE(records[1].message.find("reaches"), std::string::npos) << records[1].message;
  EXPECT_EQ(records[1].start_s, records[1].end_s);
  EXPECT_EQ(records[2].status, TaskStatus::skipped);
  EXPECT_EQ(records[3].status, TaskStatus::skipped);
  // Afterwards the sequencer holds the last goal.
  const TaskCommand cmd = seq.step(plant.observe());
  EXPECT_TRUE(cmd.finished);
  EXPECT_NEAR(cmd.vehicle_goal_W.z(), 1.5, 1e-12);
}

TEST(TaskSequencer, GraspOfNothingTimesOut) {
  TaskSpec grasp = task(TaskKind::grasp);
  grasp.timeout_s = 1.0;
  TaskSequencer seq({grasp}, arm(), config());
  FakePlant plant;
  plant.box_present = false;
  const auto records = run(seq, plant, 5.0);
  ASSERT_TRUE(seq.finished());
  EXPECT_EQ(records[0].status, TaskStatus::timeout);
  EXPECT_NEAR(records[0].end_s - records[0].start_s, 1.0, kPeriod + 1e-9);
}

TEST(TaskSequencer, LosingTheBoxFailsTheCarry) {
  std::vector<TaskSpec> tasks = {task(TaskKind::take_off, {0, 0, 1.0}),
                                 task(TaskKind::go_to, {0.9, 0.0, 0.75}),
                                 task(TaskKind::reach, {1.0, 0.0, 0.52}), task(TaskKind::grasp),
                                 task(TaskKind::carry, {-0.5, 0.4, 0.95})};
  TaskSequencer seq(tasks, arm(), config());
  FakePlant plant;
  // Find when the carry starts with a dry run, then drop the box 0.5 s into it.
  {
    TaskSequencer dry(tasks, arm(), config());
    FakePlant p;
    run(dry, p, 60.0);
    ASSERT_TRUE(dry.succeeded());
    const double drop = dry.records()[4].start_s + 0.5;
    const auto records = run(seq, plant, 60.0, drop);
    EXPECT_EQ(records[4].status, TaskStatus::failed);
    EXPECT_NE(records[4].message.find("grasp lost"), std::string::npos) << records[4].message;
    EXPECT_NEAR(records[4].end_s, drop + config().grasp_loss_s, 2 * kPeriod);
  }
}

// A box that slides in the gripper (2 cm/s from 0.5 s into the carry) fails the carry once it has
// moved the slip tolerance (1 cm): 0.5 s later, with the distance in the message.
TEST(TaskSequencer, ASlippingBoxFailsTheCarry) {
  const std::vector<TaskSpec> tasks = {
      task(TaskKind::take_off, {0, 0, 1.0}), task(TaskKind::go_to, {0.9, 0.0, 0.75}),
      task(TaskKind::reach, {1.0, 0.0, 0.52}), task(TaskKind::grasp),
      task(TaskKind::carry, {-0.5, 0.4, 0.95})};
  TaskSequencer dry(tasks, arm(), config());
  FakePlant p;
  run(dry, p, 60.0);
  ASSERT_TRUE(dry.succeeded());
  const double slip_from = dry.records()[4].start_s + 0.5;
  const double slip_mps = 0.02;

  TaskSequencer seq(tasks, arm(), config());
  FakePlant plant;
  while (plant.t < 60.0 && !seq.finished()) {
    TaskObservation obs = plant.observe();
    if (obs.grasped) obs.grasp_drift_m = slip_mps * std::max(0.0, plant.t - slip_from);
    plant.apply(seq.step(obs));
  }
  const TaskRecord& carry = seq.records()[4];
  EXPECT_EQ(carry.status, TaskStatus::failed);
  EXPECT_NE(carry.message.find("slipped"), std::string::npos) << carry.message;
  EXPECT_NEAR(carry.end_s, slip_from + config().slip_tolerance_m / slip_mps, 2 * kPeriod);
  EXPECT_FALSE(seq.succeeded());
}

// Reach needs no closed-form arm: yaw + three pitch joints (test/sim/data/ik_yaw_3pitch.urdf)
// reach a vehicle-frame goal through the numeric inverse kinematics, the servos following their
// targets one period late.
TEST(TaskSequencer, ReachWithAnArmWithoutClosedForm) {
  const sim::UrdfModel model = sim::parse_urdf_file(std::filesystem::path(AEROWRENCH_SOURCE_DIR) /
                                                    "test/sim/data/ik_yaw_3pitch.urdf");
  sim::ArmChainSpec spec;
  spec.joints = {"yaw", "pitch_1", "pitch_2", "pitch_3"};
  spec.p_tool_L_m = Eigen::Vector3d(0.0, 0.0, -0.08);
  const sim::ArmKinematics four(model, spec);
  ASSERT_FALSE(four.has_closed_form_ik());
  SequencerConfig c = config();
  c.arm_limits.velocity_max = Eigen::Vector4d::Constant(2.0);
  c.arm_limits.acceleration_max = Eigen::Vector4d::Constant(20.0);
  TaskSpec reach =
      task(TaskKind::reach, four.tool_position_B(Eigen::Vector4d(0.5, 0.6, -0.4, 0.3)));
  reach.frame = GoalFrame::vehicle;
  reach.tolerance_m = 1e-6;
  TaskSequencer seq({reach}, four, c);
  TaskObservation obs;
  obs.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  obs.q_arm = Eigen::Vector4d::Zero();
  while (obs.t_s < 10.0 && !seq.finished()) {
    obs.q_arm = seq.step(obs).arm_targets_rad;
    obs.t_s += kPeriod;
  }
  ASSERT_TRUE(seq.succeeded()) << seq.records()[0].message;
  EXPECT_LT((four.tool_position_B(obs.q_arm) - reach.position_m).norm(), 1e-6);
}

TEST(TaskSequencer, RejectsBadInput) {
  EXPECT_EQ(task_kind_from_string("carry"), TaskKind::carry);
  EXPECT_THROW(task_kind_from_string("juggle"), std::invalid_argument);
  TaskSpec bad = task(TaskKind::hold);
  bad.timeout_s = 0.0;
  try {
    TaskSequencer seq({bad}, arm(), config());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tasks[0] (hold).timeout_s = 0"), std::string::npos)
        << e.what();
  }
  SequencerConfig c = config();
  c.arm_limits.velocity_max = Eigen::Vector2d(1, 1);
  c.arm_limits.acceleration_max = Eigen::Vector2d(1, 1);
  EXPECT_THROW(TaskSequencer({}, arm(), c), std::invalid_argument);
  TaskSequencer seq({task(TaskKind::hold)}, arm(), config());
  TaskObservation obs;
  obs.q_arm = Eigen::Vector2d::Zero();
  EXPECT_THROW(seq.step(obs), std::invalid_argument);
}

constexpr double kDt = 1e-3;
constexpr int kStepsPerPeriod = 10;
const std::filesystem::path kUrdfDir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

// The task sequencer driving the real pieces in Bullet, wired as the co-simulation would wire
// them (per 10 ms control period: observe, TaskSequencer::step, servo targets, gripper command;
// per 1 ms physics step: ServoSet::apply, GripperDrive::apply, World::step, GraspMonitor::update):
// the pelican_arm on a fixed base 1 m up folds (so that its sweep clears the table: the hanging
// tool is below the table top), reaches over a 0.2 kg, 4 cm box on a table, grasps it by
// friction, lifts it 6 cm with the arm, puts it back, releases it and retracts. Every task
// succeeds; the box rose with the gripper and ends on the table at rest.
//
// The arm servos are 10× stiffer than urdf/pelican_arm.yaml's (kp 30/30/10 N m/rad): with the
// shipped kp = 3 N m/rad on joint 2, the arm's own weight and the box (about 0.4 N m at
// 0.2 m) would sag the tool by ~2.5 cm, more than a 4 cm box allows.

TEST(TaskSequencerBullet, ArmPicksLiftsAndPutsBackABox) {
  sim::World world;
  sim::RobotOptions options;
  options.fixed_base = true;
  options.X_WB.translation() = Eigen::Vector3d(0, 0, 1);
  sim::Robot& robot = world.load_robot(kUrdfDir / "pelican_arm.urdf", options);
  robot.set_joint_position(robot.joint_index("finger_left_joint"), 0.03);
  robot.set_joint_position(robot.joint_index("finger_right_joint"), 0.03);
  std::vector<sim::ServoParams> arm_servos;
  for (sim::ServoParams p : sim::load_vehicle_config(kUrdfDir / "pelican_arm.yaml").servos) {
    if (p.joint.rfind("arm_joint_", 0) != 0) continue;
    p.kp *= 10.0;
    p.kd *= 3.0;
    arm_servos.push_back(p);
  }
  sim::ServoSet servos(arm_servos, robot);
  sim::GripperDrive gripper(robot, test::pelican_arm_gripper_drive(robot.model()));
  sim::SceneObjects objects(world);
  objects.add(
      sim::table_spec("table", Eigen::Vector3d(0.3, 0.3, 0.7), Eigen::Vector3d(0.22, 0.0, 0.70)));
  sim::SceneObjectSpec box;
  box.name = "box";
  box.geometry.box_size_m = Eigen::Vector3d::Constant(0.04);
  box.mass_kg = 0.2;
  box.X_WO.translation() = Eigen::Vector3d(0.10, 0.0, 0.72);
  const int b = objects.add(box);
  sim::GraspMonitor monitor(world, robot, objects, b,
                            test::pelican_arm_grasp_monitor(robot.model()));
  const sim::ArmKinematics arm(robot.model(), test::pelican_arm_chain_spec());
  ASSERT_EQ(servos.size(), arm.size());

  auto reach = [](TaskKind kind, const Eigen::Vector3d& p_W) {
    TaskSpec t;
    t.kind = kind;
    t.position_m = p_W;
    t.tolerance_m = 0.01;
    t.timeout_s = 5.0;
    return t;
  };
  std::vector<TaskSpec> tasks = {
      reach(TaskKind::reach, {0.02, 0.0, 0.76}),  // fold: elbow back, clear of the table
      reach(TaskKind::reach, {0.10, 0.0, 0.80}),  // above the box
      reach(TaskKind::reach, {0.10, 0.0, 0.73}),  // pads around it, clear of the table
      reach(TaskKind::grasp, Eigen::Vector3d::Zero()),
      reach(TaskKind::place, {0.10, 0.0, 0.79}),  // lift with the arm
      reach(TaskKind::place, {0.10, 0.0, 0.732}),
      reach(TaskKind::release, Eigen::Vector3d::Zero()),
      reach(TaskKind::reach, {0.10, 0.0, 0.80}),
      reach(TaskKind::reach, {0.02, 0.0, 0.76}),
      reach(TaskKind::retract, Eigen::Vector3d::Zero()),
  };
  tasks[0].name = "fold";
  tasks[1].name = "pre_grasp";
  tasks[4].name = "lift";
  tasks[5].name = "put_down";
  tasks[7].name = "clear";
  tasks[8].name = "fold_back";
  SequencerConfig config;
  config.arm_limits = motion_limits_from_servos(arm_servos, 0.5, 20.0);
  config.control_period_s = kStepsPerPeriod * kDt;
  config.joint_tolerance_rad = 0.05;
  TaskSequencer sequencer(tasks, arm, config);

  double highest_box_z = 0.0;
  while (!sequencer.finished() && world.time_s() < 30.0) {
    TaskObservation obs;
    obs.t_s = world.time_s();
    obs.X_WB = robot.base_pose_W();
    obs.v_WB_mps = robot.base_linear_velocity_W();
    obs.q_arm.resize(arm.size());
    for (int i = 0; i < arm.size(); ++i) obs.q_arm[i] = robot.joint_position(arm.model_joint(i));
    obs.grasped = monitor.status().grasped;
    obs.object_contact = monitor.status().any_contact;
    const TaskCommand cmd = sequencer.step(obs);
    servos.set_targets(cmd.arm_targets_rad);
    if (cmd.grip_force_N > 0.0) {
      gripper.close(cmd.grip_force_N);
    } else {
      gripper.open();
    }
    for (int k = 0; k < kStepsPerPeriod; ++k) {
      servos.apply(robot, kDt);
      gripper.apply(robot, kDt);
      world.step(kDt);
      monitor.update(kDt);
    }
    highest_box_z = std::max(highest_box_z, objects.pose_W(b).translation().z());
  }
  for (const TaskRecord& r : sequencer.records()) {
    EXPECT_EQ(r.status, TaskStatus::ok) << r.name << " " << to_string(r.status) << " [" << r.start_s
                                        << ", " << r.end_s << "] s: " << r.message;
  }
  EXPECT_TRUE(sequencer.succeeded());
  // Lifted 6 cm with the gripper (to the servos' sag), then back on the table at rest.
  EXPECT_GT(highest_box_z, 0.72 + 0.05);
  EXPECT_NEAR(objects.pose_W(b).translation().z(), 0.72, 2e-3);
  EXPECT_LT(objects.linear_velocity_W(b).norm(), 1e-2);
  EXPECT_FALSE(monitor.status().any_contact);
}

}  // namespace
}  // namespace aerowrench::runtime
