// What the closed loop costs per physics step against the raw step of the same model, side by
// side in one process (issue 21 targets: the closed loop ≤ 10 % CPU over the raw step for case B
// and arm_swing; arm_swing ≥ 160× real time on one core, pick_and_place ≥ 150×).
//
// Each iteration runs, one after the other:
//   - closed: experiment::ScenarioRun of the scenario as `aerowrench run` flies it, without log
//     files: CoSimulation::run (sensors, tasks, failure checks, the controller stack and its
//     hand-off, ground truth, physical wrench split, energy balance, the rows) and finish()
//     (metrics and summary). CPU time of the process (all threads);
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
// 2026-12-24, build/release, taskset -c 1, load 1.9 (other work on the 2 cores), medians of 5:
//   case_b          closed 2.96 µs, raw 2.15 µs per step: overhead 38 %, rtf 341
//   arm_swing       closed 6.00 µs, raw 4.93 µs:          overhead 22 %, rtf 168 (target 160)
//   pick_and_place  closed 6.63 µs, raw 5.43 µs:          overhead 22 %, rtf 152 (target 150)
// 2026-12-24, the same, load 0.6, medians of 5, with the *_no_split variants (the loop without
// metrics.physical_wrench, which the shipped scenarios turn on):
//   case_b 2.76 vs 2.03 µs: +36 %, rtf 365;   case_b_no_split 2.49 vs 2.03: +23 %, rtf 405
//   arm_swing 5.83 vs 4.80: +22 %, rtf 173;    arm_swing_no_split 5.36 vs 4.79: +12 %, rtf 188
//   pick_and_place 6.47 vs 5.31: +22 %, rtf 156
// The 10 % target is not met. Before this cuts (the first run of this bench, load 4, no
// taskset) case B was at +67 %, arm_swing +41 %, pick_and_place +32 %. In instructions (callgrind,
// `aerowrench run` of case B, log off, inline controller; load-independent) the loop went from
// 1366 to 1224 M against the raw step's 907 M (World::step, RotorSet::step and apply): +51 % ->
// +35 %. What is left per step on case B (M instructions per run): the physical wrench split 119
// (metrics.physical_wrench: the body motions 61, the contact loads), the state in the paper's
// frames 57 (Euler angles, Q⁻¹ω), the ground truth 25, the base state 22; per period the
// observation, the checks and the row's state half 40 (begin_period), the controller and its
// hand-off 32, the row's completion 13.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <optional>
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

struct Closed {
  double cpu_s = 0.0;
  double rtf = 0.0;
  long steps = 0;
  std::string status;
  std::vector<runtime::LogRow> rows;
};

Closed run_closed(const experiment::Scenario& scenario) {
  Closed out;
  const double cpu0 = process_cpu_s();
  experiment::ScenarioRun run(scenario, experiment::RunOptions{});
  const double build_cpu_s = process_cpu_s() - cpu0;
  const auto wall0 = std::chrono::steady_clock::now();
  const runtime::RunStatus status =
      run.co_simulation().run(run.duration_s(), run.reference(), run.sink());
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const experiment::RunOutcome outcome = run.finish(status, wall_s);
  out.cpu_s = process_cpu_s() - cpu0 - build_cpu_s;
  out.rtf = status.sim_time_s / wall_s;
  const runtime::CoSimulationConfig& cfg = run.scenario().sim;
  out.steps = status.periods * std::lround(cfg.controller.period_s / cfg.physics_dt_s);
  out.status = outcome.status.status;
  out.rows = run.rows();
  return out;
}

struct Raw {
  double cpu_s = 0.0;
  int mismatched_period = -1;  // the first period whose base position differs from the log
};

// The closed loop's physics (co_simulation.cpp physics_period) without the loop around it.
Raw run_raw(const experiment::Scenario& input, const std::vector<runtime::LogRow>& rows) {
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
  rotors.reset(rows.front().rotor_applied_radps);
  Raw out;
  const double cpu0 = process_cpu_s();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (out.mismatched_period < 0 && robot.base_pose_W().translation() != rows[k].p_W_m) {
      out.mismatched_period = static_cast<int>(k);
    }
    if (tasks) tasks->step(static_cast<double>(k) * T);
    const Eigen::VectorXd& command = rows[k].rotor_cmd_radps;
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
    const Raw raw = run_raw(scenario, closed.rows);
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
