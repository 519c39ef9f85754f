// Cost of a free scene object per 1 ms physics step, as a btRigidBody (sim::SceneObjects) and as
// a 0-link btMultiBody, in the two situations of a manipulation run:
//   - resting: a 0.2 kg, 4 cm box resting on a static table (the pelican_arm hanging at 1 m,
//     fixed base, finger servos holding open);
//   - held: the same box squeezed by the two fingers (sim::GripperDrive, 5 N each), gravity on,
//     its centre placed at the arm's tool point (urdf/pelican_arm.yaml's tool_point_m, between
//     the finger domes) with the fingers' innermost points (the domes, from the finger link's
//     collision shapes in the URDF) touching its sides;
//   - held_10_iterations: held, with 10 solver iterations instead of WorldSettings' 50;
//   - attached: grasped, attached (GraspMonitor::attach), fingers opened: the fixed constraint
//     alone holds it;
// and the baseline without an object. Each iteration is 1000 steps in a fresh, settled world
// (settling with the timer paused). time_per_step: time per step.
// Physical checks (a failed one is reported as an error, so the smoke test in the suite fails):
// a resting box stays on the table (centre within 1 mm of 2 cm above its top); a held or
// attached box is between the fingers (centre within 1 cm of the tool point: it may sag while
// the grip force builds) and does not move in the gripper over the timed steps (its
// centre in the tool link's frame moves by at most 0.5 mm). Counters: box_offset_m, that
// distance at the end; box_drift_m, that motion.
// Run: build/<dir>/bench/aerowrench_scene_objects_bench --benchmark_repetitions=5
// Measured (median CPU time per step of 5 repetitions, 2-core VM, 2026-12-23, the domed finger
// pads): resting_none 3.3 µs, resting_rigid_body 11.5, resting_multibody 11.3, held_rigid_body
// 14.2 (offset 0.59 mm, drift 0.06 nm), held_multibody 14.9 (1.11 mm, 0.23 mm),
// held_rigid_body_10_iterations 8.7 (0.53 mm, 0.1 nm), attached_rigid_body 12.4 (0.64 mm, 0.7 nm).
// With the solver's early end of the sweeps as the default (world.solver_tolerance_mps 1e-4,
// solver_warm_start 1; 2026-12-24, taskset -c 1, load 1.3-1.7, medians of 5): resting_none 3.2 µs,
// resting_rigid_body 4.5, resting_multibody 6.3, held_rigid_body 14.2 (offset 0.59 mm, drift
// 0.06 nm), held_multibody 14.9 (1.11 mm, 0.23 mm), held_rigid_body_10_iterations 8.7 (0.53 mm,
// 0.1 nm), attached_rigid_body 7.9 (0.64 mm, 8 pm): what rests or is attached ends its sweeps
// early, a box squeezed by the finger drives does not.

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/actuators/gripper_drive.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/arm_setup.hpp"
#include "sim/model/robot.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/objects/grasp_monitor.hpp"
#include "sim/objects/scene_objects.hpp"
#include "sim/world/bullet_conversions.hpp"
#include "sim/world/world.hpp"

namespace {

using namespace aerowrench;
constexpr double kDt = 1e-3;
constexpr int kSteps = 1000;
const std::filesystem::path kUrdfDir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

constexpr double kBoxSide_m = 0.04;
const Eigen::Vector3d kTableTop_W(0.3, 0.0, 0.5);
const Eigen::Vector3d kTableSize_m(0.6, 0.6, 0.5);

const sim::ArmConfig& pelican_arm() {
  static const sim::ArmConfig arm =
      sim::load_vehicle_config(kUrdfDir / "pelican_arm.yaml").arms.at(0);
  return arm;
}
sim::GripperConfig pelican_arm_gripper() { return *pelican_arm().gripper; }

// How far the left finger's innermost point is from the middle at q = 0, along the joint axis
// (+y) [m]: the nearest side of its collision boxes and spheres (the pad and its domes).
double finger_inner_face_m(const sim::Robot& robot) {
  const sim::Link& finger = robot.model().links.at(
      static_cast<std::size_t>(robot.link_index(pelican_arm_gripper().finger_links.at(0))));
  double inner_m = std::numeric_limits<double>::infinity();
  for (const sim::Collision& c : finger.collisions) {
    const double half_m = c.geometry.type == sim::GeometryType::sphere
                              ? c.geometry.radius_m
                              : 0.5 * c.geometry.box_size_m.y();
    inner_m = std::min(inner_m, c.X_LG.translation().y() - half_m);
  }
  return inner_m;
}

enum class Body { none, rigid_body, multibody };
enum class Situation { resting, held, held_10_iterations, attached };

struct Scene {
  std::unique_ptr<sim::World> world;
  sim::Robot* robot = nullptr;
  std::unique_ptr<sim::ServoSet> servos;  // arm joints
  std::unique_ptr<sim::GripperDrive> gripper;
  std::unique_ptr<sim::SceneObjects> objects;
  std::unique_ptr<sim::GraspMonitor> monitor;
  std::unique_ptr<btBoxShape> box_shape;
  std::unique_ptr<btMultiBody> box_mb;
  std::unique_ptr<btMultiBodyLinkCollider> box_collider;

