#include "experiment/runner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

using test_support::read_text;

const std::filesystem::path kPaper =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "paper";

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("aerowrench_runner_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

RunOutcome run_b(const std::filesystem::path& out, std::vector<std::string> overrides = {}) {
  overrides.push_back("duration_s=8");
  RunOptions options;
  options.out_dir = out;
  return run_scenario(load_scenario(kPaper / "case_b_pendulum.yaml", overrides), options);
}

TEST(Runner, CaseBTwiceGivesByteIdenticalLogs) {
  const auto a = fresh_dir("b1"), b = fresh_dir("b2"), c = fresh_dir("b3");
  run_b(a);
  run_b(b);
  const std::string log = read_text(a / "log.csv");
  ASSERT_GT(log.size(), 100000u);  // 800 rows
  EXPECT_EQ(log, read_text(b / "log.csv"));
  // The sensors' noise follows the seed: another seed, another log.
  run_b(c, {"seed=2"});
  EXPECT_NE(log, read_text(c / "log.csv"));
}

TEST(Runner, SummaryHasTheDocumentedKeys) {
  const auto dir = fresh_dir("summary");
  const RunOutcome outcome = run_b(dir);
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "summary.json"));
  for (const char* key :
       {"status", "reason", "sim_time_s", "wall_time_s", "real_time_factor",
        "mean_position_error_m", "rms_position_error_m", "max_position_error_m",
        "mean_attitude_error_deg", "max_attitude_error_deg", "estimator_force_rms_error_N",
        "estimator_moment_rms_error_Nm", "estimator_fidelity_rel_rms", "saturation_fraction",
        "seed", "scenario_sha256", "version"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["seed"], 1);
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), outcome.status.sim_time_s);
  EXPECT_NEAR(j["sim_time_s"].get<double>(), 8.0, 0.011);
  EXPECT_FALSE(std::filesystem::exists(dir / "log.csv.part"));
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
}

TEST(Runner, AFailedRunKeepsACompleteLogAndSaysWhy) {
  // A 60 N downward push from t = 1 s: more than the rotors can lift; the vehicle hits the
  // ground while the reference is at 1 m.
  const auto dir = fresh_dir("crash");
  RunOptions options;
  options.out_dir = dir;
  const Scenario s = parse_scenario(read_text(kPaper / "case_a_circle.yaml") +
                                        "disturbances:\n  - {type: step, force_N: [0, 0, -60], "
                                        "start_s: 1.0}\n",
                                    kPaper / "crash.yaml");
  const RunOutcome outcome = run_scenario(s, options);
  EXPECT_EQ(outcome.status.status, "crashed");
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(j["status"], "crashed");
  EXPECT_NE(j["reason"].get<std::string>().find("hit the ground"), std::string::npos);
  // The log is complete (renamed from .part) and has one row per period flown.
  const std::string log = read_text(dir / "log.csv");
  const auto lines = std::count(log.begin(), log.end(), '\n');
  EXPECT_EQ(lines, 1 + outcome.status.periods);
  // The crash came before the metrics window (the circle): metrics are null, not made up.
  EXPECT_TRUE(j["mean_position_error_m"].is_null());
}

TEST(Runner, UnstableGainsAreRefusedBeforeFlying) {
  const auto dir = fresh_dir("unstable");
  RunOptions options;
  options.out_dir = dir;
  const Scenario s =
      load_scenario(kPaper / "case_a_circle.yaml", {"controller.attitude_preset=paper"});
  try {
    run_scenario(s, options);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("not stable"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "log.csv"));
}

}  // namespace
}  // namespace aerowrench::experiment
