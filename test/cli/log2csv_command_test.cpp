// `aerowrench log2csv` through the real CLI: a run with log.format=binary, converted from its
// directory, gives the log.csv of the same run with log.format=csv, byte for byte; a file that is
// not a binary log is bad input (exit 2, naming the file).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_command.hpp"
#include "support/temp_files.hpp"

namespace {

const std::filesystem::path kSource(AEROWRENCH_SOURCE_DIR);

using aerowrench::test_support::exit_code_of;
using aerowrench::test_support::quoted;

TEST(Log2csvCommand, ConvertsARunDirectoryToTheCsvRunsLog) {
  const auto dir = aerowrench::test_support::fresh_dir("log2csv_command", "run");
  const std::string run = quoted(AEROWRENCH_BINARY) + " run " +
                          quoted(kSource / "experiments/paper/case_b_pendulum.yaml") +
                          " --set duration_s=2 --out ";
  std::string out;
  ASSERT_EQ(exit_code_of(run + quoted(dir / "csv"), out), 0) << out;
  ASSERT_EQ(exit_code_of(run + quoted(dir / "bin") + " --set log.format=binary", out), 0) << out;
  out.clear();
  ASSERT_EQ(exit_code_of(quoted(AEROWRENCH_BINARY) + " log2csv " + quoted(dir / "bin"), out), 0)
      << out;
  EXPECT_NE(out.find("200 rows"), std::string::npos) << out;
  EXPECT_TRUE(aerowrench::test_support::read_text(dir / "bin" / "log.csv") ==
              aerowrench::test_support::read_text(dir / "csv" / "log.csv"));
}

TEST(Log2csvCommand, AFileThatIsNotABinaryLogIsBadInput) {
  const auto dir = aerowrench::test_support::fresh_dir("log2csv_command", "bad");
  std::ofstream(dir / "log.bin") << "t_s\n0\n";
  std::string out;
  EXPECT_EQ(exit_code_of(quoted(AEROWRENCH_BINARY) + " log2csv " + quoted(dir / "log.bin") +
                             " --out " + quoted(dir / "x.csv"),
                         out),
            2);
  EXPECT_NE(out.find((dir / "log.bin").string()), std::string::npos) << out;
  EXPECT_NE(out.find("AWLOG001"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.csv"));
}

}  // namespace
