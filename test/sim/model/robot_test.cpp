// Tests of the URDF -> btMultiBody build (robot.cpp): link poses against the URDF composed by
// hand, mass properties, joint damping and friction, fixed bases, collision shapes, and the
// errors only the build can find (an unreadable mesh).

#include "sim/model/robot.hpp"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "sim/model/collision_shapes.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/model_kinematics.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/world/bullet_conversions.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kSource(AEROWRENCH_SOURCE_DIR);
const char* const kShippedModels[] = {"pelican", "pelican_pendulum", "pelican_arm",
                                      "pelican_arm_pendulum"};

fs::path model_path(const std::string& name) { return kSource / "urdf" / (name + ".urdf"); }

WorldSettings no_ground() {
  WorldSettings settings;
  settings.ground_plane = false;
  return settings;
}

// X_PC of one joint composed by hand from the URDF fields: origin, then the motion about/along
// the unit axis (Rodrigues' formula written out, not Eigen::AngleAxis).
Eigen::Isometry3d joint_pose_by_hand(const Joint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d a = joint.axis_J;
  if (joint.type == JointType::revolute || joint.type == JointType::continuous) {
    Eigen::Matrix3d K;
    K << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    motion.linear() = Eigen::Matrix3d::Identity() + std::sin(q) * K + (1.0 - std::cos(q)) * K * K;
  } else if (joint.type == JointType::prismatic) {
    motion.translation() = q * a;
  }
  return joint.X_PJ * motion;
}

// A random joint vector within the position limits (±π for unlimited joints).
Eigen::VectorXd random_positions(const UrdfModel& model, std::mt19937& generator) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.joint_count());
  for (int j = 0; j < model.joint_count(); ++j) {
    const Joint& joint = model.joints[j];
    if (!joint.moving()) continue;
    const double lo = joint.limits.has_position_limits ? joint.limits.lower : -std::numbers::pi;
    const double hi = joint.limits.has_position_limits ? joint.limits.upper : std::numbers::pi;
    q[j] = std::uniform_real_distribution<double>(lo, hi)(generator);
  }
  return q;
}

Eigen::Isometry3d random_pose(std::mt19937& generator) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(u(generator), u(generator), 1.0 + u(generator));
  X.linear() = Eigen::Quaterniond(u(generator), u(generator), u(generator), u(generator))
                   .normalized()
                   .toRotationMatrix();
  return X;
}

void expect_pose_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol,
                      const std::string& what) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol) << what;
  EXPECT_LT((a.linear() - b.linear()).norm(), tol) << what;
}

// ---- Kinematics -----------------------------------------------------------------------------

RobotOptions fixed_links(bool merged) {
  RobotOptions options;
  options.merge_fixed_links = merged;
  return options;
}

// For random base poses and joint positions, every URDF link frame from Bullet — both the
// Robot API and the collider transforms Bullet itself computed with forwardKinematics — equals
// X_WB · Π X_PJ · motion(q) composed by hand, to 1e-9 m and 1e-9 in the rotation matrix; with
// fixed links merged into their parents' bodies (frames on those bodies) and as separate links.
TEST(Robot, LinkPosesFromBulletEqualTheUrdfComposedByHand) {
  std::mt19937 generator(20240607);
  for (const char* name : kShippedModels) {
    for (const bool merged : {true, false}) {
      SCOPED_TRACE(std::string(name) + (merged ? ", merged" : ", separate"));
      World world(no_ground());
      Robot& robot = world.load_robot(model_path(name), fixed_links(merged));
      const UrdfModel& model = robot.model();
      for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = random_positions(model, generator);
        const Eigen::Isometry3d X_WB = random_pose(generator);
        robot.set_base_pose_W(X_WB);
        robot.set_joint_positions(q);
        std::vector<Eigen::Isometry3d> expected(model.links.size(), X_WB);
        for (const Joint& joint : model.joints) {
          expected[joint.child_link] =
              expected[joint.parent_link] * joint_pose_by_hand(joint, q[joint.child_link - 1]);
        }
        const std::vector<Eigen::Isometry3d> api = robot.link_poses_W();
        for (int l = 0; l < robot.link_count(); ++l) {
          const std::string what = model.links[l].name + ", trial " + std::to_string(trial);
          expect_pose_near(api[l], expected[l], 1e-9, what + " (Robot API)");
          const Eigen::Isometry3d from_collider = to_eigen(robot.collider(l).getWorldTransform()) *
                                                  robot.com_frame_in_link(l).inverse();
          expect_pose_near(from_collider, expected[l], 1e-9, what + " (Bullet collider)");
        }
        for (int j = 0; j < model.joint_count(); ++j) {
          EXPECT_NEAR(robot.joint_position(j), model.joints[j].moving() ? q[j] : 0.0, 1e-15);
        }
      }
    }
  }
}

