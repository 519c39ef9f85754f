// Tests of the shipped vehicles (urdf/<name>.urdf + <name>.yaml): the four Pelican files of
// scripts/make_urdf.py and the three examples of scripts/make_vehicles.py, each against the
// numbers it is designed to. The expected masses, centres of mass, hubs and lowest points are
// computed here from the designs' parts (datasheet masses, stated dimensions), not read from
// the generated files. Per vehicle: the files load and match; the total mass and centre of mass
// (sim::compute_mass_properties); the hubs and spins (sim::rotor_mounts); the layout flies in
// the controller's frame (control::check_rotor_layout at the hover thrust m g); the lowest
// collision point; and in Bullet, dropped with the base at 1 m, nothing starts below the ground
// and no link starts in contact with another. Per arm: inverse kinematics reaches goals in the
// vehicle frame within 1e-6 m (checked by an independent forward kinematics) and refuses one
// out of reach; the hexa's gripper takes a 4 cm, 0.2 kg box.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "control/rotor_allocation.hpp"
#include "sim/model/arm_kinematics.hpp"
#include "sim/model/model_kinematics.hpp"
#include "sim/model/robot.hpp"
#include "sim/model/rotor_mounts.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/world/ground_contact.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_settings.hpp"

namespace aerowrench::sim {
namespace {

using Eigen::Vector3d;

const std::filesystem::path kUrdfDir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";
const double kG = -WorldSettings{}.gravity_W.z();  // the simulation world's gravity [m/s²]
// The files print 15 significant digits: sums of a few dozen such numbers agree to ~1e-15.
constexpr double kMassTolerance_kg = 1e-12;
constexpr double kLengthTolerance_m = 1e-12;

// A solid of a design: its mass and centre in the base frame at zero joint positions.
struct Solid {
  double mass_kg;
  Vector3d center_m;
};

struct Design {
  std::string name;
  double bare_mass_kg = 0;     // the vehicle without arm and pendulum; its COM at the origin
  std::vector<Solid> payload;  // arm and pendulum solids
  std::vector<Vector3d> hubs_m;
  std::vector<double> spins;  // +1 ccw seen from above
  double lowest_z_m = 0;      // lowest collision point at zero joint positions
};

double mass_of(const Design& d) {
  double m = d.bare_mass_kg;
  for (const Solid& s : d.payload) m += s.mass_kg;
  return m;
}

Vector3d com_of(const Design& d) {
  Vector3d moment = Vector3d::Zero();  // the bare vehicle's is zero by design
  for (const Solid& s : d.payload) moment += s.mass_kg * s.center_m;
  return moment / mass_of(d);
}

Vector3d z(double z_m) { return {0.0, 0.0, z_m}; }

// ---- The Pelican (scripts/model_parts.py): 1.2 kg with its COM at the origin (paper, 7.1) ----
constexpr double kXL430_kg = 0.0572, kXM430_kg = 0.082;  // ROBOTIS e-Manual

std::vector<Vector3d> pelican_hubs() {  // 1 back, 2 left, 3 front, 4 right, l = 0.21 m
  return {{-0.21, 0, 0.05}, {0, 0.21, 0.05}, {0.21, 0, 0.05}, {0, -0.21, 0.05}};
}

// Mount under the hub at z = −0.05, joint 1 0.04 below, joint 2 0.03 below that, joint 3 0.1
// further, fingers 0.0805 below joint 3 with 0.045 m pads.
std::vector<Solid> pelican_arm_solids() {
  const double j1 = -0.09, j2 = -0.12, j3 = -0.22;
  return {{0.012, z(-0.052)},
          {kXL430_kg, z(-0.071)},
          {0.010, z(j1 - 0.003)},
          {kXM430_kg, z(j2)},
          {0.015, z(j2 - 0.035)},
          {kXL430_kg, z(j3)},
          {0.010, z(j3 - 0.020)},
          {kXL430_kg, z(j3 - 0.057)},
          {0.012, z(j3 - 0.0775)},
          {0.008, {0, 0.003, j3 - 0.103}},
          {0.008, {0, -0.003, j3 - 0.103}}};
}

// Hook 0.15 m behind the axis, 0.03 m down; 1 g gimbal, 10 g rod, the rest of 0.15 kg in the
// bob 0.21 m below the hook.
std::vector<Solid> pendulum_solids() {
  const Vector3d hook(-0.15, 0, -0.03);
  return {{0.001, hook}, {0.010, hook + z(-0.095)}, {0.139, hook + z(-0.21)}};
}

Design pelican(bool arm, bool pendulum) {
  Design d{"pelican", 1.2, {}, pelican_hubs(), {1, -1, 1, -1}, -0.19};  // feet r 0.01 at −0.18
  if (pendulum) {
    d.name += "_pendulum";
    d.payload = pendulum_solids();
    d.lowest_z_m = -0.03 - 0.21 - 0.02;  // the bob
  }
  if (arm) {
    d.name = pendulum ? "pelican_arm_pendulum" : "pelican_arm";
    for (const Solid& s : pelican_arm_solids()) d.payload.push_back(s);
    d.lowest_z_m = -0.22 - 0.0805 - 0.045;  // the finger pads
  }
  return d;
}

// ---- x_quad_arm (scripts/make_vehicles.py XQuad) ----
// Bare: stack 0.42, battery 0.30, per corner an arm 0.04, a 2212 motor 0.056, a leg 0.02, a
// foot 0.003 and a propeller 0.013 kg. Arm: shoulder at 0.069 m below the origin (mount at
// −0.039, horn axis 0.03 below), upper arm 0.13 m, flange 0.12 m below the elbow, a 24 mm ball
// 0.02 m below the flange.
constexpr double kXQuadShoulder_m = -0.069, kXQuadUpperArm_m = 0.13, kXQuadForearm_m = 0.14;

Design x_quad_arm() {
  Design d;
  d.name = "x_quad_arm";
  d.bare_mass_kg = 0.42 + 0.30 + 4 * (0.04 + 0.056 + 0.02 + 0.003 + 0.013);
  const double s = kXQuadShoulder_m, e = s - kXQuadUpperArm_m, flange = e - 0.12;
  d.payload = {{0.012, z(-0.041)},       {kXL430_kg, z(s)},      {0.015, z(s - 0.065)},
               {kXL430_kg, z(e)},        {0.012, z(e - 0.0725)}, {0.004, z(flange - 0.005)},
               {0.008, z(flange - 0.02)}};
  const double a = 0.2 / std::numbers::sqrt2;  // 45°, 0.2 m from the centre
  // PX4 Quadrotor X: 1 front-right ccw, 2 back-left ccw, 3 front-left cw, 4 back-right cw.
  d.hubs_m = {{a, -a, 0.035}, {-a, a, 0.035}, {a, a, 0.035}, {-a, -a, 0.035}};
  d.spins = {1, 1, -1, -1};
  d.lowest_z_m = flange - 0.02 - 0.012;  // the ball
  return d;
}

// ---- hexa_arm (scripts/make_vehicles.py Hexa) ----
// Bare: stack 0.42, battery 0.36, six arms 0.045, motors 0.056 and propellers 0.014, four legs
// 0.03 with feet 0.004 kg. Arm: mount at −0.041, yaw joint 0.04 below, shoulder 0.03 below that,
// elbow 0.12 and wrist 0.10 further, finger joints 0.0705 below the wrist with 0.035 m pads
// whose inner faces sit 3 mm from the middle when closed; 6 mm domes of 0.2 g, 25 mm below the
// finger joints, their apexes 1 mm from the middle: two on the left pad at x = ±7 mm, one on
// the right pad at x = 0. The tool point is between the domes.
constexpr double kHexaShoulder_m = -0.111, kHexaWristToTool_m = 0.0705 + 0.025;

Design hexa_arm() {
  Design d;
  d.name = "hexa_arm";
  d.bare_mass_kg = 0.42 + 0.36 + 6 * (0.045 + 0.056 + 0.014) + 4 * (0.03 + 0.004);
  const double j1 = -0.081, s = kHexaShoulder_m, e = s - 0.12, w = e - 0.10, f = w - 0.0705;
  d.payload = {{0.015, z(-0.043)},
               {kXL430_kg, z(-0.062)},
               {0.012, z(j1 - 0.003)},
               {kXM430_kg, z(s)},
               {0.018, z(s - 0.06)},
               {kXM430_kg, z(e)},
               {0.012, z(e - 0.05)},
               {kXL430_kg, z(w)},
               {0.008, z(w - 0.03)},
               {kXL430_kg, z(w - 0.05025)},
               {0.012, z(w - 0.0675)},
               {0.010, {0, 0.006, f - 0.0175}},
               {0.0002, {-0.007, 0.004, f - 0.025}},
               {0.0002, {0.007, 0.004, f - 0.025}},
               {0.010, {0, -0.006, f - 0.0175}},
               {0.0002, {0, -0.004, f - 0.025}}};
  // rotor_k at 30° + 60°(k − 1), 0.275 m out, 0.035 m up; odd k ccw.
  for (int k = 0; k < 6; ++k) {
    const double angle = (30.0 + 60.0 * k) * std::numbers::pi / 180.0;
    d.hubs_m.emplace_back(0.275 * std::cos(angle), 0.275 * std::sin(angle), 0.035);
    d.spins.push_back(k % 2 == 0 ? 1.0 : -1.0);
  }
  d.lowest_z_m = f - 0.035;  // the finger pads
  return d;
}

// ---- small_quad: cf2x.urdf's numbers (gym-pybullet-drones) ----
Design small_quad() {
  Design d;
  d.name = "small_quad";
  d.bare_mass_kg = 0.027;
  // prop0 front-left, prop1 back-left, prop2 back-right, prop3 front-right at (±0.028, ±0.028)
  d.hubs_m = {{0.028, 0.028, 0}, {-0.028, 0.028, 0}, {-0.028, -0.028, 0}, {0.028, -0.028, 0}};
  d.spins = {1, -1, 1, -1};  // gym-pybullet-drones' yaw torque −km (w0² − w1² + w2² − w3²)
  d.lowest_z_m = -0.029 / 2;  // body cylinder 29 mm tall, centred on the origin
  return d;
}

std::vector<Design> designs() {
  return {pelican(false, false), pelican(false, true), pelican(true, false), pelican(true, true),
          x_quad_arm(),          hexa_arm(),           small_quad()};
}

struct Loaded {
  VehicleConfig config;
  UrdfModel model;
};

Loaded load(const std::string& name) {
  VehicleConfig config = load_vehicle_config(kUrdfDir / (name + ".yaml"));
  UrdfModel model = parse_urdf_file(config.model_path);
  return {std::move(config), std::move(model)};
}

// The lowest point of the collision geometry at zero joint positions [m].
double lowest_collision_z(const UrdfModel& model) {
  const std::vector<Eigen::Isometry3d> X_RL = link_poses_in_root(model);
  double lowest = std::numeric_limits<double>::infinity();
  for (int l = 0; l < model.link_count(); ++l) {
    for (const Collision& c : model.links[static_cast<std::size_t>(l)].collisions) {
      const Eigen::Isometry3d X = X_RL[static_cast<std::size_t>(l)] * c.X_LG;
      const Vector3d a = X.linear().row(2).transpose();  // world z in the geometry's axes
      const Geometry& g = c.geometry;
      double reach = 0.0;  // extent of the shape below its centre
      switch (g.type) {
        case GeometryType::box:
          reach = 0.5 * a.cwiseAbs().dot(g.box_size_m);
          break;
        case GeometryType::sphere:
          reach = g.radius_m;
          break;
        case GeometryType::cylinder:
          reach = g.radius_m * std::sqrt(std::max(0.0, 1.0 - a.z() * a.z())) +
                  0.5 * g.length_m * std::abs(a.z());
          break;
        case GeometryType::mesh:
          ADD_FAILURE() << "no meshes in the collision geometry of " << model.name;
          break;
      }
      lowest = std::min(lowest, X.translation().z() - reach);
    }
  }
  return lowest;
}

// The rotors of the vehicle file in the controller's frame: the paper's body frame (x forward,
// y right, z down) is the URDF base frame turned by P = diag(1, −1, −1); the spin sign is that
// of the propeller's rate about its thrust axis, which P maps along with the axis.
std::vector<control::RotorGeometry> controller_rotors(const Loaded& v) {
  const Eigen::Matrix3d P = Vector3d(1, -1, -1).asDiagonal();
  const std::vector<RotorMount> mounts = rotor_mounts(v.config, v.model);
  std::vector<control::RotorGeometry> rotors;
  for (std::size_t i = 0; i < mounts.size(); ++i) {
    const RotorParams& p = v.config.rotors[i];
    rotors.push_back({mounts[i].link, P * mounts[i].hub_R_m, P * mounts[i].thrust_axis_R,
                      mounts[i].spin_sign, p.thrust_coeff_Ns2, p.drag_coeff_Nms2, p.min_speed_radps,
                      p.max_speed_radps});
  }
  return rotors;
}

TEST(ShippedVehicles, FilesLoadAndMatchEachOther) {
  for (const Design& d : designs()) {
    SCOPED_TRACE(d.name);
    const Loaded v = load(d.name);
    EXPECT_EQ(v.config.model_path, kUrdfDir / (d.name + ".urdf"));
    EXPECT_NO_THROW(check_vehicle_config(v.config, v.model));
    EXPECT_EQ(v.config.rotors.size(), d.hubs_m.size());
  }
}

TEST(ShippedVehicles, MassAndCentreOfMassAreTheDesigned) {
  for (const Design& d : designs()) {
    SCOPED_TRACE(d.name);
    const MassProperties m = compute_mass_properties(load(d.name).model);
    EXPECT_NEAR(m.total_mass_kg, mass_of(d), kMassTolerance_kg);
    EXPECT_LT((m.com_R - com_of(d)).norm(), kLengthTolerance_m)
        << m.com_R.transpose() << " vs " << com_of(d).transpose();
    const Eigen::Vector3d principal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.inertia_about_com_R).eigenvalues();
    EXPECT_GT(principal.minCoeff(), 0.0);
    EXPECT_GE(principal.sum(), 2.0 * principal.maxCoeff());  // triangle inequality
  }
  // the small quad is cf2x's identified body: I = diag(1.4, 1.4, 2.17)e-5 kg m²
  const MassProperties cf = compute_mass_properties(load("small_quad").model);
  EXPECT_LT(
      (cf.inertia_about_com_R - Vector3d(1.4e-5, 1.4e-5, 2.17e-5).asDiagonal().toDenseMatrix())
          .norm(),
      1e-18);
}

TEST(ShippedVehicles, HubsAndSpinsAreTheDesigned) {
  for (const Design& d : designs()) {
    SCOPED_TRACE(d.name);
    const Loaded v = load(d.name);
    const std::vector<RotorMount> mounts = rotor_mounts(v.config, v.model);
    ASSERT_EQ(mounts.size(), d.hubs_m.size());
    for (std::size_t i = 0; i < mounts.size(); ++i) {
      SCOPED_TRACE(mounts[i].link);
      EXPECT_LT((mounts[i].hub_R_m - d.hubs_m[i]).norm(), kLengthTolerance_m)
          << mounts[i].hub_R_m.transpose();
      EXPECT_LT((mounts[i].thrust_axis_R - Vector3d::UnitZ()).norm(), 1e-15);
      EXPECT_EQ(mounts[i].spin_sign, d.spins[i]);
    }
  }
}

// The cf2x convention: read at the prop links' frame origins the hubs all sit at the centre.
TEST(ShippedVehicles, SmallQuadNeedsItsHubsFromTheInertialOrigins) {
  Loaded v = load("small_quad");
  for (RotorParams& rotor : v.config.rotors) {
    EXPECT_EQ(rotor.hub, RotorHub::inertial_origin);
    rotor.hub = RotorHub::link_origin;
  }
  EXPECT_THROW(rotor_mounts(v.config, v.model), VehicleConfigError);
}

TEST(ShippedVehicles, LayoutsFlyInTheControllersFrameAtHover) {
  for (const Design& d : designs()) {
    SCOPED_TRACE(d.name);
    const Loaded v = load(d.name);
    const double weight_N = compute_mass_properties(v.model).total_mass_kg * kG;
    const std::vector<control::RotorGeometry> rotors = controller_rotors(v);
    EXPECT_NO_THROW(control::check_rotor_layout(rotors, weight_N));
    // thrust-to-weight at full speed: at least 2; cf2x's 2.25 for the small quad, whose
    // max_speed_rpm comes from it (printed to 1e-6 rpm: 2.25 to 1e-10)
    double max_thrust_N = 0.0;
    for (const control::RotorGeometry& r : rotors) {
      max_thrust_N += r.thrust_coeff_Ns2 * r.max_speed_radps * r.max_speed_radps;
    }
    EXPECT_GE(max_thrust_N / weight_N, 2.0);
    if (d.name == "small_quad") {
      EXPECT_NEAR(max_thrust_N / weight_N, 2.25, 1e-9);
    }
  }
}

// Every shipped layout with all its spins turned one way gives no independent yaw moment, and
// with its rotors too weak to hover (max speed at 90 % of the hover speed) no hover: refused
// naming the rotors.
TEST(ShippedVehicles, EveryLayoutIsRefusedWithOneSpinOrTooWeakRotors) {
  for (const Design& d : designs()) {
    SCOPED_TRACE(d.name);
    const Loaded v = load(d.name);
    const double weight_N = compute_mass_properties(v.model).total_mass_kg * kG;
    std::vector<control::RotorGeometry> one_spin = controller_rotors(v);
    for (control::RotorGeometry& r : one_spin) r.spin_sign = 1.0;
    try {
      control::check_rotor_layout(one_spin, weight_N);
      ADD_FAILURE() << "one spin accepted";
    } catch (const control::RotorLayoutError& e) {
      EXPECT_NE(std::string(e.what()).find("no independent yaw moment"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(one_spin.back().name), std::string::npos) << e.what();
    }
    std::vector<control::RotorGeometry> weak = controller_rotors(v);
    double rho_sum = 0.0;
    for (const control::RotorGeometry& r : weak) rho_sum += r.thrust_coeff_Ns2;
    const double hover_radps = std::sqrt(weight_N / rho_sum);  // equal speeds, upright rotors
    for (control::RotorGeometry& r : weak) r.max_speed_radps = 0.9 * hover_radps;
    try {
      control::check_rotor_layout(weak, weight_N);
      ADD_FAILURE() << "rotors too weak to hover accepted";
    } catch (const control::RotorLayoutError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot hover"), std::string::npos) << e.what();
    }
  }
}

// Test the check: the X quad's rotors with the Pelican's alternating spin order (1 and 3 ccw)
// put both front rotors on one spin, which ties yaw to pitch.
TEST(ShippedVehicles, XQuadWithThePelicansSpinOrderIsRefused) {
  const Loaded v = load("x_quad_arm");
  std::vector<control::RotorGeometry> rotors = controller_rotors(v);
  for (std::size_t i = 0; i < rotors.size(); ++i) rotors[i].spin_sign = i % 2 == 0 ? 1.0 : -1.0;
  const double weight_N = compute_mass_properties(v.model).total_mass_kg * kG;
  try {
    control::check_rotor_layout(rotors, weight_N);
    ADD_FAILURE() << "accepted";
  } catch (const control::RotorLayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("no independent yaw moment"), std::string::npos)
        << e.what();
  }
}

TEST(ShippedVehicles, LowestCollisionPointIsTheDesigned) {
  for (const Design& d : designs()) {
    SCOPED_TRACE(d.name);
    EXPECT_NEAR(lowest_collision_z(load(d.name).model), d.lowest_z_m, kLengthTolerance_m);
  }
}

// Dropped in Bullet with the base at 1 m: nothing below the ground, and a free fall (no
// relative acceleration) leaves every joint at rest unless two links start in contact. For the
// arms, at zero joint positions and at the home pose of the vehicle file.
TEST(ShippedVehicles, StartAboveTheGroundWithoutSelfContact) {
  for (const Design& d : designs()) {
    SCOPED_TRACE(d.name);
    const Loaded v = load(d.name);
    std::vector<Eigen::VectorXd> poses{Eigen::VectorXd::Zero(v.model.joint_count())};
    for (const ArmConfig& arm : v.config.arms) {
      if (arm.home.empty()) continue;
      Eigen::VectorXd q = poses.front();
      for (std::size_t k = 0; k < arm.joints.size(); ++k) {
        q[v.model.joint_index(arm.joints[k])] = arm.home[k];
      }
      poses.push_back(q);
    }
    for (const Eigen::VectorXd& q : poses) {
      SCOPED_TRACE("q = " + std::to_string(q.norm()));
      World world;
      RobotOptions options;
      options.X_WB = Eigen::Translation3d(0, 0, 1) * Eigen::Isometry3d::Identity();
      Robot& robot = world.add_robot(v.model, options);
      robot.set_joint_positions(q);
      EXPECT_FALSE(first_link_below_ground(world, robot, 0.0).has_value());
      for (int n = 0; n < 100; ++n) world.step(1e-3);
      EXPECT_LT(robot.joint_velocities().cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LT(robot.base_angular_velocity_W().norm(), 1e-9);
      EXPECT_LT((robot.joint_positions() - q).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// The hexa's gripper around a 4 cm, 0.2 kg box. What touches a held box are the fingers'
// domes (spheres): two on the left finger, one on the right midway between them along x, all at
// the tool point's height (a three-point pinch, scripts/make_vehicles.py); they open wider than
// the box with room to spare and close narrower than it, the tool point lies midway between
// their apexes, they stand proud of the pads (a box squeezed between them touches nothing
// else), and with them at a 4 cm box's mid-height the palm clears its top. The force limit
// holds the box by friction.
TEST(ShippedVehicles, HexaGripperTakesA4cmBox) {
  const Loaded v = load("hexa_arm");
  const ArmConfig& arm = v.config.arms.front();
  ASSERT_TRUE(arm.gripper.has_value());
  const GripperConfig& g = *arm.gripper;
  const int tool = v.model.link_index(arm.tool_link);
  // A finger's dome apexes and the inner face of its pad (y), and its frame's origin on the
  // palm's underside, in the tool link's frame, with the finger at q [m].
  struct Finger {
    std::vector<Vector3d> apexes;
    double pad_face_y = std::numeric_limits<double>::quiet_NaN();
    Vector3d palm = Vector3d::Zero();
  };
  const auto finger = [&](int k, double q) {
    Eigen::VectorXd qs = Eigen::VectorXd::Zero(v.model.joint_count());
    qs[v.model.joint_index(g.finger_joints[static_cast<std::size_t>(k)])] = q;
    const std::vector<Eigen::Isometry3d> X = link_poses_in_root(v.model, qs);
    const int link = v.model.link_index(g.finger_links[static_cast<std::size_t>(k)]);
    const Eigen::Isometry3d X_TF =
        X[static_cast<std::size_t>(tool)].inverse() * X[static_cast<std::size_t>(link)];
    const double inward = k == 0 ? -1.0 : 1.0;  // the left finger opens along +y
    Finger f;
    f.palm = X_TF.translation();
    for (const Collision& c : v.model.links[static_cast<std::size_t>(link)].collisions) {
      const Eigen::Isometry3d X_TG = X_TF * c.X_LG;
      if (c.geometry.type == GeometryType::sphere) {
        f.apexes.push_back(X_TG.translation() + inward * c.geometry.radius_m * Vector3d::UnitY());
      } else {
        EXPECT_EQ(c.geometry.type, GeometryType::box);
        const Vector3d half = 0.5 * X_TG.linear().cwiseAbs() * c.geometry.box_size_m;
        f.pad_face_y = X_TG.translation().y() + inward * half.y();
      }
    }
    return f;
  };
  const double box_m = 0.04, box_kg = 0.2;
  const double open_m = g.open_m.value();
  const Finger left_open = finger(0, open_m), right_open = finger(1, open_m);
  const Finger left_closed = finger(0, 0.0), right_closed = finger(1, 0.0);
  ASSERT_EQ(left_open.apexes.size(), 2u);
  ASSERT_EQ(right_open.apexes.size(), 1u);
  const Vector3d &l0 = left_open.apexes[0], &l1 = left_open.apexes[1], &r = right_open.apexes[0];
  // one plane of apexes on each side, the right one midway between the left two along x,
  // 14 mm apart, all at the tool point's height
  EXPECT_NEAR(l0.y(), l1.y(), 1e-12);
  EXPECT_NEAR(r.x(), 0.5 * (l0.x() + l1.x()), 1e-12);
  EXPECT_NEAR(std::abs(l1.x() - l0.x()), 0.014, 1e-12);
  for (const Vector3d& p : {l0, l1, r}) EXPECT_NEAR(p.z(), arm.tool_point_m.z(), 1e-12);
  EXPECT_NEAR(arm.tool_point_m.x(), r.x(), 1e-12);
  // open wider than the box with 5 mm each side at least, closed narrower, tool point midway
  EXPECT_GE(l0.y() - r.y(), box_m + 2 * 0.005);
  EXPECT_LT(left_closed.apexes[0].y() - right_closed.apexes[0].y(), box_m);
  EXPECT_NEAR(arm.tool_point_m.y(), 0.5 * (l0.y() + r.y()), 1e-12);
  // the domes stand 2 mm proud of the pads, open and closed
  for (const auto& [f, side] : {std::pair{left_open, 1.0}, std::pair{right_open, -1.0},
                                std::pair{left_closed, 1.0}, std::pair{right_closed, -1.0}}) {
    EXPECT_NEAR(side * (f.pad_face_y - f.apexes[0].y()), 0.002, 1e-12);
  }
  // the domes at the box's mid-height leave the palm 5 mm above its top
  EXPECT_NEAR(left_open.palm.z() - arm.tool_point_m.z() - 0.5 * box_m, 0.005, 1e-12);
  // 2 mu F >= m (g + a): mu = 0.8 per collider, multiplied by Bullet; 1 g of upward acceleration
  const double mu = WorldSettings{}.contact_friction * WorldSettings{}.contact_friction;
  EXPECT_GE(2.0 * mu * g.max_force_N, box_kg * (kG + 10.0));
}

// The arm's tool point by an independent walk of the URDF tree (model_kinematics), for the
// chain's joint positions q.
Vector3d tool_by_model_tree(const UrdfModel& model, const ArmConfig& arm,
                            const Eigen::VectorXd& q) {
  Eigen::VectorXd q_model = Eigen::VectorXd::Zero(model.joint_count());
  for (std::size_t k = 0; k < arm.joints.size(); ++k) {
    q_model[model.joint_index(arm.joints[k])] = q[static_cast<Eigen::Index>(k)];
  }
  const std::string& tool_link =
      arm.tool_link.empty()
          ? model
                .links[static_cast<std::size_t>(
                    model.joints[model.joint_index(arm.joints.back())].child_link)]
                .name
          : arm.tool_link;
  return link_poses_in_root(model, q_model)[static_cast<std::size_t>(model.link_index(tool_link))] *
         arm.tool_point_m;
}

struct ArmCase {
  std::string vehicle;
  std::vector<Vector3d> goals_B_m;  // reachable, in the vehicle frame
  Vector3d unreachable_B_m;
};

// Reaches each goal from the home pose (zeros without one) within 1e-6 m, inside the joint
// limits, and refuses the unreachable goal.
void expect_reaches(const ArmCase& c) {
  SCOPED_TRACE(c.vehicle);
  const Loaded v = load(c.vehicle);
  ASSERT_FALSE(v.config.arms.empty());
  const ArmConfig& arm = v.config.arms.front();
  const ArmKinematics kinematics(v.model, {arm.joints, arm.tool_link, arm.tool_point_m});
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(kinematics.size());
  for (std::size_t k = 0; k < arm.home.size(); ++k)
    seed[static_cast<Eigen::Index>(k)] = arm.home[k];
  for (const Vector3d& goal : c.goals_B_m) {
    SCOPED_TRACE("goal " + std::to_string(goal.x()) + " " + std::to_string(goal.y()) + " " +
                 std::to_string(goal.z()));
    const IkResult ik = kinematics.inverse_kinematics(goal, seed);
    ASSERT_TRUE(ik.ok()) << ik.reason;
    EXPECT_LT((tool_by_model_tree(v.model, arm, ik.q) - goal).norm(), 1e-6);
    for (int i = 0; i < kinematics.size(); ++i) {
      EXPECT_GE(ik.q[i], kinematics.lower_limit(i));
      EXPECT_LE(ik.q[i], kinematics.upper_limit(i));
    }
  }
  const IkResult far = kinematics.inverse_kinematics(c.unreachable_B_m, seed);
  EXPECT_EQ(far.status, IkStatus::out_of_reach) << far.reason;
  EXPECT_EQ(far.q.size(), 0);
}

// Shoulder at 0.069 m below the origin, links 0.13 and 0.14 m: the plane y = 0 from 0.05 to
// 0.27 m around the shoulder (the elbow's ±2.4 rad limit keeps it 0.09 m away).
TEST(ShippedVehicles, XQuadArmReachesPointsInItsPlane) {
  const Vector3d shoulder = z(kXQuadShoulder_m);
  const double reach = kXQuadUpperArm_m + kXQuadForearm_m;
  expect_reaches({"x_quad_arm",
                  {{0.0, 0.0, -0.25}, {0.15, 0.0, -0.2}, {-0.12, 0.0, -0.12}, {0.2, 0.0, -0.1}},
                  shoulder + Vector3d(0.0, 0.0, -(reach + 0.03))});
  // Off the arm's plane a two-joint arm cannot reach at all: 5 cm aside of a reachable goal.
  const Loaded v = load("x_quad_arm");
  const ArmConfig& arm = v.config.arms.front();
  const ArmKinematics kinematics(v.model, {arm.joints, arm.tool_link, arm.tool_point_m});
  const IkResult aside = kinematics.inverse_kinematics(Vector3d(0.0, 0.05, -0.25),
                                                       Eigen::Vector2d(arm.home[0], arm.home[1]));
  EXPECT_EQ(aside.status, IkStatus::out_of_reach);
  EXPECT_NEAR(aside.closest_m, 0.05, 1e-6);
}

// Shoulder 0.111 m below the origin, 0.12 + 0.10 + 0.0955 m to the tool: 0.2 to 0.35 m below
// the base, around it, and not 0.457 m below (0.346 m from the shoulder).
TEST(ShippedVehicles, HexaArmReachesBelowTheBase) {
  expect_reaches({"hexa_arm",
                  {{0.0, 0.0, -0.2},
                   {0.0, 0.0, -0.25},
                   {0.0, 0.0, -0.35},
                   {0.15, 0.10, -0.30},
                   {-0.10, -0.12, -0.22},
                   {0.20, 0.0, -0.15}},
                  z(kHexaShoulder_m - (0.12 + 0.10 + kHexaWristToTool_m) - 0.03)});
}

TEST(ShippedVehicles, PelicanArmReachesBelowTheBase) {
  for (const char* name : {"pelican_arm", "pelican_arm_pendulum"}) {
    expect_reaches({name,
                    {{0.0, 0.0, -0.25}, {0.1, 0.05, -0.28}, {-0.08, 0.1, -0.2}},
                    z(-0.12 - 0.2055 - 0.03)});  // joint 2 at −0.12, 0.1 + 0.1055 m to the tool
  }
}

// Every shipped arm, random reachable goals: q drawn within the joint limits, the goal its tool
// point, the IK started from the home pose must land on it (1e-6 m) within the limits.
TEST(ShippedVehicles, EveryArmRoundTripsRandomReachableGoals) {
  std::mt19937 rng(7);
  for (const char* name : {"pelican_arm", "pelican_arm_pendulum", "x_quad_arm", "hexa_arm"}) {
    SCOPED_TRACE(name);
    const Loaded v = load(name);
    const ArmConfig& arm = v.config.arms.front();
    const ArmKinematics kinematics(v.model, {arm.joints, arm.tool_link, arm.tool_point_m});
    Eigen::VectorXd home = Eigen::VectorXd::Zero(kinematics.size());
    for (std::size_t k = 0; k < arm.home.size(); ++k)
      home[static_cast<Eigen::Index>(k)] = arm.home[k];
    int solved = 0;
    for (int trial = 0; trial < 100; ++trial) {
      Eigen::VectorXd q(kinematics.size());
      for (int i = 0; i < kinematics.size(); ++i) {
        const double lo = std::max(kinematics.lower_limit(i), -3.0);
        const double hi = std::min(kinematics.upper_limit(i), 3.0);
        q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      const Vector3d goal = kinematics.tool_position_B(q);
      const IkResult ik = kinematics.inverse_kinematics(goal, home);
      ASSERT_TRUE(ik.ok()) << "trial " << trial << ": " << ik.reason;
      EXPECT_LT((kinematics.tool_position_B(ik.q) - goal).norm(), 1e-6);
      for (int i = 0; i < kinematics.size(); ++i) {
        EXPECT_GE(ik.q[i], kinematics.lower_limit(i));
        EXPECT_LE(ik.q[i], kinematics.upper_limit(i));
      }
      ++solved;
    }
    EXPECT_EQ(solved, 100);
  }
}

}  // namespace
}  // namespace aerowrench::sim
