// Cross-check of the URDF -> btMultiBody import and of Bullet's multibody dynamics against an
// independent engine: MuJoCo 2.2.2, which reads the same URDF text with its own importer (see
// test/sim/mujoco_reference.hpp for what is added to the text and which options are set).
//
// Both engines get the same loads, held constant over each step (zero-order hold):
//   - a base wrench at the root link's COM (world frame), open loop in time: the weight of the
//     whole robot plus sinusoids, so that the robot stays near its start;
//   - on every moving joint a sinusoid plus a weak spring-damper about the start position,
//     τ = a·sin(2πft + φ) − k(q − q0) − d·q̇, evaluated from each engine's own state at the start
//     of the step (the spring keeps prismatic joints and pendulums inside their limits under
//     gravity, so that joint limits, disabled in both, never matter — the test checks it).
// Compared over 1 s, every 1 ms: the world pose of every URDF link frame and every joint position.
//
// Tolerance. MuJoCo integrates with RK4, so its own time-discretization error is O(dt⁴) and
// negligible here; Bullet integrates with semi-implicit Euler, which is first order. The
// difference D(dt) = x_Bullet − x_MuJoCo is therefore C·dt + E, where E is whatever does not
// vanish with dt: a wrong inertia frame, axis, joint origin, load point or sign. The test runs
// at dt = 0.25 ms and 0.125 ms and checks
//   (1) first-order convergence: max|D(dt)| / max|D(dt/2)| within [1.7, 2.3];
//   (2) the Richardson estimate of the dt-independent part, E ≈ 2·D(dt/2) − D(dt), is below
//       10% of max|D(dt/2)|: the two engines agree in the limit dt → 0;
//   (3) absolute bounds at dt = 0.125 ms (stated per test; they are the measured differences
//       with about a factor 3 of margin, and are orders of magnitude below the effect of any
//       modelling error tried — e.g. an inertia tensor used in the wrong frame moves link frames
//       by millimetres within 1 s).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "sim/model/model_kinematics.hpp"
#include "sim/model/robot.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/mujoco_reference.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
const Eigen::Vector3d kGravity_W(0.0, 0.0, -9.80665);

std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(AEROWRENCH_SOURCE_DIR) / relative;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read " + path.string());
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// τ = a·sin(2πft + φ) − k(q − q0) − d·q̇ on one moving joint.
struct JointDrive {
  std::string joint;
  double q0 = 0.0;            // start position and spring rest position [rad or m]
  double stiffness = 0.0;     // k [N m/rad or N/m]
  double damping = 0.0;       // d [N m s/rad or N s/m]
  double amplitude = 0.0;     // a [N m or N]
  double frequency_hz = 0.0;  // f [Hz]
  double phase_rad = 0.0;     // φ [rad]

  double effort(double t_s, double q, double qd) const {
    return amplitude * std::sin(kTwoPi * frequency_hz * t_s + phase_rad) - stiffness * (q - q0) -
           damping * qd;
  }
};

struct Scenario {
  std::filesystem::path urdf_path;
  Eigen::Isometry3d X_WB0 = Eigen::Isometry3d::Identity();  // root link frame at t = 0
  std::vector<JointDrive> drives;                           // every moving joint
  // Base wrench: −m·g plus f_amp[i]·sin(2π f_hz[i] t + i) per world axis i.
  Eigen::Vector3d force_amplitude_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_frequency_hz = Eigen::Vector3d(0.7, 0.9, 1.1);
  Eigen::Vector3d torque_amplitude_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_frequency_hz = Eigen::Vector3d(0.6, 1.3, 0.8);
  double duration_s = 1.0;
  double sample_period_s = 1e-3;
};

Eigen::Vector3d base_force_W(const Scenario& s, double total_mass_kg, double t_s) {
  Eigen::Vector3d f = -total_mass_kg * kGravity_W;
  for (int i = 0; i < 3; ++i) {
    f[i] += s.force_amplitude_N[i] * std::sin(kTwoPi * s.force_frequency_hz[i] * t_s + i);
  }
  return f;
}

Eigen::Vector3d base_torque_W(const Scenario& s, double t_s) {
  Eigen::Vector3d tau;
  for (int i = 0; i < 3; ++i) {
    tau[i] = s.torque_amplitude_Nm[i] * std::sin(kTwoPi * s.torque_frequency_hz[i] * t_s + 2 * i);
  }
  return tau;
}

