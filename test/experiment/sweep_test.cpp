#include "experiment/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>

#include "experiment/scenario.hpp"
#include "experiment/sha256.hpp"
#include "experiment/yaml_reader.hpp"
#include "sim/random.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kSweepFile =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "sweeps" / "test.yaml";

Sweep parse(const std::string& body, const std::vector<std::string>& extra = {}) {
  return parse_sweep("name: t\nbase: ../paper/case_b_pendulum.yaml\n" + body, kSweepFile, extra);
}

TEST(Sweep, AFileNameTooLongForTheSystemIsBadInput) {
  // 300 characters: more than a file name may have (255), so no corpus file can hold it.
  const std::filesystem::path file = kSweepFile.parent_path() / (std::string(300, 'b') + ".yaml");
  std::string e;
  try {
    load_sweep(file);
  } catch (const ScenarioError& error) {
    e = error.what();
  }
  EXPECT_NE(e.find(": cannot read the sweep file: it cannot be read: File name too long"),
            std::string::npos)
      << e;
}

std::string setting(const Sweep& sweep, const SweepRun& run, const std::string& key) {
  for (const auto& s : sweep.settings(run)) {
    if (s.key == key) return s.text;
  }
  return "<absent>";
}

TEST(Sweep, CartesianProductFirstAxisSlowestRepetitionsFastest) {
  const Sweep sweep = parse(
      "axes:\n"
      "  - {key: estimator.natural_frequency_radps, values: [1, 3, 7]}\n"
      "  - {key: mismatch.added_mass_kg, values: [0.0, 0.1]}\n"
      "compensation: [true, false]\n"
      "repetitions: {seeds: [4, 5]}\n");
  ASSERT_EQ(sweep.runs.size(), 3u * 2u * 2u * 2u);
  EXPECT_EQ(sweep.parameters(),
            (std::vector<std::string>{"estimator.natural_frequency_radps", "mismatch.added_mass_kg",
                                      "controller.compensation", "seed"}));
  const char* omegas[] = {"1", "3", "7"};
  const char* masses[] = {"0.0", "0.1"};
  const char* comps[] = {"true", "false"};
  const char* seeds[] = {"4", "5"};
  std::size_t i = 0;
  for (auto omega : omegas)
    for (auto mass : masses)
      for (auto comp : comps)
        for (auto seed : seeds) {
          const SweepRun& run = sweep.runs[i];
          EXPECT_EQ(run.index, i);
          EXPECT_EQ(setting(sweep, run, "estimator.natural_frequency_radps"), omega);
          EXPECT_EQ(setting(sweep, run, "mismatch.added_mass_kg"), mass);
          EXPECT_EQ(setting(sweep, run, "controller.compensation"), comp);
          EXPECT_EQ(setting(sweep, run, "seed"), seed);
          ++i;
        }
  EXPECT_EQ(
      sweep.overrides(sweep.runs[0]),
      (std::vector<std::string>{"estimator.natural_frequency_radps=1", "mismatch.added_mass_kg=0.0",
                                "controller.compensation=true", "seed=4"}));
}

TEST(Sweep, IdIsTheHashOfTheSortedSettingsAndIgnoresAxisOrder) {
  const Sweep a = parse("axes:\n  - {key: b.y, values: [1, 2]}\n  - {key: a.x, values: [3]}\n");
  const Sweep b = parse("axes:\n  - {key: a.x, values: [3]}\n  - {key: b.y, values: [1, 2]}\n");
  ASSERT_EQ(a.runs.size(), 2u);
  // Sorted lines "a.x=3\n" < "b.y=1\n".
  EXPECT_EQ(a.runs[0].id, sha256_hex("a.x=3\nb.y=1\n").substr(0, 12));
  EXPECT_EQ(a.runs[0].id, b.runs[0].id);
  EXPECT_EQ(a.runs[1].id, b.runs[1].id);
  EXPECT_NE(a.runs[0].id, a.runs[1].id);
  EXPECT_EQ(a.runs[0].id.size(), 12u);
  EXPECT_EQ(a.runs[0].id.find_first_not_of("0123456789abcdef"), std::string::npos);
  // The same file gives the same ids, and they do not depend on the other axes' values.
  const Sweep c = parse("axes:\n  - {key: b.y, values: [2, 9]}\n  - {key: a.x, values: [3]}\n");
  EXPECT_EQ(c.runs[0].id, a.runs[1].id);
}

