// Tests of experiment/paper_variant: the shipped variant becomes its `--set` overrides in the
// file's order and every one of them parses as an override of each case; a variant file without
// `set`, with an empty one or with a nested value is refused naming the file and key.

#include "experiment/paper_variant.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "experiment/scenario.hpp"
#include "experiment/yaml_reader.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kPaper =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "paper";

TEST(PaperVariant, TheShippedVariantIsItsOverridesInOrder) {
  const PaperVariant v = load_paper_variant(kPaper / "variants" / "realistic.yaml");
  EXPECT_EQ(v.name, "realistic");
  const std::vector<std::string> expected = {"sensors.motion_capture.latency_s=0.02",
                                             "sensors.motion_capture.jitter_s=0.005",
                                             "sensors.motion_capture.drop_rate=0.02"};
  EXPECT_EQ(v.overrides, expected);
  for (const char* scenario : {"case_a_circle", "case_b_pendulum", "case_c_fan"}) {
    const Scenario s = load_scenario(kPaper / (std::string(scenario) + ".yaml"), v.overrides);
    EXPECT_EQ(s.sensors.motion_capture.latency_s, 0.02) << scenario;
    EXPECT_EQ(s.sensors.motion_capture.jitter_s, 0.005) << scenario;
    EXPECT_EQ(s.sensors.motion_capture.drop_rate, 0.02) << scenario;
  }
}

std::string error_of(const std::string& text) {
  const auto dir = test_support::fresh_dir("paper_variant", std::to_string(text.size()));
  const auto file = dir / "variant.yaml";
  std::ofstream(file) << text;
  try {
    load_paper_variant(file);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(PaperVariant, BadFilesAreRefusedNamingTheKey) {
  EXPECT_NE(error_of("name: x\n").find("key 'set': is required but missing"), std::string::npos);
  EXPECT_NE(error_of("name: x\nset: {}\n").find("key 'set': expected a mapping"),
            std::string::npos);
  EXPECT_NE(error_of("name: x\nset:\n  a.b: {c: 1}\n").find("key 'set.a.b': expected a value"),
            std::string::npos)
      << error_of("name: x\nset:\n  a.b: {c: 1}\n");
  EXPECT_NE(error_of("set:\n  a: 1\n").find("name"), std::string::npos);
  EXPECT_NE(error_of("name: x\nset:\n  a: 1\nextra: 2\n").find("unknown key"), std::string::npos);
}

}  // namespace
}  // namespace aerowrench::experiment
