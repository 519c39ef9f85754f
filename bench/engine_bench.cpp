// Bullet (this project's sim::World) beside MuJoCo 2.2.2 on the same scenes, in one run, with
// the ratio Bullet/MuJoCo printed at the end (issue 21).
//
// Scenes, each one benchmark per engine, one iteration = 1000 steps of 1 ms in a fresh world
// (built, and for the boxes settled for 0.5 s, with the timer paused):
//   - <model>: every shipped vehicle (urdf/*.yaml) hovering at 1.5 m with contacts on (ground
//     plane, every collision shape, self-collision as each engine filters it: Bullet's pair
//     filter of sim/world/world.cpp, MuJoCo's parent-child exclusion). Same actuation in both
//     (bench/engine_hover.hpp): each rotor's hover thrust as a force at its hub and its reaction
//     torque, from a law that reads each engine's own base state; servos held at their start
//     positions by the vehicle file's PD (explicit torque, effort-limited). MuJoCo reads the
//     URDF with its own importer (world link and floating joint added, fixed links fused:
//     bench/mujoco_scenes.hpp).
//   - boxes: 64 cubes (5 cm, 0.1 kg) in 16 towers of 4 on the ground, touching, at rest, every
//     body awake (Bullet's sleeping off, as MuJoCo 2.2.2 has none). Bullet: sim::SceneObjects;
//     MuJoCo: the same cubes as MJCF. 64 touching pairs (16 on the ground, 48 box on box).
// Counters: time_per_step (CPU); Bullet: manifolds (contact manifolds with points at the end)
// and time_per_manifold = time_per_step / manifolds; MuJoCo: contacts (d->ncon), pairs (distinct
// geom pairs in contact, the counterpart of a manifold) and time_per_pair.
// Checks (a failure is an error, so that the smoke test bench.engine_bench fails): a model that
// does not load, a vehicle that leaves 1.5 ± 0.5 m or tilts more than 0.2 rad, a box that moves
// more than 5 mm, a non-finite state, or masses that differ between the engines by 1e-6.
//
// Bullet variants of boxes (the world keys of docs/scenario.md); boxes/bullet has the defaults,
// the solver's early end of the sweeps at 1e-4 m/s with the warm start from each contact's whole
// last impulse (world.solver_tolerance_mps 1e-4, world.solver_warm_start 1):
//   - bullet_all_sweeps: tolerance 0 and warm start 0.85, Bullet's own settings (every step runs
//     all 50 sweeps; the defaults before c20ab5f);
//   - bullet_warm_start_0.85: tolerance 1e-4 with Bullet's warm start 0.85.
//
// Run: build/release/bench/aerowrench_engine_bench --benchmark_repetitions=5
//        --benchmark_enable_random_interleaving=true
// The table after the benchmarks gives, per scene, the medians (the single run without
// repetitions) of both engines and their ratio.
//
// Measured 2026-12-24, build/release, 2 shared cores, load 5.3 at the start and 3.2 at the end
// (uptime), medians of 5, CPU time per step, Bullet / MuJoCo, same run:
//   pelican 0.91 / 2.01 µs (0.45), pelican_pendulum 2.16 / 3.00 (0.72), pelican_arm
//   4.01 / 6.55 (0.61), pelican_arm_pendulum 5.09 / 7.99 (0.64), x_quad_arm 2.22 / 4.10 (0.54),
//   hexa_arm 4.93 / 10.14 (0.49), small_quad 0.91 / 1.46 (0.62). In hover neither engine has a
//   contact (0 manifolds, 0 contacts): these are steps of the multibody, its actuation and the
//   broad phase.
//   boxes 588 / 382 µs (1.54) at tolerance 0 and warm start 0.85: 9.19 µs per manifold (64)
//   against 5.97 µs per MuJoCo pair (64 pairs, 256 contacts); tolerance 1e-4 alone 556 µs (8.69
//   per manifold, 1.45); with warm start 1 (now the defaults) 366 µs (5.72 per manifold, 0.96:
//   within MuJoCo's). The boxes end 25 µm from their start in Bullet with or without the options,
//   0.86 mm in MuJoCo (soft contacts).
//   Tighter tolerances with warm start 1 (registered for two runs, 2026-12-24 later, load 3.1-3.5,
//   medians of 5; MuJoCo 5.87-5.90 µs per pair, the defaults' setting 5.63-5.69 and tolerance
//   0 with warm start 0.85 9.16-9.17 per manifold): 7e-5 6.62 µs per manifold (1.13), 5e-5 8.20
//   (1.40), 3e-5 9.13-9.26, 1e-5 9.17-9.23, 1e-6 9.26-9.46 (1.55-1.60): below 1e-4 the sweeps
//   rarely end early.
// With those as the defaults (2026-12-24, last; taskset -c 1, load 1.7-1.9, medians of 5, same
// run):
//   boxes/bullet 358 µs, 5.60 µs per manifold against MuJoCo's 5.90 per pair (0.95);
//   bullet_all_sweeps 594 µs (9.29, 1.57); bullet_warm_start_0.85 550 µs (8.59, 1.46). The
//   vehicles in hover, which have no contact row, within a few % of the run above: pelican 0.91
//   / 2.04 µs (0.45), pelican_pendulum 2.03 / 3.02 (0.67), pelican_arm 3.87 / 6.56 (0.59),
//   pelican_arm_pendulum 5.02 / 8.01 (0.63), x_quad_arm 2.07 / 4.09 (0.51), hexa_arm 4.79 / 10.21
//   (0.47), small_quad 0.91 / 1.47 (0.62).
// Why Bullet's manifolds cost what they did, under callgrind (load-independent; boxes/bullet when
// it had tolerance 0 and warm start 0.85, the settings of boxes/bullet_all_sweeps now;
// --benchmark_min_time=0): 81 % of the instructions are the solver's sweeps
// (btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyIterations: 50 sweeps of 768 rows, a
// normal and two friction rows per contact point, every step), 7 % collision detection. Bullet ends
// the sweeps early only below m_leastSquaresResidualThreshold, 0 by default in Bullet. A tolerance
// alone saves 5 % of the step; with each contact starting from its whole last impulse instead of 85
// % of it, 38 %. Issue 21's 1.1-1.4 ms for 64 touching boxes was another arrangement; this one cost
// 0.59 ms per step with tolerance 0 and warm start 0.85.
// (Google Benchmark's "Library was built as DEBUG" warning is about Debian's libbenchmark.)

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine_hover.hpp"
#include "mujoco_scenes.hpp"
#include "sim/actuators/rotor_model.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/robot.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/objects/scene_objects.hpp"
#include "sim/world/world.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerowrench;