// base_motion_W is base_pose_W, base_linear_velocity_W and base_angular_velocity_W from one
// evaluation of Bullet's base transform: the same numbers bit for bit, and the root link origin's
// velocity that set_base_velocity_W was given (to rounding; the COM of these bases is off it).
TEST(Robot, BaseMotionIsThePoseAndVelocitiesReadOneByOne) {
  std::mt19937 generator(20261224);
  std::uniform_real_distribution<double> speed(-3.0, 3.0);
  for (const char* name : kShippedModels) {
    SCOPED_TRACE(name);
    World world(no_ground());
    Robot& robot = world.load_robot(model_path(name));
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d v_W(speed(generator), speed(generator), speed(generator));
      const Eigen::Vector3d w_W(speed(generator), speed(generator), speed(generator));
      robot.set_base_pose_W(random_pose(generator));
      robot.set_base_velocity_W(v_W, w_W);
      const Robot::BaseMotionW m = robot.base_motion_W();
      const Eigen::Isometry3d X_WB = robot.base_pose_W();
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(m.X_WB.translation()[i], X_WB.translation()[i]);
        EXPECT_EQ(m.v_W_mps[i], robot.base_linear_velocity_W()[i]);
        EXPECT_EQ(m.omega_W_radps[i], robot.base_angular_velocity_W()[i]);
        for (int j = 0; j < 3; ++j) EXPECT_EQ(m.X_WB.linear()(i, j), X_WB.linear()(i, j));
      }
      EXPECT_LT((m.v_W_mps - v_W).norm(), 1e-12);
      EXPECT_LT((m.omega_W_radps - w_W).norm(), 1e-12);
    }
  }
}

// The load on a Bullet body, as Bullet accumulated it: force, and torque about its COM.
struct BodyLoadSum {
  Eigen::Vector3d force_W_N, torque_W_Nm;
};
BodyLoadSum accumulated_load(const Robot& robot, int link) {
  const int k = robot.bullet_link_index(link);
  const btMultiBody& mb = robot.multibody();
  if (k < 0) return {to_eigen(mb.getBaseForce()), to_eigen(mb.getBaseTorque())};
  return {to_eigen(mb.getLinkForce(k)), to_eigen(mb.getLinkTorque(k))};
}

// A point of every link (on the base, merged into it, or on moving joints; fixed links merged and
// not), resolved once by link_point(), is where link_pose_W() puts it at random states, with the
// link's +z and the lever from its body's centre of mass (the collider's origin); a force and a
// torque applied there with apply_wrench_W() add to the body what apply_force_W() and
// apply_torque_W() add. To 1e-12 m, 1e-12 and 1e-12 N m for loads of a few N at levers < 1 m.
TEST(Robot, LinkPointIsWhereTheLinkPoseMovesItAndTakesTheSameLoad) {
  std::mt19937 generator(20261225);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random_vector = [&](double scale) {
    return Eigen::Vector3d(scale * u(generator), scale * u(generator), scale * u(generator));
  };
  for (const char* name : kShippedModels) {
    for (const bool merged : {true, false}) {
      SCOPED_TRACE(std::string(name) + (merged ? ", merged" : ", separate"));
      World world(no_ground());
      World twin_world(no_ground());
      Robot& robot = world.load_robot(model_path(name), fixed_links(merged));
      Robot& twin = twin_world.load_robot(model_path(name), fixed_links(merged));
      for (int trial = 0; trial < 5; ++trial) {
        const Eigen::Isometry3d X_WB = random_pose(generator);
        const Eigen::VectorXd q = random_positions(robot.model(), generator);
        for (Robot* r : {&robot, &twin}) {
          r->set_base_pose_W(X_WB);
          r->set_joint_positions(q);
        }
        for (int link = 0; link < robot.link_count(); ++link) {
          SCOPED_TRACE(robot.model().links[link].name);
          const Eigen::Vector3d p_L = random_vector(0.2);
          const Robot::LinkPoint point = robot.link_point(link, p_L);
          const Robot::LinkPointW at = robot.link_point_W(point);
          const Eigen::Isometry3d X_WL = robot.link_pose_W(link);
          const Eigen::Vector3d com_W =
              to_eigen(robot.collider(link).getWorldTransform().getOrigin());
          EXPECT_LT((at.point_W_m - X_WL * p_L).norm(), 1e-12);
          EXPECT_LT((at.z_W - X_WL.linear().col(2)).norm(), 1e-12);
          EXPECT_LT((at.lever_W_m - (X_WL * p_L - com_W)).norm(), 1e-12);

          const Eigen::Vector3d f_W = random_vector(5.0), tau_W = random_vector(0.5);
          const BodyLoadSum before = accumulated_load(robot, link);
          const BodyLoadSum twin_before = accumulated_load(twin, link);
          robot.apply_wrench_W(point, at, f_W, tau_W);
          twin.apply_force_W(link, f_W, X_WL * p_L);
          twin.apply_torque_W(link, tau_W);
          const BodyLoadSum after = accumulated_load(robot, link);
          const BodyLoadSum twin_after = accumulated_load(twin, link);
          EXPECT_LT(((after.force_W_N - before.force_W_N) -
                     (twin_after.force_W_N - twin_before.force_W_N))
                        .norm(),
                    1e-12);
          EXPECT_LT(((after.torque_W_Nm - before.torque_W_Nm) -
                     (twin_after.torque_W_Nm - twin_before.torque_W_Nm))
                        .norm(),
                    1e-12);
          EXPECT_GT((after.torque_W_Nm - before.torque_W_Nm - tau_W).norm(), 1e-3);  // a lever
        }
        world.step(1e-3);  // clears the loads
        twin_world.step(1e-3);
      }
    }
  }
}

