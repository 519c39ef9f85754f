// JointSpaceInertia forms M and M⁻¹ of a btMultiBody from its link frames, masses and inertias;
// Bullet applies the same M⁻¹ by its articulated-body pass and gives contact Jacobians of its
// own. Test: on the shipped manipulators at a random pose (floating and fixed base, fixed links
// merged or kept), the Jacobians of random contacts on every link equal Bullet's to 1e-12 and
// the responses to random generalized impulses Bullet's to 1e-9 (relative).

#include "sim/bullet/joint_space_inertia.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sim/model/robot.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::sim {
namespace {

struct Case {
  std::string urdf;
  bool fixed_base;
  bool merge_fixed_links;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.urdf + (info.param.fixed_base ? "_fixed_base" : "_floating") +
                     (info.param.merge_fixed_links ? "_merged" : "_fixed_links_kept");
  return name;
}

class JointSpaceInertiaTest : public testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    WorldSettings settings;
    settings.ground_plane = false;
    world_ = std::make_unique<World>(settings);
    RobotOptions options;
    options.fixed_base = GetParam().fixed_base;
    options.merge_fixed_links = GetParam().merge_fixed_links;
    robot_ = &world_->load_robot(
        std::string(AEROWRENCH_SOURCE_DIR) + "/urdf/" + GetParam().urdf + ".urdf", options);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-0.8, 0.8);
    for (int j = 0; j < robot_->joint_count(); ++j) robot_->set_joint_position(j, 0.3 * angle(rng));
    if (!GetParam().fixed_base) {
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.linear() =
          Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).matrix();
      X_WB.translation() = Eigen::Vector3d(0.4, -0.2, 1.3);
      robot_->set_base_pose_W(X_WB);
    }
    // Bullet's articulated-inertia caches at this pose (dt = 0 integrates nothing).
    btMultiBody& body = robot_->multibody();
    btAlignedObjectArray<btMatrix3x3> scratch_m;
    body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r_, scratch_v_,
                                                              scratch_m, false, false, false);
  }

  std::unique_ptr<World> world_;
  Robot* robot_ = nullptr;
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
};

TEST_P(JointSpaceInertiaTest, ContactJacobiansAreBullets) {
  btMultiBody& body = robot_->multibody();
  ASSERT_TRUE(JointSpaceInertia::supports(body));
  JointSpaceInertia inertia;
  ASSERT_TRUE(inertia.update(body));
  const int n = body.getNumDofs() + 6;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> offset_m(-0.1, 0.1);
  std::vector<btScalar> ours(n), bullets(n);
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  int links_with_a_joint_entry = 0;
  for (int link = -1; link < body.getNumLinks(); ++link) {
    const btVector3 origin_W =
        link < 0 ? body.getBasePos() : body.getLink(link).m_cachedWorldTransform.getOrigin();
    for (int trial = 0; trial < 5; ++trial) {
      const btVector3 point_W = origin_W + btVector3(offset_m(rng), offset_m(rng), offset_m(rng));
      const btVector3 direction_W =
          btVector3(offset_m(rng), offset_m(rng), offset_m(rng)).normalized();
      inertia.contact_jacobian(link, point_W, direction_W, ours.data());
      body.fillContactJacobianMultiDof(link, point_W, direction_W, bullets.data(), scratch_r_,
                                       scratch_v_, scratch_m);
      bool joint_entry = false;
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(ours[i], bullets[i], 1e-12) << "link " << link << ", coordinate " << i;
        if (i >= 6 && bullets[i] != 0.0) joint_entry = true;
      }
      if (joint_entry && trial == 0) ++links_with_a_joint_entry;
    }
  }
  // The joints were in the Jacobians: every link on a moving joint, or below one.
  EXPECT_GE(links_with_a_joint_entry, body.getNumDofs());
}

TEST_P(JointSpaceInertiaTest, InverseMassIsBulletsArticulatedBodyResponse) {
  btMultiBody& body = robot_->multibody();
  JointSpaceInertia inertia;
  ASSERT_TRUE(inertia.update(body));
  const int n = body.getNumDofs() + 6;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> impulse(-1.0, 1.0);
  std::vector<btScalar> f(n), ours(n), bullets(n);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& value : f) value = impulse(rng);
    inertia.apply_inverse(f.data(), ours.data());
    body.calcAccelerationDeltasMultiDof(f.data(), bullets.data(), scratch_r_, scratch_v_);
    double largest = 0.0;
    for (double value : bullets) largest = std::max(largest, std::abs(value));
    ASSERT_GT(largest, 1.0);  // light links: responses of order 1/mass
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(ours[i], bullets[i], 1e-9 * largest) << "trial " << trial << ", coordinate " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, JointSpaceInertiaTest,
                         testing::Values(Case{"pelican_arm", false, true},
                                         Case{"pelican_arm_pendulum", false, true},
                                         Case{"pelican_arm_pendulum", false, false},
                                         Case{"pelican_arm", true, true}),
                         case_name);

TEST(JointSpaceInertia, RejectsAMultibodyWithASphericalJoint) {
  btMultiBody body(1, 1.0, btVector3(0.1, 0.1, 0.1), false, false);
  body.setupSpherical(0, 0.5, btVector3(0.01, 0.01, 0.01), -1, btQuaternion::getIdentity(),
                      btVector3(0, 0, -0.1), btVector3(0, 0, -0.1), true);
  body.finalizeMultiDof();
  EXPECT_FALSE(JointSpaceInertia::supports(body));
}

}  // namespace
}  // namespace aerowrench::sim