// One sample of one engine: every link pose, every driven joint position.
struct Sample {
  std::vector<Eigen::Isometry3d> X_WL;
  std::vector<double> q;
};

struct Trajectory {
  std::vector<Sample> samples;       // at t = 0, T, 2T, ... (T = sample period)
  double max_limit_violation = 0.0;  // how far any joint went past its URDF limits [rad or m]
};

int steps_of(double duration_s, double dt_s) {
  return static_cast<int>(std::lround(duration_s / dt_s));
}

Trajectory run_bullet(const Scenario& s, double dt_s) {
  WorldSettings settings;
  settings.gravity_W = kGravity_W;
  settings.ground_plane = false;
  World world(settings);
  RobotOptions options;
  options.X_WB = s.X_WB0;
  options.self_collision = false;
  options.enforce_joint_limits = false;
  Robot& robot = world.load_robot(s.urdf_path, options);
  const UrdfModel& model = robot.model();

  std::vector<int> joints;
  for (const JointDrive& drive : s.drives) {
    joints.push_back(robot.joint_index(drive.joint));
    robot.set_joint_position(joints.back(), drive.q0);
  }
  const double mass_kg = robot.total_mass_kg();
  const Eigen::Vector3d p_LC_base = model.links[0].inertial->X_LI.translation();

  Trajectory trajectory;
  const auto record = [&] {
    Sample sample;
    sample.X_WL = robot.link_poses_W();
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const double q = robot.joint_position(joints[i]);
      sample.q.push_back(q);
      const JointLimits& limits = model.joints[joints[i]].limits;
      if (limits.has_position_limits) {
        trajectory.max_limit_violation =
            std::max({trajectory.max_limit_violation, q - limits.upper, limits.lower - q});
      }
    }
    trajectory.samples.push_back(std::move(sample));
  };

  const int steps = steps_of(s.duration_s, dt_s);
  const int steps_per_sample = steps_of(s.sample_period_s, dt_s);
  record();
  for (int k = 0; k < steps; ++k) {
    const double t_s = k * dt_s;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      robot.apply_joint_torque(joints[i], s.drives[i].effort(t_s, robot.joint_position(joints[i]),
                                                             robot.joint_velocity(joints[i])));
    }
    const Eigen::Vector3d p_WC = robot.base_pose_W() * p_LC_base;
    robot.apply_force_W(0, base_force_W(s, mass_kg, t_s), p_WC);
    robot.apply_torque_W(0, base_torque_W(s, t_s));
    world.step(dt_s);
    if ((k + 1) % steps_per_sample == 0) {
      record();
    }
  }
  return trajectory;
}

Trajectory run_mujoco(const Scenario& s, double dt_s, const std::vector<std::string>& links) {
  test::MujocoReference mujoco(read_text(s.urdf_path), dt_s, kGravity_W);
  mujoco.set_root_pose(s.X_WB0);
  for (const JointDrive& drive : s.drives) {
    mujoco.set_joint_position(drive.joint, drive.q0);
  }
  const double mass_kg = mujoco.total_mass_kg();

  Trajectory trajectory;
  const auto record = [&] {
    Sample sample;
    for (const std::string& link : links) {
      sample.X_WL.push_back(mujoco.link_pose(link));
    }
    for (const JointDrive& drive : s.drives) {
      sample.q.push_back(mujoco.joint_position(drive.joint));
    }
    trajectory.samples.push_back(std::move(sample));
  };

  const int steps = steps_of(s.duration_s, dt_s);
  const int steps_per_sample = steps_of(s.sample_period_s, dt_s);
  record();
  for (int k = 0; k < steps; ++k) {
    const double t_s = k * dt_s;
    for (const JointDrive& drive : s.drives) {
      mujoco.set_joint_effort(drive.joint, drive.effort(t_s, mujoco.joint_position(drive.joint),
                                                        mujoco.joint_velocity(drive.joint)));
    }
    mujoco.set_base_wrench(base_force_W(s, mass_kg, t_s), base_torque_W(s, t_s));
    mujoco.step();
    if ((k + 1) % steps_per_sample == 0) {
      record();
    }
  }
  return trajectory;
}