// The whole-body mass properties from Bullet's per-link masses and principal inertias equal
// those computed from the URDF inertials (model_kinematics), at random joint positions: this
// checks the diagonalization of the non-diagonal tensors and the COM frames, and with merged
// fixed links the combination of rotated inertias (crosscheck_tree's fixed joint j3 joins two
// links with rotated, non-diagonal inertials).
TEST(Robot, MassPropertiesEqualThoseOfTheUrdf) {
  std::mt19937 generator(7);
  for (const fs::path& path :
       {model_path("pelican_arm_pendulum"), kSource / "test/sim/data/crosscheck_tree.urdf"}) {
    for (const bool merged : {true, false}) {
      SCOPED_TRACE(path.filename().string() + (merged ? ", merged" : ", separate"));
      World world(no_ground());
      Robot& robot = world.load_robot(path, fixed_links(merged));
      for (int trial = 0; trial < 5; ++trial) {
        const Eigen::VectorXd q = random_positions(robot.model(), generator);
        const Eigen::Isometry3d X_WB = random_pose(generator);
        robot.set_base_pose_W(X_WB);
        robot.set_joint_positions(q);
        const MassProperties urdf = compute_mass_properties(robot.model(), q);
        EXPECT_NEAR(robot.total_mass_kg(), urdf.total_mass_kg, 1e-14);
        EXPECT_LT((robot.com_W() - X_WB * urdf.com_R).norm(), 1e-12);
        const Eigen::Matrix3d I_W =
            X_WB.linear() * urdf.inertia_about_com_R * X_WB.linear().transpose();
        EXPECT_LT((robot.inertia_about_com_W() - I_W).norm(), 1e-10 * I_W.norm());
      }
    }
  }
}

// ---- Merged fixed links ---------------------------------------------------------------------

// Loads of one step: rotor-like thrust and drag torque on each rotor link, a torque on every
// moving joint, a force at a point of the arm; all vary with time.
void apply_test_loads(Robot& robot, double t_s) {
  for (int i = 1; i <= 4; ++i) {
    const int link = robot.link_index("rotor_" + std::to_string(i));
    const Eigen::Isometry3d X_WL = robot.link_pose_W(link);
    const double thrust_N = 3.0 + 0.5 * i + std::sin(3.0 * t_s + i);
    robot.apply_force_W(link, thrust_N * X_WL.linear().col(2), X_WL.translation());
    robot.apply_torque_W(link, (i % 2 == 0 ? 0.02 : -0.02) * X_WL.linear().col(2));
  }
  for (int j = 0; j < robot.joint_count(); ++j) {
    if (robot.model().joints[j].moving()) {
      robot.apply_joint_torque(j, 0.01 * std::sin(5.0 * t_s + j));
    }
  }
  const int mount = robot.link_index("arm_mount");
  robot.apply_force_W(mount, Eigen::Vector3d(0.3, -0.2, 0.1) * std::cos(2.0 * t_s),
                      robot.link_pose_W(mount) * Eigen::Vector3d(0.01, 0.02, -0.03));
}

// The largest differences between pelican_arm_pendulum with fixed links merged and with one
// Bullet link per URDF link after 0.5 s under the same loads (free fall, no ground) at step dt:
// over all link frames (position [m], rotation matrix), the velocities of merged links and of
// the arm's end [m/s, rad/s], and the joint velocities [rad/s, m/s].
struct MergeDifference {
  double position_m = 0.0;
  double rotation = 0.0;
  double link_velocity = 0.0;
  double joint_velocity = 0.0;
  double separate_joint_speed = 0.0;  // |q̇| of the separate robot (a guard that things moved)
};

