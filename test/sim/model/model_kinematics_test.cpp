// Tests of the URDF-only kinematics and mass properties (model_kinematics.cpp): a two-link model
// against the parallel-axis theorem by hand, and the shipped models against the numbers they
// are built to (issue 3 / the paper's Section 7.1).

#include "sim/model/model_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "sim/model/model_error.hpp"
#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {
namespace {

const std::filesystem::path kUrdfDir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

UrdfModel shipped(const std::string& name) { return parse_urdf_file(kUrdfDir / (name + ".urdf")); }

// A 2 kg base (inertia diag(0.02, 0.03, 0.04) at its origin) and a 0.5 kg point-like link
// (inertia 1e-4·I) hinged 0.3 m along x about z, its COM 0.2 m further along its own x.
UrdfModel two_links() {
  return parse_urdf_string(
      "<robot name=\"two\"><link name=\"base\"><inertial><mass value=\"2\"/>"
      "<inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.04\"/></inertial>"
      "</link><link name=\"arm\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"0.5\"/>"
      "<inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/>"
      "</inertial></link><joint name=\"hinge\" type=\"revolute\"><parent link=\"base\"/>"
      "<child link=\"arm\"/><origin xyz=\"0.3 0 0\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint></robot>",
      "two.urdf");
}

TEST(ModelKinematics, TwoLinksFollowTheParallelAxisTheorem) {
  const UrdfModel model = two_links();
  const double q = std::numbers::pi / 2;  // arm along +y
  Eigen::VectorXd qs(1);
  qs << q;
  const std::vector<Eigen::Isometry3d> X = link_poses_in_root(model, qs);
  EXPECT_LT((X[1].translation() - Eigen::Vector3d(0.3, 0.0, 0.0)).norm(), 1e-15);
  EXPECT_LT((X[1] * Eigen::Vector3d(0.2, 0.0, 0.0) - Eigen::Vector3d(0.3, 0.2, 0.0)).norm(), 1e-15);

  const MassProperties m = compute_mass_properties(model, qs);
  EXPECT_DOUBLE_EQ(m.total_mass_kg, 2.5);
  // COM = (0.5·(0.3, 0.2, 0)) / 2.5 = (0.06, 0.04, 0).
  EXPECT_LT((m.com_R - Eigen::Vector3d(0.06, 0.04, 0.0)).norm(), 1e-15);
  // About the COM: base at d0 = (−0.06, −0.04, 0), arm at d1 = (0.24, 0.16, 0).
  Eigen::Matrix3d expected = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal();
  expected += 1e-4 * Eigen::Matrix3d::Identity();
  const auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass *
                           (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  expected +=
      shift(2.0, Eigen::Vector3d(-0.06, -0.04, 0.0)) + shift(0.5, Eigen::Vector3d(0.24, 0.16, 0.0));
  EXPECT_LT((m.inertia_about_com_R - expected).norm(), 1e-15);

  EXPECT_THROW(link_poses_in_root(model, Eigen::VectorXd::Zero(3)), ModelError);
}

TEST(ModelKinematics, PelicanIsThePapersVehicle) {
  const UrdfModel model = shipped("pelican");
  const MassProperties m = compute_mass_properties(model);
  EXPECT_NEAR(m.total_mass_kg, 1.2, 1e-12);  // Section 7.1
  EXPECT_LT(m.com_R.norm(), 1e-12);
  const Eigen::Matrix3d I_b = Eigen::Vector3d(3.4e-3, 3.4e-3, 4.7e-3).asDiagonal();
  EXPECT_LT((m.inertia_about_com_R - I_b).norm(), 1e-12);
  const std::vector<RotorFrame> rotors = find_rotor_frames(model);
  ASSERT_EQ(rotors.size(), 4u);
  // 1 back, 2 left, 3 front, 4 right at l = 0.21 m; thrust along +z.
  const Eigen::Vector2d xy[4] = {{-0.21, 0.0}, {0.0, 0.21}, {0.21, 0.0}, {0.0, -0.21}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rotors[i].number, i + 1);
    EXPECT_LT((rotors[i].p_R.head<2>() - xy[i]).norm(), 1e-15);
    EXPECT_LT((rotors[i].axis_R - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  }
}

TEST(ModelKinematics, PendulumHangsFromAHook15cmOffTheAxisOnTwoPassiveJoints) {
  for (const char* name : {"pelican_pendulum", "pelican_arm_pendulum"}) {
    SCOPED_TRACE(name);
    const UrdfModel model = shipped(name);
    const Joint& jx = model.joints[model.joint_index("pendulum_joint_x")];
    const Joint& jy = model.joints[model.joint_index("pendulum_joint_y")];
    EXPECT_EQ(jx.type, JointType::revolute);
    EXPECT_EQ(jy.type, JointType::revolute);
    EXPECT_NEAR(jx.axis_J.dot(jy.axis_J), 0.0, 1e-15);  // a 2-DoF universal joint
    EXPECT_EQ(jx.limits.effort, 0.0);                   // passive
    EXPECT_EQ(jy.limits.effort, 0.0);
    const std::vector<Eigen::Isometry3d> X = link_poses_in_root(model);
    const Eigen::Vector3d hook = X[jx.child_link].translation();
    EXPECT_NEAR(hook.head<2>().norm(), 0.15, 1e-12);  // off the vertical axis
    double pendulum_mass = 0.0;
    for (const int l : {jx.child_link, jy.child_link}) {
      pendulum_mass += model.links[l].inertial->mass_kg;
    }
    EXPECT_NEAR(pendulum_mass, 0.15, 1e-12);
  }
}

TEST(ModelKinematics, ArmHasThreeRevoluteJointsAndATwoFingerGripper) {
  for (const char* name : {"pelican_arm", "pelican_arm_pendulum"}) {
    SCOPED_TRACE(name);
    const UrdfModel model = shipped(name);
    int revolute = 0;
    int prismatic = 0;
    for (const Joint& j : model.joints) {
      if (j.name.rfind("arm_joint_", 0) == 0 && j.type == JointType::revolute) ++revolute;
      if (j.name.rfind("finger_", 0) == 0 && j.type == JointType::prismatic) ++prismatic;
      if (j.moving() && j.name.rfind("pendulum", 0) != 0) {
        EXPECT_GT(j.limits.effort, 0.0) << j.name;  // every servo joint declares its limits
        EXPECT_GT(j.limits.velocity, 0.0) << j.name;
        EXPECT_TRUE(j.limits.has_position_limits) << j.name;
      }
    }
    EXPECT_GE(revolute, 3);
    EXPECT_EQ(prismatic, 2);
  }
}

}  // namespace
}  // namespace aerowrench::sim
