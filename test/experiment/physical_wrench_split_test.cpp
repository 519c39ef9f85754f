// The physical wrench on the base by source (runtime/physical_wrench.hpp), on shipped scenarios:
// the five sources add up to the unknown wrench (the base's momentum balance in Bullet, with the
// moving links' reaction measured from their own momentum and the contact loads from the
// manifolds; an attached object counted with the links), each source shows up where the scenario
// puts it, the pendulum's reaction at hover is its weight, and turning the split on changes nothing
// else in the log.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "support/log_columns.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kExperiments =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments";
const std::array<std::string, 5> kSources = {"joints", "aero", "contacts", "actuator", "mismatch"};

using Columns = std::map<std::string, std::vector<double>>;

// Flies `scenario` with the split on (unless an override turns it off) and reads its log.
Columns fly(const std::filesystem::path& scenario, const std::string& name,
            const std::vector<std::string>& overrides) {
  const auto out = test_support::fresh_dir("physical_wrench_split", name);
  RunOptions options;
  options.out_dir = out;
  std::vector<std::string> with_split = overrides;
  with_split.insert(with_split.begin(), "metrics.physical_wrench=true");
  const RunOutcome outcome = run_scenario(load_scenario(scenario, with_split), options);
  EXPECT_EQ(outcome.status.status, "ok") << outcome.status.reason;
  return test_support::read_log_columns(out / "log.csv");
}

Eigen::Vector3d vec(const Columns& log, const std::string& stem, const std::string& unit,
                    std::size_t row) {
  return {log.at(stem + "_x_W_" + unit)[row], log.at(stem + "_y_W_" + unit)[row],
          log.at(stem + "_z_W_" + unit)[row]};
}

struct Balance {
  double truth_rms = 0.0;  // rms ‖truth‖
  double max_error = 0.0;  // max ‖truth − Σ sources‖
  double rms_error = 0.0;
};

Balance balance(const Columns& log, const std::string& quantity, const std::string& unit) {
  Balance b;
  const std::size_t n = log.at("t_s").size();
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const std::string& s : kSources) sum += vec(log, quantity + "_" + s, unit, k);
    const Eigen::Vector3d truth = vec(log, quantity + "_true", unit, k);
    const double error = (truth - sum).norm();
    b.truth_rms += truth.squaredNorm();
    b.rms_error += error * error;
    b.max_error = std::max(b.max_error, error);
  }
  b.truth_rms = std::sqrt(b.truth_rms / static_cast<double>(n));
  b.rms_error = std::sqrt(b.rms_error / static_cast<double>(n));
  return b;
}

double source_rms(const Columns& log, const std::string& stem, const std::string& unit) {
  double sum = 0.0;
  const std::size_t n = log.at("t_s").size();
  for (std::size_t k = 0; k < n; ++k) sum += vec(log, stem, unit, k).squaredNorm();
  return std::sqrt(sum / static_cast<double>(n));
}

// Tolerances: every period within 5 % of the run's rms unknown wrench and the rms within 0.2 %.
// Measured: arm_swing's median period closes to 4e-6 N; the worst is arm_swing at 3.91 s (0.047 N
// of 4.6 N rms, 0.0068 N m of 0.23 N m), when a joint stops within a step — the semi-implicit step
// evaluates the links' momentum at the step's start, an O(dt) difference under such jolts.
void expect_sources_add_up(const Columns& log) {
  for (const auto& [quantity, unit] : {std::pair{"f", "N"}, std::pair{"tau", "Nm"}}) {
    SCOPED_TRACE(quantity);
    const Balance b = balance(log, quantity, unit);
    ASSERT_GT(b.truth_rms, 0.0);
    EXPECT_LT(b.max_error, 0.05 * b.truth_rms);
    EXPECT_LT(b.rms_error, 0.002 * b.truth_rms);
  }
}

