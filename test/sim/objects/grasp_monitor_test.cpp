// Tests of the grasp monitor in a small Bullet world: the pelican_arm gripper (fixed base, arm
// servos from urdf/pelican_arm.yaml, fingers driven by sim::GripperDrive) closes on a 4 cm box,
// upright cylinder, ball or mesh block at its tool point. A 0.2 kg object is held by friction alone
// against gravity (μ·2F = 0.8 · 2 · 5 N ≫ m g = 1.96 N); opening the fingers drops it. The
// finger forces the monitor reads from the manifolds are the drive's forces on a box's flat
// faces; on the cylinder the left finger's two domes (±7 mm from the right's) touch along
// normals tilted by asin(7 / 23) from the pinch axis, where friction may carry part of the
// drive's force, so their normal forces sum to between F and F / cos of that; the fingers stop
// where the domes (r = 3 mm) touch it. A 2 kg object (m g = 19.6 N > μ·2·10 N = 16 N) slips
// out of even the strongest friction grasp, whatever its shape, and a box is held only by the
// attachment, which release() removes. A 4 cm ball needs torsional friction at the contacts as
// well; the mesh block is held on its faces like the box.

#include "sim/objects/grasp_monitor.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "sim/actuators/gripper_drive.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/world/bullet_conversions.hpp"
#include "support/pelican_arm_gripper.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kDt = 1e-3;
const std::filesystem::path kUrdfDir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

struct Rig {
  std::unique_ptr<World> world;
  Robot* robot = nullptr;
  std::unique_ptr<SceneObjects> objects;
  std::unique_ptr<ServoSet> servos;  // the arm joints
  std::unique_ptr<GripperDrive> gripper;
  std::unique_ptr<GraspMonitor> monitor;
  int box = -1;

  // A weightless box of side_m [m] (or a cylinder or sphere of diameter side_m, or the mesh
  // block meshes/objects/corner_block.obj) centred at the tool point, between the open fingers of
  // the arm hanging at z = 1 m.
  Rig(double mass_kg, double side_m, GeometryType shape = GeometryType::box,
      double spinning_friction_m = 0.0) {
    world = std::make_unique<World>();
    RobotOptions options;
    options.fixed_base = true;
    options.X_WB.translation() = Eigen::Vector3d(0, 0, 1);
    robot = &world->load_robot(kUrdfDir / "pelican_arm.urdf", options);
    robot->set_joint_position(robot->joint_index("finger_left_joint"), 0.03);
    robot->set_joint_position(robot->joint_index("finger_right_joint"), 0.03);
    std::vector<ServoParams> arm_servos;
    for (const ServoParams& p : load_vehicle_config(kUrdfDir / "pelican_arm.yaml").servos) {
      if (p.joint.rfind("arm_joint_", 0) == 0) arm_servos.push_back(p);
    }
    servos = std::make_unique<ServoSet>(arm_servos, *robot);
    gripper =
        std::make_unique<GripperDrive>(*robot, test::pelican_arm_gripper_drive(robot->model()));
    objects = std::make_unique<SceneObjects>(*world);
    SceneObjectSpec spec;
    spec.name = "object";
    spec.geometry.type = shape;
    spec.geometry.box_size_m = Eigen::Vector3d::Constant(side_m);
    spec.geometry.radius_m = 0.5 * side_m;
    spec.geometry.length_m = 1.25 * side_m;  // upright: its axis along the hanging arm
    spec.mass_kg = mass_kg;
    spec.spinning_friction = spinning_friction_m;
    spec.X_WO.translation() = tool_point_W();
    if (shape == GeometryType::mesh) {
      spec.geometry.mesh_path = kUrdfDir / ".." / "meshes" / "objects" / "corner_block.obj";
      spec.X_WO.translation() -= Eigen::Vector3d(0.02, 0.02, 0.02);  // its origin: a corner
    }
    box = objects->add(spec);
    objects->body(box).setGravity(btVector3(0, 0, 0));
    monitor = std::make_unique<GraspMonitor>(*world, *robot, *objects, box,
                                             test::pelican_arm_grasp_monitor(robot->model()));
  }

