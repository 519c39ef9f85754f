// Keeps docs/scenario.md honest: its complete example must parse (so every key in it is a real
// key), the values it calls defaults must be the parser's defaults, every key of its tables must
// appear in the example, and every key of the example must be documented. And docs/log-format.md:
// a short run of that example must write no log column and no summary key it does not list.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/fault_types.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "experiment/yaml_reader.hpp"
#include "sim/aero/disturbance_fan_jet.hpp"
#include "sim/aero/disturbance_wind.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

using test_support::read_text;

const std::filesystem::path kSource(AEROWRENCH_SOURCE_DIR);
const std::filesystem::path kDoc = kSource / "docs" / "scenario.md";
// The example is parsed as if it were this file, so its relative paths resolve as in a real one.
const std::filesystem::path kExampleFile = kSource / "experiments" / "paper" / "doc_example.yaml";
const std::string kMarker = "<!-- scenario-docs-example";
// Keys of the example that are names chosen by the user, not parser keys.
const std::set<std::string> kUserNames{"arm_joint_1", "arm_joint_2"};

// The first ```yaml block after the marker.
std::string example_block(const std::string& doc) {
  const auto marker = doc.find(kMarker);
  if (marker == std::string::npos) return "";
  const std::string fence = "```yaml\n";
  const auto begin = doc.find(fence, marker);
  if (begin == std::string::npos) return "";
  const auto end = doc.find("\n```", begin + fence.size());
  if (end == std::string::npos) return "";
  return doc.substr(begin + fence.size(), end + 1 - begin - fence.size());
}

// The doc with the example block cut out.
std::string doc_without_example(const std::string& doc, const std::string& example) {
  std::string rest = doc;
  const auto at = rest.find(example);
  if (at != std::string::npos) rest.erase(at, example.size());
  return rest;
}

// The first cell of every table row, when it is a single `code` span: the documented keys.
std::set<std::string> table_keys(const std::string& doc) {
  std::set<std::string> keys;
  const std::regex row(R"(^\| `([A-Za-z_][A-Za-z0-9_]*)` \|)");
  std::stringstream lines(doc);
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_search(line, match, row)) keys.insert(match[1].str());
  }
  return keys;
}

// Every mapping key of the example text (before a ':' that is followed by a space or a line end).
std::set<std::string> example_keys(const std::string& example) {
  std::set<std::string> keys;
  std::stringstream lines(example);
  for (std::string line; std::getline(lines, line);) {
    line = line.substr(0, line.find('#'));
    const std::regex key(R"((?:^|[\s{,])([A-Za-z_][A-Za-z0-9_]*):(?:\s|$))");
    for (auto it = std::sregex_iterator(line.begin(), line.end(), key);
         it != std::sregex_iterator(); ++it) {
      keys.insert((*it)[1].str());
    }
  }
  return keys;
}

class ScenarioDocs : public ::testing::Test {
 protected:
  void SetUp() override {
    doc_ = read_text(kDoc);
    ASSERT_FALSE(doc_.empty()) << kDoc << " is missing or empty";
    example_ = example_block(doc_);
    ASSERT_FALSE(example_.empty()) << kDoc << ": no ```yaml block after '" << kMarker << "'";
  }
  std::string doc_;
  std::string example_;
};

constexpr double kTol = 1e-12;  // the doc prints some defaults computed as products (84·I_b)

void expect_near(const Eigen::VectorXd& documented, const Eigen::VectorXd& parser,
                 const std::string& what) {
  ASSERT_EQ(documented.size(), parser.size()) << what;
  for (Eigen::Index i = 0; i < documented.size(); ++i) {
    EXPECT_NEAR(documented[i], parser[i], kTol * std::max(1.0, std::abs(parser[i])))
        << what << "[" << i << "]: the doc's example says " << documented[i]
        << ", the parser's default is " << parser[i];
  }
}
void expect_near(double documented, double parser, const std::string& what) {
  expect_near(Eigen::VectorXd::Constant(1, documented), Eigen::VectorXd::Constant(1, parser), what);
}

TEST_F(ScenarioDocs, ExampleParses) {
  try {
    const Scenario s = parse_scenario(example_, kExampleFile);
    EXPECT_EQ(s.name, "doc_example");
  } catch (const ScenarioError& e) {
    FAIL() << "the example of docs/scenario.md does not parse: " << e.what();
  }
}