  Scene(Body body, Situation situation) {
    sim::WorldSettings settings;
    if (situation == Situation::held_10_iterations) settings.solver_iterations = 10;
    world = std::make_unique<sim::World>(settings);
    sim::RobotOptions options;
    options.fixed_base = true;
    options.X_WB.translation() = Eigen::Vector3d(0, 0, 1);
    robot = &world->load_robot(kUrdfDir / "pelican_arm.urdf", options);
    held = situation != Situation::resting;
    // Held: the fingers start on the box's sides, so that the box is caught before it falls (an
    // open gap of 1.5 mm let it drop 1.5 cm before the fingers closed on it).
    const double finger = held ? 0.5 * kBoxSide_m - finger_inner_face_m(*robot) : 0.03;
    robot->set_joint_position(robot->joint_index("finger_left_joint"), finger);
    robot->set_joint_position(robot->joint_index("finger_right_joint"), finger);
    std::vector<sim::ServoParams> arm_servos;
    for (const sim::ServoParams& p :
         sim::load_vehicle_config(kUrdfDir / "pelican_arm.yaml").servos) {
      if (p.joint.rfind("arm_joint_", 0) == 0) arm_servos.push_back(p);
    }
    servos = std::make_unique<sim::ServoSet>(arm_servos, *robot);
    gripper = std::make_unique<sim::GripperDrive>(
        *robot, sim::gripper_drive_params(pelican_arm_gripper(), robot->model()));
    if (held) gripper->close(5.0);
    objects = std::make_unique<sim::SceneObjects>(*world);
    p_rest_W = kTableTop_W + Eigen::Vector3d(0.0, 0.0, 0.5 * kBoxSide_m);
    const Eigen::Vector3d p_box = held ? tool_point_W() : p_rest_W;
    objects->add(sim::table_spec("table", kTableSize_m, kTableTop_W));
    if (body == Body::rigid_body) {
      sim::SceneObjectSpec spec;
      spec.name = "box";
      spec.geometry.box_size_m = Eigen::Vector3d::Constant(kBoxSide_m);
      spec.mass_kg = 0.2;
      spec.X_WO.translation() = p_box;
      objects->add(spec);
    } else if (body == Body::multibody) {
      const double m = 0.2, I = m / 6.0 * kBoxSide_m * kBoxSide_m;
      box_mb = std::make_unique<btMultiBody>(0, m, btVector3(I, I, I), false, false);
      box_mb->setBaseWorldTransform(
          btTransform(btQuaternion::getIdentity(), sim::to_bullet(p_box)));
      box_mb->setLinearDamping(0.0);
      box_mb->setAngularDamping(0.0);
      box_mb->setMaxCoordinateVelocity(1e4);
      box_mb->finalizeMultiDof();
      const double half_m = 0.5 * kBoxSide_m;
      box_shape = std::make_unique<btBoxShape>(btVector3(half_m, half_m, half_m));
      box_shape->setMargin(world->settings().collision_margin_m);
      box_collider = std::make_unique<btMultiBodyLinkCollider>(box_mb.get(), -1);
      box_collider->setCollisionShape(box_shape.get());
      box_collider->setWorldTransform(box_mb->getBaseWorldTransform());
      box_collider->setFriction(world->settings().contact_friction);
      box_collider->setActivationState(DISABLE_DEACTIVATION);
      world->bullet_world().addMultiBody(box_mb.get());
      world->bullet_world().addCollisionObject(box_collider.get(), btBroadphaseProxy::DefaultFilter,
                                               btBroadphaseProxy::AllFilter);
      box_mb->setBaseCollider(box_collider.get());
    }
    for (int k = 0; k < 500; ++k) step();
    if (situation == Situation::attached && body == Body::rigid_body) {
      // Latched: attach while grasped, then open the fingers; the constraint alone holds it.
      monitor = std::make_unique<sim::GraspMonitor>(
          *world, *robot, *objects, 1,
          sim::grasp_monitor_params(pelican_arm_gripper(), robot->model()));
      monitor->update(kDt);
      if (!monitor->attach(kDt)) throw std::runtime_error("bench: no grasp to attach");
      gripper->open();
      for (int k = 0; k < 500; ++k) step();
    }
  }
  ~Scene() {
    monitor.reset();
    if (box_mb) {
      world->bullet_world().removeCollisionObject(box_collider.get());
      world->bullet_world().removeMultiBody(box_mb.get());
    }
  }
  void step() {
    servos->apply(*robot, kDt);
    gripper->apply(*robot, kDt);
    world->step(kDt);
  }
  Eigen::Vector3d tool_point_W() const {
    return robot->link_pose_W(pelican_arm().tool_link) * pelican_arm().tool_point_m;
  }
  bool has_box() const { return box_mb != nullptr || objects->size() > 1; }
  Eigen::Vector3d box_W() const {
    if (box_mb) return sim::to_eigen(box_mb->getBaseWorldTransform().getOrigin());
    return objects->pose_W(1).translation();
  }
  // Distance of the box from where it should be: the tool point (held) or on the table [m].
  double box_offset_m() const { return (box_W() - (held ? tool_point_W() : p_rest_W)).norm(); }
  // The box's centre in the tool link's frame [m].
  Eigen::Vector3d box_in_tool_m() const {
    return robot->link_pose_W(pelican_arm().tool_link).inverse() * box_W();
  }

