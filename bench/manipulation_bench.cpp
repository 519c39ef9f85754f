// End-to-end speed of the manipulation experiments (experiments/manipulation/*.yaml) through
// experiment::run_scenario, the path `aerowrench run` takes: pick_and_place (50 s: grasp by
// friction, carry, place, then a hover with the box asleep on the second table), arm_swing and
// payload_drop. Issue 5's target: pick_and_place ≥ 100× real time on one core, contacts
// included. A run that fails or leaves a task not ok is reported as an error, not timed.
//
// Args: scenario (0 pick_and_place, 1 arm_swing, 2 payload_drop), solver iterations (0: the
// scenario's own), controller thread (0 inline, 1 hybrid hand-off; on one CPU both run inline).
// Counters: rtf = simulated seconds per wall second of the whole run_scenario (gain check, world
// and scene built, co-simulation, metrics); rtf_loop = the same for the co-simulation loop
// alone, the real_time_factor that `aerowrench run` prints and summary.json reports.
// Run on one core: taskset -c 1 build/release/bench/aerowrench_manipulation_bench
//   --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <string>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerowrench;

const std::array<const char*, 3> kScenarios = {"pick_and_place", "arm_swing", "payload_drop"};

void BM_Manipulation(benchmark::State& state) {
  experiment::Scenario scenario = experiment::load_scenario(
      fs::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "manipulation" /
      (std::string(kScenarios.at(static_cast<std::size_t>(state.range(0)))) + ".yaml"));
  if (state.range(1) > 0) scenario.sim.world.solver_iterations = static_cast<int>(state.range(1));
  scenario.sim.controller_thread = state.range(2) != 0;
  double rtf_sum = 0.0, rtf_loop_sum = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const experiment::RunOutcome outcome = experiment::run_scenario(scenario, {});
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (outcome.status.status != "ok" || !outcome.status.tasks_ok) {
      std::string why = "run not ok: status " + outcome.status.status + " " + outcome.status.reason;
      for (const runtime::TaskRecord& t : outcome.status.tasks) {
        if (t.status != runtime::TaskStatus::ok) {
          why += "; task " + t.name + " " + std::string(runtime::to_string(t.status)) + " " +
                 t.message;
          break;
        }
      }
      state.SkipWithError(why.c_str());
      break;
    }
    rtf_sum += outcome.status.sim_time_s / wall_s;
    rtf_loop_sum += outcome.status.sim_time_s / outcome.wall_time_s;
  }
  state.counters["rtf"] = rtf_sum / static_cast<double>(state.iterations());
  state.counters["rtf_loop"] = rtf_loop_sum / static_cast<double>(state.iterations());
}

BENCHMARK(BM_Manipulation)
    ->ArgNames({"scenario", "iterations", "thread"})
    ->Args({0, 0, 0})
    ->Args({0, 0, 1})
    ->Args({0, 20, 0})
    ->Args({1, 0, 0})
    ->Args({2, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
