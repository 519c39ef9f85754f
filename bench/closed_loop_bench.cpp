// What the closed loop costs per physics step against the raw step of the same model, side by
// side in one process (issue 21 targets: the closed loop ≤ 10 % CPU over the raw step for case B
// and arm_swing; arm_swing ≥ 160× real time on one core, pick_and_place ≥ 150×).
//
// Each iteration runs, one after the other:
//   - closed: experiment::ScenarioRun of the scenario as `aerowrench run` flies it, without log
//     files: CoSimulation::run (sensors, tasks, failure checks, the controller stack and its
//     hand-off, ground truth, physical wrench split, energy balance, the rows and the summary's
//     sums over them) and finish() (metrics and summary). Its sink also records what the raw
//     replay needs of each row (base position, rotor commands: 56 B a row for four rotors) into
//     storage reserved before the timing starts. CPU time of the process (all threads);
//   - raw: a runtime::Plant built from the same config, stepped under the closed loop's rotor
//     commands (LogRow::rotor_cmd_radps, held over each period) from its initial rotor speeds,
//     with a runtime::TaskDriver setting the servo targets and the grasps once per period as the
//     closed loop does: rotors, servos, gripper, Bullet, the grasp monitor, the tasks. Its base
//     passes through every logged position of the closed loop bit for bit (checked each period;
//     a mismatch is an error), so both time the same states and the same contacts.
// Counters: closed_per_step, raw_per_step (CPU seconds per physics step, 8.1u = 8.1 µs),
// overhead = closed / raw − 1, rtf = simulated seconds per wall second of CoSimulation::run
// (summary.json's real_time_factor).
// Run: build/<dir>/bench/aerowrench_closed_loop_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true   (one CPU: prefix with taskset -c 1)
//
// 2026-12-24 (that day's last session), build/release, taskset -c 1, load 0.1-0.7, medians of 5,
// this tree and the one before its last cuts (b3a6834) alternated three times; overhead, then
// closed µs/step (raw 2.00-2.04 for case B, 4.76-4.81 for arm_swing in both):
//                        before (b3a6834)          after
//   case_b               +28..+29 % (2.57-2.63)    +25..+26 % (2.52-2.53)
//   case_b_no_split      +16..+17 %                +15 %
//   arm_swing            +16..+17 % (5.53-5.59)    +15 %      (5.48-5.52)
//   arm_swing_no_split   +9 %                      +8 %
//   pick_and_place       +18 %                     +17 %
// rtf: case_b 385-393 -> 398-400, arm_swing 181-182 -> 183-184 (target 160), pick_and_place
// 161-162 -> 162-164 (target 150). With the solver's early end of the sweeps as the default
// (world.solver_tolerance_mps 1e-4, solver_warm_start 1; three runs, taskset -c 1, load 1.3-1.7):
// pick_and_place raw 5.10-5.15 µs/step, +16..+18 %, rtf 168-170; case_b +24..+25 % (rtf 409-411),
// no split +15 %; arm_swing +14..+15 % (rtf 185-186), no split +8 % (case B and arm_swing hold no
// object: their costs did not move). The 10 % target is met by arm_swing without the
// physical wrench split only. Earlier in the issue, alternated with 71b0a6c (load 1.0-1.2): case B
// +33..+36 %, arm_swing +20 %; before its first cuts (load 4, no taskset) case B was at +67 %,
// arm_swing +41 %, pick_and_place +32 %.
// 2026-12-25, the rotors' loads from points resolved once on their bodies (6d81d92) and no rows
// kept (96b93c9); taskset -c 1, load 1.2-2.6, medians of 5, the three trees alternated twice;
// closed µs/step (overhead), then raw µs/step, at 9f79515 / 6d81d92 / 25e152c:
//   case_b          2.51-2.52 (+25 %) / 2.45-2.47 (+26..+27 %) / 2.43-2.45 (+25..+26 %);
//                   raw 2.02 / 1.94 / 1.94
//   no split        2.32 (+15 %) / 2.24-2.26 (+16 %) / 2.24-2.26 (+15..+16 %)
//   arm_swing       5.47-5.49 (+14..+15 %) / 5.39-5.41 (+15..+16 %) / 5.40-5.42 (+16 %);
//                   raw 4.77 / 4.68 / 4.68
//   no split        +8 % / +8..+9 % / +9 %
//   pick_and_place  5.95-6.01 (+17 %) / 6.10-6.12 (+17..+18 %) / 5.91 (+15 %);
//                   raw 5.11-5.14 / 5.20 / 5.16
// The physics got cheaper by about as much as the loop: the ratios stay. pick_and_place's raw step
// is slower by its contact path, which the rotors' rounding moved (World::step 3089.6 -> 3178.1 M
// instructions; its RotorSet::apply 91 -> 46 M). rtf on 25e152c (load 0.5): case_b 409, no split
// 444, arm_swing 182, no split 194, pick_and_place 166. Not keeping the rows shows in a fresh
// process, not here, where each iteration reuses the last one's memory: `perf stat -r 15
// aerowrench run experiments/paper/case_b_pendulum.yaml --set log.csv=false` task-clock 135.8 ->
// 122.0 ms, page faults 1806 -> 900 (load 3-4).
// Where it goes, in instructions (callgrind, `aerowrench run`, log off, inline controller;
// load-independent), against the raw step (World::step, RotorSet::step and apply, servos,
// gripper):
//   case B, 10 s: loop 277.0 M against raw 227.4 M (+21.8 %; 282.7 at b3a6834, +24.3 %): the
//     split 22.9 by itself (10.1 % of the raw step; 10.4 its body motions, compTreeLinkVelocities
//     7.0 of those), the rest of the per-step bookkeeping (the base's state in the paper's frames,
//     the ground truth's sums) 8.7, per period 19.2 (8.5 %): the controller
//     (ControllerStack::step) 6.1; begin_period 7.9 (the sample, the sensors' noise, the checks,
//     the row's state half, the ground truth's and the split's period ends); the row's completion
//     with its energy balance 2.6; the period starts of both 0.6; the row sink 0.6. So case B
//     cannot reach +10 % with the split on: the split's per-step accounting alone is 10 % of a
//     2.0 µs step of this model, and each period observes, checks and logs. Without the split:
//     254.1 against 226.7 M (+12.1 %; +14.3 % before the last cuts).
//   arm_swing, 35 s: 2428.5 against 2153.1 M (+12.8 %; was +14.0 %): the split 148.8 (6.9 %;
//     compTreeLinkVelocities for 7 bodies 58.8 of it); without the split 2279.7 against 2150.6 M
//     (+6.0 %; was +6.8 %).
//   case B, 40 s, 2026-12-25 (logs cmp-identical with 618f262's on case B, arm_swing,
//     pick_and_place and case C): the truth's control::EulerTrig(η) is formed once a period for
//     the ground truth, the row and its energy balance, and the ground truth's M(η)η̇ at t_k is
//     the one of the last period's end. Without the split 1013.7 against 906.6 M (+11.8 %; +12.4 %
//     at 618f262), with it 1105.2 against 909.7 M (+21.5 %; +22.0 %). The CPU medians did not
//     move past the noise (taskset -c 1, load 1.3-2.0, the two trees alternated twice):
//     case_b_no_split +14.4..+14.8 % before, +14.5..+15.0 % after; case_b +24.7..+24.9 % and
//     +24.6..+25.3 %. The whole bench on this tree, twice (load 0.7), overhead and rtf: case_b
//     +25.1..+25.7 % (397-399), no split +14.7 % (431-435); arm_swing +14.6..+14.7 % (182-183),
//     no split +7.8..+8.7 % (193); pick_and_place +16.9..+17.4 % (165). What is left, in M
//     instructions of the 40 s: without the split, per step the base's state
//     (Robot::base_motion_W 11.0, to_paper_step 10.0), the ground truth's sums 9.0 and the step
//     loop 7.1; per period the controller stack 24.3 (PassivityController 10.3, the mixer 6.8, the
//     estimator 6.2, the rest 1.0), the sample and its checks (the sensors 9.3, the fault
//     detector 3.4, the truth's and the sample's paper-frame conversions 5.1), the row 15.2 (its
//     state half 4.7, its completion with the energy balance 7.4, the sink 3.1); with the split,
//     its 86.0 more per step (the bodies' motion 41.5, of which Bullet's
//     compTreeLinkVelocities 25.3; its sums and frame changes 44.5), 9.5 % of the raw step by
//     itself.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "runtime/plant.hpp"
#include "runtime/task_driver.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerowrench;

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// What the raw replay needs of the closed loop's rows: per row the base position, then the rotor
// commands, recorded by the closed loop's sink into storage reserved before it is timed.
struct Replay {
  std::size_t rotors = 0;
  Eigen::VectorXd first_rotor_applied_radps;
  std::vector<double> values;
  std::size_t rows() const { return values.size() / (3 + rotors); }
  Eigen::Map<const Eigen::Vector3d> p_W_m(std::size_t k) const {
    return Eigen::Map<const Eigen::Vector3d>(&values[k * (3 + rotors)]);
  }
  Eigen::Map<const Eigen::VectorXd> rotor_cmd_radps(std::size_t k) const {
    return {&values[k * (3 + rotors) + 3], static_cast<Eigen::Index>(rotors)};
  }
};

