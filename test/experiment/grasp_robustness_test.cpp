// experiments/sweeps/grasp_robustness.yaml: pick_and_place under random box pose, mass, friction
// and approach height, flown at three contact-solver iteration counts, two physics steps and
// with both contact solvers. The sweep is checked to be what its header says (≥ 200 random
// trials, each in all 12 configurations, samples within their bounds); 24 of its runs, spread
// over the trials and all 12 configurations (every 101st), are flown here: each must end with
// every task ok and the box never more than the slip tolerance (1 cm) from where it sat in the
// gripper. The full sweep's figures are in the sweep file's header.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "experiment/sweep.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kSweep = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" /
                                     "sweeps" / "grasp_robustness.yaml";
constexpr std::size_t kFlown = 24;
constexpr std::size_t kStride = 101;  // coprime with the 12 configurations: all of them come up

const Sweep& sweep() {
  static const Sweep s = load_sweep(kSweep);
  return s;
}

TEST(GraspRobustness, TheSweepIsWhatItsHeaderSays) {
  const Sweep& s = sweep();
  ASSERT_GE(s.runs.size(), 2400u);
  std::set<std::string> trials;
  std::map<std::string, int> configurations;
  const std::map<std::string, std::pair<double, double>> bounds = {
      {"objects[2].position_m[0]", {0.095, 0.105}}, {"objects[2].position_m[1]", {-0.005, 0.005}},
      {"objects[2].rpy_rad[2]", {-0.1746, 0.1746}}, {"objects[2].mass_kg", {0.1, 0.3}},
      {"objects[2].friction", {0.5, 1.0}},          {"tasks[4].position_m[2]", {-0.273, -0.267}}};
  for (const SweepRun& run : s.runs) {
    std::string trial, configuration;
    for (const SweepSetting& setting : s.settings(run)) {
      const auto b = bounds.find(setting.key);
      if (b == bounds.end()) {
        configuration += setting.key + "=" + setting.text + " ";
        continue;
      }
      trial += setting.text + " ";
      const double v = std::stod(setting.text);
      EXPECT_GE(v, b->second.first) << setting.key;
      EXPECT_LE(v, b->second.second) << setting.key;
    }
    trials.insert(trial);
    ++configurations[configuration];
  }
  EXPECT_GE(trials.size(), 200u);
  EXPECT_EQ(configurations.size(), 12u);
  for (const auto& [configuration, count] : configurations) {
    EXPECT_EQ(count, static_cast<int>(trials.size())) << configuration;
  }
}

class GraspRobustnessRun : public ::testing::TestWithParam<std::size_t> {};

TEST_P(GraspRobustnessRun, TheBoxHoldsInTheGripper) {
  const SweepRun& run = sweep().runs.at(GetParam() * kStride);
  std::vector<std::string> overrides = sweep().fixed_overrides;
  for (const std::string& o : sweep().overrides(run)) overrides.push_back(o);
  std::string what;
  for (const std::string& o : overrides) what += o + " ";
  const Scenario scenario = load_scenario(sweep().base, overrides);
  const RunOutcome outcome = run_scenario(scenario, {});
  ASSERT_EQ(outcome.status.status, "ok") << what << outcome.status.reason;
  for (const runtime::TaskRecord& t : outcome.status.tasks) {
    EXPECT_EQ(t.status, runtime::TaskStatus::ok)
        << what << t.name << ": " << runtime::to_string(t.status) << " " << t.message;
  }
  EXPECT_TRUE(outcome.status.tasks_ok) << what;
  EXPECT_LE(outcome.status.max_grasp_drift_m, scenario.sim.sequencer.slip_tolerance_m) << what;
}

INSTANTIATE_TEST_SUITE_P(EveryHundredAndFirst, GraspRobustnessRun,
                         ::testing::Range<std::size_t>(0, kFlown));

}  // namespace
}  // namespace aerowrench::experiment
