// Cost of one 1 ms physics step of each shipped model with its actuators active: four rotors
// (motor lag, thrust, reaction torque) and, on the arm models, five servos tracking moving
// targets; ground plane, colliders on every link, self-collision on (pairs that cannot touch are
// filtered before the narrow phase, sim/world/world.cpp). A small attitude/height loop keeps the
// vehicle hovering (an open-loop vehicle with a pendulum on a hook flips within a second and would
// measure ground contacts instead of flight).
//
// Servo variants on pelican_arm_pendulum (the sim/actuators/servo_model.hpp choice):
//   - pd_implicit: sim::ServoSet, explicit PD torque with the implicit-velocity envelope (default)
//   - pd_explicit: sim::ServoSet, torque from the start-of-step state
//   - bullet_motor: btMultiBodyJointMotor per servo (position + velocity targets, impulse limit)
// and, for reference, pd_implicit with self-collision off.
//
// RobotOptions variants on pelican_arm_pendulum (pd_implicit), both on by default:
//   - merge_fixed_links: the rotors and the arm mount are folded into the base's Bullet body
//     (7 Bullet links instead of 12). Why: a rigid chain of links is one rigid body, so Bullet's
//     per-link work (articulated-body passes, collider transforms, broadphase proxies, one pair
//     per collider) was spent on nothing physical; sim/model/robot.hpp explains the frame
//     bookkeeping.
//   - compound_aabb_trees: collider compounds keep their children in an AABB tree, so a
//     self-collision pair tests only children whose boxes overlap (the merged base has 12).
//   separate_no_trees is the step before both (the reproducible "before").
// Measured 2026-12-15, build/simperf (Release), 2 shared cores at load ~6, medians of 5,
// --benchmark_filter=pelican_arm_pendulum_pd_implicit --benchmark_enable_random_interleaving=true:
//   default 6.3 µs, separate_no_trees 8.9, merged_no_trees 7.5, separate 8.4,
//   no_self_collision 5.2. Under callgrind (load-independent): 76 k instructions per step vs
//   118 k for separate_no_trees. Full run at load ~6: pelican 1.6 µs (separate_no_trees 2.8),
//   pelican_pendulum 3.4, pelican_arm 5.0.
// Then the near callback skipped pairs whose exact boxes are apart (sim/world/world.cpp); the
// binaries before and after, alternated five times on the idle machine (load 0.4), medians:
//   pelican_arm_pendulum 6.50 -> 5.86 µs, no_self_collision 5.35 -> 5.36, pelican_arm
//   4.88 -> 4.61, pelican_pendulum 2.44 -> 2.46, pelican 1.09 -> 1.09.
//
// Each iteration runs 1000 steps (1 s simulated) in a fresh world built with the timer paused;
// the counter time_per_step is the time per step (5.2u = 5.2 µs). Target: <= 6 us for
// pelican_arm_pendulum. Run: build/<dir>/bench/aerowrench_sim_step_bench --benchmark_repetitions=5

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "control/rotor_mixer.hpp"
#include "control/vehicle_params.hpp"
#include "runtime/frame_adapter.hpp"
#include "sim/actuators/rotor_model.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/model_kinematics.hpp"
#include "sim/model/robot.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/world/world.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerowrench;

constexpr double kDt = 1e-3;
constexpr int kStepsPerIteration = 1000;
const char* const kModels[] = {"pelican", "pelican_pendulum", "pelican_arm",
                               "pelican_arm_pendulum"};

enum class ServoMode { pd_implicit, pd_explicit, bullet_motor };
// The RobotOptions that change the cost of a step (all on by default).
struct Variant {
  bool self_collision = true;
  bool merge_fixed_links = true;
  bool compound_aabb_trees = true;
};

struct Scene {
  std::unique_ptr<sim::World> world;
  sim::Robot* robot = nullptr;
  std::unique_ptr<sim::RotorSet> rotors;
  std::unique_ptr<sim::ServoSet> servos;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::vector<sim::ServoParams> servo_params;
  std::unique_ptr<control::RotorMixer> mixer;
  double mass_kg = 0.0;
  double t_s = 0.0;
};