struct Closed {
  double cpu_s = 0.0;
  double rtf = 0.0;
  long steps = 0;
  std::string status;
  Replay replay;
};

Closed run_closed(const experiment::Scenario& scenario) {
  Closed out;
  const double cpu0 = process_cpu_s();
  experiment::ScenarioRun run(scenario, experiment::RunOptions{});
  Replay& replay = out.replay;
  replay.rotors = static_cast<std::size_t>(run.co_simulation().rotor_count());
  const runtime::CoSimulationConfig& cfg = run.scenario().sim;
  replay.values.reserve((static_cast<std::size_t>(run.duration_s() / cfg.controller.period_s) + 2) *
                        (3 + replay.rotors));
  const runtime::CoSimulation::RowSink sink = run.sink();
  const runtime::CoSimulation::RowSink recording_sink = [&](const runtime::LogRow& row) {
    sink(row);
    if (static_cast<std::size_t>(row.rotor_cmd_radps.size()) != replay.rotors) {
      throw std::logic_error("closed_loop_bench: a row with " +
                             std::to_string(row.rotor_cmd_radps.size()) + " rotor commands for " +
                             std::to_string(replay.rotors) + " rotors");
    }
    if (replay.values.empty()) replay.first_rotor_applied_radps = row.rotor_applied_radps;
    replay.values.insert(replay.values.end(), row.p_W_m.data(), row.p_W_m.data() + 3);
    replay.values.insert(replay.values.end(), row.rotor_cmd_radps.data(),
                         row.rotor_cmd_radps.data() + row.rotor_cmd_radps.size());
  };
  const double build_cpu_s = process_cpu_s() - cpu0;
  const auto wall0 = std::chrono::steady_clock::now();
  const runtime::RunStatus status =
      run.co_simulation().run(run.duration_s(), run.reference(), recording_sink);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const experiment::RunOutcome outcome = run.finish(status, wall_s);
  out.cpu_s = process_cpu_s() - cpu0 - build_cpu_s;
  out.rtf = status.sim_time_s / wall_s;
  out.steps = status.periods * std::lround(cfg.controller.period_s / cfg.physics_dt_s);
  out.status = outcome.status.status;
  return out;
}