// D = Bullet − MuJoCo at every sample, as one vector per sample:
// [p_WL (3 per link) | rotation vector of R_WL,bullet·R_WL,mujocoᵀ (3 per link) | q (1 per joint)].
std::vector<Eigen::VectorXd> differences(const Trajectory& bullet, const Trajectory& mujoco) {
  std::vector<Eigen::VectorXd> d;
  for (std::size_t k = 0; k < bullet.samples.size(); ++k) {
    const Sample& b = bullet.samples[k];
    const Sample& m = mujoco.samples[k];
    const std::size_t n_links = b.X_WL.size();
    Eigen::VectorXd v(6 * n_links + b.q.size());
    for (std::size_t l = 0; l < n_links; ++l) {
      v.segment<3>(3 * l) = b.X_WL[l].translation() - m.X_WL[l].translation();
      const Eigen::AngleAxisd rotation(b.X_WL[l].linear() * m.X_WL[l].linear().transpose());
      v.segment<3>(3 * (n_links + l)) = rotation.angle() * rotation.axis();
    }
    for (std::size_t j = 0; j < b.q.size(); ++j) {
      v[6 * n_links + j] = b.q[j] - m.q[j];
    }
    d.push_back(v);
  }
  return d;
}

// Largest difference over all samples, per kind.
struct ErrorNorms {
  double position_m = 0.0;    // max over links of |Δp_WL|
  double rotation_rad = 0.0;  // max over links of the rotation angle between the two poses
  double joint = 0.0;         // max over joints of |Δq| [rad or m]
};

ErrorNorms norms(const std::vector<Eigen::VectorXd>& d, std::size_t n_links) {
  ErrorNorms e;
  for (const Eigen::VectorXd& v : d) {
    for (std::size_t l = 0; l < n_links; ++l) {
      e.position_m = std::max(e.position_m, v.segment<3>(3 * l).norm());
      e.rotation_rad = std::max(e.rotation_rad, v.segment<3>(3 * (n_links + l)).norm());
    }
    const auto n_q = v.size() - 6 * static_cast<Eigen::Index>(n_links);
    if (n_q > 0) {
      e.joint = std::max(e.joint, v.tail(n_q).cwiseAbs().maxCoeff());
    }
  }
  return e;
}

std::ostream& operator<<(std::ostream& out, const ErrorNorms& e) {
  return out << "position " << e.position_m << " m, rotation " << e.rotation_rad << " rad, joints "
             << e.joint;
}

struct Bounds {
  ErrorNorms at_fine_dt;  // absolute bounds on the differences at dt_fine
};

