// Conservation laws of the Bullet-built robot in free flight, and free fall.
//
// Momentum. Without gravity and without external loads, joint torques, joint springs and joint
// damping are internal: the whole-body linear momentum P = Σ m_k·v_Ck and the angular momentum
// about the whole-body centre of mass G, L_G = Σ [m_k·(c_k − G) × (v_Ck − v_G) + I_k,W·ω_k], are
// constant. They are computed here from the public Robot API only — link frame poses and
// velocities, and the URDF inertials — not from Bullet's internals: v_Ck = v_L + ω_L × (R_WL·p_LC),
// I_k,W = R_WI·I_I·R_WIᵀ. Bullet integrates with semi-implicit Euler, which conserves neither
// exactly; the drift must be small (< 2% over 10 s at dt = 1 ms) and first order (halving dt
// halves it, ratio within 2 ± 20%). A drift that does not shrink with dt would mean a modelling
// error (e.g. a missing gyroscopic term, or loads that are not internal).
//
// Free fall. With gravity and no loads, every point of a robot that starts at rest falls with
// v = g·t exactly (the joints see no relative load): semi-implicit Euler reproduces this up to
// round-off, so the bound is 1e-9 m/s.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "sim/model/robot.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(AEROWRENCH_SOURCE_DIR) / relative;
}

struct Momentum {
  Eigen::Vector3d P_W = Eigen::Vector3d::Zero();  // linear [kg m/s]
  Eigen::Vector3d L_G = Eigen::Vector3d::Zero();  // angular about the COM, world axes [kg m²/s]
};

// From link frame poses and velocities (Robot API) and the URDF inertials only.
Momentum whole_body_momentum(const Robot& robot) {
  const UrdfModel& model = robot.model();
  double mass_kg = 0.0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> c_W, v_C_W, w_W;
  std::vector<Eigen::Matrix3d> I_W;
  std::vector<double> m;
  for (int l = 0; l < robot.link_count(); ++l) {
    const auto& inertial = model.links[l].inertial;
    if (!inertial) {
      continue;
    }
    const Eigen::Isometry3d X_WL = robot.link_pose_W(l);
    const Eigen::Vector3d w = robot.link_angular_velocity_W(l);
    const Eigen::Vector3d r_W = X_WL.linear() * inertial->X_LI.translation();
    const Eigen::Matrix3d R_WI = X_WL.linear() * inertial->X_LI.linear();
    m.push_back(inertial->mass_kg);
    c_W.push_back(X_WL.translation() + r_W);
    v_C_W.push_back(robot.link_linear_velocity_W(l) + w.cross(r_W));
    w_W.push_back(w);
    I_W.push_back(R_WI * inertial->I_I * R_WI.transpose());
    mass_kg += m.back();
    mc += m.back() * c_W.back();
  }
  Momentum momentum;
  for (std::size_t k = 0; k < m.size(); ++k) {
    momentum.P_W += m[k] * v_C_W[k];
  }
  const Eigen::Vector3d G = mc / mass_kg;
  const Eigen::Vector3d v_G = momentum.P_W / mass_kg;
  for (std::size_t k = 0; k < m.size(); ++k) {
    momentum.L_G += m[k] * (c_W[k] - G).cross(v_C_W[k] - v_G) + I_W[k] * w_W[k];
  }
  return momentum;
}

// Internal joint load τ = a·sin(2πft + φ) − k·q − d·q̇ on one moving joint.
struct JointDrive {
  std::string joint;
  double qd0 = 0.0;           // initial velocity [rad/s or m/s]
  double stiffness = 0.0;     // k [N m/rad or N/m]
  double damping = 0.0;       // d [N m s/rad or N s/m]
  double amplitude = 0.0;     // a [N m or N]
  double frequency_hz = 0.0;  // f [Hz]
  double phase_rad = 0.0;     // φ [rad]
};

struct FreeFlight {
  std::filesystem::path urdf_path;
  Eigen::Vector3d v_WB0 = Eigen::Vector3d::Zero();  // initial root link frame velocity [m/s]
  Eigen::Vector3d w_WB0 = Eigen::Vector3d::Zero();  // initial root angular velocity [rad/s]
  std::vector<JointDrive> drives;
  double duration_s = 10.0;
};

struct Drift {
  double linear = 0.0;           // max_t |P(t) − P(0)| / |P(0)|
  double angular = 0.0;          // max_t |L_G(t) − L_G(0)| / |L_G(0)|
  double max_joint_speed = 0.0;  // guard: the arm did move [rad/s or m/s]
};

Drift free_flight_drift(const FreeFlight& f, double dt_s) {
  WorldSettings settings;
  settings.gravity_W.setZero();
  settings.ground_plane = false;
  World world(settings);
  RobotOptions options;
  options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  options.self_collision = false;
  options.enforce_joint_limits = false;
  Robot& robot = world.load_robot(f.urdf_path, options);
  std::vector<int> joints;
  for (const JointDrive& drive : f.drives) {
    joints.push_back(robot.joint_index(drive.joint));
  }
  robot.set_base_velocity_W(f.v_WB0, f.w_WB0);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    robot.set_joint_velocity(joints[i], f.drives[i].qd0);
  }

  const Momentum m0 = whole_body_momentum(robot);
  Drift drift;
  const int steps = static_cast<int>(std::lround(f.duration_s / dt_s));
  for (int k = 0; k < steps; ++k) {
    const double t_s = k * dt_s;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const JointDrive& d = f.drives[i];
      const double q = robot.joint_position(joints[i]);
      const double qd = robot.joint_velocity(joints[i]);
      drift.max_joint_speed = std::max(drift.max_joint_speed, std::abs(qd));
      robot.apply_joint_torque(joints[i],
                               d.amplitude * std::sin(kTwoPi * d.frequency_hz * t_s + d.phase_rad) -
                                   d.stiffness * q - d.damping * qd);
    }
    world.step(dt_s);
    const Momentum m = whole_body_momentum(robot);
    drift.linear = std::max(drift.linear, (m.P_W - m0.P_W).norm() / m0.P_W.norm());
    drift.angular = std::max(drift.angular, (m.L_G - m0.L_G).norm() / m0.L_G.norm());
  }
  return drift;
}