// The run list is built with each value's id line made once and the lines joined in key order;
// run_id sorts whole lines. Keys that are prefixes of each other ("a", "a.b", "ab") and values
// that would sort before '=' (".", "-") are where the two orders could part.
TEST(Sweep, EveryRunsIdIsTheHashOfItsSortedSettings) {
  const Sweep sweep = parse(
      "axes:\n"
      "  - {key: ab, values: ['-1', '.5', x]}\n"
      "  - zipped:\n"
      "      - {key: a.b, values: ['!', 'a=b']}\n"
      "      - {key: a, values: [[1, 2], '']}\n"
      "compensation: [true, false]\n"
      "repetitions: {count: 2}\n");
  ASSERT_EQ(sweep.runs.size(), 3u * 2u * 2u * 2u);
  std::set<std::string> ids;
  for (const SweepRun& run : sweep.runs) {
    const std::vector<SweepSetting> settings = sweep.settings(run);
    ASSERT_EQ(settings.size(), 5u);
    std::vector<std::string> lines;
    for (const auto& s : settings) lines.push_back(s.key + "=" + s.text + "\n");
    std::sort(lines.begin(), lines.end());
    std::string canonical;
    for (const auto& line : lines) canonical += line;
    EXPECT_EQ(run.id, sha256_hex(canonical).substr(0, 12)) << canonical;
    EXPECT_EQ(run.id, run_id(settings));
    ids.insert(run.id);
  }
  EXPECT_EQ(ids.size(), sweep.runs.size());
  EXPECT_EQ(setting(sweep, sweep.runs[23], "ab"), "x");
  EXPECT_EQ(setting(sweep, sweep.runs[23], "a.b"), "a=b");
  EXPECT_EQ(setting(sweep, sweep.runs[23], "a"), "");
  EXPECT_EQ(setting(sweep, sweep.runs[23], "seed"), "2");
  EXPECT_EQ(setting(sweep, sweep.runs[2], "a"), "[1, 2]");
  EXPECT_EQ(setting(sweep, sweep.runs[2], "controller.compensation"), "false");
}

// A run's settings are decoded from its index, so a run of another sweep would get wrong ones.
TEST(Sweep, SettingsRefuseARunOfAnotherSweep) {
  const Sweep a = parse("axes:\n  - {key: k, values: [1, 2]}\n");
  const Sweep b = parse("axes:\n  - {key: k, values: [3, 4, 5]}\n");
  EXPECT_EQ(a.settings(a.runs[1])[0].text, "2");
  EXPECT_THROW(a.settings(b.runs[0]), std::invalid_argument);
  EXPECT_THROW(a.settings(b.runs[2]), std::invalid_argument);  // past a's last run
  EXPECT_THROW(a.overrides(SweepRun{1, a.runs[0].id}), std::invalid_argument);
}