void expect_engines_agree(const Scenario& s, double dt_coarse_s, const Bounds& bounds) {
  const UrdfModel model = parse_urdf_file(s.urdf_path);
  std::vector<std::string> links;
  for (const Link& link : model.links) {
    links.push_back(link.name);
  }
  const double dt_fine_s = dt_coarse_s / 2;

  const Trajectory bullet_coarse = run_bullet(s, dt_coarse_s);
  const Trajectory bullet_fine = run_bullet(s, dt_fine_s);
  const Trajectory mujoco_coarse = run_mujoco(s, dt_coarse_s, links);
  const Trajectory mujoco_fine = run_mujoco(s, dt_fine_s, links);
  ASSERT_EQ(bullet_coarse.samples.size(), mujoco_coarse.samples.size());
  ASSERT_EQ(bullet_fine.samples.size(), bullet_coarse.samples.size());

  // The drive must keep every joint inside its limits: limits are disabled in both engines.
  EXPECT_LE(bullet_fine.max_limit_violation, 0.0) << "the test drive leaves the joint limits";

  const std::vector<Eigen::VectorXd> d_coarse = differences(bullet_coarse, mujoco_coarse);
  const std::vector<Eigen::VectorXd> d_fine = differences(bullet_fine, mujoco_fine);
  std::vector<Eigen::VectorXd> d_limit;  // Richardson: 2·D(dt/2) − D(dt)
  for (std::size_t k = 0; k < d_fine.size(); ++k) {
    d_limit.push_back(2.0 * d_fine[k] - d_coarse[k]);
  }
  const ErrorNorms e_coarse = norms(d_coarse, links.size());
  const ErrorNorms e_fine = norms(d_fine, links.size());
  const ErrorNorms e_limit = norms(d_limit, links.size());
  std::cout << s.urdf_path.filename().string() << ": max |Bullet - MuJoCo| at dt = " << dt_coarse_s
            << " s: " << e_coarse << "\n  at dt = " << dt_fine_s << " s: " << e_fine
            << "\n  extrapolated to dt -> 0: " << e_limit << "\n";

  // Guard: the motion must be large enough for the comparison to mean something.
  double travel_m = 0.0;
  double rotation_rad = 0.0;
  for (const Sample& sample : bullet_fine.samples) {
    for (std::size_t l = 0; l < links.size(); ++l) {
      travel_m = std::max(travel_m, (sample.X_WL[l].translation() -
                                     bullet_fine.samples.front().X_WL[l].translation())
                                        .norm());
      rotation_rad = std::max(
          rotation_rad, Eigen::AngleAxisd(sample.X_WL[l].linear() *
                                          bullet_fine.samples.front().X_WL[l].linear().transpose())
                            .angle());
    }
  }
  EXPECT_GT(travel_m, 0.02);
  EXPECT_GT(rotation_rad, 0.3);

  // (1) first order in dt.
  EXPECT_GT(e_coarse.position_m / e_fine.position_m, 1.7);
  EXPECT_LT(e_coarse.position_m / e_fine.position_m, 2.3);
  EXPECT_GT(e_coarse.rotation_rad / e_fine.rotation_rad, 1.7);
  EXPECT_LT(e_coarse.rotation_rad / e_fine.rotation_rad, 2.3);
  EXPECT_GT(e_coarse.joint / e_fine.joint, 1.7);
  EXPECT_LT(e_coarse.joint / e_fine.joint, 2.3);
  // (2) the engines agree in the limit dt -> 0.
  EXPECT_LT(e_limit.position_m, 0.1 * e_fine.position_m);
  EXPECT_LT(e_limit.rotation_rad, 0.1 * e_fine.rotation_rad);
  EXPECT_LT(e_limit.joint, 0.1 * e_fine.joint);
  // (3) absolute agreement at the fine step.
  EXPECT_LT(e_fine.position_m, bounds.at_fine_dt.position_m);
  EXPECT_LT(e_fine.rotation_rad, bounds.at_fine_dt.rotation_rad);
  EXPECT_LT(e_fine.joint, bounds.at_fine_dt.joint);
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p_m, const Eigen::Vector3d& rpy_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p_m;
  X.linear() = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

Scenario crosscheck_tree_scenario() {
  Scenario s;
  s.urdf_path = source_path("test/sim/data/crosscheck_tree.urdf");
  s.X_WB0 = pose({0.3, -0.2, 1.5}, {0.2, -0.1, 0.7});
  //          joint  q0    k     d      a     f     φ
  s.drives = {{"j1", 0.4, 2.0, 0.08, 0.5, 0.8, 0.0},
              {"j2", 0.05, 23.0, 1.0, 1.0, 1.7, 0.5},
              {"j4", -0.3, 0.15, 0.006, 0.05, 1.2, 1.0},
              {"j5", 0.6, 0.2, 0.008, 0.08, 0.9, 2.0}};
  s.force_amplitude_N = Eigen::Vector3d(1.5, -1.0, 2.0);
  s.torque_amplitude_Nm = Eigen::Vector3d(0.05, -0.04, 0.06);
  return s;
}

// Before any dynamics: the same URDF gives the same link frames and mass properties.
TEST(MujocoCrosscheck, InitialKinematicsAndMassPropertiesAgree) {
  const Scenario s = crosscheck_tree_scenario();
  World world([] {
    WorldSettings settings;
    settings.ground_plane = false;
    return settings;
  }());
  RobotOptions options;
  options.X_WB = s.X_WB0;
  Robot& robot = world.load_robot(s.urdf_path, options);
  test::MujocoReference mujoco(read_text(s.urdf_path), 1e-3, kGravity_W);
  mujoco.set_root_pose(s.X_WB0);
  for (const JointDrive& drive : s.drives) {
    robot.set_joint_position(robot.joint_index(drive.joint), drive.q0);
    mujoco.set_joint_position(drive.joint, drive.q0);
  }

  const std::vector<Eigen::Isometry3d> X_WL = robot.link_poses_W();
  for (int l = 0; l < robot.link_count(); ++l) {
    const Eigen::Isometry3d X_mujoco = mujoco.link_pose(robot.model().links[l].name);
    EXPECT_LT((X_WL[l].translation() - X_mujoco.translation()).norm(), 1e-12)
        << robot.model().links[l].name;
    EXPECT_LT((X_WL[l].linear() - X_mujoco.linear()).norm(), 1e-12) << robot.model().links[l].name;
  }
  Eigen::Vector3d com_W;
  Eigen::Matrix3d inertia_W;
  mujoco.mass_properties(com_W, inertia_W);
  EXPECT_NEAR(robot.total_mass_kg(), mujoco.total_mass_kg(), 1e-12);
  EXPECT_LT((robot.com_W() - com_W).norm(), 1e-12);
  // MuJoCo's URDF import diagonalizes every full inertia tensor with its own 3x3 eigensolver
  // (mju_eig3), whose principal axes rebuild the URDF tensor only to about 5e-8 relative
  // (measured on this file: the base tensor comes back 1.45e-9 kg m² off, of 0.032 kg m²; its
  // principal moments are exact to 1e-17). Hence 2e-7 relative against MuJoCo, and the tighter
  // check against the URDF tensors themselves, composed without any engine (model_kinematics).
  EXPECT_LT((robot.inertia_about_com_W() - inertia_W).norm(), 2e-7 * inertia_W.norm());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.joint_count());
  for (const JointDrive& drive : s.drives) q[robot.joint_index(drive.joint)] = drive.q0;
  const MassProperties urdf = compute_mass_properties(robot.model(), q);
  const Eigen::Matrix3d R_WB = s.X_WB0.linear();
  const Eigen::Matrix3d urdf_inertia_W = R_WB * urdf.inertia_about_com_R * R_WB.transpose();
  EXPECT_LT((robot.inertia_about_com_W() - urdf_inertia_W).norm(), 1e-12 * urdf_inertia_W.norm());
}