MergeDifference merge_difference(double dt) {
  World merged_world(no_ground());
  World separate_world(no_ground());
  RobotOptions options = fixed_links(true);
  options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 2.0);
  // Limit constraints switch on when a joint crosses its limit: a rounding-level difference can
  // move that by a step and the trajectories apart by the impulse (1e-4 rad/s was seen at
  // dt = 0.25 ms). The rigid-body dynamics compared here need no limits.
  options.enforce_joint_limits = false;
  Robot& merged = merged_world.load_robot(model_path("pelican_arm_pendulum"), options);
  options.merge_fixed_links = false;
  Robot& separate = separate_world.load_robot(model_path("pelican_arm_pendulum"), options);
  const int steps = static_cast<int>(std::lround(0.5 / dt));
  for (int k = 0; k < steps; ++k) {
    apply_test_loads(merged, k * dt);
    apply_test_loads(separate, k * dt);
    merged_world.step(dt);
    separate_world.step(dt);
  }
  MergeDifference d;
  const std::vector<Eigen::Isometry3d> a = merged.link_poses_W();
  const std::vector<Eigen::Isometry3d> b = separate.link_poses_W();
  for (int l = 0; l < merged.link_count(); ++l) {
    d.position_m = std::max(d.position_m, (a[l].translation() - b[l].translation()).norm());
    d.rotation = std::max(d.rotation, (a[l].linear() - b[l].linear()).norm());
  }
  for (const char* name : {"rotor_2", "arm_mount", "arm_link_3"}) {
    const int l = merged.link_index(name);
    d.link_velocity = std::max(
        {d.link_velocity,
         (merged.link_linear_velocity_W(l) - separate.link_linear_velocity_W(l)).norm(),
         (merged.link_angular_velocity_W(l) - separate.link_angular_velocity_W(l)).norm()});
  }
  d.joint_velocity = (merged.joint_velocities() - separate.joint_velocities()).norm();
  d.separate_joint_speed = separate.joint_velocities().norm();
  return d;
}

// Merging (the default) leaves Bullet 7 links of pelican_arm_pendulum's 12 (the four rotors and
// the arm mount join the base), and the same physics. Rotations and joint motion agree to
// rounding (1e-12). Positions are not bitwise the same: Bullet integrates each body's COM with
// semi-implicit Euler, and the base's COM moves when the rotors and the mount join it, so the
// translations of the two discretizations differ by O(dt) (measured 8.0e-6 m after 0.5 s at
// 1 ms, 2.0e-6 m at 0.25 ms). Checked: below 2e-5 m (2e-4 m/s) at 1 ms, and a quarter of the
// step gives at most 0.3 of the difference, i.e. both converge to the same motion.
TEST(Robot, MergedFixedLinksMoveLikeSeparateOnes) {
  World world(no_ground());
  Robot& merged = world.load_robot(model_path("pelican_arm_pendulum"), fixed_links(true));
  Robot& separate = world.load_robot(model_path("pelican_arm_pendulum"), fixed_links(false));
  EXPECT_EQ(merged.multibody().getNumLinks(), 7);
  EXPECT_EQ(separate.multibody().getNumLinks(), 12);
  EXPECT_EQ(merged.bullet_link_index(merged.link_index("rotor_3")), -1);
  EXPECT_EQ(merged.bullet_joint_index(merged.joint_index("rotor_3_joint")), -1);
  EXPECT_EQ(merged.bullet_link_index(merged.link_index("arm_link_1")),
            merged.bullet_joint_index(merged.joint_index("arm_joint_1")));
  EXPECT_NEAR(merged.total_mass_kg(), separate.total_mass_kg(), 1e-14);

  const MergeDifference coarse = merge_difference(1e-3);
  const MergeDifference fine = merge_difference(2.5e-4);
  for (const MergeDifference& d : {coarse, fine}) {
    EXPECT_LT(d.rotation, 1e-12);
    EXPECT_LT(d.joint_velocity, 1e-11);
    EXPECT_GT(d.separate_joint_speed, 1.0);  // guard: the loads did move the joints
  }
  EXPECT_LT(coarse.position_m, 2e-5);
  EXPECT_LT(coarse.link_velocity, 2e-4);
  EXPECT_LT(fine.position_m, 0.3 * coarse.position_m);
  EXPECT_LT(fine.link_velocity, 0.3 * coarse.link_velocity);
}

// ---- Joint dynamics -------------------------------------------------------------------------

std::string one_joint_urdf(const std::string& dynamics) {
  return "<robot name=\"hinge\"><link name=\"base\"><inertial><mass value=\"2\"/>"
         "<inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"/>"
         "</inertial></link><link name=\"wheel\"><inertial><mass value=\"0.5\"/>"
         "<inertia ixx=\"0.003\" ixy=\"0\" ixz=\"0\" iyy=\"0.003\" iyz=\"0\" izz=\"0.004\"/>"
         "</inertial></link><joint name=\"axle\" type=\"continuous\"><parent link=\"base\"/>"
         "<child link=\"wheel\"/><axis xyz=\"0 0 1\"/>" +
         dynamics + "</joint></robot>";
}

