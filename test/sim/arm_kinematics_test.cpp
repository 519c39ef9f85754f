// Tests of the arm kinematics: forward kinematics against the link poses of model_kinematics
// (an independent walk of the whole tree), the Jacobian against central differences, the
// closed-form inverse kinematics by round trip over random configurations within the limits,
// and unreachable goals (too far, too near, beyond the joint limits, not finite) reported.

#include "sim/arm_kinematics.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "sim/model_error.hpp"
#include "sim/model_kinematics.hpp"

namespace aerowrench::sim {
namespace {

const UrdfModel& arm_model() {
  static const UrdfModel model =
      parse_urdf_file(std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican_arm.urdf");
  return model;
}

Eigen::VectorXd random_within_limits(const ArmKinematics& arm, std::mt19937_64& rng) {
  Eigen::VectorXd q(arm.size());
  for (int i = 0; i < arm.size(); ++i) {
    std::uniform_real_distribution<double> u(arm.lower_limit(i), arm.upper_limit(i));
    q[i] = u(rng);
  }
  return q;
}

TEST(ArmKinematics, ShippedArmHasTheClosedFormStructure) {
  const ArmKinematics arm(arm_model(), pelican_arm_chain_spec());
  ASSERT_TRUE(arm.has_closed_form_ik()) << arm.closed_form_problem();
  // URDF by hand: mount 0.05, joint 1 0.04, joint 2 0.03 below; links 0.1 and 0.0805 + 0.0225.
  EXPECT_NEAR((arm.shoulder_B() - Eigen::Vector3d(0, 0, -0.12)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(arm.max_reach_m(), 0.1 + 0.103, 1e-12);
  EXPECT_NEAR(arm.min_reach_m(), 0.003, 1e-12);
  EXPECT_NEAR((arm.tool_position_B(Eigen::Vector3d::Zero()) - Eigen::Vector3d(0, 0, -0.323)).norm(),
              0.0, 1e-12);
  EXPECT_DOUBLE_EQ(arm.lower_limit(1), -1.75);
  EXPECT_DOUBLE_EQ(arm.upper_limit(2), 2.0);
}

TEST(ArmKinematics, ForwardKinematicsMatchesTheModelTree) {
  const UrdfModel& model = arm_model();
  const ArmKinematics arm(model, pelican_arm_chain_spec());
  std::mt19937_64 rng(7);
  for (int n = 0; n < 100; ++n) {
    const Eigen::VectorXd q = random_within_limits(arm, rng);
    Eigen::VectorXd q_model = Eigen::VectorXd::Zero(model.joint_count());
    for (int i = 0; i < arm.size(); ++i) q_model[arm.model_joint(i)] = q[i];
    const auto X_RL = link_poses_in_root(model, q_model);
    const Eigen::Isometry3d X_link = X_RL[static_cast<std::size_t>(model.link_index("arm_link_3"))];
    const Eigen::Isometry3d X_BT = arm.tool_pose_B(q);
    EXPECT_NEAR((X_BT.translation() - X_link * arm.spec().p_tool_L_m).norm(), 0.0, 1e-14);
    EXPECT_NEAR((X_BT.linear() - X_link.linear()).norm(), 0.0, 1e-14);
  }
}

TEST(ArmKinematics, JacobianMatchesCentralDifferences) {
  const ArmKinematics arm(arm_model(), pelican_arm_chain_spec());
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (int n = 0; n < 20; ++n) {
    const Eigen::VectorXd q = random_within_limits(arm, rng);
    const auto J = arm.position_jacobian_B(q);
    for (int i = 0; i < arm.size(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Vector3d fd = (arm.tool_position_B(qp) - arm.tool_position_B(qm)) / (2 * h);
      EXPECT_NEAR((J.col(i) - fd).norm(), 0.0, 1e-8) << "joint " << i;
    }
  }
}

TEST(ArmKinematics, InverseKinematicsRoundTripWithinLimits) {
  const ArmKinematics arm(arm_model(), pelican_arm_chain_spec());
  std::mt19937_64 rng(2026);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::VectorXd q_true = random_within_limits(arm, rng);
    const Eigen::Vector3d p = arm.tool_position_B(q_true);
    const Eigen::VectorXd seed = random_within_limits(arm, rng);
    const IkResult ik = arm.inverse_kinematics(p, seed);
    ASSERT_TRUE(ik.ok()) << ik.reason << " (q_true " << q_true.transpose() << ")";
    EXPECT_EQ(ik.solver, IkSolver::closed_form);
    EXPECT_LT((arm.tool_position_B(ik.q) - p).norm(), 1e-6);
    EXPECT_LE(ik.residual_m, 1e-9);
    for (int i = 0; i < arm.size(); ++i) {
      EXPECT_GE(ik.q[i], arm.lower_limit(i));
      EXPECT_LE(ik.q[i], arm.upper_limit(i));
    }
  }
}

TEST(ArmKinematics, SeedPicksTheNearestSolution) {
  const ArmKinematics arm(arm_model(), pelican_arm_chain_spec());
  const Eigen::Vector3d q_true(0.3, 0.6, -0.9);
  const IkResult ik = arm.inverse_kinematics(arm.tool_position_B(q_true), q_true);
  ASSERT_TRUE(ik.ok()) << ik.reason;
  EXPECT_NEAR((ik.q - q_true).norm(), 0.0, 1e-9);
  // Seeded at the mirrored elbow, the mirrored solution (same tool point) is chosen.
  const IkResult other =
      arm.inverse_kinematics(arm.tool_position_B(q_true), Eigen::Vector3d(0.3, -0.3, 0.9));
  ASSERT_TRUE(other.ok()) << other.reason;
  EXPECT_GT(other.q[2], 0.0);
  EXPECT_LT((arm.tool_position_B(other.q) - arm.tool_position_B(q_true)).norm(), 1e-9);
}

TEST(ArmKinematics, GoalOnTheYawAxisKeepsTheSeedYaw) {
  const ArmKinematics arm(arm_model(), pelican_arm_chain_spec());
  const Eigen::Vector3d p(0, 0, -0.25);
  const IkResult ik = arm.inverse_kinematics(p, Eigen::Vector3d(0.7, 0.2, -0.2));
  ASSERT_TRUE(ik.ok()) << ik.reason;
  EXPECT_DOUBLE_EQ(ik.q[0], 0.7);
  EXPECT_LT((arm.tool_position_B(ik.q) - p).norm(), 1e-9);
}

TEST(ArmKinematics, ReportsUnreachableGoals) {
  const ArmKinematics arm(arm_model(), pelican_arm_chain_spec());
  const Eigen::Vector3d seed = Eigen::Vector3d::Zero();
  const Eigen::Vector3d dir = Eigen::Vector3d(0.6, -0.3, -0.5).normalized();
  // Just beyond full stretch, and inside the minimum reach.
  IkResult ik = arm.inverse_kinematics(arm.shoulder_B() + (arm.max_reach_m() + 1e-4) * dir, seed);
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  EXPECT_EQ(ik.q.size(), 0);
  EXPECT_NE(ik.reason.find("reaches"), std::string::npos) << ik.reason;
  ik = arm.inverse_kinematics(arm.shoulder_B() + 0.5 * arm.min_reach_m() * dir, seed);
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  // Just within full stretch: reachable.
  ik = arm.inverse_kinematics(arm.shoulder_B() + (arm.max_reach_m() - 1e-4) * dir, seed);
  EXPECT_TRUE(ik.ok()) << ik.reason;
  // Straight up from the shoulder needs |q2| near π: beyond the ±1.75 rad limit.
  ik = arm.inverse_kinematics(arm.shoulder_B() + Eigen::Vector3d(0, 0, 0.2), seed);
  EXPECT_EQ(ik.status, IkStatus::beyond_joint_limits);
  EXPECT_EQ(ik.q.size(), 0);
  EXPECT_NE(ik.reason.find("arm_joint_"), std::string::npos) << ik.reason;
  ik = arm.inverse_kinematics(Eigen::Vector3d(std::nan(""), 0, 0), seed);
  EXPECT_EQ(ik.status, IkStatus::not_finite);
}

TEST(ArmKinematics, RejectsBadChains) {
  ArmChainSpec spec = pelican_arm_chain_spec();
  spec.joints = {"arm_mount_joint", "arm_joint_1"};
  EXPECT_THROW(ArmKinematics(arm_model(), spec), ModelError);
  spec.joints = {"arm_joint_2", "arm_joint_1", "arm_joint_3"};
  EXPECT_THROW(ArmKinematics(arm_model(), spec), ModelError);
  spec.joints = {"arm_joint_1", "arm_joint_3"};  // skips a moving joint on the path
  EXPECT_THROW(ArmKinematics(arm_model(), spec), ModelError);
  spec.joints = {"arm_joint_1", "no_such_joint"};
  EXPECT_THROW(ArmKinematics(arm_model(), spec), ModelError);
  // A valid chain without the closed-form structure: the numeric solver serves it.
  spec.joints = {"arm_joint_1", "arm_joint_2"};
  const ArmKinematics two(arm_model(), spec);
  EXPECT_FALSE(two.has_closed_form_ik());
  const Eigen::Vector3d p_goal_B = two.tool_position_B(Eigen::Vector2d(0.4, -0.7));
  const IkResult ik = two.inverse_kinematics(p_goal_B, Eigen::Vector2d::Zero());
  ASSERT_TRUE(ik.ok()) << ik.reason;
  EXPECT_EQ(ik.solver, IkSolver::numeric);
  EXPECT_LE((two.tool_position_B(ik.q) - p_goal_B).norm(), 1e-6);
  // Seeds and options are checked.
  EXPECT_THROW(two.inverse_kinematics(p_goal_B, Eigen::Vector3d::Zero()), std::invalid_argument);
  IkOptions bad;
  bad.spread_starts = -1;
  EXPECT_THROW(two.inverse_kinematics(p_goal_B, Eigen::Vector2d::Zero(), bad),
               std::invalid_argument);
  bad = IkOptions{};
  bad.residual_tolerance_m = 0.0;
  EXPECT_THROW(two.inverse_kinematics(p_goal_B, Eigen::Vector2d::Zero(), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::sim