TEST(MujocoCrosscheck, CrosscheckTreeTrajectoriesAgree) {
  Bounds bounds;
  bounds.at_fine_dt = {.position_m = 1e-4, .rotation_rad = 1e-3, .joint = 1e-3};
  expect_engines_agree(crosscheck_tree_scenario(), 0.25e-3, bounds);
}

// The shipped aerial manipulator: floating base, a fixed arm mount, three revolute arm joints,
// two prismatic fingers, the 2-DoF passive pendulum on its hook (URDF <dynamics damping>
// applied by both engines), meshes stripped for MuJoCo and ignored here (no contacts).
Scenario pelican_arm_pendulum_scenario() {
  Scenario s;
  s.urdf_path = source_path("urdf/pelican_arm_pendulum.urdf");
  s.X_WB0 = pose({0.1, 0.2, 1.2}, {0.1, 0.15, -0.4});
  //          joint                 q0     k     d      a      f     φ
  s.drives = {{"arm_joint_1", 0.3, 0.5, 0.01, 0.03, 0.7, 0.0},
              {"arm_joint_2", 0.4, 2.0, 0.05, 0.15, 1.1, 0.5},
              {"arm_joint_3", -0.5, 0.8, 0.02, 0.05, 0.9, 1.0},
              {"finger_left_joint", 0.012, 20.0, 0.3, 0.2, 1.3, 0.0},
              {"finger_right_joint", 0.018, 20.0, 0.3, 0.2, 1.6, 2.0},
              {"pendulum_joint_x", 0.3, 0.05, 0.0, 0.01, 0.8, 0.0},
              {"pendulum_joint_y", -0.2, 0.05, 0.0, 0.01, 1.0, 1.0}};
  s.force_amplitude_N = Eigen::Vector3d(1.0, -1.5, 2.0);
  s.torque_amplitude_Nm = Eigen::Vector3d(0.02, -0.03, 0.01);
  return s;
}

TEST(MujocoCrosscheck, PelicanArmPendulumTrajectoriesAgree) {
  Bounds bounds;
  bounds.at_fine_dt = {.position_m = 3e-4, .rotation_rad = 2e-3, .joint = 1.2e-3};
  expect_engines_agree(pelican_arm_pendulum_scenario(), 0.25e-3, bounds);
}

}  // namespace
}  // namespace aerowrench::sim