constexpr double kDt_s = 1e-3;
constexpr int kSteps = 1000;
constexpr double kHover_m = 1.5;
const fs::path kUrdfDir = fs::path(AEROWRENCH_SOURCE_DIR) / "urdf";
const char* const kModels[] = {
    "pelican",    "pelican_pendulum", "pelican_arm", "pelican_arm_pendulum",
    "x_quad_arm", "hexa_arm",         "small_quad"};

constexpr double kBoxSide_m = 0.05;
constexpr double kBoxMass_kg = 0.1;
constexpr int kSettleSteps = 500;

// ---- shared -------------------------------------------------------------------------------

bool vehicle_ok(const Eigen::Isometry3d& X_WB, std::string& why) {
  const double z = X_WB.translation().z();
  const double tilt = std::acos(std::clamp(X_WB.linear()(2, 2), -1.0, 1.0));
  if (!X_WB.matrix().allFinite()) {
    why = "non-finite base pose";
  } else if (std::abs(z - kHover_m) > 0.5) {
    why = "the vehicle flew away: root at z = " + std::to_string(z) + " m";
  } else if (tilt > 0.2) {
    why = "the vehicle tilted " + std::to_string(tilt) + " rad (0.2 at most)";
  } else {
    return true;
  }
  return false;
}