// URDF <dynamics damping friction> are applied as τ = −d·q̇ − f·tanh(q̇/ε) each step; on a
// wheel spinning about its own symmetry axis on a fixed base the velocity then follows the
// explicit-Euler recursion of I q̈ = τ exactly (no other coordinate moves).
TEST(Robot, UrdfDampingAndFrictionAreAppliedAsJointTorques) {
  World world(no_ground());
  RobotOptions options;
  options.fixed_base = true;
  Robot& robot = world.add_robot(
      parse_urdf_string(one_joint_urdf("<dynamics damping=\"0.01\" friction=\"0.002\"/>"),
                        "hinge.urdf"),
      options);
  robot.set_joint_velocity(0, 3.0);
  const double I = 0.004;  // izz of the wheel [kg m²]
  const double eps = options.friction_smoothing_velocity;
  double qd = 3.0;
  const double dt = 1e-3;
  for (int k = 0; k < 500; ++k) {
    const double tau = -0.01 * qd - 0.002 * std::tanh(qd / eps);
    world.step(dt);
    EXPECT_NEAR(robot.joint_dynamics_torques()[0], tau, 1e-15);
    qd += dt * tau / I;
    ASSERT_NEAR(robot.joint_velocity(0), qd, 1e-12) << "step " << k;
  }
  EXPECT_LT(qd, 3.0 * 0.5);  // guard: damping and friction did slow it
}

// ---- Bases ----------------------------------------------------------------------------------

TEST(Robot, FixedBaseStaysPutUnderGravityAndLoads) {
  World world;
  RobotOptions options;
  options.fixed_base = true;
  options.X_WB.translation() = Eigen::Vector3d(0.2, -0.1, 0.75);
  Robot& robot = world.load_robot(kSource / "test/sim/data/crosscheck_tree.urdf", options);
  for (int k = 0; k < 200; ++k) {
    robot.apply_force_W(0, Eigen::Vector3d(5.0, 3.0, -20.0), Eigen::Vector3d(0.3, 0.0, 1.0));
    world.step(1e-3);
  }
  expect_pose_near(robot.base_pose_W(), options.X_WB, 1e-15, "fixed base");
  EXPECT_GT(std::abs(robot.joint_position(robot.joint_index("j5"))), 1e-3);  // the tree moves
}

// A massless root frame (ROS's base_footprint, say) with the vehicle's mass fixed to it is a
// floating base like any other: merged or not, it falls freely at g.
TEST(Robot, FloatingBaseWhoseMassIsInALinkFixedToTheRootLoads) {
  const std::string urdf =
      "<robot name=\"frame\"><link name=\"root\"/><link name=\"body\"><inertial>"
      "<origin xyz=\"0.1 -0.05 0.02\"/><mass value=\"1.3\"/><inertia ixx=\"0.01\" ixy=\"0\" "
      "ixz=\"0\" iyy=\"0.012\" iyz=\"0\" izz=\"0.015\"/></inertial></link><joint name=\"weld\" "
      "type=\"fixed\"><parent link=\"root\"/><child link=\"body\"/><origin xyz=\"0 0 0.3\" "
      "rpy=\"0.2 0 0.4\"/></joint></robot>";
  for (const bool merged : {true, false}) {
    SCOPED_TRACE(merged ? "merged" : "separate");
    World world(no_ground());
    Robot& robot = world.add_robot(parse_urdf_string(urdf, "frame.urdf"), fixed_links(merged));
    EXPECT_NEAR(robot.total_mass_kg(), 1.3, 1e-15);
    const double dt = 1e-3;
    for (int k = 0; k < 200; ++k) world.step(dt);
    EXPECT_NEAR(robot.base_linear_velocity_W().z(), -9.80665 * 0.2, 1e-9);
    EXPECT_LT(robot.base_angular_velocity_W().norm(), 1e-12);
  }
}

TEST(Robot, MasslessFloatingBaseIsRejected) {
  // The root and the link fixed to it are massless; the mass hangs from a revolute joint.
  const std::string urdf =
      "<robot name=\"frame\"><link name=\"root\"/><link name=\"mount\"><inertial><mass "
      "value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>"
      "</inertial></link><link name=\"arm\"><inertial><mass value=\"1\"/><inertia "
      "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>"
      "<joint name=\"weld\" type=\"fixed\"><parent link=\"root\"/><child link=\"mount\"/>"
      "</joint><joint name=\"hinge\" type=\"continuous\"><parent link=\"mount\"/><child "
      "link=\"arm\"/><axis xyz=\"0 1 0\"/></joint></robot>";
  for (const bool merged : {true, false}) {
    World world(no_ground());
    try {
      world.add_robot(parse_urdf_string(urdf, "frame.urdf"), fixed_links(merged));
      FAIL() << "accepted";
    } catch (const ModelError& e) {
      EXPECT_EQ(std::string(e.what()),
                "frame.urdf: link 'root': massless floating base (neither the root link nor a "
                "link fixed to it has mass): massless link would move freely: give it an "
                "<inertial> or load the robot with a fixed base");
    }
  }
  World world(no_ground());
  RobotOptions fixed;
  fixed.fixed_base = true;
  EXPECT_NO_THROW(world.add_robot(parse_urdf_string(urdf, "frame.urdf"), fixed));
}

