#include "experiment/scenario.hpp"

#include <gtest/gtest.h>

#include <string>

#include "experiment/yaml_reader.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kSource(AEROWRENCH_SOURCE_DIR);
// A scenario file in experiments/, so that its relative paths resolve as in a real one.
const std::filesystem::path kFile = kSource / "experiments" / "paper" / "inline.yaml";

const std::string kMinimal = R"(name: minimal
robot:
  urdf: ../../urdf/pelican.urdf
trajectory:
  segments:
    - {type: hover, duration_s: 2.0, label: hold}
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(text, kFile, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, MinimalFileGetsThePaperDefaults) {
  const Scenario s = parse_scenario(kMinimal, kFile);
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.sim.urdf_path, kSource / "experiments/paper/../../urdf/pelican.urdf");
  EXPECT_EQ(s.sim.vehicle_path, kSource / "experiments/paper/../../urdf/pelican.yaml");
  EXPECT_DOUBLE_EQ(s.sim.controller.nominal.mass_kg, 1.2);
  EXPECT_DOUBLE_EQ(s.sim.controller.controller.position.stiffness_N_per_m.z(), 100.0);
  EXPECT_DOUBLE_EQ(s.sim.controller.estimator.natural_frequency_radps[3], 7.0);
  EXPECT_DOUBLE_EQ(s.sim.controller.period_s, 0.01);
  EXPECT_DOUBLE_EQ(s.sim.physics_dt_s, 0.001);
  EXPECT_TRUE(s.sim.controller.controller.compensate_estimated_wrench);
  EXPECT_DOUBLE_EQ(s.trajectory.duration_s(), 2.0);
  EXPECT_EQ(s.sha256.size(), 64u);
}

TEST(Scenario, ShippedPaperScenariosParseAndTheirGainsAreStable) {
  for (const char* name : {"case_a_circle", "case_b_pendulum", "case_c_fan"}) {
    const Scenario s =
        load_scenario(kSource / "experiments" / "paper" / (name + std::string(".yaml")));
    EXPECT_EQ(s.name, name);
    EXPECT_TRUE(control::check_gain_stability(gain_check_input(s)).stable) << name;
  }
}

TEST(Scenario, UnknownKeyNamesFileLineAndTheNearestKey) {
  const std::string e = error_of(kMinimal + "mismatch:\n  added_mas_kg: 0.1\n");
  EXPECT_NE(e.find("inline.yaml:8:3"), std::string::npos) << e;
  EXPECT_NE(e.find("mismatch.added_mas_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'added_mass_kg'"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeNamesTheKeyAndWhatWasExpected) {
  const std::string e = error_of(kMinimal + "estimator:\n  damping_ratio: fast\n");
  EXPECT_NE(e.find("estimator.damping_ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number, found 'fast'"), std::string::npos) << e;
}

TEST(Scenario, OutOfRangeValueNamesFieldValueAndRange) {
  const std::string e = error_of(kMinimal + "nominal:\n  mass_kg: -1\n");
  EXPECT_NE(e.find("nominal.mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("-1"), std::string::npos) << e;
}

TEST(Scenario, AFileNameTooLongForTheSystemIsBadInput) {
  // 300 characters: more than a file name may have (255), so no corpus file can hold it.
  const std::filesystem::path file = kSource / (std::string(300, 'a') + ".yaml");
  std::string e;
  try {
    load_scenario(file);
  } catch (const ScenarioError& error) {
    e = error.what();
  }
  EXPECT_NE(e.find(": cannot open the scenario file: it cannot be read: File name too long"),
            std::string::npos)
      << e;
}

TEST(Scenario, AScenarioOverOneMebibyteIsRefusedBeforeParsing) {
  // A comment keeps the text valid YAML: only its size is wrong.
  const std::string text = kMinimal + "# " + std::string(std::size_t{1} << 20, 'x') + "\n";
  const std::string e = error_of(text);
  EXPECT_NE(e.find("inline.yaml: the scenario is " + std::to_string(text.size()) +
                   " bytes: more than the 1048576 bytes (1 MiB) a scenario file may have"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of(kMinimal + "# " + std::string(1000, 'x') + "\n"), "");
}

TEST(Scenario, MissingUrdfFileIsNamed) {
  std::string text = kMinimal;
  text.replace(text.find("pelican.urdf"), 12, "nowhere.urdf");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("robot.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.urdf' does not exist"), std::string::npos) << e;
}

TEST(Scenario, UnknownDisturbanceAndSegmentTypesSuggestTheNearest) {
  EXPECT_NE(error_of(kMinimal + "disturbances:\n  - {type: fna}\n").find("did you mean 'fan'"),
            std::string::npos);
  std::string text = kMinimal;
  text.replace(text.find("type: hover"), 11, "type: hovr");
  EXPECT_NE(error_of(text).find("did you mean 'hover'"), std::string::npos) << error_of(text);
}

TEST(Scenario, MetricsWindowMustNameASegment) {
  const std::string e = error_of(kMinimal + "metrics:\n  from_segment: hodl\n");
  EXPECT_NE(e.find("no trajectory segment is labelled 'hodl'; did you mean 'hold'"),
            std::string::npos)
      << e;
}

TEST(Scenario, SetOverridesChangeValuesAndTheDigest) {
  const Scenario base = parse_scenario(kMinimal, kFile);
  const Scenario changed = parse_scenario(kMinimal, kFile, {"estimator.natural_frequency_radps=3"});
  EXPECT_DOUBLE_EQ(changed.sim.controller.estimator.natural_frequency_radps[0], 3.0);
  EXPECT_NE(base.sha256, changed.sha256);
  EXPECT_EQ(base.sha256, parse_scenario(kMinimal, kFile).sha256);
  // An override of an unknown key is caught like a typo in the file.
  EXPECT_NE(error_of(kMinimal, {"estimator.omega=3"}).find("unknown key"), std::string::npos);
}

TEST(Scenario, PaperAttitudePresetIsRefusedByTheGainCheck) {
  const Scenario s = parse_scenario(kMinimal + "controller:\n  attitude_preset: paper\n", kFile);
  EXPECT_FALSE(control::check_gain_stability(gain_check_input(s)).stable);
}

TEST(Scenario, ControlPeriodMustBeAMultipleOfThePhysicsStep) {
  const std::string e = error_of(kMinimal + "runtime:\n  control_period_s: 0.0105\n");
  EXPECT_NE(e.find("integer multiple"), std::string::npos) << e;
}

TEST(Scenario, SeedTakesTheWholeUnsignedRangeAndRejectsNegatives) {
  EXPECT_EQ(parse_scenario(kMinimal + "seed: 18446744073709551615\n", kFile).seed,
            18446744073709551615ull);
  EXPECT_NE(error_of(kMinimal + "seed: -1\n").find("expected an integer in [0, 2^64)"),
            std::string::npos);
}

TEST(Scenario, HoldWindowMustFitItsSegment) {
  const std::string e = error_of(kMinimal + "metrics:\n  hold_segment: hold\n  hold_skip_s: 5\n");
  EXPECT_NE(e.find("metrics.hold_skip_s"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a value in [0, 2"), std::string::npos) << e;
  EXPECT_NE(error_of(kMinimal + "metrics:\n  hold_skip_s: 1\n").find("only meaningful with"),
            std::string::npos);
}

}  // namespace
}  // namespace aerowrench::experiment
