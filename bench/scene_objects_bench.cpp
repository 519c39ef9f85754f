// Cost of a free scene object per 1 ms physics step, as a btRigidBody (sim::SceneObjects) and as
// a 0-link btMultiBody, in the two situations of a manipulation run:
//   - resting: a 0.2 kg, 4 cm box resting on a static table (the pelican_arm hanging at 1 m,
//     fixed base, finger servos holding open);
//   - held: the same box squeezed by the two fingers (sim::GripperDrive, 5 N each), gravity on.
//   - held_10_iterations: held, with 10 solver iterations instead of WorldSettings' 50;
//   - attached: grasped, attached (GraspMonitor::attach), fingers opened: the fixed constraint
//     alone holds it;
// and the baseline without an object. Each iteration is 1000 steps in a fresh, settled world
// (settling with the timer paused). time_per_step: time per step.
// Run: build/<dir>/bench/aerowrench_scene_objects_bench --benchmark_repetitions=5
// Measured (median CPU time per step, 5 repetitions, shared 2-core VM at load ~7, 2026-12-15):
//   resting_none 7.4 µs, resting_rigid_body 18.9 µs, resting_multibody 21.6 µs,
//   held_rigid_body 60.1 µs, held_multibody 66.5 µs, held_rigid_body_10_iterations 23.6 µs,
//   attached_rigid_body 21.3 µs. The box stays held in every held variant (box_z_m ≈ 0.672).

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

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

sim::GripperConfig pelican_arm_gripper() {
  return *sim::load_vehicle_config(kUrdfDir / "pelican_arm.yaml").arms.at(0).gripper;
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
    const bool held = situation != Situation::resting;
    // Held: the fingers start 0.5 mm from the box so that it is caught before it falls far.
    const double finger = held ? 0.0195 : 0.03;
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
    const Eigen::Vector3d p_box =
        held ? Eigen::Vector3d(0, 0, 0.677) : Eigen::Vector3d(0.3, 0, 0.52);
    objects->add(
        sim::table_spec("table", Eigen::Vector3d(0.6, 0.6, 0.5), Eigen::Vector3d(0.3, 0, 0.5)));
    if (body == Body::rigid_body) {
      sim::SceneObjectSpec spec;
      spec.name = "box";
      spec.geometry.box_size_m = Eigen::Vector3d::Constant(0.04);
      spec.mass_kg = 0.2;
      spec.X_WO.translation() = p_box;
      objects->add(spec);
    } else if (body == Body::multibody) {
      const double m = 0.2, I = m / 6.0 * 0.04 * 0.04;
      box_mb = std::make_unique<btMultiBody>(0, m, btVector3(I, I, I), false, false);
      box_mb->setBaseWorldTransform(
          btTransform(btQuaternion::getIdentity(), sim::to_bullet(p_box)));
      box_mb->setLinearDamping(0.0);
      box_mb->setAngularDamping(0.0);
      box_mb->setMaxCoordinateVelocity(1e4);
      box_mb->finalizeMultiDof();
      box_shape = std::make_unique<btBoxShape>(btVector3(0.02, 0.02, 0.02));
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
  double box_z() const {
    if (box_mb) return box_mb->getBaseWorldTransform().getOrigin().z();
    if (objects->size() > 1) return objects->pose_W(1).translation().z();
    return 0.0;
  }
};

void BM_SceneObject(benchmark::State& state, Body body, Situation situation) {
  double z = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Scene scene(body, situation);
    state.ResumeTiming();
    for (int k = 0; k < kSteps; ++k) scene.step();
    z = scene.box_z();
  }
  state.counters["time_per_step"] = benchmark::Counter(
      static_cast<double>(kSteps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["box_z_m"] = z;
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