// ---- Massless links ---------------------------------------------------------------------------

// A PyBullet-style quadrotor (massless props on fixed joints, their hubs in the inertial origins):
// the props join the base, the mass is the body's alone, the COM frame is the body's, and the
// vehicle falls freely at g, merged or not.
TEST(Robot, QuadrotorWithMasslessPropsHasTheBodyMassAndMergedProps) {
  const fs::path path = kSource / "test/sim/data/quadrotor_massless_props.urdf";
  for (const bool merged : {true, false}) {
    SCOPED_TRACE(merged ? "merged" : "separate");
    World world(no_ground());
    Robot& robot = world.load_robot(path, fixed_links(merged));
    EXPECT_EQ(robot.multibody().getNumLinks(), merged ? 0 : 5);
    EXPECT_NEAR(robot.total_mass_kg(), 0.032, 1e-15);
    const Eigen::Matrix3d I = robot.inertia_about_com_W();
    EXPECT_TRUE(
        I.isApprox(Eigen::Vector3d(1.6e-5, 1.7e-5, 2.9e-5).asDiagonal().toDenseMatrix(), 1e-12))
        << I;
    for (int p = 0; p < 4; ++p) {
      const int prop = robot.link_index("prop" + std::to_string(p) + "_link");
      if (merged) {
        EXPECT_EQ(robot.bullet_link_index(prop), -1);
        EXPECT_EQ(robot.bullet_joint_index(prop - 1), -1);
      }
      expect_pose_near(robot.link_pose_W(prop), robot.base_pose_W(), 1e-15, "prop link frame");
    }
    for (int k = 0; k < 100; ++k) world.step(1e-3);
    EXPECT_NEAR(robot.base_linear_velocity_W().z(), -9.80665 * 0.1, 1e-9);
    EXPECT_LT(robot.base_angular_velocity_W().norm(), 1e-12);
  }
}

// A bolted-down arm with a mass-0 root and a massless flange between the forearm and the hand:
// merged (flange and hand in the forearm's body) and separate (the flange a massless Bullet link)
// swing the same under gravity, to rounding.
TEST(Robot, MasslessFlangeMovesLikeAMergedOne) {
  const fs::path path = kSource / "test/sim/data/arm_massless_flange.urdf";
  std::vector<Eigen::VectorXd> q;
  for (const bool merged : {true, false}) {
    World world(no_ground());
    RobotOptions options = fixed_links(merged);
    options.fixed_base = true;
    options.enforce_joint_limits = false;  // swing freely through the elbow's range
    Robot& robot = world.load_robot(path, options);
    EXPECT_EQ(robot.multibody().getNumLinks(), merged ? 2 : 4);
    EXPECT_NEAR(robot.total_mass_kg(), 0.9 + 0.6 + 0.35, 1e-14);
    robot.set_joint_positions(Eigen::Vector4d(0.3, 0.9, 0.0, 0.0));  // fixed joints: 0
    for (int k = 0; k < 400; ++k) world.step(1e-3);
    q.push_back(robot.joint_positions());
  }
  EXPECT_GT(std::abs(q[0][1] - 0.9), 0.1);  // guard: the elbow did swing
  EXPECT_LT((q[0] - q[1]).norm(), 1e-12) << q[0].transpose() << " vs " << q[1].transpose();
}

// A universal joint (roll about x, then pitch about y, through one point) with a massless cross
// link between the two revolute joints, and below it a bob: mass m, centre of mass at
// r = (0, 0, −L) in its link frame, principal inertia Ic about it along the link axes. The bob's
// inertia about the pivot is J = Ic + m L² diag(1, 1, 0), its orientation Rx(θ₁) Ry(θ₂), its
// body angular velocity ω = (cos θ₂ θ̇₁, θ̇₂, sin θ₂ θ̇₁), so (Lagrange, with
// M₁₁ = Jx cos²θ₂ + Jz sin²θ₂ and V = −m g L cos θ₁ cos θ₂)
//   M₁₁ θ̈₁ + 2 (Jz − Jx) sin θ₂ cos θ₂ θ̇₁ θ̇₂ = −m g L sin θ₁ cos θ₂,
//   Jy θ̈₂ −    (Jz − Jx) sin θ₂ cos θ₂ θ̇₁²   = −m g L cos θ₁ sin θ₂,
// integrated with RK4 at a hundredth of Bullet's step as the reference. Bullet (semi-implicit
// Euler, first order) must converge to it: halving dt halves the difference (ratio in
// [1.7, 2.3]), and at dt = 0.1 ms it stays below 1e-3 rad (measured 2.5e-4) over 1 s of large,
// coupled swinging.
struct UniversalJointBob {
  double m = 0.5, L = 0.2, g = 9.80665;
  Eigen::Vector3d Ic{0.001, 0.002, 0.0015};
  double Jx() const { return Ic.x() + m * L * L; }
  double Jy() const { return Ic.y() + m * L * L; }
  double Jz() const { return Ic.z(); }

