// Cost of parsing a sweep file and expanding its run list (the Cartesian product of its axes:
// each run's index and id), for sweeps of 10^3 to 10^6 runs on pick_and_place: two sampled
// axes of n samples each and three two-valued axes, 8 n^2 runs. A batch expands its sweep
// before its first run, on the same thread; a Slurm shard expands the whole sweep too.
// Target: 10^6 runs, the most a sweep may have, in under 2 s.
// Measured 2026-12-25 on 2 cores (medians of 3): 10^3, 10^5 and 10^6 runs in 0.60, 59 and
// 699 ms (1.6, 1.7 and 1.4 M runs/s).
// Run: build/<dir>/bench/aerowrench_sweep_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <string>

#include "experiment/sweep.hpp"

namespace {

using namespace aerowrench;

std::string sweep_text(int samples_per_axis) {
  const std::string n = std::to_string(samples_per_axis);
  return "name: expansion\n"
         "base: ../manipulation/pick_and_place.yaml\n"
         "write_logs: false\n"
         "axes:\n"
         "  - {key: 'objects[2].mass_kg', distribution: {uniform: [0.1, 0.3]}, samples: " +
         n +
         ", seed: 4}\n"
         "  - {key: 'tasks[4].position_m[2]', distribution: {uniform: [-0.273, -0.267]}, "
         "samples: " +
         n +
         ", seed: 6}\n"
         "  - {key: world.solver_iterations, values: [10, 20]}\n"
         "  - {key: runtime.physics_dt_s, values: [0.001, 0.0005]}\n"
         "  - {key: world.contact_solver, values: [project, bullet]}\n";
}

void BM_ExpandSweep(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const std::string text = sweep_text(samples);
  const std::string file = std::string(AEROWRENCH_SOURCE_DIR) + "/experiments/sweeps/bench.yaml";
  std::size_t runs = 0;
  for (auto _ : state) {
    const experiment::Sweep sweep = experiment::parse_sweep(text, file);
    runs = sweep.runs.size();
    benchmark::DoNotOptimize(sweep.runs.data());
  }
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_ExpandSweep)->Arg(11)->Arg(112)->Arg(353)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