TEST_F(ScenarioDocs, ExampleUsesEveryDisturbanceAndSegmentType) {
  const Scenario s = parse_scenario(example_, kExampleFile);
  for (const DisturbanceType& type : disturbance_types()) {
    EXPECT_EQ(s.disturbances.count(type.name), 1u) << type.name;
  }
  EXPECT_TRUE(s.disturbances.params<sim::WindParams>("wind", 0).turbulence_enabled);
  std::set<SegmentKind> kinds;
  for (const auto& segment : s.trajectory.segments()) kinds.insert(segment.kind);
  for (SegmentKind kind : {SegmentKind::take_off, SegmentKind::change_altitude,
                           SegmentKind::move_to, SegmentKind::go_to, SegmentKind::hover,
                           SegmentKind::circle, SegmentKind::waypoint_leg, SegmentKind::land}) {
    EXPECT_TRUE(kinds.count(kind)) << "no " << to_string(kind) << " segment in the example";
  }
  EXPECT_TRUE(s.hold.has_value());
  EXPECT_EQ(s.sim.servo_joint_targets_names.size(), 2u);
}

// Every registered fault type (experiment/fault_types.cpp) is in the example and has its row in
// the faults table.
TEST_F(ScenarioDocs, ExampleAndFaultsTableHaveEveryFaultType) {
  const Scenario s = parse_scenario(example_, kExampleFile);
  for (const FaultType& type : fault_types()) {
    const auto in_example =
        std::count_if(s.sim.faults.begin(), s.sim.faults.end(),
                      [&](const auto& fault) { return fault->kind() == type.name; });
    EXPECT_EQ(in_example, 1) << type.name;
    EXPECT_NE(doc_.find("| `kind: " + type.name + "` |"), std::string::npos)
        << "no row for " << type.name << " in the faults table of docs/scenario.md";
  }
}