Scene make_scene(const std::string& name, ServoMode mode, const Variant& variant) {
  const fs::path dir = fs::path(AEROWRENCH_SOURCE_DIR) / "urdf";
  const sim::VehicleConfig config = sim::load_vehicle_config(dir / (name + ".yaml"));
  Scene s;
  s.world = std::make_unique<sim::World>();
  sim::RobotOptions options;
  options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 1.5);
  options.self_collision = variant.self_collision;
  options.merge_fixed_links = variant.merge_fixed_links;
  options.compound_aabb_trees = variant.compound_aabb_trees;
  s.robot = &s.world->load_robot(config.model_path, options);
  s.rotors = std::make_unique<sim::RotorSet>(config.rotors, *s.robot);
  s.servo_params = config.servos;
  s.mass_kg = s.robot->total_mass_kg();
  control::RotorLimits limits;
  limits.max_speed_radps = config.rotors.front().max_speed_radps;
  s.mixer = std::make_unique<control::RotorMixer>(control::VehicleParams{}, limits);
  if (!config.servos.empty()) {
    if (mode == ServoMode::bullet_motor) {
      btMultiBody& mb = s.robot->multibody();
      for (const sim::ServoParams& p : config.servos) {
        const int joint = s.robot->bullet_joint_index(s.robot->joint_index(p.joint));
        auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, joint, 0.0, p.effort_limit * kDt);
        // Bullet's gains are dimensionless (an end-of-step velocity error correction); these
        // track as stiffly as the PD servo without oscillating at dt = 1 ms.
        motor->setPositionTarget(s.robot->joint_position(p.joint), 0.2);
        motor->setVelocityTarget(0.0, 1.0);
        motor->setRhsClamp(p.velocity_limit);
        s.world->bullet_world().addMultiBodyConstraint(motor.get());
        s.motors.push_back(std::move(motor));
      }
    } else {
      sim::ServoSetOptions servo_options;
      servo_options.discretization = mode == ServoMode::pd_implicit
                                         ? sim::ServoDiscretization::implicit_velocity
                                         : sim::ServoDiscretization::explicit_torque;
      s.servos = std::make_unique<sim::ServoSet>(config.servos, *s.robot, servo_options);
    }
  }
  return s;
}

void remove_motors(Scene& s) {
  for (auto& motor : s.motors) s.world->bullet_world().removeMultiBodyConstraint(motor.get());
}

// Hover: thrust for the weight plus a height PD; an attitude PD keeps the body level.
Eigen::VectorXd rotor_commands(const Scene& s) {
  const Eigen::Isometry3d X_WB = s.robot->base_pose_W();
  const Eigen::Matrix3d R = X_WB.linear();
  const Eigen::Vector3d w_B = R.transpose() * s.robot->base_angular_velocity_W();
  const Eigen::Matrix3d skew = R - R.transpose();
  const Eigen::Vector3d e_R(0.5 * skew(2, 1), 0.5 * skew(0, 2), 0.5 * skew(1, 0));
  const double z_error = X_WB.translation().z() - 1.5;
  const double vz = s.robot->base_linear_velocity_W().z();
  const double u = s.mass_kg * (9.80665 - 4.0 * z_error - 3.0 * vz) / std::max(R(2, 2), 0.5);
  // The mixer places the torque about the rotor centre (the base origin); the thrust u acting
  // there has the moment −c_B × (u z) about the whole-body COM c_B (the hook and the arm move
  // it off the axis): add it back. [N m], URDF body frame.
  const Eigen::Vector3d c_B = R.transpose() * (s.robot->com_W() - X_WB.translation());
  const Eigen::Vector3d tau_B = -0.6 * e_R - 0.06 * w_B + c_B.cross(Eigen::Vector3d(0.0, 0.0, u));
  const control::MixerOutput out = s.mixer->mix(u, runtime::body_paper_to_urdf(tau_B));
  return Eigen::VectorXd(out.rotor_speeds_radps);
}