  std::string urdf() const {
    std::ostringstream out;
    out.precision(17);
    out << "<robot name=\"universal\"><link name=\"base\"><inertial><mass value=\"1\"/>"
        << "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>"
        << "</inertial></link><link name=\"cross\"><inertial><mass value=\"0\"/><inertia "
        << "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>"
        << "<link name=\"bob\"><inertial><origin xyz=\"0 0 " << -L << "\"/><mass value=\"" << m
        << "\"/><inertia ixx=\"" << Ic.x() << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << Ic.y()
        << "\" iyz=\"0\" izz=\"" << Ic.z() << "\"/></inertial></link>"
        << "<joint name=\"roll\" type=\"continuous\"><parent link=\"base\"/><child "
        << "link=\"cross\"/><axis xyz=\"1 0 0\"/></joint><joint name=\"pitch\" "
        << "type=\"continuous\"><parent link=\"cross\"/><child link=\"bob\"/><axis xyz=\"0 1 "
        << "0\"/></joint></robot>";
    return out.str();
  }

  // d/dt (θ₁, θ₂, θ̇₁, θ̇₂).
  Eigen::Vector4d derivative(const Eigen::Vector4d& x) const {
    const double s1 = std::sin(x[0]), c1 = std::cos(x[0]);
    const double s2 = std::sin(x[1]), c2 = std::cos(x[1]);
    const double M11 = Jx() * c2 * c2 + Jz() * s2 * s2;
    const double k = (Jz() - Jx()) * s2 * c2;
    return {x[2], x[3], (-m * g * L * s1 * c2 - 2.0 * k * x[2] * x[3]) / M11,
            (-m * g * L * c1 * s2 + k * x[2] * x[2]) / Jy()};
  }

  Eigen::Vector4d rk4_step(const Eigen::Vector4d& x, double h) const {
    const Eigen::Vector4d k1 = derivative(x);
    const Eigen::Vector4d k2 = derivative(x + 0.5 * h * k1);
    const Eigen::Vector4d k3 = derivative(x + 0.5 * h * k2);
    const Eigen::Vector4d k4 = derivative(x + h * k3);
    return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
};

TEST(Robot, UniversalJointWithAMasslessCrossLinkFollowsTheAnalyticDynamics) {
  const UniversalJointBob bob;
  const Eigen::Vector4d x0(0.6, -0.4, 1.5, 0.8);
  const double duration_s = 1.0;
  // max over the run of |(θ₁, θ₂)_Bullet − (θ₁, θ₂)_reference|, and the range of θ₂ covered.
  const auto run = [&](double dt, double* theta2_range) {
    World world(no_ground());
    RobotOptions options;
    options.fixed_base = true;
    Robot& robot = world.add_robot(parse_urdf_string(bob.urdf(), "universal.urdf"), options);
    EXPECT_EQ(robot.multibody().getNumLinks(), 2);
    robot.set_joint_positions(x0.head<2>());
    robot.set_joint_velocities(x0.tail<2>());
    Eigen::Vector4d x = x0;
    double worst = 0.0, lo = x0[1], hi = x0[1];
    const int steps = static_cast<int>(std::lround(duration_s / dt));
    for (int k = 0; k < steps; ++k) {
      world.step(dt);
      for (int i = 0; i < 100; ++i) x = bob.rk4_step(x, dt / 100.0);
      worst = std::max(worst, (robot.joint_positions() - x.head<2>()).cwiseAbs().maxCoeff());
      lo = std::min(lo, x[1]);
      hi = std::max(hi, x[1]);
    }
    if (theta2_range != nullptr) *theta2_range = hi - lo;
    return worst;
  };
  double theta2_range = 0.0;
  const double coarse = run(2e-4, nullptr);
  const double fine = run(1e-4, &theta2_range);
  EXPECT_GT(theta2_range, 0.5);  // guard: both joints swing far, so the coupling matters
  EXPECT_LT(fine, 1e-3);
  EXPECT_GT(coarse / fine, 1.7) << coarse << " " << fine;
  EXPECT_LT(coarse / fine, 2.3) << coarse << " " << fine;
}

// ---- Collision shapes -----------------------------------------------------------------------

class MeshFiles : public testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        fs::temp_directory_path() / ("aerowrench_robot_test_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(directory_ / name) << text;
    return directory_ / name;
  }