// The example says its values are the defaults unless a comment says otherwise: the sections
// without such comments must equal those of a scenario that leaves them out. The nominal
// vehicle (the robot's own by default) is the example's in both, so that what derives from it
// (gains, thrust limits) compares.
TEST_F(ScenarioDocs, ExampleValuesCalledDefaultsAreTheParsersDefaults) {
  const Scenario documented = parse_scenario(example_, kExampleFile);
  const Scenario defaults = parse_scenario(R"(name: defaults
robot:
  urdf: ../../urdf/pelican_arm.urdf
nominal: {mass_kg: 1.2, inertia_diagonal_kgm2: [3.4e-3, 3.4e-3, 4.7e-3]}
trajectory:
  segments:
    - {type: hover, duration_s: 1.0}
)",
                                           kExampleFile);
  EXPECT_EQ(documented.seed, defaults.seed);
  expect_near(documented.duration_s, defaults.duration_s, "duration_s");
  EXPECT_EQ(documented.sim.vehicle_path, defaults.sim.vehicle_path);
  expect_near(documented.sim.initial_yaw_rad, defaults.sim.initial_yaw_rad, "initial_yaw_rad");

  const auto& vn = documented.sim.controller.nominal;
  const auto& dn = defaults.sim.controller.nominal;
  expect_near(vn.mass_kg, dn.mass_kg, "nominal.mass_kg");
  expect_near(vn.inertia_body_kgm2.diagonal(), dn.inertia_body_kgm2.diagonal(),
              "nominal.inertia_diagonal_kgm2");
  expect_near(vn.thrust_coeff_Ns2, dn.thrust_coeff_Ns2, "nominal.thrust_coeff_Ns2");
  expect_near(vn.drag_coeff_Nms2, dn.drag_coeff_Nms2, "nominal.drag_coeff_Nms2");
  expect_near(vn.gravity_mps2, dn.gravity_mps2, "nominal.gravity_mps2");
  expect_near(documented.sim.mismatch.drag_coeff_scale, defaults.sim.mismatch.drag_coeff_scale,
              "mismatch.drag_coeff_scale");

  const auto& vc = documented.sim.controller;
  const auto& dc = defaults.sim.controller;
  EXPECT_EQ(vc.controller.compensate_estimated_wrench, dc.controller.compensate_estimated_wrench);
  EXPECT_EQ(documented.allow_unstable_gains, defaults.allow_unstable_gains);
  EXPECT_EQ(vc.mixer_priority, dc.mixer_priority);
  expect_near(vc.controller.position.stiffness_N_per_m, dc.controller.position.stiffness_N_per_m,
              "controller.position.stiffness_N_per_m");
  expect_near(vc.controller.position.damping_Ns_per_m, dc.controller.position.damping_Ns_per_m,
              "controller.position.damping_Ns_per_m");
  expect_near(vc.controller.attitude.stiffness_Nm_per_rad,
              dc.controller.attitude.stiffness_Nm_per_rad,
              "controller.attitude.stiffness_Nm_per_rad");
  expect_near(vc.controller.attitude.damping_Nms_per_rad,
              dc.controller.attitude.damping_Nms_per_rad,
              "controller.attitude.damping_Nms_per_rad");
  expect_near(vc.controller.attitude.coupling_per_s, dc.controller.attitude.coupling_per_s,
              "controller.attitude.coupling_per_s");
  const auto& vf = vc.controller.reference_filter;
  const auto& df = dc.controller.reference_filter;
  expect_near(vf.natural_frequency_radps, df.natural_frequency_radps,
              "controller.reference_filter.natural_frequency_radps");
  expect_near(vf.damping_ratio, df.damping_ratio, "controller.reference_filter.damping_ratio");
  EXPECT_EQ(vf.yaw_from_planner, df.yaw_from_planner);
  const auto& vi = vc.controller.inversion;
  const auto& di = dc.controller.inversion;
  expect_near(vi.min_thrust_N, di.min_thrust_N, "controller.inversion.min_thrust_N");
  expect_near(vi.max_tilt_rad, di.max_tilt_rad, "controller.inversion.max_tilt_rad");
  expect_near(vi.max_thrust_N, di.max_thrust_N, "controller.inversion.max_thrust_N");
  EXPECT_EQ(vi.level_when_floored, di.level_when_floored);
  expect_near(vc.estimator.natural_frequency_radps, dc.estimator.natural_frequency_radps,
              "estimator.natural_frequency_radps");
  expect_near(vc.estimator.damping_ratio, dc.estimator.damping_ratio, "estimator.damping_ratio");

  expect_near(documented.sim.physics_dt_s, defaults.sim.physics_dt_s, "runtime.physics_dt_s");
  expect_near(vc.period_s, dc.period_s, "runtime.control_period_s");
  EXPECT_EQ(vc.delay_periods, dc.delay_periods);
  EXPECT_EQ(documented.sim.controller_thread, defaults.sim.controller_thread);
  EXPECT_EQ(documented.sim.handoff, defaults.sim.handoff);
  expect_near(documented.motor_time_constant_s, defaults.motor_time_constant_s,
              "runtime.motor_time_constant_s");

  const auto& vw = documented.sim.world;
  const auto& dw = defaults.sim.world;
  expect_near(vw.gravity_W, dw.gravity_W, "world.gravity_mps2");
  EXPECT_EQ(vw.solver_iterations, dw.solver_iterations);
  expect_near(vw.solver_tolerance_mps, dw.solver_tolerance_mps, "world.solver_tolerance_mps");
  expect_near(vw.solver_warm_start, dw.solver_warm_start, "world.solver_warm_start");
  expect_near(vw.contact_friction, dw.contact_friction, "world.contact_friction");
  expect_near(vw.contact_restitution, dw.contact_restitution, "world.contact_restitution");
  expect_near(vw.collision_margin_m, dw.collision_margin_m, "world.collision_margin_m");
  EXPECT_EQ(vw.ground_plane, dw.ground_plane);
  expect_near(vw.linear_damping, dw.linear_damping, "world.linear_damping");
  expect_near(vw.angular_damping, dw.angular_damping, "world.angular_damping");
  EXPECT_EQ(vw.contact_solver, dw.contact_solver);

  const auto& vl = documented.sim.failure;
  const auto& dl = defaults.sim.failure;
  expect_near(vl.max_position_error_m, dl.max_position_error_m, "failure.max_position_error_m");
  expect_near(vl.max_tilt_rad, dl.max_tilt_rad, "failure.max_tilt_rad");
  expect_near(vl.airborne_reference_height_m, dl.airborne_reference_height_m,
              "failure.airborne_reference_height_m");
  expect_near(vl.max_saturation_s, dl.max_saturation_s, "failure.max_saturation_s");

  const auto& vs = documented.sensors;
  const auto& ds = defaults.sensors;
  EXPECT_EQ(vs.noise_free, ds.noise_free);
  expect_near(vs.motion_capture.position_noise_std_m, ds.motion_capture.position_noise_std_m,
              "sensors.motion_capture.position_noise_std_m");
  expect_near(vs.motion_capture.velocity_noise_std_mps, ds.motion_capture.velocity_noise_std_mps,
              "sensors.motion_capture.velocity_noise_std_mps");
  expect_near(vs.motion_capture.update_rate_hz, ds.motion_capture.update_rate_hz,
              "sensors.motion_capture.update_rate_hz");
  expect_near(vs.motion_capture.latency_s, ds.motion_capture.latency_s,
              "sensors.motion_capture.latency_s");
  expect_near(vs.imu.attitude_noise_std_rad, ds.imu.attitude_noise_std_rad,
              "sensors.imu.attitude_noise_std_rad");
  expect_near(vs.imu.rate_noise_std_radps, ds.imu.rate_noise_std_radps,
              "sensors.imu.rate_noise_std_radps");
  expect_near(vs.imu.gyro_bias_radps, ds.imu.gyro_bias_radps, "sensors.imu.gyro_bias_radps");
  expect_near(vs.imu.gyro_turn_on_bias_std_radps, ds.imu.gyro_turn_on_bias_std_radps,
              "sensors.imu.gyro_turn_on_bias_std_radps");
  expect_near(vs.imu.gyro_bias_random_walk_radps_per_sqrt_s,
              ds.imu.gyro_bias_random_walk_radps_per_sqrt_s,
              "sensors.imu.gyro_bias_random_walk_radps_per_sqrt_s");

  // Disturbance entries the example gives with default values (the fan's exit_centre_m and
  // the wind's mean velocity are its own choices).
  ASSERT_EQ(documented.disturbances.count("fan"), 1u);
  const auto& fan = documented.disturbances.params<sim::FanJetParams>("fan", 0);
  const sim::FanJetParams fan_default;
  expect_near(fan.direction_W, fan_default.direction_W, "fan.direction");
  expect_near(fan.nozzle_radius_m, fan_default.nozzle_radius_m, "fan.nozzle_radius_m");
  expect_near(fan.exit_speed_mps, fan_default.exit_speed_mps, "fan.exit_speed_mps");
  expect_near(fan.decay_constant, fan_default.decay_constant, "fan.decay_constant");
  expect_near(fan.spreading_rate, fan_default.spreading_rate, "fan.spreading_rate");
  expect_near(fan.turbulence_intensity, fan_default.turbulence_intensity,
              "fan.turbulence_intensity");
  expect_near(fan.turbulence_time_constant_s, fan_default.turbulence_time_constant_s,
              "fan.turbulence_time_constant_s");
  ASSERT_EQ(documented.disturbances.count("wind"), 1u);
  const auto& wind = documented.disturbances.params<sim::WindParams>("wind", 0);
  const sim::DrydenParams& turbulence = wind.turbulence;
  const sim::DrydenParams turbulence_default;
  expect_near(turbulence.sigma_mps, turbulence_default.sigma_mps, "wind.turbulence.sigma_mps");
  expect_near(turbulence.length_m, turbulence_default.length_m, "wind.turbulence.length_m");
  // airspeed_mps: documented default max(|mean_velocity_mps|, 0.1).
  expect_near(turbulence.airspeed_mps, std::max(wind.mean_velocity_W_mps.norm(), 0.1),
              "wind.turbulence.airspeed_mps");
  ASSERT_EQ(documented.disturbances.count("drag"), 1u);
  const auto& drag = documented.disturbances.params<sim::AeroDragParams>("drag", 0);
  const sim::AeroDragParams drag_default;
  EXPECT_EQ(drag.body_drag_enabled, drag_default.body_drag_enabled);
  EXPECT_EQ(drag.rotor_drag_enabled, drag_default.rotor_drag_enabled);
  expect_near(drag.body.air_density_kgpm3, drag_default.body.air_density_kgpm3,
              "drag.body.air_density_kgpm3");
  expect_near(drag.body.linear_coeff_Nspm, drag_default.body.linear_coeff_Nspm,
              "drag.body.linear_coeff_Nspm");
  expect_near(drag.body.drag_area_m2, drag_default.body.drag_area_m2, "drag.body.drag_area_m2");
  expect_near(drag.rotor.drag_coeff, drag_default.rotor.drag_coeff, "drag.rotor.drag_coeff");
  expect_near(drag.rotor.disc_radius_m, drag_default.rotor.disc_radius_m,
              "drag.rotor.disc_radius_m");
  EXPECT_TRUE(documented.write_log);
}

