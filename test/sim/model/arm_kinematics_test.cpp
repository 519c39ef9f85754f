// Tests of the arm kinematics: forward kinematics against the link poses of model_kinematics
// (an independent walk of the whole tree), the Jacobian against central differences, the
// closed-form inverse kinematics by round trip over random configurations within the limits,
// and unreachable goals (too far, too near, beyond the joint limits, not finite) reported.
// The numeric inverse kinematics is checked against the closed form on the shipped arm (the
// oracle), and by round trips and unreachable goals on the arms of test/sim/data/ik_*.urdf:
// a two-joint planar arm (a surface of goals), yaw + three pitch joints (redundant), a six-joint
// arm with a tool0 frame behind fixed joints, and yaw + pitch + a prismatic telescope.

#include "sim/model/arm_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/model/model_error.hpp"
#include "sim/model/model_kinematics.hpp"
#include "support/pelican_arm_chain.hpp"

namespace aerowrench::sim {
namespace {

const UrdfModel& arm_model() {
  static const UrdfModel model =
      parse_urdf_file(std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican_arm.urdf");
  return model;
}

// Uniform within the limits; within [−π, π] for continuous joints.
template <class Rng>
Eigen::VectorXd random_within_limits(const ArmKinematics& arm, Rng& rng) {
  Eigen::VectorXd q(arm.size());
  for (int i = 0; i < arm.size(); ++i) {
    const bool limited = std::isfinite(arm.lower_limit(i)) && std::isfinite(arm.upper_limit(i));
    std::uniform_real_distribution<double> u(limited ? arm.lower_limit(i) : -std::numbers::pi,
                                             limited ? arm.upper_limit(i) : std::numbers::pi);
    q[i] = u(rng);
  }
  return q;
}

std::filesystem::path test_urdf(const std::string& file_name) {
  return std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "test/sim/data" / file_name;
}

// The test arms of test/sim/data (see the header comments of the URDFs).
const UrdfModel& planar_model() {
  static const UrdfModel model = parse_urdf_file(test_urdf("ik_planar_2dof.urdf"));
  return model;
}
const UrdfModel& yaw_3pitch_model() {
  static const UrdfModel model = parse_urdf_file(test_urdf("ik_yaw_3pitch.urdf"));
  return model;
}
const UrdfModel& six_dof_model() {
  static const UrdfModel model = parse_urdf_file(test_urdf("ik_6dof_tool0.urdf"));
  return model;
}
const UrdfModel& rrp_model() {
  static const UrdfModel model = parse_urdf_file(test_urdf("ik_rrp.urdf"));
  return model;
}

ArmChainSpec planar_spec() {
  ArmChainSpec spec;
  spec.joints = {"joint_1", "joint_2"};
  spec.p_tool_L_m = Eigen::Vector3d(0.2, 0.0, 0.0);
  return spec;
}
ArmChainSpec yaw_3pitch_spec() {
  ArmChainSpec spec;
  spec.joints = {"yaw", "pitch_1", "pitch_2", "pitch_3"};
  spec.p_tool_L_m = Eigen::Vector3d(0.0, 0.0, -0.08);
  return spec;
}
ArmChainSpec six_dof_spec() {
  ArmChainSpec spec;
  spec.joints = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  spec.tool_link = "tool0";
  spec.p_tool_L_m = Eigen::Vector3d(0.01, -0.02, 0.05);
  return spec;
}
ArmChainSpec rrp_spec() {
  ArmChainSpec spec;
  spec.joints = {"yaw", "pitch", "telescope"};
  spec.p_tool_L_m = Eigen::Vector3d(0.05, 0.0, 0.0);
  return spec;
}

// Origin of `link`'s frame in the root frame at zero joint positions [m].
Eigen::Vector3d link_origin(const UrdfModel& model, const std::string& link) {
  return link_poses_in_root(model)[static_cast<std::size_t>(model.link_index(link))].translation();
}

struct RoundTrips {
  double worst_residual_m = 0.0;
  int nearer_than_truth = 0;  // solutions at least as near to the seed as q_true
};

// `count` goals p = FK(q_true), q_true within the limits, solved from another random seed:
// every solution is ok, from `solver`, reaches p within options.residual_tolerance_m (checked
// here by forward kinematics, and as reported) and lies within the limits.
RoundTrips expect_round_trips(const ArmKinematics& arm, int count, unsigned rng_seed,
                              IkSolver solver, const IkOptions& options = {}) {
  std::mt19937 rng(rng_seed);
  RoundTrips trips;
  for (int n = 0; n < count; ++n) {
    const Eigen::VectorXd q_true = random_within_limits(arm, rng);
    const Eigen::Vector3d p_goal_B = arm.tool_position_B(q_true);
    const Eigen::VectorXd seed = random_within_limits(arm, rng);
    const IkResult ik = arm.inverse_kinematics(p_goal_B, seed, options);
    EXPECT_TRUE(ik.ok()) << ik.reason << " (q_true " << q_true.transpose() << ", seed "
                         << seed.transpose() << ")";
    if (!ik.ok()) continue;
    EXPECT_EQ(ik.solver, solver);
    const double residual_m = (arm.tool_position_B(ik.q) - p_goal_B).norm();
    EXPECT_LE(residual_m, options.residual_tolerance_m) << "q_true " << q_true.transpose();
    EXPECT_EQ(ik.residual_m, residual_m);
    trips.worst_residual_m = std::max(trips.worst_residual_m, residual_m);
    for (int i = 0; i < arm.size(); ++i) {
      EXPECT_GE(ik.q[i], arm.lower_limit(i)) << "joint " << i;
      EXPECT_LE(ik.q[i], arm.upper_limit(i)) << "joint " << i;
    }
    if ((ik.q - seed).norm() <= (q_true - seed).norm()) ++trips.nearer_than_truth;
  }
  return trips;
}

void expect_reason_mentions(const IkResult& ik, const std::string& text) {
  EXPECT_NE(ik.reason.find(text), std::string::npos) << ik.reason;
}

TEST(ArmKinematics, ShippedArmHasTheClosedFormStructure) {
  const ArmKinematics arm(arm_model(), test::pelican_arm_chain_spec());
  ASSERT_TRUE(arm.has_closed_form_ik()) << arm.closed_form_problem();
  // URDF by hand: mount 0.05, joint 1 0.04, joint 2 0.03 below; links 0.1 and 0.0805 + 0.025
  // (the finger joints, then the domes).
  EXPECT_NEAR((arm.shoulder_B() - Eigen::Vector3d(0, 0, -0.12)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(arm.max_reach_m(), 0.1 + 0.1055, 1e-12);
  EXPECT_NEAR(arm.min_reach_m(), 0.0055, 1e-12);
  EXPECT_NEAR(
      (arm.tool_position_B(Eigen::Vector3d::Zero()) - Eigen::Vector3d(0, 0, -0.3255)).norm(), 0.0,
      1e-12);
  EXPECT_DOUBLE_EQ(arm.lower_limit(1), -1.75);
  EXPECT_DOUBLE_EQ(arm.upper_limit(2), 2.0);
}

TEST(ArmKinematics, ForwardKinematicsMatchesTheModelTree) {
  const UrdfModel& model = arm_model();
  const ArmKinematics arm(model, test::pelican_arm_chain_spec());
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
  const ArmKinematics arm(arm_model(), test::pelican_arm_chain_spec());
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
  const ArmKinematics arm(arm_model(), test::pelican_arm_chain_spec());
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
  const ArmKinematics arm(arm_model(), test::pelican_arm_chain_spec());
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
  const ArmKinematics arm(arm_model(), test::pelican_arm_chain_spec());
  const Eigen::Vector3d p(0, 0, -0.25);
  const IkResult ik = arm.inverse_kinematics(p, Eigen::Vector3d(0.7, 0.2, -0.2));
  ASSERT_TRUE(ik.ok()) << ik.reason;
  EXPECT_DOUBLE_EQ(ik.q[0], 0.7);
  EXPECT_LT((arm.tool_position_B(ik.q) - p).norm(), 1e-9);
}

TEST(ArmKinematics, ReportsUnreachableGoals) {
  const ArmKinematics arm(arm_model(), test::pelican_arm_chain_spec());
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
  ArmChainSpec spec = test::pelican_arm_chain_spec();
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

TEST(ArmKinematics, ToolLinkFoldsTheFixedJointsBehindTheLastJoint) {
  EXPECT_EQ(ArmKinematics(arm_model(), test::pelican_arm_chain_spec()).spec().tool_link,
            "arm_link_3");
  const UrdfModel& model = six_dof_model();
  const ArmKinematics arm(model, six_dof_spec());
  EXPECT_EQ(arm.spec().tool_link, "tool0");
  EXPECT_FALSE(arm.has_closed_form_ik());
  // The same tool point given in wrist_3_link, the last joint's child.
  const Eigen::Isometry3d X_R_tool0 =
      link_poses_in_root(model)[static_cast<std::size_t>(model.link_index("tool0"))];
  const Eigen::Isometry3d X_R_wrist3 =
      link_poses_in_root(model)[static_cast<std::size_t>(model.link_index("wrist_3_link"))];
  ArmChainSpec in_wrist = six_dof_spec();
  in_wrist.tool_link.clear();
  in_wrist.p_tool_L_m = X_R_wrist3.inverse() * X_R_tool0 * six_dof_spec().p_tool_L_m;
  const ArmKinematics wrist(model, in_wrist);
  std::mt19937 rng(3);
  for (int n = 0; n < 50; ++n) {
    const Eigen::VectorXd q = random_within_limits(arm, rng);
    Eigen::VectorXd q_model = Eigen::VectorXd::Zero(model.joint_count());
    for (int i = 0; i < arm.size(); ++i) q_model[arm.model_joint(i)] = q[i];
    const Eigen::Isometry3d X_link =
        link_poses_in_root(model, q_model)[static_cast<std::size_t>(model.link_index("tool0"))];
    const Eigen::Isometry3d X_BT = arm.tool_pose_B(q);
    EXPECT_NEAR((X_BT.translation() - X_link * arm.spec().p_tool_L_m).norm(), 0.0, 1e-14);
    EXPECT_NEAR((X_BT.linear() - X_link.linear()).norm(), 0.0, 1e-14);
    EXPECT_NEAR((wrist.tool_position_B(q) - X_BT.translation()).norm(), 0.0, 1e-14);
  }
  // Errors name the file, the link and the joint in the way.
  ArmChainSpec spec = test::pelican_arm_chain_spec();
  const auto expect_model_error = [&](const std::string& tool_link, const std::string& text) {
    spec.tool_link = tool_link;
    try {
      ArmKinematics bad(arm_model(), spec);
      ADD_FAILURE() << "tool link '" << tool_link << "' accepted";
    } catch (const ModelError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("pelican_arm.urdf"), std::string::npos) << what;
      EXPECT_NE(what.find("'" + tool_link + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(text), std::string::npos) << what;
    }
  };
  expect_model_error("no_such_link", "does not exist");
  expect_model_error("finger_left", "'finger_left_joint'");  // a prismatic joint in the way
  expect_model_error("arm_link_1", "'arm_link_3'");          // not below the last joint
}

TEST(ArmKinematics, ForwardKinematicsAndJacobianOfTheTestArms) {
  const std::vector<std::pair<const UrdfModel*, ArmChainSpec>> arms = {
      {&planar_model(), planar_spec()},
      {&yaw_3pitch_model(), yaw_3pitch_spec()},
      {&six_dof_model(), six_dof_spec()},
      {&rrp_model(), rrp_spec()}};
  std::mt19937 rng(5);
  for (const auto& [model, spec] : arms) {
    const ArmKinematics arm(*model, spec);
    const int tool = model->link_index(arm.spec().tool_link);
    for (int n = 0; n < 20; ++n) {
      const Eigen::VectorXd q = random_within_limits(arm, rng);
      Eigen::VectorXd q_model = Eigen::VectorXd::Zero(model->joint_count());
      for (int i = 0; i < arm.size(); ++i) q_model[arm.model_joint(i)] = q[i];
      const Eigen::Isometry3d X_link =
          link_poses_in_root(*model, q_model)[static_cast<std::size_t>(tool)];
      EXPECT_NEAR((arm.tool_position_B(q) - X_link * spec.p_tool_L_m).norm(), 0.0, 1e-14)
          << model->name;
      const auto J = arm.position_jacobian_B(q);
      const double h = 1e-6;
      for (int i = 0; i < arm.size(); ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Vector3d fd = (arm.tool_position_B(qp) - arm.tool_position_B(qm)) / (2 * h);
        EXPECT_NEAR((J.col(i) - fd).norm(), 0.0, 1e-8) << model->name << " joint " << i;
      }
    }
  }
}

// The oracle: on the shipped arm the numeric solver, forced, finds the closed form's solution
// (the one nearest the seed of the up to four) for nearly every goal, and never one nearer the
// seed; unreachable goals get the same status from both.
TEST(ArmKinematics, NumericSolverAgreesWithTheClosedFormOnTheShippedArm) {
  const ArmKinematics arm(arm_model(), test::pelican_arm_chain_spec());
  IkOptions numeric;
  numeric.force_numeric = true;
  expect_round_trips(arm, 300, 41, IkSolver::numeric, numeric);
  std::mt19937 rng(2027);
  const int count = 500;
  int same = 0;
  for (int n = 0; n < count; ++n) {
    const Eigen::Vector3d p_goal_B = arm.tool_position_B(random_within_limits(arm, rng));
    const Eigen::VectorXd seed = random_within_limits(arm, rng);
    const IkResult closed = arm.inverse_kinematics(p_goal_B, seed);
    const IkResult ik = arm.inverse_kinematics(p_goal_B, seed, numeric);
    ASSERT_TRUE(closed.ok()) << closed.reason;
    ASSERT_TRUE(ik.ok()) << ik.reason;
    EXPECT_EQ(closed.solver, IkSolver::closed_form);
    EXPECT_EQ(ik.solver, IkSolver::numeric);
    // Near a stretched elbow the numeric q is only as good as √(residual / link): 1e-4 rad.
    EXPECT_GE((ik.q - seed).norm(), (closed.q - seed).norm() - 1e-4);
    if ((ik.q - closed.q).norm() < 1e-6) ++same;
  }
  EXPECT_GE(same, count * 98 / 100);
  const Eigen::Vector3d dir = Eigen::Vector3d(0.6, -0.3, -0.5).normalized();
  const Eigen::Vector3d goals[] = {
      arm.shoulder_B() + (arm.max_reach_m() + 1e-4) * dir,  // beyond full stretch
      arm.shoulder_B() + 0.5 * arm.min_reach_m() * dir,     // inside the minimum reach
      arm.shoulder_B() + (arm.max_reach_m() - 1e-4) * dir,  // just reachable
      arm.shoulder_B() + Eigen::Vector3d(0, 0, 0.2)};       // only with |q2| near π
  for (const Eigen::Vector3d& p_goal_B : goals) {
    const IkResult closed = arm.inverse_kinematics(p_goal_B, Eigen::Vector3d::Zero());
    const IkResult ik = arm.inverse_kinematics(p_goal_B, Eigen::Vector3d::Zero(), numeric);
    EXPECT_EQ(ik.status, closed.status) << ik.reason << " | " << closed.reason;
  }
  const IkResult far = arm.inverse_kinematics(goals[0], Eigen::Vector3d::Zero(), numeric);
  EXPECT_NEAR(far.closest_m, 1e-4, 1e-8);
  const IkResult near = arm.inverse_kinematics(goals[1], Eigen::Vector3d::Zero(), numeric);
  EXPECT_NEAR(near.closest_m, 0.5 * arm.min_reach_m(), 1e-8);
}

// Two parallel pitch joints reach the plane y = 0.04 only: goals in it are solved, goals off it
// are out of reach by their distance from it.
TEST(ArmKinematics, PlanarTwoJointArmReachesItsPlaneOnly) {
  const ArmKinematics arm(planar_model(), planar_spec());
  ASSERT_EQ(arm.size(), 2);
  expect_round_trips(arm, 500, 1, IkSolver::numeric);
  const Eigen::Vector3d shoulder_B(0.0, 0.04, 0.2);
  const Eigen::Vector3d in_plane = Eigen::Vector3d(0.8, 0.0, -0.6);  // unit, ⟂ y
  const Eigen::Vector2d seed(0.3, 0.5);
  IkResult ik =
      arm.inverse_kinematics(shoulder_B + 0.3 * in_plane + Eigen::Vector3d(0, 0.03, 0), seed);
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  EXPECT_EQ(ik.q.size(), 0);
  EXPECT_NEAR(ik.closest_m, 0.03, 1e-9);
  expect_reason_mentions(ik, "no closer than 0.03 m");
  ik = arm.inverse_kinematics(shoulder_B + 0.5 * in_plane, seed);  // reach 0.45
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  EXPECT_NEAR(ik.closest_m, 0.05, 1e-9);
  ik = arm.inverse_kinematics(shoulder_B + 0.02 * in_plane, seed);  // minimum reach 0.05
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  EXPECT_NEAR(ik.closest_m, 0.03, 1e-9);
  // 0.06 m from the shoulder needs the elbow at ±2.99 rad, beyond its ±2.6; within the limits
  // the tool comes no nearer than √(0.25² + 0.2² + 2 · 0.25 · 0.2 · cos 2.6) − 0.06 m.
  ik = arm.inverse_kinematics(shoulder_B + 0.06 * in_plane, seed);
  EXPECT_EQ(ik.status, IkStatus::beyond_joint_limits);
  EXPECT_EQ(ik.q.size(), 0);
  expect_reason_mentions(ik, "joint_2 = ");
  expect_reason_mentions(ik, "outside [-2.6, 2.6]");
  EXPECT_GE(ik.closest_m, std::sqrt(0.1025 + 0.1 * std::cos(2.6)) - 0.06 - 1e-9);
}

// Yaw (continuous) and three pitch joints: one redundant degree of freedom for a position goal.
TEST(ArmKinematics, RedundantFourJointArm) {
  const UrdfModel& model = yaw_3pitch_model();
  const ArmKinematics arm(model, yaw_3pitch_spec());
  EXPECT_FALSE(arm.has_closed_form_ik());
  const RoundTrips trips = expect_round_trips(arm, 500, 2, IkSolver::numeric);
  // With a redundant joint the seed's run ends near the seed: mostly nearer than q_true.
  EXPECT_GE(trips.nearer_than_truth, 450);
  const Eigen::Vector3d shoulder_B = link_origin(model, "link_2");
  const Eigen::Matrix3d R_B_mount =
      link_poses_in_root(model)[static_cast<std::size_t>(model.link_index("mount_link"))].linear();
  const Eigen::Vector3d dir = (R_B_mount * Eigen::Vector3d(0.3, -0.5, -0.6)).normalized();
  const Eigen::Vector4d seed(0.1, 0.2, 0.3, -0.2);
  // The links 0.3, 0.1, 0.08 reach 0.12 .. 0.48 m from the shoulder, limits ignored.
  IkResult ik = arm.inverse_kinematics(shoulder_B + 0.05 * dir, seed);
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  EXPECT_NEAR(ik.closest_m, 0.07, 1e-6);
  ik = arm.inverse_kinematics(shoulder_B + 0.6 * dir, seed);
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  EXPECT_NEAR(ik.closest_m, 0.12, 1e-6);
  expect_reason_mentions(ik, "no closer than 0.12 m");
  // Along the mount's +z (up) the arm must point nearly straight up: pitch_1 near ±π.
  ik = arm.inverse_kinematics(shoulder_B + 0.46 * R_B_mount.col(2), seed);
  EXPECT_EQ(ik.status, IkStatus::beyond_joint_limits);
  expect_reason_mentions(ik, "pitch_1 = ");
  EXPECT_GT(ik.closest_m, 0.1);
}

TEST(ArmKinematics, SixJointArmWithAToolFrame) {
  const ArmKinematics arm(six_dof_model(), six_dof_spec());
  expect_round_trips(arm, 300, 3, IkSolver::numeric);
  const IkResult ik =
      arm.inverse_kinematics(Eigen::Vector3d(2.0, 1.0, 0.5), Eigen::VectorXd::Constant(6, 0.1));
  EXPECT_EQ(ik.status, IkStatus::out_of_reach);
  // Links 0.42 and 0.39, offsets 0.135, 0.12, 0.095, 0.095, 0.08 and the tool: < 1.4 m.
  EXPECT_GT(ik.closest_m,
            (Eigen::Vector3d(2.0, 1.0, 0.5) - Eigen::Vector3d(0, 0, 0.09)).norm() - 1.4);
}

// Yaw, pitch and a telescope of 0.1 .. 0.35 m: 0.15 .. 0.4 m from the shoulder. With the
// telescope's limits ignored every point is reached, so goals nearer or farther are reachable
// only outside the limits.
TEST(ArmKinematics, ChainWithAPrismaticJoint) {
  const UrdfModel& model = rrp_model();
  const ArmKinematics arm(model, rrp_spec());
  expect_round_trips(arm, 500, 4, IkSolver::numeric);
  const Eigen::Vector3d shoulder_B = link_origin(model, "link_2");
  const Eigen::Vector3d dir = Eigen::Vector3d(0.7, 0.2, -0.3).normalized();
  const Eigen::Vector3d seed(0.0, 0.0, 0.2);
  IkResult ik = arm.inverse_kinematics(shoulder_B + 0.3 * dir, seed);
  ASSERT_TRUE(ik.ok()) << ik.reason;
  EXPECT_NEAR(ik.q[2], 0.25, 1e-6);
  ik = arm.inverse_kinematics(shoulder_B + 0.1 * dir, seed);
  EXPECT_EQ(ik.status, IkStatus::beyond_joint_limits);
  expect_reason_mentions(ik, "telescope = 0.05 outside [0.1, 0.35]");
  EXPECT_NEAR(ik.closest_m, 0.05, 1e-6);
  ik = arm.inverse_kinematics(shoulder_B + 0.5 * dir, seed);
  EXPECT_EQ(ik.status, IkStatus::beyond_joint_limits);
  expect_reason_mentions(ik, "telescope = 0.45 outside [0.1, 0.35]");
  EXPECT_NEAR(ik.closest_m, 0.1, 1e-6);
}

// The same goal and seed give the same bits, from the same object or another one.
TEST(ArmKinematics, NumericSolverIsDeterministic) {
  const ArmKinematics a(six_dof_model(), six_dof_spec());
  const ArmKinematics b(six_dof_model(), six_dof_spec());
  std::mt19937 rng(6);
  for (int n = 0; n < 20; ++n) {
    const Eigen::Vector3d p_goal_B = a.tool_position_B(random_within_limits(a, rng));
    const Eigen::VectorXd seed = random_within_limits(a, rng);
    const IkResult first = a.inverse_kinematics(p_goal_B, seed);
    const IkResult again = a.inverse_kinematics(p_goal_B, seed);
    const IkResult other = b.inverse_kinematics(p_goal_B, seed);
    ASSERT_TRUE(first.ok()) << first.reason;
    ASSERT_EQ(again.q.size(), first.q.size());
    ASSERT_EQ(other.q.size(), first.q.size());
    for (int i = 0; i < a.size(); ++i) {
      EXPECT_EQ(again.q[i], first.q[i]);
      EXPECT_EQ(other.q[i], first.q[i]);
    }
    EXPECT_EQ(again.residual_m, first.residual_m);
  }
  const ArmKinematics planar(planar_model(), planar_spec());
  const Eigen::Vector3d off_plane(0.1, 0.1, 0.1);
  const IkResult first = planar.inverse_kinematics(off_plane, Eigen::Vector2d(0.2, 0.1));
  const IkResult again = planar.inverse_kinematics(off_plane, Eigen::Vector2d(0.2, 0.1));
  EXPECT_EQ(first.status, IkStatus::out_of_reach);
  EXPECT_EQ(again.closest_m, first.closest_m);
  EXPECT_EQ(again.reason, first.reason);
}

}  // namespace
}  // namespace aerowrench::sim