  // The arm's tool point (urdf/pelican_arm.yaml: between the finger domes) [m].
  Eigen::Vector3d tool_point_W() const {
    const ArmConfig arm = load_vehicle_config(kUrdfDir / "pelican_arm.yaml").arms.at(0);
    return robot->link_pose_W(arm.tool_link) * arm.tool_point_m;
  }
  double finger(int f) const {
    return robot->joint_position(f == 0 ? "finger_left_joint" : "finger_right_joint");
  }
  void gravity_on() { objects->body(box).setGravity(to_bullet(world->settings().gravity_W)); }
  const GraspStatus& step() {
    servos->apply(*robot, kDt);
    gripper->apply(*robot, kDt);
    world->step(kDt);
    return monitor->update(kDt);
  }
  Eigen::Vector3d box_in_tool() const { return monitor->status().p_object_T_m; }
};

std::string describe(const Rig& rig) {
  const GraspStatus& s = rig.monitor->status();
  std::ostringstream out;
  out << "forces " << s.finger_force_N[0] << ", " << s.finger_force_N[1] << " N; points "
      << s.finger_points[0] << ", " << s.finger_points[1] << "; fingers " << rig.finger(0) << ", "
      << rig.finger(1) << " m; drive " << rig.gripper->applied_forces().transpose()
      << " N; box in tool " << s.p_object_T_m.transpose();
  return out.str();
}

// With gravity on for 1 s the object stays grasped within 1 mm of where it was in the gripper;
// opening the fingers drops it within 0.3 s.
void expect_held_then_dropped(Rig& rig) {
  rig.gravity_on();
  const Eigen::Vector3d held = rig.box_in_tool();
  bool always_grasped = true;
  for (int k = 0; k < 1000; ++k) always_grasped = rig.step().grasped && always_grasped;
  EXPECT_TRUE(always_grasped) << describe(rig);
  EXPECT_LT((rig.box_in_tool() - held).norm(), 1e-3) << describe(rig);
  rig.gripper->open();
  bool dropped = false;
  for (int k = 0; k < 300; ++k) dropped = rig.step().dropped || dropped;
  EXPECT_TRUE(dropped);
}

// A 2 kg object (m g = 19.6 N > μ·2·10 N = 16 N) grasped with the servos' full 10 N slips out
// under gravity: the monitor reports slipping, and it is 1 cm below the tool point after 0.3 s.
void expect_heavy_one_slips(GeometryType shape) {
  Rig heavy(2.0, 0.04, shape);
  heavy.gripper->close(10.0);
  for (int k = 0; k < 500; ++k) heavy.step();
  ASSERT_TRUE(heavy.monitor->status().grasped) << describe(heavy);
  heavy.gravity_on();
  bool slipped = false;
  for (int k = 0; k < 300; ++k) slipped = heavy.step().slipping || slipped;
  EXPECT_TRUE(slipped);
  EXPECT_LT(heavy.objects->center_of_mass_W(heavy.box).z(), heavy.tool_point_W().z() - 0.01);
}