// 16 towers of 4 cubes, 2 cm apart.
std::vector<Eigen::Vector3d> box_centres_W() {
  std::vector<Eigen::Vector3d> centres;
  const double pitch_m = kBoxSide_m + 0.02;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) {
        centres.emplace_back((i - 1.5) * pitch_m, (j - 1.5) * pitch_m, (k + 0.5) * kBoxSide_m);
      }
    }
  }
  return centres;
}

// The largest distance of a box from its start [m].
double largest_move_m(const std::vector<Eigen::Vector3d>& now_W) {
  const std::vector<Eigen::Vector3d> start = box_centres_W();
  double moved_m = 0.0;
  for (std::size_t i = 0; i < now_W.size(); ++i) {
    moved_m = std::max(moved_m, (now_W[i] - start[i]).norm());
  }
  return moved_m;
}

bool boxes_ok(const std::vector<Eigen::Vector3d>& now_W, std::string& why) {
  const std::vector<Eigen::Vector3d> start = box_centres_W();
  for (std::size_t i = 0; i < now_W.size(); ++i) {
    const double moved_m = (now_W[i] - start[i]).norm();
    if (!(moved_m <= 5e-3)) {
      why = "box " + std::to_string(i) + " moved " + std::to_string(moved_m) + " m (5 mm at most)";
      return false;
    }
  }
  return true;
}

void set_time_counters(benchmark::State& state, const char* per, int count) {
  state.counters["time_per_step"] = benchmark::Counter(
      kSteps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  if (count > 0) {
    state.counters[per] = benchmark::Counter(
        static_cast<double>(kSteps) * count,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  }
}

// ---- Bullet -------------------------------------------------------------------------------

int bullet_manifolds(sim::World& world) {
  btDispatcher& dispatcher = *world.bullet_world().getDispatcher();
  int n = 0;
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    if (dispatcher.getManifoldByIndexInternal(i)->getNumContacts() > 0) ++n;
  }
  return n;
}

struct BulletVehicle {
  std::unique_ptr<sim::World> world;
  sim::Robot* robot = nullptr;
  std::unique_ptr<sim::ServoSet> servos;
  std::unique_ptr<bench::HoverLaw> law;

  explicit BulletVehicle(const std::string& name) {
    const sim::VehicleConfig config = sim::load_vehicle_config(kUrdfDir / (name + ".yaml"));
    world = std::make_unique<sim::World>();
    sim::RobotOptions options;
    options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, kHover_m);
    robot = &world->load_robot(config.model_path, options);
    const sim::RotorSet rotor_set(config.rotors, *robot);
    const Eigen::Isometry3d X_BW = robot->base_pose_W().inverse();
    std::vector<bench::HoverRotor> rotors;
    for (int i = 0; i < rotor_set.size(); ++i) {
      const sim::RotorParams& p = rotor_set.rotor(i).params();
      const Eigen::Isometry3d X_BL = X_BW * robot->link_pose_W(rotor_set.link_index(i));
      rotors.push_back({X_BL * rotor_set.hub_in_link(i), X_BL.linear().col(2),
                        sim::spin_sign(p.spin) * p.drag_coeff_Nms2 / p.thrust_coeff_Ns2});
    }
    const Eigen::Matrix3d R = robot->base_pose_W().linear();
    law = std::make_unique<bench::HoverLaw>(std::move(rotors), robot->total_mass_kg(),
                                            R.transpose() * robot->inertia_about_com_W() * R,
                                            kHover_m);
    sim::ServoSetOptions servo_options;
    servo_options.discretization = sim::ServoDiscretization::explicit_torque;
    servos = std::make_unique<sim::ServoSet>(config.servos, *robot, servo_options);
    for (int i = 0; i < servos->size(); ++i) {
      servos->set_target(i, robot->joint_position(servos->joint_index(i)));
    }
  }

  void step() {
    const bench::HoverState s{robot->base_pose_W(), robot->base_linear_velocity_W(),
                              robot->base_angular_velocity_W(), robot->com_W()};
    for (const bench::RotorLoad& load : law->loads(s)) {
      robot->apply_force_W(0, load.force_W_N, load.point_W_m);
      robot->apply_torque_W(0, load.torque_W_Nm);
    }
    servos->apply(*robot, kDt_s);
    world->step(kDt_s);
  }
};

