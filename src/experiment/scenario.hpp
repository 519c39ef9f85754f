#pragma once
// A scenario: everything one run needs, read from a YAML file. docs/scenario.md lists every key
// with its unit and default. Relative paths in the file are relative to the file's directory.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "control/gain_stability.hpp"
#include "experiment/disturbance_spec.hpp"
#include "experiment/sensor_spec.hpp"
#include "experiment/trajectory_builder.hpp"
#include "runtime/co_simulation_config.hpp"

namespace aerowrench::experiment {

// The part of the run the metrics cover: from the start of the first segment labelled
// `from_segment` plus skip_s, to the end of the first segment labelled `to_segment`. Empty
// labels: the start and the end of the run.
struct MetricsWindow {
  std::string from_segment;
  std::string to_segment;
  double skip_s = 0.0;  // [s] left out after the window's start (transients), >= 0
};

// A time window over which one more quantity is averaged (e.g. "hold in front of the fan").
struct HoldWindow {
  std::string segment;  // label of the segment
  double skip_s = 0.0;  // [s] left out at its start
};

struct Scenario {
  std::filesystem::path file;  // the scenario file ("" when parsed from text without one)
  std::string sha256;          // of the scenario text, then of each --set override in order
  std::string name;
  std::string description;
  unsigned long long seed = 1;  // every random stream of the run derives from it
  double duration_s = 0.0;      // [s]; 0: the trajectory's duration
  runtime::CoSimulationConfig sim;
  double motor_time_constant_s = 0.025;  // τ_m for the gain check [s] (the vehicle's slowest)
  bool allow_unstable_gains = false;     // fly a gain set that the check flags (with a warning)
  double min_damping_ratio = 0.1;        // the check flags a closed-loop mode damped less, [0, 1)
  // The default gains (realizable preset, no gains given) are fitted to the vehicle: every rate
  // slowed by gain_time_scale κ <= 1 until the gain check passes (control::fit_gains_to_loop).
  bool fit_gains_to_vehicle = false;
  double gain_time_scale = 1.0;
  DisturbanceSpec disturbances;
  SensorSpec sensors;
  // The parser replaces this placeholder (a hover at the origin) with the file's trajectory.
  Trajectory trajectory = TrajectoryBuilder(Eigen::Vector3d::Zero()).hover(1.0).build();
  MetricsWindow metrics;
  std::optional<HoldWindow> hold;  // "hold" metrics: mean f̂, f_true over this segment
  bool write_log = true;
  // The pose log poses.bin (log.poses, log.pose_rate_hz; docs/log-format.md): "auto" writes it
  // when the robot has a moving joint or the scene has objects; "on", "off".
  std::string pose_log = "auto";
  // log.format: "csv" writes log.csv, "binary" log.bin (float64 rows; aerowrench log2csv
  // converts it to the same log.csv byte for byte).
  std::string log_format = "csv";
  double pose_rate_hz = 0.0;  // [Hz]; 0: the control rate 1/T
};

// Reads a scenario file; `overrides` are "key.path=value" (--set). Throws ScenarioError naming
// the file, line and key.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {});
// The same from text; `file` labels messages and anchors relative paths.
Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides = {});

// The default scenario: the paper's case study A, experiments/paper/case_a_circle.yaml in the
// data folder (data_dir(), experiment/data_dir.hpp).
std::filesystem::path default_scenario_path();

// The loop the gain check sees for this scenario's controller, nominal vehicle and timing.
control::GainCheckInput gain_check_input(const Scenario& scenario);

}  // namespace aerowrench::experiment