struct Raw {
  double cpu_s = 0.0;
  int mismatched_period = -1;  // the first period whose base position differs from the log
};

// The closed loop's physics (co_simulation.cpp physics_period) without the loop around it.
Raw run_raw(const experiment::Scenario& input, const Replay& replay) {
  experiment::ScenarioRun run(input, experiment::RunOptions{});  // the scenario as flown
  const runtime::CoSimulationConfig& cfg = run.scenario().sim;
  runtime::Plant plant(cfg);
  std::optional<runtime::TaskDriver> tasks;
  if (plant.sequencer()) tasks.emplace(plant, cfg, run.reference());
  const double dt = cfg.physics_dt_s;
  const double T = cfg.controller.period_s;
  const int steps = static_cast<int>(std::lround(T / dt));
  sim::Robot& robot = plant.robot();
  sim::RotorSet& rotors = plant.rotors();
  rotors.reset(replay.first_rotor_applied_radps);
  Eigen::VectorXd command(static_cast<Eigen::Index>(replay.rotors));  // allocated before timing
  Raw out;
  const double cpu0 = process_cpu_s();
  for (std::size_t k = 0; k < replay.rows(); ++k) {
    if (out.mismatched_period < 0 && robot.base_pose_W().translation() != replay.p_W_m(k)) {
      out.mismatched_period = static_cast<int>(k);
    }
    if (tasks) tasks->step(static_cast<double>(k) * T);
    command = replay.rotor_cmd_radps(k);
    for (int i = 0; i < steps; ++i) {
      rotors.step(command, dt);
      rotors.apply(robot);
      if (sim::ServoSet* servos = plant.servos()) servos->apply(robot, dt);
      if (sim::GripperDrive* gripper = plant.gripper()) gripper->apply(robot, dt);
      plant.world().step(dt);
      if (sim::GraspMonitor* monitor = plant.monitor(); monitor && i == steps - 1) {
        monitor->update(dt);
      }
    }
  }
  out.cpu_s = process_cpu_s() - cpu0;
  return out;
}