TEST(PhysicalWrenchSplit, SourcesAddUpToTheUnknownWrenchOnCaseB) {
  const Columns log = fly(kExperiments / "paper/case_b_pendulum.yaml", "case_b", {});
  expect_sources_add_up(log);
  // The pendulum is the only moving link; nothing touches the base, nothing blows.
  EXPECT_GT(source_rms(log, "f_joints", "N"), 1.0);
  EXPECT_EQ(source_rms(log, "f_aero", "N"), 0.0);
  EXPECT_EQ(source_rms(log, "f_contacts", "N"), 0.0);
  // Hanging still at the end of the settle hover (t in [3.5 s, 4 s] after a 2 s reach): the
  // reaction is the pendulum's weight, 0.15 kg (gimbal 0.001 + link 0.149) × g, pulling down.
  const double weight_N = 0.150 * 9.80665;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int rows = 0;
  for (std::size_t k = 0; k < log.at("t_s").size(); ++k) {
    if (log.at("t_s")[k] < 3.5 || log.at("t_s")[k] > 4.0) continue;
    mean += vec(log, "f_joints", "N", k);
    ++rows;
  }
  ASSERT_GT(rows, 40);
  mean /= rows;
  EXPECT_NEAR(mean.z(), -weight_N, 0.02 * weight_N);
  EXPECT_LT(mean.head<2>().norm(), 0.05 * weight_N);
}

TEST(PhysicalWrenchSplit, SourcesAddUpToTheUnknownWrenchOnArmSwing) {
  const Columns log = fly(kExperiments / "manipulation/arm_swing.yaml", "arm_swing", {});
  expect_sources_add_up(log);
  EXPECT_GT(source_rms(log, "f_joints", "N"), 1.0);
}

// The grasped box hangs from the fingers by friction: its weight reaches the base through the
// arm only if the contact loads on the fingers (normal and friction) are counted.
TEST(PhysicalWrenchSplit, SourcesAddUpToTheUnknownWrenchOnPickAndPlace) {
  const Columns log = fly(kExperiments / "manipulation/pick_and_place.yaml", "pick", {});
  expect_sources_add_up(log);
}

// The latched box (grasp.attach) moves with the links while attached: its weight and its contacts
// with the table reach the base through them, the attachment's constraint load is internal.
TEST(PhysicalWrenchSplit, SourcesAddUpToTheUnknownWrenchWithAnAttachedPayload) {
  const Columns log = fly(kExperiments / "manipulation/payload_drop.yaml", "payload_drop", {});
  expect_sources_add_up(log);
}

// Case C: the fan's jet is the aero source; a rigid vehicle has no moving links. Its force
// balance is exact to rounding (one body: the momentum change is the applied impulse).
TEST(PhysicalWrenchSplit, TheFanIsTheAeroSourceAndARigidBodyBalancesExactly) {
  const Columns log = fly(kExperiments / "paper/case_c_fan.yaml", "case_c", {});
  EXPECT_GT(source_rms(log, "f_aero", "N"), 0.3);
  EXPECT_EQ(source_rms(log, "f_joints", "N"), 0.0);
  EXPECT_LT(balance(log, "f", "N").max_error, 1e-9);
  EXPECT_LT(balance(log, "tau", "Nm").max_error, 1e-4 * balance(log, "tau", "Nm").truth_rms);
}

// The split only reads the simulation: every other column is bit-identical with it off.
TEST(PhysicalWrenchSplit, TurningItOnChangesNothingElse) {
  const std::filesystem::path scenario = kExperiments / "manipulation/pick_and_place.yaml";
  const Columns on = fly(scenario, "on", {"duration_s=8"});
  const Columns off = fly(scenario, "off", {"duration_s=8", "metrics.physical_wrench=false"});
  ASSERT_EQ(on.size(), off.size() + 2 * 3 * kSources.size());
  for (const auto& [name, values] : off) {
    ASSERT_TRUE(on.count(name)) << name;
    for (std::size_t k = 0; k < values.size(); ++k) {
      ASSERT_TRUE(on.at(name)[k] == values[k] ||
                  (std::isnan(on.at(name)[k]) && std::isnan(values[k])))
          << name << " row " << k;
    }
  }
}

}  // namespace
}  // namespace aerowrench::experiment
