// log.poses and log.pose_rate_hz: parsing, the refusals, and the file a run writes.
#include "experiment/pose_log.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "experiment/runner.hpp"
#include "experiment/yaml_reader.hpp"
#include "runtime/pose_log_writer.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kSource(AEROWRENCH_SOURCE_DIR);
const std::filesystem::path kFile = kSource / "experiments" / "paper" / "inline.yaml";

const std::string kHover = R"(name: hover
robot:
  urdf: ../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 0.4, label: hold}
)";

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    parse_scenario(kHover, kFile, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(PoseLog, DefaultsToAutoAtTheControlRate) {
  const Scenario s = parse_scenario(kHover, kFile);
  EXPECT_EQ(s.pose_log, "auto");
  EXPECT_DOUBLE_EQ(s.pose_rate_hz, 100.0);
  EXPECT_EQ(pose_log_every_periods(s), 1);
  EXPECT_EQ(pose_log_every_periods(parse_scenario(kHover, kFile, {"log.pose_rate_hz=25"})), 4);
}

TEST(PoseLog, RefusesAnUnknownModeAndARateThatDoesNotDivideTheControlRate) {
  EXPECT_NE(error_of({"log.poses=sometimes"})
                .find("key 'log.poses': 'sometimes': expected one of "
                      "auto, on, off"),
            std::string::npos);
  for (const char* rate : {"30", "0", "-5", "200"}) {
    const std::string e = error_of({std::string("log.pose_rate_hz=") + rate});
    EXPECT_NE(e.find("key 'log.pose_rate_hz'"), std::string::npos) << rate << ": " << e;
    EXPECT_NE(e.find("divided by a whole number"), std::string::npos) << rate << ": " << e;
  }
  EXPECT_EQ(error_of({"log.pose_rate_hz=50"}), "");
}

// Header and frame count of a run's poses.bin.
std::pair<nlohmann::json, std::size_t> read_poses(const std::filesystem::path& path) {
  const std::string bytes = test_support::read_text(path);
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 8, 4);
  nlohmann::json header = nlohmann::json::parse(bytes.substr(12, n));
  const std::size_t frame_bytes = header.at("frame_bytes").get<std::size_t>();
  EXPECT_EQ((bytes.size() - 12 - n) % frame_bytes, 0u);
  return {header, (bytes.size() - 12 - n) / frame_bytes};
}

TEST(PoseLog, AutoSkipsABareVehicleAndOnWritesEveryLinkAtTheRate) {
  const auto dir = test_support::fresh_dir("pose_log", "run");
  RunOptions options;
  options.out_dir = dir / "auto";
  run_scenario(parse_scenario(kHover, kFile), options);
  EXPECT_TRUE(std::filesystem::exists(dir / "auto" / "log.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "auto" / "poses.bin"));

  options.out_dir = dir / "on";
  run_scenario(parse_scenario(kHover, kFile, {"log.poses=on", "log.pose_rate_hz=25"}), options);
  const auto [header, frames] = read_poses(dir / "on" / "poses.bin");
  EXPECT_EQ(frames, 11u);  // t = 0, 0.04, …, 0.4 s
  EXPECT_DOUBLE_EQ(header.at("pose_rate_hz").get<double>(), 25.0);
  EXPECT_EQ(header.at("every_periods").get<int>(), 4);
  EXPECT_EQ(header.at("bodies").size(), 5u);  // base_link and the four rotor links
  EXPECT_EQ(header.at("bodies")[0].at("name"), "base_link");
  EXPECT_EQ(header.at("segments")[0].at("label"), "hold");
  EXPECT_FALSE(std::filesystem::exists(dir / "on" / "poses.bin.part"));
}

}  // namespace
}  // namespace aerowrench::experiment