// `overrides`: --set entries, e.g. metrics.physical_wrench=false (the *_no_split variants: the
// loop without the physical wrench split, an opt-in measurement that the shipped scenarios turn
// on).
void BM_ClosedLoop(benchmark::State& state, const std::string& scenario_path,
                   const std::vector<std::string>& overrides) {
  const experiment::Scenario scenario = experiment::load_scenario(
      fs::path(AEROWRENCH_SOURCE_DIR) / "experiments" / scenario_path, overrides);
  double closed_s = 0.0, raw_s = 0.0, rtf_sum = 0.0, overhead_sum = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const Closed closed = run_closed(scenario);
    if (closed.status != "ok") {
      state.SkipWithError(("closed loop not ok: " + closed.status).c_str());
      break;
    }
    const Raw raw = run_raw(scenario, closed.replay);
    if (raw.mismatched_period >= 0) {
      state.SkipWithError(("the raw steps left the closed loop's states at period " +
                           std::to_string(raw.mismatched_period))
                              .c_str());
      break;
    }
    closed_s += closed.cpu_s;
    raw_s += raw.cpu_s;
    steps += closed.steps;
    rtf_sum += closed.rtf;
    overhead_sum += closed.cpu_s / raw.cpu_s - 1.0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["closed_per_step"] = closed_s / static_cast<double>(steps);
  state.counters["raw_per_step"] = raw_s / static_cast<double>(steps);
  state.counters["overhead"] = overhead_sum / n;
  state.counters["rtf"] = rtf_sum / n;
}

}  // namespace

const std::vector<std::string> kAsShipped{};
const std::vector<std::string> kNoSplit{"metrics.physical_wrench=false"};

BENCHMARK_CAPTURE(BM_ClosedLoop, case_b, std::string("paper/case_b_pendulum.yaml"), kAsShipped)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ClosedLoop, case_b_no_split, std::string("paper/case_b_pendulum.yaml"),
                  kNoSplit)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ClosedLoop, arm_swing, std::string("manipulation/arm_swing.yaml"), kAsShipped)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ClosedLoop, arm_swing_no_split, std::string("manipulation/arm_swing.yaml"),
                  kNoSplit)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ClosedLoop, pick_and_place, std::string("manipulation/pick_and_place.yaml"),
                  kAsShipped)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