  bool held = false;
  Eigen::Vector3d p_rest_W = Eigen::Vector3d::Zero();
};

void BM_SceneObject(benchmark::State& state, Body body, Situation situation) {
  double offset_m = 0.0, drift_m = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Scene scene(body, situation);
    const Eigen::Vector3d start_T = scene.has_box() ? scene.box_in_tool_m() : Eigen::Vector3d();
    state.ResumeTiming();
    for (int k = 0; k < kSteps; ++k) scene.step();
    state.PauseTiming();
    if (scene.has_box()) {
      offset_m = std::max(offset_m, scene.box_offset_m());
      drift_m = std::max(drift_m, (scene.box_in_tool_m() - start_T).norm());
    }
    state.ResumeTiming();
  }
  state.counters["time_per_step"] = benchmark::Counter(
      static_cast<double>(kSteps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["box_offset_m"] = offset_m;
  const bool resting = situation == Situation::resting;
  if (!resting) state.counters["box_drift_m"] = drift_m;
  const double offset_limit_m = resting ? 1e-3 : 1e-2;
  if (offset_m > offset_limit_m) {
    state.SkipWithError(("the box is " + std::to_string(offset_m) + " m from where it should be (" +
                         std::to_string(offset_limit_m) + " m at most)")
                            .c_str());
  } else if (!resting && drift_m > 5e-4) {
    state.SkipWithError(
        ("the box moved " + std::to_string(drift_m) + " m in the gripper (0.0005 m at most)")
            .c_str());
  }
}

BENCHMARK_CAPTURE(BM_SceneObject, resting_none, Body::none, Situation::resting)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneObject, resting_rigid_body, Body::rigid_body, Situation::resting)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneObject, resting_multibody, Body::multibody, Situation::resting)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneObject, held_rigid_body, Body::rigid_body, Situation::held)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneObject, held_multibody, Body::multibody, Situation::held)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneObject, held_rigid_body_10_iterations, Body::rigid_body,
                  Situation::held_10_iterations)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneObject, attached_rigid_body, Body::rigid_body, Situation::attached)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