TEST(GraspMonitor, FrictionGraspHoldsALightBoxAndOpeningDropsIt) {
  Rig rig(0.2, 0.04);
  EXPECT_FALSE(rig.step().any_contact);
  EXPECT_FALSE(rig.monitor->attach(kDt));  // refused: no grasp
  rig.gripper->close(5.0);
  for (int k = 0; k < 500; ++k) rig.step();
  const GraspStatus& closed = rig.monitor->status();
  ASSERT_TRUE(closed.grasped) << describe(rig);
  // The domes' apexes are 1 mm off the finger frames: each finger stops at 0.019 m and presses
  // with the drive's 5 N; the manifold forces are the drive forces.
  EXPECT_NEAR(rig.finger(0), 0.019, 5e-4);
  EXPECT_NEAR(rig.finger(1), 0.019, 5e-4);
  EXPECT_NEAR(closed.finger_force_N[0], 5.0, 0.05) << describe(rig);
  EXPECT_NEAR(closed.finger_force_N[1], 5.0, 0.05) << describe(rig);

  rig.gravity_on();
  const Eigen::Vector3d held = rig.box_in_tool();
  bool always_grasped = true;
  for (int k = 0; k < 1000; ++k) always_grasped = rig.step().grasped && always_grasped;
  EXPECT_TRUE(always_grasped);
  EXPECT_LT((rig.box_in_tool() - held).norm(), 1e-3);
  EXPECT_FALSE(rig.monitor->status().slipping);
  EXPECT_FALSE(rig.monitor->status().dropped);

  rig.gripper->open();
  bool dropped = false;
  for (int k = 0; k < 300; ++k) dropped = rig.step().dropped || dropped;
  EXPECT_TRUE(dropped);
  EXPECT_FALSE(rig.monitor->status().any_contact);
  EXPECT_LT(rig.objects->pose_W(rig.box).translation().z(), rig.tool_point_W().z() - 0.1);
}

TEST(GraspMonitor, HeavyBoxSlipsUnlessAttached) {
  {
    Rig rig(2.0, 0.04);
    rig.gripper->close(10.0);
    for (int k = 0; k < 500; ++k) rig.step();
    ASSERT_TRUE(rig.monitor->status().grasped);
    rig.gravity_on();
    bool slipped = false;
    for (int k = 0; k < 300; ++k) slipped = rig.step().slipping || slipped;
    EXPECT_TRUE(slipped);
    EXPECT_LT(rig.objects->pose_W(rig.box).translation().z(), rig.tool_point_W().z() - 0.01);
  }
  Rig rig(2.0, 0.04);
  rig.gripper->close(10.0);
  for (int k = 0; k < 500; ++k) rig.step();
  ASSERT_TRUE(rig.monitor->attach(kDt));
  EXPECT_TRUE(rig.monitor->attached());
  rig.gravity_on();
  const Eigen::Vector3d held = rig.box_in_tool();
  for (int k = 0; k < 1000; ++k) rig.step();
  EXPECT_TRUE(rig.monitor->status().attached);
  EXPECT_LT((rig.box_in_tool() - held).norm(), 1e-3);
  rig.monitor->release();
  rig.gripper->open();
  bool dropped = false;
  for (int k = 0; k < 300; ++k) dropped = rig.step().dropped || dropped;
  EXPECT_TRUE(dropped);
  EXPECT_FALSE(rig.monitor->attached());
}

// An upright cylinder of 4 cm diameter: the left domes touch where the distance from its axis
// to a dome's centre is R + r_dome, 7 mm off the pinch axis.
TEST(GraspMonitor, CylinderHeldLightDroppedWhenOpenedAndSlipsWhenHeavy) {
  constexpr double kR = 0.02, kDome = 0.003, kApex = 0.001, kDomeX = 0.007;
  const double tilt = std::asin(kDomeX / (kR + kDome));
  // Dome centre at y = q + apex + r_dome from the middle.
  const double left_q = std::sqrt((kR + kDome) * (kR + kDome) - kDomeX * kDomeX) - kDome - kApex;
  const double right_q = kR - kApex;
  Rig rig(0.2, 2.0 * kR, GeometryType::cylinder);
  rig.gripper->close(5.0);
  for (int k = 0; k < 500; ++k) rig.step();
  const GraspStatus& closed = rig.monitor->status();
  ASSERT_TRUE(closed.grasped) << describe(rig);
  // The object may sit off the middle along the pinch axis; the fingers' sum is fixed.
  EXPECT_NEAR(rig.finger(0) + rig.finger(1), left_q + right_q, 5e-4) << describe(rig);
  EXPECT_GE(closed.finger_force_N[0], 5.0 - 0.05) << describe(rig);
  EXPECT_LE(closed.finger_force_N[0], 5.0 / std::cos(tilt) + 0.05) << describe(rig);
  EXPECT_NEAR(closed.finger_force_N[1], 5.0, 0.05) << describe(rig);
  EXPECT_EQ(closed.finger_points[0], 2) << describe(rig);
  EXPECT_EQ(closed.finger_points[1], 1) << describe(rig);

  expect_held_then_dropped(rig);

  expect_heavy_one_slips(GeometryType::cylinder);
}