void BM_BulletVehicle(benchmark::State& state, const std::string& name) {
  int manifolds = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::unique_ptr<BulletVehicle> v;
    try {
      v = std::make_unique<BulletVehicle>(name);
    } catch (const std::exception& e) {
      state.SkipWithError((name + " does not load in Bullet: " + e.what()).c_str());
      return;
    }
    state.ResumeTiming();
    for (int k = 0; k < kSteps; ++k) v->step();
    state.PauseTiming();
    manifolds = bullet_manifolds(*v->world);
    std::string why;
    if (!vehicle_ok(v->robot->base_pose_W(), why)) {
      state.SkipWithError(why.c_str());
      return;
    }
    state.counters["mass_kg"] = v->robot->total_mass_kg();
    state.ResumeTiming();
  }
  state.counters["manifolds"] = manifolds;
  set_time_counters(state, "time_per_manifold", manifolds);
}

struct BulletBoxes {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SceneObjects> objects;

  explicit BulletBoxes(const sim::WorldSettings& settings) {
    world = std::make_unique<sim::World>(settings);
    objects = std::make_unique<sim::SceneObjects>(*world);
    int i = 0;
    for (const Eigen::Vector3d& p : box_centres_W()) {
      sim::SceneObjectSpec spec;
      spec.name = "box_" + std::to_string(i++);
      spec.geometry.type = sim::GeometryType::box;
      spec.geometry.box_size_m = Eigen::Vector3d::Constant(kBoxSide_m);
      spec.mass_kg = kBoxMass_kg;
      spec.X_WO.translation() = p;
      objects->add(spec);
    }
  }
  std::vector<Eigen::Vector3d> centres_W() const {
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < objects->size(); ++i) out.push_back(objects->pose_W(i).translation());
    return out;
  }
};

// Every box awake (sleeping off), the solver's keys at their defaults.
sim::WorldSettings awake_settings() {
  sim::WorldSettings settings;
  settings.sleep_speed_mps = 0.0;
  settings.sleep_angular_speed_radps = 0.0;
  return settings;
}

// The same with the solver's early end of the sweeps [m/s] and warm start [-] set.
sim::WorldSettings awake_settings(double solver_tolerance_mps, double solver_warm_start) {
  sim::WorldSettings settings = awake_settings();
  settings.solver_tolerance_mps = solver_tolerance_mps;
  settings.solver_warm_start = solver_warm_start;
  return settings;
}

void BM_BulletBoxes(benchmark::State& state, const sim::WorldSettings& settings) {
  int manifolds = 0;
  double moved_m = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    BulletBoxes scene(settings);
    for (int k = 0; k < kSettleSteps; ++k) scene.world->step(kDt_s);
    state.ResumeTiming();
    for (int k = 0; k < kSteps; ++k) scene.world->step(kDt_s);
    state.PauseTiming();
    manifolds = bullet_manifolds(*scene.world);
    moved_m = std::max(moved_m, largest_move_m(scene.centres_W()));
    std::string why;
    if (!boxes_ok(scene.centres_W(), why)) {
      state.SkipWithError(why.c_str());
      return;
    }
    state.ResumeTiming();
  }
  state.counters["manifolds"] = manifolds;
  state.counters["box_moved_m"] = moved_m;
  set_time_counters(state, "time_per_manifold", manifolds);
}

// ---- MuJoCo -------------------------------------------------------------------------------

struct MujocoServo {
  int qpos = 0, dof = 0;
  double target = 0.0;
  sim::ServoParams params;
};

struct MujocoVehicle {
  test::MujocoModel model;
  test::MujocoData data;
  int root = 0, root_qpos = 0, root_dof = 0;
  std::vector<MujocoServo> servos;
  std::unique_ptr<bench::HoverLaw> law;
  double bullet_mass_kg = 0.0;

