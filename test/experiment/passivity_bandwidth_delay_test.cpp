// experiments/sweeps/passivity_bandwidth_delay.yaml, two of its points cut to 6 s: a compute
// delay makes the sampled loop add energy (the residual ratio of summary.json grows with it), and
// the summary's residual energy is the change of the logged storages that the logged port powers
// and dissipations do not explain, recomputed from log.csv.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "experiment/sweep.hpp"
#include "support/log_columns.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kSweep = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" /
                                     "sweeps" / "passivity_bandwidth_delay.yaml";

// The scenario of the sweep's run with these settings, cut to 6 s and writing its log.
Scenario point(const Sweep& sweep, const std::vector<std::string>& settings) {
  for (const SweepRun& run : sweep.runs) {
    const std::vector<std::string> o = sweep.overrides(run);
    if (!std::all_of(settings.begin(), settings.end(), [&](const std::string& s) {
          return std::find(o.begin(), o.end(), s) != o.end();
        })) {
      continue;
    }
    std::vector<std::string> overrides = sweep.fixed_overrides;
    overrides.insert(overrides.end(), o.begin(), o.end());
    overrides.push_back("duration_s=6");
    overrides.push_back("log.csv=true");
    return load_scenario(sweep.base, overrides);
  }
  throw std::runtime_error("no run of the sweep has these settings");
}

TEST(PassivityBandwidthDelay, DelayRaisesTheResidualAndTheSummaryMatchesTheLog) {
  const Sweep sweep = load_sweep(kSweep);
  std::vector<double> ratios;
  for (const std::string periods : {"0", "2"}) {
    const std::string delay = "runtime.delay_periods=" + periods;
    SCOPED_TRACE(delay);
    const auto out = test_support::fresh_dir("passivity_bandwidth_delay", "delay_" + periods);
    RunOptions options;
    options.out_dir = out;
    options.compensation = true;
    const RunOutcome outcome =
        run_scenario(point(sweep, {"estimator.natural_frequency_radps=7", delay}), options);
    ASSERT_EQ(outcome.status.status, "ok") << outcome.status.reason;
    ratios.push_back(outcome.summary["passivity_residual_ratio"].get<double>());

    // ΔS − Σ ½T[(P − D)_{k−1} + (P − D)_k] over the window, from the storage, port and
    // dissipation columns (not the residual's).
    auto log = test_support::read_log_columns(out / "log.csv");
    const std::vector<double>& t = log["t_s"];
    const double T = t[1] - t[0];
    const auto supplied = [&](std::size_t k) {
      return log["port_power_translational_W"][k] + log["port_power_rotational_W"][k] -
             log["dissipation_translational_W"][k] - log["dissipation_rotational_W"][k];
    };
    const auto storage = [&](std::size_t k) {
      return log["storage_translational_J"][k] + log["storage_rotational_J"][k];
    };
    const double begin = outcome.metrics_begin_s, end = outcome.metrics_end_s;
    double unexplained = 0.0, dissipated = 0.0;
    for (std::size_t k = 1; k < t.size(); ++k) {
      if (!in_window(t[k - 1], begin, end) || !in_window(t[k], begin, end)) continue;
      unexplained += storage(k) - storage(k - 1) - 0.5 * T * (supplied(k - 1) + supplied(k));
      dissipated +=
          0.5 * T *
          (log["dissipation_translational_W"][k - 1] + log["dissipation_rotational_W"][k - 1] +
           log["dissipation_translational_W"][k] + log["dissipation_rotational_W"][k]);
    }
    EXPECT_NEAR(outcome.summary["passivity_residual_energy_J"].get<double>(), unexplained,
                1e-9 * dissipated);
    EXPECT_NEAR(outcome.summary["passivity_dissipated_energy_J"].get<double>(), dissipated,
                1e-12 * dissipated);
    std::filesystem::remove_all(out);
  }
  // The sampled loop adds energy (ratio > 0), and more of it with two periods of compute delay.
  EXPECT_GT(ratios[0], 0.0);
  EXPECT_GT(ratios[1], 1.5 * ratios[0]);
}

}  // namespace
}  // namespace aerowrench::experiment