  fs::path directory_;
};

// A unit tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) as ASCII STL.
const char* const kTetrahedronStl =
    "solid t\n"
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\n"
    "endfacet\n"
    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\n"
    "endfacet\n"
    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\n"
    "endfacet\n"
    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\n"
    "endfacet\n"
    "endsolid t\n";

std::string mesh_link_urdf(const std::string& mesh, const std::string& scale) {
  return "<robot name=\"meshy\"><link name=\"base\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>"
         "</inertial><collision><geometry><mesh filename=\"" +
         mesh + "\" scale=\"" + scale + "\"/></geometry></collision></link></robot>";
}

TEST_F(MeshFiles, UnreadableMeshNamesTheUrdfTheLinkAndTheMesh) {
  const fs::path mesh = write("broken.stl", "this is not a mesh\n");
  const fs::path urdf = write("broken.urdf", mesh_link_urdf("broken.stl", "1 1 1"));
  World world(no_ground());
  try {
    world.load_robot(urdf);
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(urdf.string() + ": link 'base': ", 0), 0u) << message;
    EXPECT_NE(message.find(mesh.string()), std::string::npos) << message;
    EXPECT_NE(message.find("cannot read mesh"), std::string::npos) << message;
  }
}

// A mesh that cannot be used is the same error whether `aerowrench inspect` finds it
// (check_collision_meshes) or the simulation does when it builds the colliders: the URDF, the
// link, the mesh file and what is wrong with it.
TEST_F(MeshFiles, BadMeshesGiveTheSameErrorAtInspectAndWhenBuilt) {
  const std::string no_faces = "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n";
  const std::string non_finite =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1e999\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  const struct {
    const char* mesh;
    std::string text;
    const char* reason;
  } cases[] = {{"garbage.stl", "solid x\nfacet normal 0 0 1 junk\n", "cannot read mesh (assimp: "},
               {"empty.obj", "", "cannot read mesh (assimp: "},
               {"lines.obj", no_faces, "mesh has no triangles ("},
               {"infinite.obj", non_finite, "mesh has a non-finite vertex (vertex "}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.mesh);
    const fs::path mesh = write(c.mesh, c.text);
    const fs::path urdf = write("robot.urdf", mesh_link_urdf(c.mesh, "1 1 1"));
    const std::string expected_start =
        urdf.string() + ": link 'base': collision mesh " + mesh.string() + ": " + c.reason;
    std::string at_inspect, when_built;
    try {
      check_collision_meshes(parse_urdf_file(urdf));
    } catch (const ModelError& e) {
      at_inspect = e.what();
    }
    try {
      World world(no_ground());
      world.load_robot(urdf);
    } catch (const ModelError& e) {
      when_built = e.what();
    }
    EXPECT_EQ(at_inspect.rfind(expected_start, 0), 0u) << at_inspect;
    EXPECT_EQ(at_inspect, when_built);
  }
}

// Moving links get a convex hull, a fixed base a triangle mesh; both honour a per-axis scale:
// the collider's bounding box is the scaled tetrahedron's, [0, 0.1]×[0, 0.2]×[0, 0.3] (+ margin).
TEST_F(MeshFiles, MeshesBecomeHullsOnMovingLinksAndTriangleMeshesOnStaticOnes) {
  write("tetra.stl", kTetrahedronStl);
  const fs::path urdf = write("tetra.urdf", mesh_link_urdf("tetra.stl", "0.1 0.2 0.3"));
  for (const bool fixed : {false, true}) {
    SCOPED_TRACE(fixed ? "fixed base" : "floating base");
    World world(no_ground());
    RobotOptions options;
    options.fixed_base = fixed;
    Robot& robot = world.load_robot(urdf, options);
    const auto* compound =
        static_cast<const btCompoundShape*>(robot.collider(0).getCollisionShape());
    ASSERT_EQ(compound->getNumChildShapes(), 1);
    const btCollisionShape* shape = compound->getChildShape(0);
    EXPECT_EQ(shape->getShapeType(),
              fixed ? TRIANGLE_MESH_SHAPE_PROXYTYPE : CONVEX_HULL_SHAPE_PROXYTYPE);
    btVector3 lo, hi;
    shape->getAabb(btTransform::getIdentity(), lo, hi);
    const double margin = world.settings().collision_margin_m;
    const Eigen::Vector3d extent(0.1, 0.2, 0.3);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(lo[i], 0.0, 2.0 * margin + 1e-9) << "axis " << i;
      EXPECT_NEAR(hi[i], extent[i], 2.0 * margin + 1e-9) << "axis " << i;
    }
  }
}

}  // namespace
}  // namespace aerowrench::sim