  explicit MujocoVehicle(const std::string& name) {
    const sim::VehicleConfig config = sim::load_vehicle_config(kUrdfDir / (name + ".yaml"));
    model = bench::mujoco_robot_on_ground(config.model_path);
    mjModel* m = model.get();
    m->opt.timestep = kDt_s;
    const std::string root_link = test::urdf_root_link(bench::read_text_file(config.model_path));
    root = mj_name2id(m, mjOBJ_BODY, root_link.c_str());
    const int free = mj_name2id(m, mjOBJ_JOINT, ("world_to_" + root_link).c_str());
    if (root < 0 || free < 0) throw std::runtime_error("no body or free joint for " + root_link);
    root_qpos = m->jnt_qposadr[free];
    root_dof = m->jnt_dofadr[free];
    for (const sim::ServoParams& p : config.servos) {
      const int j = mj_name2id(m, mjOBJ_JOINT, p.joint.c_str());
      if (j < 0) throw std::runtime_error("MuJoCo model has no joint " + p.joint);
      servos.push_back({m->jnt_qposadr[j], m->jnt_dofadr[j], 0.0, p});
    }
    // The same law, rotor geometry, mass and inertia as the Bullet side (read from its model).
    BulletVehicle bullet(name);
    law = std::move(bullet.law);
    bullet_mass_kg = bullet.robot->total_mass_kg();
    data.reset(mj_makeData(m));
  }

  void reset() {
    mj_resetData(model.get(), data.get());
    mjtNum* q = data->qpos + root_qpos;
    q[2] = kHover_m;  // x, y 0; identity quaternion from qpos0
    for (MujocoServo& s : servos) s.target = data->qpos[s.qpos];
    mj_forward(model.get(), data.get());
  }

  Eigen::Isometry3d base_pose_W() const {
    const mjtNum* q = data->qpos + root_qpos;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
    return X;
  }

  void step() {
    mjModel* m = model.get();
    mjData* d = data.get();
    mj_step1(m, d);
    const Eigen::Isometry3d X_WB = base_pose_W();
    const mjtNum* v = d->qvel + root_dof;
    const bench::HoverState s{X_WB, Eigen::Vector3d(v[0], v[1], v[2]),
                              X_WB.linear() * Eigen::Vector3d(v[3], v[4], v[5]),
                              Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * root)};
    mju_zero(d->qfrc_applied, m->nv);
    for (const MujocoServo& servo : servos) {
      const double tau = servo.params.kp * (servo.target - d->qpos[servo.qpos]) -
                         servo.params.kd * d->qvel[servo.dof];
      d->qfrc_applied[servo.dof] =
          std::clamp(tau, -servo.params.effort_limit, servo.params.effort_limit);
    }
    for (bench::RotorLoad load : law->loads(s)) {
      mj_applyFT(m, d, load.force_W_N.data(), load.torque_W_Nm.data(), load.point_W_m.data(), root,
                 d->qfrc_applied);
    }
    mj_step2(m, d);
  }
};

void BM_MujocoVehicle(benchmark::State& state, const std::string& name) {
  std::unique_ptr<MujocoVehicle> v;
  try {
    v = std::make_unique<MujocoVehicle>(name);
  } catch (const std::exception& e) {
    state.SkipWithError((name + " does not load in MuJoCo: " + e.what()).c_str());
    return;
  }
  const double mass_kg = mj_getTotalmass(v->model.get());
  if (std::abs(mass_kg - v->bullet_mass_kg) > 1e-6) {
    state.SkipWithError(("MuJoCo's mass " + std::to_string(mass_kg) + " kg is not Bullet's " +
                         std::to_string(v->bullet_mass_kg))
                            .c_str());
    return;
  }
  int contacts = 0, pairs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    v->reset();
    state.ResumeTiming();
    for (int k = 0; k < kSteps; ++k) v->step();
    state.PauseTiming();
    contacts = v->data->ncon;
    pairs = bench::contact_pairs(*v->data);
    std::string why;
    if (!vehicle_ok(v->base_pose_W(), why)) {
      state.SkipWithError(why.c_str());
      return;
    }
    state.ResumeTiming();
  }
  state.counters["mass_kg"] = mass_kg;
  state.counters["contacts"] = contacts;
  state.counters["pairs"] = pairs;
  set_time_counters(state, "time_per_pair", pairs);
}