TEST(Sweep, RangeIsInclusiveAndPrintedWithoutRoundingNoise) {
  const Sweep sweep = parse("axes:\n  - {key: k, range: {start: 0.1, stop: 0.5, step: 0.1}}\n");
  std::vector<std::string> values;
  for (const auto& run : sweep.runs) values.push_back(sweep.settings(run)[0].text);
  EXPECT_EQ(values, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5"}));
  const Sweep coarse = parse("axes:\n  - {key: k, range: {start: 0, stop: 1, step: 0.3}}\n");
  ASSERT_EQ(coarse.runs.size(), 4u);  // 0, 0.3, 0.6, 0.9 (1.2 > 1)
  EXPECT_EQ(coarse.settings(coarse.runs[3])[0].text, "0.9");
}

TEST(Sweep, ZippedAxesVaryTogether) {
  const Sweep sweep = parse(
      "axes:\n"
      "  - zipped:\n"
      "      - {key: a, values: [1, 2, 3]}\n"
      "      - {key: b, values: [x, y, z]}\n"
      "  - {key: c, values: [[1, 2, 3], [4, 5, 6]]}\n");
  ASSERT_EQ(sweep.runs.size(), 6u);
  EXPECT_EQ(setting(sweep, sweep.runs[2], "a"), "2");
  EXPECT_EQ(setting(sweep, sweep.runs[2], "b"), "y");
  EXPECT_EQ(setting(sweep, sweep.runs[2], "c"), "[1, 2, 3]");  // lists in flow style
  EXPECT_EQ(setting(sweep, sweep.runs[5], "c"), "[4, 5, 6]");
  EXPECT_THROW(parse("axes:\n  - zipped:\n      - {key: a, values: [1, 2]}\n"
                     "      - {key: b, values: [1]}\n"),
               ScenarioError);
}

TEST(Sweep, UniformSamplesComeFromTheAxisStreamOfTheSeed) {
  const Sweep sweep =
      parse("axes:\n  - {key: k, distribution: {uniform: [2, 5]}, samples: 50, seed: 9}\n");
  ASSERT_EQ(sweep.runs.size(), 50u);
  sim::Rng rng = sim::make_stream(9, "k");
  for (const auto& run : sweep.runs) {
    const double v = std::stod(sweep.settings(run)[0].text);
    EXPECT_GE(v, 2.0);
    EXPECT_LT(v, 5.0);
    EXPECT_EQ(v, 2.0 + 3.0 * rng.uniform());  // written with 17 digits: reads back exactly
  }
  const Sweep again =
      parse("axes:\n  - {key: k, distribution: {uniform: [2, 5]}, samples: 50, seed: 9}\n");
  const Sweep other =
      parse("axes:\n  - {key: k, distribution: {uniform: [2, 5]}, samples: 50, seed: 10}\n");
  EXPECT_EQ(sweep.settings(sweep.runs[7])[0].text, again.settings(again.runs[7])[0].text);
  EXPECT_NE(sweep.settings(sweep.runs[7])[0].text, other.settings(other.runs[7])[0].text);
}

TEST(Sweep, NormalSamplesHaveTheirMoments) {
  const Sweep sweep =
      parse("axes:\n  - {key: k, distribution: {normal: [1.5, 0.2]}, samples: 4000}\n");
  double sum = 0.0, squares = 0.0;
  for (const auto& run : sweep.runs) sum += std::stod(sweep.settings(run)[0].text);
  const double mean = sum / 4000.0;
  for (const auto& run : sweep.runs)
    squares += std::pow(std::stod(sweep.settings(run)[0].text) - mean, 2);
  // Standard error of the mean 0.2/sqrt(4000) = 0.0032; of the std about 0.0022.
  EXPECT_NEAR(mean, 1.5, 0.013);
  EXPECT_NEAR(std::sqrt(squares / 3999.0), 0.2, 0.009);
}

TEST(Sweep, ChoiceSamplesAreFromTheListAndZipWithSeeds) {
  // Repeated choices need another axis that tells the runs apart, here a zipped seed.
  const Sweep sweep = parse(
      "axes:\n"
      "  - zipped:\n"
      "      - {key: k, distribution: {choice: [a, b, c]}, samples: 300}\n"
      "      - {key: seed, range: {start: 1, stop: 300, step: 1}}\n");
  ASSERT_EQ(sweep.runs.size(), 300u);
  std::map<std::string, int> counts;
  for (const auto& run : sweep.runs) ++counts[setting(sweep, run, "k")];
  ASSERT_EQ(counts.size(), 3u);
  // 100 expected each; binomial sd sqrt(300 * 1/3 * 2/3) = 8.2, so 5 sd is 41.
  for (const auto& [value, count] : counts) EXPECT_NEAR(count, 100, 41) << value;
  EXPECT_THROW(parse("axes:\n  - {key: k, distribution: {choice: [a, b]}, samples: 3}\n"),
               ScenarioError);  // two runs with the same settings
}

TEST(Sweep, RepetitionsByCountAndFixedOverrides) {
  const Sweep sweep = parse(
      "set: {duration_s: 2, metrics.from_segment: reach}\n"
      "write_logs: false\n"
      "timeout_s: 30\n"
      "repetitions: {count: 3, first_seed: 10}\n",
      {"log.csv=true"});
  ASSERT_EQ(sweep.runs.size(), 3u);
  EXPECT_EQ(setting(sweep, sweep.runs[2], "seed"), "12");
  EXPECT_EQ(sweep.fixed_overrides,
            (std::vector<std::string>{"duration_s=2", "metrics.from_segment=reach", "log.csv=false",
                                      "log.csv=true"}));
  EXPECT_EQ(sweep.timeout_s, 30.0);
  EXPECT_EQ(sweep.base, kSweepFile.parent_path() / "../paper/case_b_pendulum.yaml");
  const Sweep plain = parse("repetitions: {count: 3, first_seed: 10}\n");
  EXPECT_NE(plain.sha256, parse("repetitions: {count: 3, first_seed: 10}\n", {"a=1"}).sha256);
}

TEST(Sweep, NoAxesIsOneRunOfTheBase) {
  const Sweep sweep = parse("");
  ASSERT_EQ(sweep.runs.size(), 1u);
  EXPECT_TRUE(sweep.settings(sweep.runs[0]).empty());
}

TEST(Sweep, BadInputNamesTheKey) {
  const auto message = [](const std::string& body) {
    try {
      parse(body);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("axes:\n  - {key: k, vaules: [1]}\n").find("did you mean 'values'"),
            std::string::npos);
  EXPECT_NE(message("axes:\n  - {key: k, values: [1], range: {start: 0, stop: 1, step: 1}}\n")
                .find("exactly one of values, range, distribution"),
            std::string::npos);
  EXPECT_NE(
      message("axes:\n  - {key: seed, values: [1]}\nrepetitions: {count: 2}\n").find("swept twice"),
      std::string::npos);
  EXPECT_NE(message("axes:\n  - {key: k, range: {start: 0, stop: 1, step: 0}}\n")
                .find("axes[0].range.step"),
            std::string::npos);
  EXPECT_NE(message("axes:\n  - {key: k, values: [1, 1]}\n").find("same parameters"),
            std::string::npos);
  EXPECT_NE(
      message("axes:\n  - {key: k, values: [1, 2, 1]}\n")
          .find("runs 0 and 2 have the same parameters (id " + sha256_hex("k=1\n").substr(0, 12)),
      std::string::npos);
  EXPECT_NE(message("axes:\n  - {key: k, distribution: {uniform: [0, 1]}}\n").find("samples"),
            std::string::npos);
  EXPECT_NE(message("compensation: [yes please]\n").find("compensation"), std::string::npos);
  EXPECT_THROW(parse_sweep("name: t\nbase: nowhere.yaml\n", kSweepFile), ScenarioError);
  EXPECT_THROW(parse_sweep("base: ../paper/case_b_pendulum.yaml\n", kSweepFile), ScenarioError);
}

TEST(Sweep, TestFaultAxisNeedsTheEnvironmentVariable) {
  ::unsetenv("AEROWRENCH_TEST_FAULTS");
  EXPECT_THROW(parse("axes:\n  - {key: debug.test_fault, values: [none, crash]}\n"), ScenarioError);
  ::setenv("AEROWRENCH_TEST_FAULTS", "1", 1);
  EXPECT_EQ(parse("axes:\n  - {key: debug.test_fault, values: [none, crash]}\n").runs.size(), 2u);
  ::unsetenv("AEROWRENCH_TEST_FAULTS");
}

TEST(Sweep, ShardsPartitionTheRunList) {
  const Sweep sweep = parse("axes:\n  - {key: k, range: {start: 0, stop: 9, step: 1}}\n");
  std::set<std::size_t> seen;
  for (std::size_t shard = 1; shard <= 3; ++shard) {
    for (const auto& run : shard_runs(sweep, shard, 3)) {
      EXPECT_EQ(run.index % 3, shard - 1);
      EXPECT_TRUE(seen.insert(run.index).second);
    }
  }
  EXPECT_EQ(seen.size(), 10u);
}

// Every run of every shipped sweep is a scenario that parses and passes the gain check, so that
// `aerowrench batch` on a shipped sweep never stops at bad input.
TEST(Sweep, EveryRunOfEveryShippedSweepParses) {
  const auto dir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "sweeps";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const Sweep sweep = load_sweep(entry.path());
    ASSERT_FALSE(sweep.runs.empty());
    for (const SweepRun& run : sweep.runs) {
      std::vector<std::string> overrides = sweep.fixed_overrides;
      for (const std::string& o : sweep.overrides(run)) overrides.push_back(o);
      try {
        const Scenario s = load_scenario(sweep.base, overrides);
        EXPECT_TRUE(s.allow_unstable_gains ||
                    control::check_gain_stability(gain_check_input(s)).stable)
            << "run " << run.index;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "run " << run.index << ": " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace aerowrench::experiment