void servo_targets(Scene& s) {
  const double a = 0.4 * std::sin(2.0 * std::numbers::pi * 0.5 * s.t_s);
  for (std::size_t i = 0; i < s.servo_params.size(); ++i) {
    const bool finger = s.servo_params[i].joint.find("finger") != std::string::npos;
    const double target = finger ? 0.015 + 0.01 * a : a * (i == 1 ? 0.5 : 1.0);
    if (s.servos) {
      s.servos->set_target(static_cast<int>(i), target);
    } else {
      s.motors[i]->setPositionTarget(target, 0.2);
    }
  }
}

void step(Scene& s) {
  if (!s.servo_params.empty()) servo_targets(s);
  s.rotors->step(rotor_commands(s), kDt);
  s.rotors->apply(*s.robot);
  if (s.servos) s.servos->apply(*s.robot, kDt);
  s.world->step(kDt);
  s.t_s += kDt;
}

void BM_SimStep(benchmark::State& state, const std::string& name, ServoMode mode,
                Variant variant = {}) {
  long steps = 0;
  double max_tilt_rad = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Scene s = make_scene(name, mode, variant);
    state.ResumeTiming();
    for (int k = 0; k < kStepsPerIteration; ++k) step(s);
    state.PauseTiming();
    const Eigen::Matrix3d R = s.robot->base_pose_W().linear();
    max_tilt_rad = std::max(max_tilt_rad, std::acos(std::clamp(R(2, 2), -1.0, 1.0)));
    remove_motors(s);
    state.ResumeTiming();
    steps += kStepsPerIteration;
  }
  // Seconds of CPU per step, printed with an SI prefix (e.g. 5.2u = 5.2 µs).
  state.counters["time_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["tilt_after_1s_rad"] = max_tilt_rad;
  // Guard: it did hover (about 0.03 rad with the arm swinging); a flipped vehicle would time
  // ground contacts instead of flight.
  if (max_tilt_rad > 0.2) {
    state.SkipWithError(("the vehicle tilted " + std::to_string(max_tilt_rad) +
                         " rad in 1 s of hover (0.2 rad at most)")
                            .c_str());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_SimStep, pelican, std::string("pelican"), ServoMode::pd_implicit)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_pendulum, std::string("pelican_pendulum"),
                  ServoMode::pd_implicit)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm, std::string("pelican_arm"), ServoMode::pd_implicit)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm_pendulum_pd_implicit, std::string("pelican_arm_pendulum"),
                  ServoMode::pd_implicit)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm_pendulum_pd_explicit, std::string("pelican_arm_pendulum"),
                  ServoMode::pd_explicit)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm_pendulum_bullet_motor,
                  std::string("pelican_arm_pendulum"), ServoMode::bullet_motor)
    ->Unit(benchmark::kMillisecond);

// Reference: the share of self-collision detection in the step.
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm_pendulum_pd_implicit_no_self_collision,
                  std::string("pelican_arm_pendulum"), ServoMode::pd_implicit,
                  Variant{.self_collision = false})
    ->Unit(benchmark::kMillisecond);

// The step before the fixed links were merged into their parents' bodies and the compounds got
// AABB trees (both off), and with one of the two.
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm_pendulum_pd_implicit_separate_no_trees,
                  std::string("pelican_arm_pendulum"), ServoMode::pd_implicit,
                  Variant{.merge_fixed_links = false, .compound_aabb_trees = false})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm_pendulum_pd_implicit_merged_no_trees,
                  std::string("pelican_arm_pendulum"), ServoMode::pd_implicit,
                  Variant{.compound_aabb_trees = false})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_arm_pendulum_pd_implicit_separate,
                  std::string("pelican_arm_pendulum"), ServoMode::pd_implicit,
                  Variant{.merge_fixed_links = false})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimStep, pelican_separate_no_trees, std::string("pelican"),
                  ServoMode::pd_implicit,
                  Variant{.merge_fixed_links = false, .compound_aabb_trees = false})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