// The message the parser gives for `bad` (empty when it parses).
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(text, kExampleFile, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// The rest of the doc's line that contains `start`, from `start` on.
std::string doc_line_from(const std::string& doc, const std::string& start) {
  const auto at = doc.find(start);
  if (at == std::string::npos) return "";
  return doc.substr(at, doc.find_first_of("\n`", at) - at);
}

TEST_F(ScenarioDocs, ErrorExamplesAreWhatTheParserSays) {
  std::string typo = example_;
  const auto at = typo.find("  position:\n");
  ASSERT_NE(at, std::string::npos);
  typo.replace(at, 11, "  positon:");
  const std::string documented_typo = doc_line_from(doc_, "key 'controller.positon'");
  ASSERT_FALSE(documented_typo.empty());
  const std::string typo_error = error_of(typo);
  EXPECT_NE(typo_error.find(documented_typo), std::string::npos)
      << "doc: " << documented_typo << "\nparser: " << typo_error;

  const std::string documented_range =
      doc_line_from(doc_, "controller.inversion.max_tilt_rad = 2:");
  ASSERT_FALSE(documented_range.empty());
  const std::string range_error = error_of(example_, {"controller.inversion.max_tilt_rad=2"});
  EXPECT_NE(range_error.find(documented_range), std::string::npos)
      << "doc: " << documented_range << "\nparser: " << range_error;
}

TEST_F(ScenarioDocs, EveryTableKeyAppearsInTheExample) {
  const std::set<std::string> in_example = example_keys(example_);
  const std::set<std::string> documented = table_keys(doc_without_example(doc_, example_));
  EXPECT_GT(documented.size(), 100u) << "too few table keys found: the table format changed?";
  for (const auto& key : documented) {
    // Rows of the segment-type table name a `type` value, not a key.
    const bool as_type = example_.find("type: " + key) != std::string::npos;
    EXPECT_TRUE(in_example.count(key) || as_type)
        << "docs/scenario.md documents `" << key << "` but its example does not use it";
  }
}

TEST_F(ScenarioDocs, EveryExampleKeyIsDocumented) {
  const std::string rest = doc_without_example(doc_, example_);
  for (const auto& key : example_keys(example_)) {
    if (kUserNames.count(key)) continue;
    EXPECT_NE(rest.find("`" + key + "`"), std::string::npos)
        << "the example of docs/scenario.md uses `" << key << "`, which no table documents";
  }
}

// A short run of the doc's example (an arm, so joint columns, and a hold window, so hold keys):
// every log.csv column and summary.json key must be in docs/log-format.md.
TEST_F(ScenarioDocs, LogFormatListsEveryColumnAndSummaryKeyOfARun) {
  const std::string log_doc = read_text(kSource / "docs" / "log-format.md");
  ASSERT_FALSE(log_doc.empty());
  const auto out = std::filesystem::temp_directory_path() / "aerowrench_scenario_docs_test";
  std::filesystem::remove_all(out);
  RunOptions options;
  options.out_dir = out;
  const RunOutcome outcome =
      run_scenario(parse_scenario(example_, kExampleFile, {"duration_s=0.2"}), options);
  EXPECT_EQ(outcome.status.status, "ok") << outcome.status.reason;

  std::ifstream log(out / "log.csv");
  std::string header;
  ASSERT_TRUE(std::getline(log, header));
  std::stringstream columns(header);
  int joint_columns = 0;
  for (std::string column; std::getline(columns, column, ',');) {
    if (column.rfind("q_arm_", 0) == 0 || column.rfind("q_finger_", 0) == 0) {
      ++joint_columns;
      column = "q_<joint>";
    } else if (column.rfind("tau_arm_", 0) == 0 || column.rfind("tau_finger_", 0) == 0) {
      column = "tau_<joint>";
    } else if (column.rfind("servo_target_", 0) == 0) {
      column = "servo_target_<joint>";
    } else if (column.rfind("rotor_", 0) == 0 && column.find("_1_") == std::string::npos) {
      continue;  // rotor_cmd_2_radps ...: documented as rotor_cmd_1_radps, …, rotor_cmd_N_radps
    }
    EXPECT_NE(log_doc.find("`" + column + "`"), std::string::npos)
        << "log.csv has a column " << column << " that docs/log-format.md does not list";
  }
  EXPECT_GT(joint_columns, 0) << "the example's robot has servos: expected q_<joint> columns";
  for (const auto& [key, value] : outcome.summary.items()) {
    EXPECT_NE(log_doc.find("`" + key + "`"), std::string::npos)
        << "summary.json has a key " << key << " that docs/log-format.md does not list";
  }
  EXPECT_TRUE(outcome.summary.contains("hold_mean_f_hat_N"));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace aerowrench::experiment