void expect_first_order_drift(const FreeFlight& f) {
  const Drift coarse = free_flight_drift(f, 1e-3);
  const Drift fine = free_flight_drift(f, 0.5e-3);
  std::cout << f.urdf_path.filename().string() << " momentum drift over " << f.duration_s
            << " s: dt = 1 ms: linear " << coarse.linear << ", angular " << coarse.angular
            << "; dt = 0.5 ms: linear " << fine.linear << ", angular " << fine.angular
            << "; max joint speed " << coarse.max_joint_speed << "\n";
  EXPECT_GT(coarse.max_joint_speed, 1.0) << "the arm must move for the test to mean something";
  EXPECT_LT(coarse.linear, 0.02);
  EXPECT_LT(coarse.angular, 0.02);
  EXPECT_GT(coarse.linear / fine.linear, 1.6);
  EXPECT_LT(coarse.linear / fine.linear, 2.4);
  EXPECT_GT(coarse.angular / fine.angular, 1.6);
  EXPECT_LT(coarse.angular / fine.angular, 2.4);
}

// The drive keeps the joints below about 9 rad/s, the speed range of a servo arm. The drift of
// semi-implicit Euler grows steeply with the link speeds (measured: as speed^1.5 to speed^1.9
// between the drives tried), so a drive that pumps the light links to 20 rad/s (j2 driven near
// its 1.5 Hz resonance) measures the integrator far outside the regime the project flies.
TEST(Momentum, CrosscheckTreeFreeFlightDriftIsSmallAndFirstOrder) {
  FreeFlight f;
  f.urdf_path = source_path("test/sim/data/crosscheck_tree.urdf");
  f.v_WB0 = Eigen::Vector3d(0.3, -0.2, 0.1);
  f.w_WB0 = Eigen::Vector3d(0.4, -0.3, 0.5);
  //         joint  qd0   k     d      a     f     φ
  f.drives = {{"j1", 1.0, 2.0, 0.02, 0.2, 0.8, 0.0},
              {"j2", 0.2, 23.0, 0.2, 0.5, 1.7, 0.5},
              {"j4", -1.0, 0.15, 0.001, 0.02, 1.2, 1.0},
              {"j5", 0.8, 0.2, 0.01, 0.03, 0.9, 2.0}};
  expect_first_order_drift(f);
}

// The shipped aerial manipulator with its arm swinging at servo-like speeds (the XL430/XM430
// no-load speeds are 4.5-6 rad/s), the gripper opening and closing and the passive pendulum
// swinging: the case the project flies.
TEST(Momentum, PelicanArmPendulumFreeFlightDriftIsSmallAndFirstOrder) {
  FreeFlight f;
  f.urdf_path = source_path("urdf/pelican_arm_pendulum.urdf");
  f.v_WB0 = Eigen::Vector3d(0.2, 0.1, -0.05);
  f.w_WB0 = Eigen::Vector3d(0.3, -0.2, 0.4);
  //         joint                qd0    k     d      a     f     φ
  f.drives = {{"arm_joint_1", 1.0, 0.05, 0.002, 0.02, 0.5, 0.0},
              {"arm_joint_2", 0.5, 0.3, 0.01, 0.1, 0.7, 0.5},
              {"arm_joint_3", -1.0, 0.1, 0.004, 0.04, 0.9, 1.0},
              {"finger_left_joint", 0.02, 20.0, 0.5, 0.5, 1.1, 0.0},
              {"finger_right_joint", -0.02, 20.0, 0.5, 0.5, 1.3, 2.0},
              {"pendulum_joint_x", 0.8, 0.0, 0.0, 0.0, 0.0, 0.0},
              {"pendulum_joint_y", -0.5, 0.0, 0.0, 0.0, 0.0, 0.0}};
  expect_first_order_drift(f);
}

TEST(Momentum, FreeFallVelocityIsGravityTimesTime) {
  WorldSettings settings;
  settings.ground_plane = false;
  World world(settings);
  RobotOptions options;
  options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 10.0);
  options.X_WB.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  Robot& robot = world.load_robot(source_path("test/sim/data/crosscheck_tree.urdf"), options);
  const double dt_s = 1e-3;
  for (int k = 1; k <= 1000; ++k) {
    world.step(dt_s);
    const Eigen::Vector3d v_expected = settings.gravity_W * (k * dt_s);
    for (int l = 0; l < robot.link_count(); ++l) {
      ASSERT_LT((robot.link_linear_velocity_W(l) - v_expected).norm(), 1e-9)
          << "link " << robot.model().links[l].name << " at t = " << k * dt_s << " s";
      ASSERT_LT(robot.link_angular_velocity_W(l).norm(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace aerowrench::sim