// A 4 cm ball hangs from the line through its contacts with the fingers, which passes (nearly)
// through its centre: point contacts give no torque about that line, so only torsional
// (spinning) friction at the contacts keeps the ball from turning about it. Without it the ball
// swings about the pinch line and sinks (measured: 9 mm in 2 s); with spinning_friction 1 mm
// (× the finger's friction: torsional friction of a rubber contact patch of ~2 mm) it stays.
TEST(GraspMonitor, BallIsHeldByTorsionalFrictionDroppedWhenOpenedAndSlipsWhenHeavy) {
  for (const double spinning_m : {0.0, 0.001}) {
    Rig rig(0.2, 0.04, GeometryType::sphere, spinning_m);
    rig.gripper->close(8.0);
    for (int k = 0; k < 500; ++k) rig.step();
    ASSERT_TRUE(rig.monitor->status().grasped) << describe(rig);
    rig.gravity_on();
    const Eigen::Vector3d held = rig.box_in_tool();
    double worst_m = 0.0;
    for (int k = 0; k < 2000; ++k) {
      rig.step();
      worst_m = std::max(worst_m, (rig.box_in_tool() - held).norm());
    }
    if (spinning_m == 0.0) {
      EXPECT_GT(worst_m, 0.005) << describe(rig);
      continue;
    }
    EXPECT_TRUE(rig.monitor->status().grasped) << describe(rig);
    EXPECT_LT(worst_m, 0.002) << describe(rig);
    rig.gripper->open();
    bool dropped = false;
    for (int k = 0; k < 300; ++k) dropped = rig.step().dropped || dropped;
    EXPECT_TRUE(dropped);
  }
  expect_heavy_one_slips(GeometryType::sphere);
}

// The shipped mesh block (meshes/objects/corner_block.obj: a 4 cm cube, origin at a corner)
// closed on at its centre: both faces touched — the left finger at its two domes — held against
// gravity and dropped when opened.
TEST(GraspMonitor, MeshBlockHeldOnItsFacesDroppedWhenOpenedAndSlipsWhenHeavy) {
  Rig rig(0.1, 0.04, GeometryType::mesh);
  rig.gripper->close(8.0);
  for (int k = 0; k < 500; ++k) rig.step();
  const GraspStatus& closed = rig.monitor->status();
  ASSERT_TRUE(closed.grasped) << describe(rig);
  EXPECT_EQ(closed.finger_points[0], 2) << describe(rig);
  EXPECT_GE(closed.finger_points[1], 1) << describe(rig);
  EXPECT_NEAR(closed.finger_force_N[0], 8.0, 0.1) << describe(rig);
  EXPECT_NEAR(closed.finger_force_N[1], 8.0, 0.1) << describe(rig);
  expect_held_then_dropped(rig);
  expect_heavy_one_slips(GeometryType::mesh);
}

TEST(GraspMonitor, RejectsBadParameters) {
  Rig rig(0.2, 0.04);
  const GraspMonitorParams good = test::pelican_arm_grasp_monitor(rig.robot->model());
  GraspMonitorParams params = good;
  params.grasp_force_N = 0.0;
  EXPECT_THROW(GraspMonitor(*rig.world, *rig.robot, *rig.objects, rig.box, params),
               std::invalid_argument);
  params = good;
  params.finger_links = {"finger_middle"};
  EXPECT_THROW(GraspMonitor(*rig.world, *rig.robot, *rig.objects, rig.box, params), ModelError);
}

}  // namespace
}  // namespace aerowrench::sim
