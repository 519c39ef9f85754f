// The rotor chain end to end (docs/design.md "Paper pitfalls", item 6): a commanded thrust u
// and torque τ in the paper's body frame (z down) → control::RotorMixer (inverse of (3)) → rotor
// speeds → sim::RotorSet thrust ρ_u w² along each rotor's +z and reaction torque ∓c w², applied
// in Bullet → the wrench the body actually receives, measured from the motion it causes, and
// brought back to the paper's frame through runtime/frame_adapter. It must equal (u, τ).
//
// Measurement. The vehicle starts at rest with gravity off. After one step of semi-implicit
// Euler from rest the velocities are v⁺ = dt·M(q₀)⁻¹·f, so the whole-body momentum at the
// start pose is exactly dt times the applied wrench: P = F·dt, L_G = τ_G·dt (no velocity-
// dependent term acts at rest). P and L_G are
// summed over the links from the Robot API (link poses, velocities and URDF inertials), so the
// measurement does not use the rotor code. Only round-off separates the two: 1e-9 relative.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/rotor_mixer.hpp"
#include "control/vehicle_params.hpp"
#include "runtime/frame_adapter.hpp"
#include "sim/actuators/rotor_model.hpp"
#include "sim/model/model_kinematics.hpp"
#include "sim/model/robot.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::runtime {
namespace {

namespace fs = std::filesystem;

struct BodyWrench {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque_W = Eigen::Vector3d::Zero();  // about the whole-body COM [N m]
};

// (P, L_G) of a robot from its link states and URDF inertials.
BodyWrench momentum(const sim::Robot& robot) {
  const sim::UrdfModel& model = robot.model();
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> c, v, w;
  std::vector<Eigen::Matrix3d> I;
  std::vector<double> m;
  for (int l = 0; l < robot.link_count(); ++l) {
    const auto& inertial = model.links[l].inertial;
    if (!inertial) continue;
    const Eigen::Isometry3d X_WL = robot.link_pose_W(l);
    const Eigen::Vector3d omega = robot.link_angular_velocity_W(l);
    const Eigen::Vector3d r = X_WL.linear() * inertial->X_LI.translation();
    const Eigen::Matrix3d R_WI = X_WL.linear() * inertial->X_LI.linear();
    m.push_back(inertial->mass_kg);
    c.push_back(X_WL.translation() + r);
    v.push_back(robot.link_linear_velocity_W(l) + omega.cross(r));
    w.push_back(omega);
    I.push_back(R_WI * inertial->I_I * R_WI.transpose());
    mass += m.back();
    first_moment += m.back() * c.back();
  }
  const Eigen::Vector3d G = first_moment / mass;
  BodyWrench out;
  for (std::size_t k = 0; k < m.size(); ++k) {
    out.force_W += m[k] * v[k];
    out.torque_W += m[k] * (c[k] - G).cross(v[k]) + I[k] * w[k];
  }
  return out;
}

// Applies the commanded (u, τ_paper) to the pelican at attitude q_WB for one step and returns
// the wrench the body received, in the URDF body frame.
std::vector<sim::RotorParams> shipped_rotors() {
  return sim::load_vehicle_config(fs::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.yaml").rotors;
}

BodyWrench received_wrench_B(double thrust_N, const Eigen::Vector3d& torque_paper_Nm,
                             const Eigen::Quaterniond& q_WB,
                             const std::vector<sim::RotorParams>& rotor_params = shipped_rotors()) {
  const fs::path urdf = fs::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.urdf";
  sim::WorldSettings settings;
  settings.gravity_W.setZero();
  settings.ground_plane = false;
  sim::World world(settings);
  sim::RobotOptions options;
  options.X_WB.linear() = q_WB.toRotationMatrix();
  options.X_WB.translation() = Eigen::Vector3d(0.4, -0.3, 2.0);
  sim::Robot& robot = world.load_robot(urdf, options);
  sim::RotorSet rotors(rotor_params, robot);

  const control::VehicleParams vehicle;  // the paper's Pelican: the controller's nominal model
  control::RotorLimits limits;
  limits.max_speed_radps = rotor_params.front().max_speed_radps;
  const control::RotorMixer mixer(vehicle, limits);
  const control::MixerOutput mixed = mixer.mix(thrust_N, torque_paper_Nm);
  EXPECT_FALSE(mixed.report.saturated);
  // No motor lag in this test: the applied speeds are the commanded ones.
  rotors.reset(Eigen::Vector4d(mixed.rotor_speeds_radps));
  rotors.apply(robot);
  const double dt_s = 1e-3;
  world.step(dt_s);
  // The step also moved the body by dt·v⁺ (an attitude change of dt²·α ≈ 2e-5 rad); at the new
  // attitude the momentum would differ from M(q₀)·v⁺ by O(dt·α) ≈ 1e-6 relative. Put the pose
  // back (velocities stay) so that P, L_G are M(q₀)·v⁺ = dt·(F, τ_G) exactly.
  robot.set_base_pose_W(options.X_WB);
  const BodyWrench p = momentum(robot);
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  return {R_WB.transpose() * p.force_W / dt_s, R_WB.transpose() * p.torque_W / dt_s};
}

// A general attitude (no zero components) to catch frame mix-ups.
Eigen::Quaterniond general_attitude() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
}

TEST(RotorWrench, ShippedPelicanMatchesTheMixerModel) {
  // The wrench chain assumes the rotors of urdf/pelican.urdf where (3) puts them: at l = 0.21 m
  // around the whole-body centre of mass, thrust along +z of the body.
  const sim::UrdfModel model =
      sim::parse_urdf_file(fs::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.urdf");
  const sim::MassProperties mass = sim::compute_mass_properties(model);
  EXPECT_NEAR(mass.total_mass_kg, 1.2, 1e-12);
  EXPECT_LT(mass.com_R.norm(), 1e-12);
  const std::vector<sim::RotorFrame> rotors = sim::find_rotor_frames(model);
  ASSERT_EQ(rotors.size(), 4u);
  const Eigen::Vector2d expected_xy[4] = {{-0.21, 0.0}, {0.0, 0.21}, {0.21, 0.0}, {0.0, -0.21}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((rotors[i].p_R.head<2>() - expected_xy[i]).norm(), 1e-12) << "rotor " << i + 1;
    EXPECT_LT((rotors[i].axis_R - Eigen::Vector3d::UnitZ()).norm(), 1e-12) << "rotor " << i + 1;
  }
}

TEST(RotorWrench, ReceivedWrenchEqualsTheCommandInThePaperFrame) {
  struct Command {
    double u_N;
    Eigen::Vector3d tau_paper_Nm;
  };
  const Command commands[] = {
      {11.77, Eigen::Vector3d::Zero()},              // hover of 1.2 kg
      {14.0, Eigen::Vector3d(0.05, 0.0, 0.0)},       // roll only
      {9.0, Eigen::Vector3d(0.0, -0.08, 0.0)},       // pitch only
      {12.0, Eigen::Vector3d(0.0, 0.0, 0.02)},       // yaw only
      {13.0, Eigen::Vector3d(-0.06, 0.04, -0.015)},  // all together
  };
  for (const Command& c : commands) {
    SCOPED_TRACE("u = " + std::to_string(c.u_N));
    for (const Eigen::Quaterniond& q : {Eigen::Quaterniond::Identity(), general_attitude()}) {
      const BodyWrench w = received_wrench_B(c.u_N, c.tau_paper_Nm, q);
      // Paper body frame (z down) → URDF body frame (z up): the thrust u along −z_b,paper is
      // +u along z of the URDF body; torques through the frame adapter.
      const Eigen::Vector3d expected_force_B =
          body_paper_to_urdf(Eigen::Vector3d(0.0, 0.0, -c.u_N));
      const Eigen::Vector3d expected_torque_B = body_paper_to_urdf(c.tau_paper_Nm);
      EXPECT_LT((w.force_W - expected_force_B).norm(), 1e-9 * c.u_N)
          << "got " << w.force_W.transpose();
      EXPECT_LT((w.torque_W - expected_torque_B).norm(), 1e-9 * c.u_N)
          << "got " << w.torque_W.transpose() << ", expected " << expected_torque_B.transpose();
    }
  }
}

// A guard that the measurement can fail: rotor 2 declared ccw instead of cw (as when a layout
// is copied from RotorS's "+" Pelican, whose rotor order and spins differ) must show up as a yaw
// torque error of −2·c·w₂² about +z of the body, while the thrust and roll/pitch stay right.
TEST(RotorWrench, AWrongSpinShowsUpAsAYawError) {
  const Eigen::Vector3d tau(0.01, -0.02, 0.0);
  std::vector<sim::RotorParams> wrong = shipped_rotors();
  ASSERT_EQ(wrong[1].spin, sim::SpinDirection::clockwise);
  wrong[1].spin = sim::SpinDirection::counter_clockwise;
  const BodyWrench w = received_wrench_B(12.0, tau, Eigen::Quaterniond::Identity(), wrong);
  const control::RotorMixer mixer(control::VehicleParams{}, control::RotorLimits{});
  const double w2 = mixer.mix(12.0, tau).rotor_speeds_radps[1];
  EXPECT_NEAR(w.force_W.z(), 12.0, 1e-8);
  EXPECT_NEAR(w.torque_W.x(), body_paper_to_urdf(tau).x(), 1e-10);
  EXPECT_NEAR(w.torque_W.y(), body_paper_to_urdf(tau).y(), 1e-10);
  EXPECT_NEAR(w.torque_W.z(), -2.0 * 8.0e-7 * w2 * w2, 1e-10);  // +c w² became −c w²
  EXPECT_GT(std::abs(w.torque_W.z()), 0.1);
}

// The rotors resolve their hubs on the bodies of the robot they were built for: another robot,
// even of the same model, is refused rather than loaded at the first one's hubs.
TEST(RotorWrench, RotorsRefuseARobotTheyWereNotBuiltFor) {
  sim::World world;
  const fs::path urdf = fs::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.urdf";
  sim::Robot& first = world.load_robot(urdf);
  sim::Robot& second = world.load_robot(urdf);
  const sim::RotorSet rotors(shipped_rotors(), first);
  rotors.apply(first);
  try {
    rotors.apply(second);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not the robot the rotors were built for"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aerowrench::runtime
