// End-to-end speed of the paper's case study B (experiments/paper/case_b_pendulum.yaml: Pelican
// with an unmodelled pendulum, 1 kHz physics, 100 Hz control, ~38 s simulated) through
// experiment::run_scenario, the path `aerowrench run` takes — gain check, co-simulation, metrics.
//
// Variants (the issue 4 targets: ≥ 150× real time; the controller thread ≤ 10% over inline):
//   - mode: the controller inline (CoSimulationConfig::controller_thread = false) or on its own
//     thread with each hand-off (spin, futex, hybrid);
//   - delay: compute delay of 0 or 1 control periods (with 1 the hand-off leaves the critical
//     path: the controller works while the physics runs on);
//   - jobs: 1 run, or 2 runs at once on 2 threads (a batch, one job per core; with the controller
//     thread that is 4 threads on the 2 cores of the VM); each run is given its share of the
//     CPUs as `aerowrench batch` does (CoSimulationConfig::cpus), so hybrid runs inline there;
//   - log: with the log written (log.csv + summary.json to a temporary directory) or not.
//
// A run whose status is not ok is reported as an error, not timed.
// Counters: rtf = simulated seconds per wall second of one run (mean over the jobs), throughput =
// simulated seconds per wall second summed over the jobs.
// Figures: src/runtime/lockstep_worker.hpp. One CPU: prefix the command with taskset -c 1.
// Run: build/<dir>/bench/aerowrench_co_simulation_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "runtime/lockstep_worker.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerowrench;

enum Mode { kInline, kSpin, kFutex, kHybrid };

const experiment::Scenario& case_b() {
  static const experiment::Scenario scenario = experiment::load_scenario(
      fs::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "paper" / "case_b_pendulum.yaml");
  return scenario;
}

experiment::Scenario variant(Mode mode, int delay_periods) {
  experiment::Scenario s = case_b();
  s.sim.controller.delay_periods = delay_periods;
  s.sim.controller_thread = mode != kInline;
  if (mode == kSpin) s.sim.handoff = runtime::HandoffMode::kSpin;
  if (mode == kFutex) s.sim.handoff = runtime::HandoffMode::kFutex;
  if (mode == kHybrid) s.sim.handoff = runtime::HandoffMode::kHybrid;
  return s;
}

struct Timed {
  double sim_s = 0.0;
  double wall_s = 0.0;
  std::string status;  // "ok" or the failure kind (runner.hpp)
};

Timed run_once(const experiment::Scenario& scenario, const fs::path& out_dir) {
  experiment::RunOptions options;
  options.out_dir = out_dir;
  const auto start = std::chrono::steady_clock::now();
  const experiment::RunOutcome outcome = experiment::run_scenario(scenario, options);
  const auto stop = std::chrono::steady_clock::now();
  return {outcome.status.sim_time_s, std::chrono::duration<double>(stop - start).count(),
          outcome.status.status};
}

// Args: mode, delay periods, jobs, write log (0/1).
void BM_CaseB(benchmark::State& state) {
  const auto mode = static_cast<Mode>(state.range(0));
  const int delay = static_cast<int>(state.range(1));
  const int jobs = static_cast<int>(state.range(2));
  const bool log = state.range(3) != 0;
  experiment::Scenario scenario = variant(mode, delay);
  // Each run's share of the CPUs, as `aerowrench batch` gives it (batch.cpp).
  scenario.sim.cpus = std::max(1, runtime::cpus_of_this_process() / jobs);
  std::vector<fs::path> out_dirs(static_cast<std::size_t>(jobs));
  for (int j = 0; j < jobs; ++j) {
    if (log) {
      out_dirs[static_cast<std::size_t>(j)] =
          fs::temp_directory_path() / ("aerowrench_co_simulation_bench_" + std::to_string(j));
    }
  }
  double rtf_sum = 0.0, throughput_sum = 0.0, sim_s = 0.0;
  for (auto _ : state) {
    std::vector<Timed> timed(static_cast<std::size_t>(jobs));
    const auto start = std::chrono::steady_clock::now();
    if (jobs == 1) {
      timed[0] = run_once(scenario, out_dirs[0]);
    } else {
      std::vector<std::thread> threads;
      for (int j = 0; j < jobs; ++j) {
        threads.emplace_back([&, j] {
          timed[static_cast<std::size_t>(j)] =
              run_once(scenario, out_dirs[static_cast<std::size_t>(j)]);
        });
      }
      for (auto& t : threads) t.join();
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double total_sim_s = 0.0;
    for (const Timed& t : timed) {
      if (t.status != "ok") {
        state.SkipWithError(("run not ok: " + t.status).c_str());
        break;
      }
      rtf_sum += t.sim_s / t.wall_s / jobs;
      total_sim_s += t.sim_s;
    }
    throughput_sum += total_sim_s / wall_s;
    sim_s = timed[0].sim_s;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rtf"] = rtf_sum / n;
  state.counters["throughput"] = throughput_sum / n;
  state.counters["sim_s"] = sim_s;
  for (const fs::path& dir : out_dirs) {
    if (!dir.empty()) fs::remove_all(dir);
  }
}

void configurations(benchmark::internal::Benchmark* b) {
  b->ArgNames({"mode", "delay", "jobs", "log"});
  for (int jobs : {1, 2}) {
    for (int delay : {0, 1}) {
      for (int mode : {kInline, kSpin, kFutex, kHybrid}) b->Args({mode, delay, jobs, 0});
    }
  }
  for (int mode : {kInline, kHybrid}) b->Args({mode, 0, 1, 1});
}

BENCHMARK(BM_CaseB)->Apply(configurations)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
