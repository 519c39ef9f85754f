// The cost of the pose log (poses.bin, docs/log-format.md): whole runs through
// experiment::run_scenario, the path `aerowrench run` takes, writing log.csv and summary.json to
// a scratch folder, with log.poses off and on; and one frame of the writer alone.
//
// BM_RunWithPoses args: scenario (0 pick_and_place: 14 bodies, 50 s; 1 case_b_pendulum: the
// pendulum, 30 s), poses (0 off, 1 on, at the control rate 100 Hz). Counters: rtf = simulated
// seconds per wall second; pose_bytes_per_s = size of poses.bin per simulated second.
// Alternated, medians:
//   taskset -c 1 build/release/bench/aerowrench_pose_log_bench --benchmark_repetitions=5
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <string>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "runtime/pose_log_writer.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aerowrench;

const std::array<const char*, 2> kScenarios = {"manipulation/pick_and_place",
                                               "paper/case_b_pendulum"};

void BM_RunWithPoses(benchmark::State& state) {
  const bool poses = state.range(1) != 0;
  const experiment::Scenario scenario = experiment::load_scenario(
      fs::path(AEROWRENCH_SOURCE_DIR) / "experiments" /
          (std::string(kScenarios.at(static_cast<std::size_t>(state.range(0)))) + ".yaml"),
      {std::string("log.poses=") + (poses ? "on" : "off")});
  experiment::RunOptions options;
  options.out_dir = fs::temp_directory_path() /
                    ("aerowrench_pose_log_bench_" + std::to_string(::getpid()) + "_" +
                     std::to_string(state.range(0)) + "_" + std::to_string(state.range(1)));
  double rtf_sum = 0.0, bytes_per_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const experiment::RunOutcome outcome = experiment::run_scenario(scenario, options);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (outcome.status.status != "ok") {
      state.SkipWithError(("run not ok: " + outcome.status.reason).c_str());
      break;
    }
    rtf_sum += outcome.status.sim_time_s / wall_s;
    const fs::path file = options.out_dir / "poses.bin";
    bytes_per_s = fs::exists(file)
                      ? static_cast<double>(fs::file_size(file)) / outcome.status.sim_time_s
                      : 0.0;
  }
  state.counters["rtf"] = rtf_sum / static_cast<double>(state.iterations());
  state.counters["pose_bytes_per_s"] = bytes_per_s;
  fs::remove_all(options.out_dir);
}
BENCHMARK(BM_RunWithPoses)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// One frame of 14 bodies (pick_and_place's) to the writer: conversion to float and fwrite.
void BM_WriteFrame(benchmark::State& state) {
  const fs::path path = fs::temp_directory_path() /
                        ("aerowrench_pose_frame_bench_" + std::to_string(::getpid()) + ".bin");
  runtime::PoseLogWriter writer(path, "{}", 14);
  std::vector<Eigen::Isometry3d> X_W(14, Eigen::Isometry3d::Identity());
  double t_s = 0.0;
  for (auto _ : state) {
    writer.write(t_s, X_W);
    t_s += 0.01;
  }
  writer.close();
  fs::remove(path);
}
BENCHMARK(BM_WriteFrame);

}  // namespace

BENCHMARK_MAIN();
