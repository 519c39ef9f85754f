// Tests of read_input_file: a file at the limit is read whole, one byte more is refused before
// it is read with its size and the limit in the message, and a stream without a size (a device)
// stops one byte past the limit; a missing file and a directory say what they are.

#include "sim/model/input_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/temp_files.hpp"

namespace aerowrench::sim {
namespace {

constexpr std::uintmax_t kLimitBytes = 1000;

std::filesystem::path write_bytes(const std::filesystem::path& dir, std::size_t count) {
  const std::filesystem::path file = dir / ("bytes_" + std::to_string(count));
  std::ofstream(file, std::ios::binary) << std::string(count, 'x');
  return file;
}

TEST(InputFile, AFileAtTheLimitIsReadWhole) {
  const auto dir = test_support::fresh_dir("input_file", "at_limit");
  const InputFile input = read_input_file(write_bytes(dir, kLimitBytes), kLimitBytes, "a test");
  EXPECT_EQ(input.error, "");
  EXPECT_EQ(input.text, std::string(kLimitBytes, 'x'));
}

TEST(InputFile, OneByteOverTheLimitIsRefusedWithBothSizes) {
  const auto dir = test_support::fresh_dir("input_file", "over_limit");
  const InputFile input =
      read_input_file(write_bytes(dir, kLimitBytes + 1), kLimitBytes, "a test file");
  EXPECT_EQ(input.text, "");
  EXPECT_EQ(input.error,
            "is 1001 bytes: more than the 1000 bytes (1000 bytes) a test file may have");
}

TEST(InputFile, TheLimitsAreStatedInMebibytes) {
  EXPECT_EQ(input_size_problem(kMaxYamlInputBytes + 1, kMaxYamlInputBytes, "a scenario file"),
            "is 1048577 bytes: more than the 1048576 bytes (1 MiB) a scenario file may have");
  EXPECT_EQ(input_size_problem(kMaxYamlInputBytes, kMaxYamlInputBytes, "a scenario file"), "");
}

TEST(InputFile, ADeviceWithoutEndStopsOneBytePastTheLimit) {
  const InputFile input = read_input_file("/dev/zero", kLimitBytes, "a test file");
  EXPECT_EQ(input.text, "");
  EXPECT_EQ(input.error, "gives more than the 1000 bytes (1000 bytes) a test file may have");
}

TEST(InputFile, AMissingFileAndADirectorySayWhatTheyAre) {
  const auto dir = test_support::fresh_dir("input_file", "missing");
  EXPECT_EQ(read_input_file(dir / "absent.yaml", kLimitBytes, "a test").error, "does not exist");
  EXPECT_EQ(read_input_file(dir, kLimitBytes, "a test").error, "is a directory, not a file");
  EXPECT_EQ(read_input_file(dir / std::string(300, 'a'), kLimitBytes, "a test").error,
            "cannot be read: File name too long");
}

TEST(InputFile, AnEmptyFileIsReadAsEmpty) {
  const auto dir = test_support::fresh_dir("input_file", "empty");
  const InputFile input = read_input_file(write_bytes(dir, 0), kLimitBytes, "a test");
  EXPECT_EQ(input.error, "");
  EXPECT_EQ(input.text, "");
}

}  // namespace
}  // namespace aerowrench::sim
