// The binary log (log.format: binary, runtime/binary_log_writer.hpp) and its conversion
// (experiment/log_conversion.hpp): converted, it is byte for byte the log.csv the same run
// writes with log.format: csv — with joints, a tool point and the physical wrench's columns
// (pick_and_place) and without (case B) — and a crashed run's .part converts its whole rows;
// files that are not binary logs are refused, naming the file.

#include "experiment/log_conversion.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kSource(AEROWRENCH_SOURCE_DIR);

void run(const fs::path& scenario, const fs::path& out, std::vector<std::string> overrides) {
  RunOptions options;
  options.out_dir = out;
  run_scenario(load_scenario(kSource / scenario, overrides), options);
}

void expect_same_log(const fs::path& scenario, const std::vector<std::string>& overrides,
                     const std::string& name) {
  const fs::path dir = test_support::fresh_dir("log_conversion", name);
  std::vector<std::string> binary = overrides;
  binary.push_back("log.format=binary");
  run(scenario, dir / "csv", overrides);
  run(scenario, dir / "bin", binary);
  ASSERT_TRUE(fs::exists(dir / "bin" / "log.bin"));
  EXPECT_FALSE(fs::exists(dir / "bin" / "log.csv"));
  const LogConversion c = convert_binary_log(dir / "bin" / "log.bin", dir / "bin" / "log.csv");
  EXPECT_EQ(c.trailing_bytes, 0u);
  const std::string expected = test_support::read_text(dir / "csv" / "log.csv");
  ASSERT_GT(expected.size(), 10000u);
  EXPECT_EQ(static_cast<long>(c.rows + 1), std::count(expected.begin(), expected.end(), '\n'));
  EXPECT_TRUE(test_support::read_text(dir / "bin" / "log.csv") == expected) << name;
  // The summary does not depend on the log's format but for the wall time.
  EXPECT_EQ(nlohmann::json::parse(test_support::read_text(dir / "csv" / "summary.json"))
                .at("mean_position_error_m"),
            nlohmann::json::parse(test_support::read_text(dir / "bin" / "summary.json"))
                .at("mean_position_error_m"));
}

TEST(LogConversion, ConvertedItIsTheCsvRunsLogByteForByte) {
  expect_same_log("experiments/paper/case_b_pendulum.yaml", {"duration_s=3"}, "case_b");
  expect_same_log("experiments/manipulation/pick_and_place.yaml",
                  {"duration_s=12", "metrics.physical_wrench=true"}, "pick");
}

TEST(LogConversion, ACrashedRunsPartFileGivesItsWholeRows) {
  const fs::path dir = test_support::fresh_dir("log_conversion", "part");
  run("experiments/paper/case_b_pendulum.yaml", dir, {"duration_s=1", "log.format=binary"});
  std::string bytes = test_support::read_text(dir / "log.bin");
  const fs::path cut = dir / "cut.bin.part";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 20);
  const LogConversion full = convert_binary_log(dir / "log.bin", dir / "full.csv");
  const LogConversion partial = convert_binary_log(cut, dir / "cut.csv");
  EXPECT_EQ(partial.rows, full.rows - 1);
  EXPECT_GT(partial.trailing_bytes, 0u);
  const std::string whole = test_support::read_text(dir / "full.csv");
  const std::string part = test_support::read_text(dir / "cut.csv");
  EXPECT_EQ(whole.substr(0, part.size()), part);  // the same rows, the last one left out
}

TEST(LogConversion, RefusesFilesThatAreNotBinaryLogs) {
  const fs::path dir = test_support::fresh_dir("log_conversion", "bad");
  const auto expect_refused = [&](const std::string& name, const std::string& bytes,
                                  const std::string& fragment) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    try {
      convert_binary_log(dir / name, dir / "out.csv");
      ADD_FAILURE() << name << ": accepted";
    } catch (const LogFileError& e) {
      EXPECT_NE(std::string(e.what()).find((dir / name).string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_refused("csv.bin", "t_s,p_x_W_m\n0,1\n", "expected the magic AWLOG001");
  expect_refused("short.bin", std::string("AWLOG001\x40\x00\x00\x00{\"col", 18),
                 "truncated header");
  expect_refused("nocolumns.bin", std::string("AWLOG001\x02\x00\x00\x00{}", 14), "header");
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
}

}  // namespace
}  // namespace aerowrench::experiment