void BM_MujocoBoxes(benchmark::State& state) {
  test::MujocoModel model;
  try {
    model = bench::mujoco_boxes_on_ground(box_centres_W(), kBoxSide_m, kBoxMass_kg);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  test::MujocoData data(mj_makeData(model.get()));
  int contacts = 0, pairs = 0;
  double moved_m = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    mj_resetData(model.get(), data.get());
    for (int k = 0; k < kSettleSteps; ++k) mj_step(model.get(), data.get());
    state.ResumeTiming();
    for (int k = 0; k < kSteps; ++k) mj_step(model.get(), data.get());
    state.PauseTiming();
    contacts = data->ncon;
    pairs = bench::contact_pairs(*data);
    std::vector<Eigen::Vector3d> centres;
    for (int b = 1; b < model->nbody; ++b) {
      centres.emplace_back(Eigen::Map<const Eigen::Vector3d>(data->xpos + 3 * b));
    }
    moved_m = std::max(moved_m, largest_move_m(centres));
    std::string why;
    if (!boxes_ok(centres, why)) {
      state.SkipWithError(why.c_str());
      return;
    }
    state.ResumeTiming();
  }
  state.counters["contacts"] = contacts;
  state.counters["pairs"] = pairs;
  state.counters["box_moved_m"] = moved_m;
  set_time_counters(state, "time_per_pair", pairs);
}

// ---- the side-by-side table ---------------------------------------------------------------

// Collects, per benchmark name, the counters of its median (or of its last run without
// repetitions), and prints Bullet beside MuJoCo per scene.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type == Run::RT_Aggregate && !median) continue;
      Entry& e = entries_[run.run_name.str()];
      if (median || !e.median) e = {median, run.counters};
    }
  }

  void print_table() const {
    std::printf(
        "\nBullet / MuJoCo, CPU time per step (median of the repetitions), same run:\n"
        "%-32s %11s %11s %7s %9s %13s %6s %6s %11s %7s\n",
        "scene", "bullet_us", "mujoco_us", "ratio", "manifolds", "us/manifold", "pairs", "ncon",
        "us/pair", "ratio");
    for (const auto& [name, bullet] : entries_) {
      const auto slash = name.find("/bullet");
      if (slash == std::string::npos) continue;
      const std::string scene = name.substr(0, slash);
      const auto mujoco = entries_.find(scene + "/mujoco");
      if (mujoco == entries_.end()) continue;
      const double b = value(bullet, "time_per_step"), m = value(mujoco->second, "time_per_step");
      const double bm = value(bullet, "time_per_manifold"),
                   mp = value(mujoco->second, "time_per_pair");
      std::printf("%-32s %11.2f %11.2f %7.2f %9.0f %13.2f %6.0f %6.0f %11.2f %7.2f\n", name.c_str(),
                  1e6 * b, 1e6 * m, b / m, value(bullet, "manifolds"), 1e6 * bm,
                  value(mujoco->second, "pairs"), value(mujoco->second, "contacts"), 1e6 * mp,
                  mp > 0.0 ? bm / mp : 0.0);
    }
  }

 private:
  struct Entry {
    bool median = false;
    benchmark::UserCounters counters;
  };
  static double value(const Entry& e, const char* key) {
    const auto it = e.counters.find(key);
    return it == e.counters.end() ? 0.0 : it->second.value;
  }
  std::map<std::string, Entry> entries_;
};

void register_benchmarks() {
  for (const char* model : kModels) {
    const std::string name(model);
    benchmark::RegisterBenchmark((name + "/bullet").c_str(), BM_BulletVehicle, name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((name + "/mujoco").c_str(), BM_MujocoVehicle, name)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("boxes/bullet", BM_BulletBoxes, awake_settings())
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("boxes/bullet_all_sweeps", BM_BulletBoxes, awake_settings(0.0, 0.85))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("boxes/bullet_warm_start_0.85", BM_BulletBoxes,
                               awake_settings(1e-4, 0.85))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("boxes/mujoco", BM_MujocoBoxes)->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_table();
  benchmark::Shutdown();
  return 0;
}
