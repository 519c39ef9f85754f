#include "experiment/scenario.hpp"

#include <cmath>

#include "check/parameter_check.hpp"
#include "control/gain_presets.hpp"
#include "experiment/data_dir.hpp"
#include "experiment/faults_spec.hpp"
#include "experiment/manipulation_spec.hpp"
#include "experiment/sha256.hpp"
#include "experiment/trajectory_spec.hpp"
#include "experiment/yaml_reader.hpp"
#include "runtime/motion_capture.hpp"
#include "runtime/nominal_vehicle.hpp"
#include "sim/model/input_file.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::experiment {
namespace {

using Eigen::Vector3d;

// The thrust floor of the inversion of (16) when the scenario gives none (Remark 3).
constexpr double kMinThrustFractionOfWeight = 0.05;
// The default gains are slowed until the gain check passes with at least this margin 1 − ρ.
constexpr double kFittedGainMargin = 0.02;

void read_robot(YamlReader r, const std::filesystem::path& file, Scenario& s) {
  std::string urdf, vehicle;
  r.require("urdf", urdf);
  s.sim.urdf_path = resolve_relative_to(file, urdf);
  if (r.has("vehicle")) {
    r.read("vehicle", vehicle);
    s.sim.vehicle_path = resolve_relative_to(file, vehicle);
  } else {
    s.sim.vehicle_path = std::filesystem::path(s.sim.urdf_path).replace_extension(".yaml");
  }
  for (const auto& [key, path] :
       {std::pair{"urdf", s.sim.urdf_path}, std::pair{"vehicle", s.sim.vehicle_path}}) {
    if (const std::string reason = missing_file_reason(path); !reason.empty()) {
      r.fail(key, "file '" + path.string() + "' " + reason);
    }
  }
  s.sim.initial_position_W_m = Vector3d(0.0, 0.0, 1.0);
  r.read("initial_position_m", s.sim.initial_position_W_m);
  r.read("initial_yaw_rad", s.sim.initial_yaw_rad);
  const YAML::Node joints = r.raw("joint_targets");
  if (joints.IsDefined() && !joints.IsNull()) {
    if (!joints.IsMap()) r.fail("joint_targets", "expected a mapping joint name: position");
    YamlReader targets(joints, file.string(), r.key_path("joint_targets"));
    for (const auto& entry : joints) {
      const std::string name = entry.first.as<std::string>();
      double q = 0.0;
      targets.read(name, q);
      s.sim.servo_joint_targets_names.push_back(name);
      s.sim.servo_joint_targets.push_back(q);
    }
  }
  r.finish();
}

// The robot's URDF and vehicle file as the nominal vehicle sees them (runtime/nominal_vehicle.hpp).
// Their loaders' errors are bad input of this scenario too: the message names the scenario first.
runtime::NominalVehicle load_robot(const YamlReader& r, const Scenario& s) {
  try {
    return runtime::load_nominal_vehicle(s.sim.urdf_path, s.sim.vehicle_path,
                                         s.sim.servo_joint_targets_names, s.sim.servo_joint_targets,
                                         control::VehicleParams{}.gravity_mps2);
  } catch (const sim::ModelError& e) {
    throw ScenarioError(r.where() + ": robot: " + e.what());
  } catch (const sim::VehicleConfigError& e) {
    throw ScenarioError(r.where() + ": robot: " + e.what());
  }
}

// The nominal vehicle: the robot itself, then each key of the `nominal` block in its place.
void read_nominal(YamlReader r, Scenario& s) {
  const runtime::NominalVehicle robot = load_robot(r, s);
  control::VehicleParams& v = s.sim.controller.nominal;
  v = robot.params;
  s.sim.controller.rotors = robot.rotors;
  s.motor_time_constant_s = robot.motor_time_constant_s;
  if (r.has("arm_length_m")) {
    r.fail("arm_length_m",
           "is not a key: the controller takes its rotors' positions from the "
           "URDF (" +
               s.sim.urdf_path.string() + ")");
  }
  r.read("mass_kg", v.mass_kg);
  if (r.has("inertia_diagonal_kgm2")) {
    Vector3d inertia = v.inertia_body_kgm2.diagonal();
    r.read("inertia_diagonal_kgm2", inertia);
    v.inertia_body_kgm2 = inertia.asDiagonal();
  }
  if (r.has("thrust_coeff_Ns2")) {
    r.read("thrust_coeff_Ns2", v.thrust_coeff_Ns2);
    for (auto& rotor : s.sim.controller.rotors) rotor.thrust_coeff_Ns2 = v.thrust_coeff_Ns2;
  }
  if (r.has("drag_coeff_Nms2")) {
    r.read("drag_coeff_Nms2", v.drag_coeff_Nms2);
    for (auto& rotor : s.sim.controller.rotors) rotor.drag_coeff_Nms2 = v.drag_coeff_Nms2;
  }
  r.read("gravity_mps2", v.gravity_mps2);
  r.finish();
  r.located([&] { v.validate("nominal"); });
}

void read_mismatch(YamlReader r, runtime::ModelMismatch& m) {
  r.read("added_mass_kg", m.added_mass_kg);
  r.read("added_mass_position_m", m.added_mass_position_B_m);
  r.read("inertia_scale", m.inertia_scale);
  r.read("thrust_coeff_scale", m.thrust_coeff_scale);
  r.read("drag_coeff_scale", m.drag_coeff_scale);
  r.finish();
  r.located([&] { m.validate(); });
}

void read_controller(YamlReader r, Scenario& s) {
  runtime::ControllerStackConfig& c = s.sim.controller;
  control::ControllerParams& p = c.controller;
  std::string preset = "realizable";
  r.read("attitude_preset", preset);
  if (preset == "realizable") {
    p.attitude = control::realizable_attitude_gains(c.nominal.inertia_body_kgm2);
  } else if (preset == "damped") {
    p.attitude = control::damped_attitude_gains(c.nominal.inertia_body_kgm2);
  } else if (preset == "paper") {
    p.attitude = control::paper_attitude_gains();
  } else {
    r.fail("attitude_preset", "'" + preset + "': expected realizable, damped or paper");
  }
  r.read("compensation", p.compensate_estimated_wrench);
  r.read("allow_unstable_gains", s.allow_unstable_gains);
  r.read("min_damping_ratio", s.min_damping_ratio);
  if (!(s.min_damping_ratio >= 0.0 && s.min_damping_ratio < 1.0)) {
    r.fail("min_damping_ratio",
           std::to_string(s.min_damping_ratio) + ": expected a damping ratio in [0, 1)");
  }
  p.position = control::paper_position_gains(c.nominal.mass_kg);
  s.fit_gains_to_vehicle = preset == "realizable" && !r.has("position") && !r.has("attitude");
  YamlReader position = r.child("position");
  position.read("stiffness_N_per_m", p.position.stiffness_N_per_m);
  position.read("damping_Ns_per_m", p.position.damping_Ns_per_m);
  position.finish();
  YamlReader attitude = r.child("attitude");
  attitude.read("stiffness_Nm_per_rad", p.attitude.stiffness_Nm_per_rad);
  attitude.read("damping_Nms_per_rad", p.attitude.damping_Nms_per_rad);
  attitude.read("coupling_per_s", p.attitude.coupling_per_s);
  attitude.finish();
  YamlReader filter = r.child("reference_filter");
  filter.read("natural_frequency_radps", p.reference_filter.natural_frequency_radps);
  filter.read("damping_ratio", p.reference_filter.damping_ratio);
  filter.read("yaw_from_planner", p.reference_filter.yaw_from_planner);
  filter.finish();
  YamlReader inversion = r.child("inversion");
  // Defaults that scale with the vehicle: 5 % of its weight, and all its rotors at full speed.
  const double weight_N = c.nominal.mass_kg * c.nominal.gravity_mps2;
  p.inversion.min_thrust_N = kMinThrustFractionOfWeight * weight_N;
  p.inversion.max_thrust_N = 0.0;
  for (const control::RotorGeometry& rotor : c.rotors) {
    p.inversion.max_thrust_N += rotor.thrust_coeff_Ns2 * rotor.max_speed_radps *
                                rotor.max_speed_radps * -rotor.thrust_axis_B.normalized().z();
  }
  inversion.read("min_thrust_N", p.inversion.min_thrust_N);
  inversion.read("max_tilt_rad", p.inversion.max_tilt_rad);
  inversion.read("max_thrust_N", p.inversion.max_thrust_N);
  inversion.read("level_when_floored", p.inversion.level_when_floored);
  inversion.finish();
  std::string priority = "thrust_roll_pitch_yaw";
  r.read("mixer_priority", priority);
  if (priority == "thrust_roll_pitch_yaw") {
    c.mixer_priority = control::MixerPriority::thrust_roll_pitch_yaw;
  } else if (priority == "roll_pitch_thrust_yaw") {
    c.mixer_priority = control::MixerPriority::roll_pitch_thrust_yaw;
  } else {
    r.fail("mixer_priority",
           "'" + priority + "': expected thrust_roll_pitch_yaw or roll_pitch_thrust_yaw");
  }
  r.finish();
  r.located([&] { p.validate("controller"); });
}

// The default gains slowed (control::fit_gains_to_loop) until this vehicle's loop — its
// inertia, motor lag, control rate and delay — passes the gain check with margin.
void fit_default_gains(const YamlReader& r, Scenario& s) {
  const control::GainFit fit = control::fit_gains_to_loop(gain_check_input(s), kFittedGainMargin);
  if (!fit.found) {
    r.fail("controller",
           "the default gains, slowed down to " + std::to_string(fit.time_scale) +
               " of their speed, still do not pass the gain check (spectral radius " +
               std::to_string(fit.report.spectral_radius) + " in the " +
               std::string(control::gain_loop_name(fit.report.worst_loop)) +
               " loop): give gains under controller.position and controller.attitude");
  }
  s.sim.controller.controller = fit.controller;
  s.gain_time_scale = fit.time_scale;
}

void read_estimator(YamlReader r, control::EstimatorParams& e) {
  r.read("natural_frequency_radps", e.natural_frequency_radps);
  r.read("damping_ratio", e.damping_ratio);
  r.finish();
  r.located([&] { e.validate("estimator"); });
}

void read_runtime(YamlReader r, Scenario& s) {
  r.read("physics_dt_s", s.sim.physics_dt_s);
  r.read("control_period_s", s.sim.controller.period_s);
  r.located([&] { runtime::check_timing(s.sim.physics_dt_s, s.sim.controller.period_s); });
  r.read("delay_periods", s.sim.controller.delay_periods);
  r.read("controller_thread", s.sim.controller_thread);
  r.read("motor_time_constant_s", s.motor_time_constant_s);
  std::string handoff = runtime::to_string(s.sim.handoff);
  r.read("handoff", handoff);
  r.located([&] { s.sim.handoff = runtime::parse_handoff_mode(handoff); });
  r.finish();
}

void read_world(YamlReader r, sim::WorldSettings& w) {
  r.read("gravity_mps2", w.gravity_W);
  r.read("solver_iterations", w.solver_iterations);
  r.read("solver_tolerance_mps", w.solver_tolerance_mps);
  r.read("solver_warm_start", w.solver_warm_start);
  r.read("contact_friction", w.contact_friction);
  r.read("contact_restitution", w.contact_restitution);
  r.read("collision_margin_m", w.collision_margin_m);
  r.read("ground_plane", w.ground_plane);
  r.read("linear_damping", w.linear_damping);
  r.read("angular_damping", w.angular_damping);
  r.read("friction_anchors", w.friction_anchors);
  r.read("contact_solver", w.contact_solver);
  r.read("sleep_speed_mps", w.sleep_speed_mps);
  r.read("sleep_angular_speed_radps", w.sleep_angular_speed_radps);
  r.finish();
  r.located([&] { w.validate(); });
}

void read_failure(YamlReader r, runtime::FailureLimits& f) {
  r.read("max_position_error_m", f.max_position_error_m);
  r.read("max_tilt_rad", f.max_tilt_rad);
  r.read("airborne_reference_height_m", f.airborne_reference_height_m);
  r.read("max_saturation_s", f.max_saturation_s);
  r.finish();
  r.located([&] { f.validate(); });
}

void check_segment(const YamlReader& r, const std::string& key, const std::string& label,
                   const Trajectory& trajectory) {
  if (label.empty() || trajectory.find_segment(label)) return;
  std::vector<std::string> labels;
  for (const auto& segment : trajectory.segments()) labels.push_back(segment.label);
  const std::string suggestion = nearest_key(label, labels);
  r.fail(key, "no trajectory segment is labelled '" + label + "'" +
                  (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?"));
}

void read_metrics(YamlReader r, Scenario& s) {
  r.read("from_segment", s.metrics.from_segment);
  r.read("to_segment", s.metrics.to_segment);
  r.read("skip_s", s.metrics.skip_s);
  r.read("physical_wrench", s.sim.physical_wrench);
  if (s.metrics.skip_s < 0) r.fail("skip_s", "expected a value >= 0");
  check_segment(r, "from_segment", s.metrics.from_segment, s.trajectory);
  check_segment(r, "to_segment", s.metrics.to_segment, s.trajectory);
  if (r.has("hold_segment")) {
    HoldWindow hold;
    r.read("hold_segment", hold.segment);
    r.read("hold_skip_s", hold.skip_s);
    check_segment(r, "hold_segment", hold.segment, s.trajectory);
    const auto& segment = s.trajectory.segments()[*s.trajectory.find_segment(hold.segment)];
    if (!(hold.skip_s >= 0 && hold.skip_s < segment.t_end_s - segment.t_begin_s)) {
      r.fail("hold_skip_s", "expected a value in [0, " +
                                std::to_string(segment.t_end_s - segment.t_begin_s) +
                                ") s, the length of segment '" + hold.segment + "'");
    }
    s.hold = hold;
  } else if (r.has("hold_skip_s")) {
    r.fail("hold_skip_s", "is only meaningful with hold_segment");
  }
  r.finish();
}

// A run lasts at most runtime::kMaxRunPeriods control periods (co_simulation_config.hpp), checked
// before the runner sizes anything by the duration.
void check_run_length(const YamlReader& r, const Scenario& s) {
  const bool given = s.duration_s > 0;
  const double duration_s = given ? s.duration_s : s.trajectory.duration_s();
  try {
    runtime::check_run_length(given ? "duration_s" : "the trajectory's duration", duration_s,
                              s.sim.controller.period_s);
  } catch (const check::ParameterError& e) {
    r.fail(given ? "duration_s" : "trajectory",
           std::string(e.what()) + (given ? "" : " (duration_s: 0 runs the whole trajectory)"));
  }
}

// The gain check models the motion capture's mean sample age as a latency of up to 100 control
// periods (control::LoopTiming).
void check_sample_age(const YamlReader& sensors, const Scenario& s) {
  if (s.sensors.noise_free) return;
  const double period_s = s.sim.controller.period_s;
  const double age_s = runtime::mean_sample_age_s(s.sensors.motion_capture, period_s);
  if (age_s <= 100.0 * period_s) return;
  sensors.fail("motion_capture",
               "its frames would be " + std::to_string(age_s) +
                   " s old on average (latency_s, jitter_s, drop_rate and update_rate_hz): "
                   "expected at most 100 control periods (" +
                   std::to_string(100.0 * period_s) + " s)");
}

// log.poses and log.pose_rate_hz: the rate must divide the control rate 1/T.
void read_pose_log(YamlReader& log, Scenario& s) {
  log.read("poses", s.pose_log);
  if (s.pose_log != "auto" && s.pose_log != "on" && s.pose_log != "off") {
    log.fail("poses", "'" + s.pose_log + "': expected one of auto, on, off");
  }
  const double control_rate_hz = 1.0 / s.sim.controller.period_s;
  s.pose_rate_hz = control_rate_hz;
  log.read("pose_rate_hz", s.pose_rate_hz);
  const double every = control_rate_hz / s.pose_rate_hz;
  if (!(s.pose_rate_hz > 0.0) || s.pose_rate_hz > control_rate_hz * (1.0 + 1e-9) ||
      std::abs(every - std::round(every)) > 1e-6 * every) {
    log.fail("pose_rate_hz", std::to_string(s.pose_rate_hz) + ": expected the control rate " +
                                 std::to_string(control_rate_hz) +
                                 " Hz divided by a whole number >= 1 (1/runtime.control_period_s)");
  }
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides) {
  const std::string label = file.empty() ? std::string("<scenario>") : file.string();
  if (const std::string problem =
          sim::input_size_problem(yaml_text.size(), sim::kMaxYamlInputBytes, "a scenario file");
      !problem.empty())
    throw ScenarioError(label + ": the scenario " + problem);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(label + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  reject_key_problems(root, label);
  if (!root.IsMap()) throw ScenarioError(label + ": expected a mapping of scenario keys");
  std::string digest_input = yaml_text;
  for (const auto& assignment : overrides) {
    apply_override(root, assignment);
    digest_input += "\n--set " + assignment;
  }

  Scenario s;
  s.file = file;
  s.sha256 = sha256_hex(digest_input);
  YamlReader r(root, label);
  r.require("name", s.name);
  r.read("description", s.description);
  r.read("seed", s.seed);
  r.read("duration_s", s.duration_s);
  if (s.duration_s < 0) r.fail("duration_s", "expected a value >= 0 (0: the trajectory's)");

  read_robot(r.child("robot"), file, s);
  read_nominal(r.child("nominal"), s);
  read_mismatch(r.child("mismatch"), s.sim.mismatch);
  read_controller(r.child("controller"), s);
  read_estimator(r.child("estimator"), s.sim.controller.estimator);
  read_runtime(r.child("runtime"), s);
  read_world(r.child("world"), s.sim.world);
  read_failure(r.child("failure"), s.sim.failure);
  YamlReader sensors = r.child("sensors");
  s.sensors = read_sensors(sensors);
  check_sample_age(sensors, s);
  s.disturbances = read_disturbances(r);
  s.sim.faults = read_faults(r, s.sim.vehicle_path);
  s.sim.fault_detection = read_fault_detection(r.child("fault_detection"));
  YamlReader trajectory = r.child("trajectory");
  if (!r.has("trajectory")) r.fail("trajectory", "is required but missing");
  s.trajectory = read_trajectory(trajectory, s.sim.initial_position_W_m, s.sim.initial_yaw_rad);
  check_run_length(r, s);
  read_manipulation(r, file, s.sim);
  read_metrics(r.child("metrics"), s);
  YamlReader log = r.child("log");
  log.read("csv", s.write_log);
  log.read("format", s.log_format);
  if (s.log_format != "csv" && s.log_format != "binary") {
    log.fail("format", "'" + s.log_format + "': expected csv or binary");
  }
  read_pose_log(log, s);
  log.finish();
  r.finish();
  r.located([&] { s.sim.validate(); });
  if (s.fit_gains_to_vehicle) fit_default_gains(r, s);
  return s;
}

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides) {
  sim::InputFile input = sim::read_input_file(file, sim::kMaxYamlInputBytes, "a scenario file");
  if (!input.error.empty())
    throw ScenarioError(file.string() + ": cannot open the scenario file: it " + input.error);
  return parse_scenario(input.text, file, overrides);
}

std::filesystem::path default_scenario_path() {
  return data_dir() / "experiments" / "paper" / "case_a_circle.yaml";
}

control::GainCheckInput gain_check_input(const Scenario& s) {
  control::GainCheckInput input;
  input.vehicle = s.sim.controller.nominal;
  input.controller = s.sim.controller.controller;
  input.timing.control_period_s = s.sim.controller.period_s;
  input.timing.motor_time_constant_s = s.motor_time_constant_s;
  input.timing.delay_periods = s.sim.controller.delay_periods;
  input.timing.measurement_latency_s =
      s.sensors.noise_free
          ? 0.0
          : runtime::mean_sample_age_s(s.sensors.motion_capture, s.sim.controller.period_s);
  input.estimator = s.sim.controller.estimator;
  input.include_estimator = true;
  return input;
}

}  // namespace aerowrench::experiment
