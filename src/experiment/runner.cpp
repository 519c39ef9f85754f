#include "experiment/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>

#include "aerowrench/version.hpp"
#include "experiment/fan_passes.hpp"
#include "experiment/inputs_digest.hpp"
#include "experiment/joint_summary.hpp"
#include "experiment/log_conversion.hpp"
#include "experiment/pose_log.hpp"
#include "experiment/summary_accumulator.hpp"
#include "runtime/binary_log_writer.hpp"
#include "runtime/csv_log_writer.hpp"
#include "runtime/pose_log_writer.hpp"
#include "sim/world/bullet_info.hpp"

namespace aerowrench::experiment {
namespace {

runtime::ReferenceWorld reference_at(const Trajectory& trajectory, double t_s) {
  const TrajectorySample s = trajectory.sample(t_s);
  runtime::ReferenceWorld r;
  r.p_W_m = s.p_W_m;
  r.v_W_mps = s.v_W_mps;
  r.a_W_mps2 = s.a_W_mps2;
  r.yaw_rad = s.yaw_rad;
  r.yaw_rate_radps = s.yaw_rate_radps;
  r.yaw_accel_radps2 = s.yaw_accel_radps2;
  return r;
}

// "" when the check passes the loop; else what it found.
std::string gain_check_problem(const control::GainCheckReport& report, double min_damping_ratio) {
  if (!report.stable) {
    return "not stable: spectral radius " + std::to_string(report.spectral_radius) + " in the " +
           std::string(control::gain_loop_name(report.worst_loop)) + " loop (expected < 1)";
  }
  if (report.min_damping_ratio < min_damping_ratio) {
    const control::DiscreteMode& mode = report.loop(report.least_damped_loop).least_damped;
    return "poorly damped: a mode at " + std::to_string(mode.natural_frequency_radps) +
           " rad/s in the " + std::string(control::gain_loop_name(report.least_damped_loop)) +
           " loop has damping ratio " + std::to_string(report.min_damping_ratio) +
           " (expected >= controller.min_damping_ratio, " + std::to_string(min_damping_ratio) + ")";
  }
  return "";
}

// Refuses a loop the gain check flags, or warns when the scenario flies it anyway.
control::GainCheckReport check_gains(const Scenario& scenario,
                                     const control::GainCheckInput& input) {
  const control::GainCheckReport report = control::check_gain_stability(input);
  const std::string problem = gain_check_problem(report, scenario.min_damping_ratio);
  if (problem.empty()) return report;
  const std::string what =
      scenario.file.string() + ": the controller gains are " + problem +
      " at T = " + std::to_string(input.timing.control_period_s) + " s, motor time constant " +
      std::to_string(input.timing.motor_time_constant_s) + " s, compute delay " +
      std::to_string(input.timing.delay_periods) + " periods, measurement latency " +
      std::to_string(input.timing.measurement_latency_s) + " s";
  if (scenario.allow_unstable_gains) {
    std::cerr << "warning: " << what << "; flown anyway (controller.allow_unstable_gains)\n";
    return report;
  }
  throw ScenarioError(what + "; set controller.allow_unstable_gains: true to fly them anyway");
}

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// What the pre-flight check saw and found (docs/log-format.md "gain_check").
nlohmann::json gain_check_json(const control::GainCheckReport& report,
                               const control::LoopTiming& timing, double min_damping_ratio) {
  return {{"control_period_s", timing.control_period_s},
          {"motor_time_constant_s", timing.motor_time_constant_s},
          {"delay_periods", timing.delay_periods},
          {"measurement_latency_s", timing.measurement_latency_s},
          {"stable", report.stable},
          {"spectral_radius", report.spectral_radius},
          {"worst_loop", std::string(control::gain_loop_name(report.worst_loop))},
          {"min_damping_ratio", report.min_damping_ratio},
          {"least_damped_loop", std::string(control::gain_loop_name(report.least_damped_loop))},
          {"least_damped_frequency_radps",
           report.loop(report.least_damped_loop).least_damped.natural_frequency_radps},
          {"problem", gain_check_problem(report, min_damping_ratio)}};
}

// A task's record in summary.json gets, when it ran: mean f̂ and f (W), mean ‖e_p‖ and mean
// p − p_d (W) over its settled second half [(start + end)/2, end] (in_window of metrics.hpp), and
// max ‖e_p‖ over all of it.
void add_task_means(nlohmann::json& record, const std::vector<TaskColumns>& rows,
                    const runtime::TaskRecord& task) {
  if (!std::isfinite(task.start_s) || !std::isfinite(task.end_s)) return;
  const double mid = 0.5 * (task.start_s + task.end_s);
  double sum_e = 0.0, max_e = 0.0;
  int n = 0;
  WindowMean f_hat(mid, task.end_s), f_true(mid, task.end_s), offset(mid, task.end_s);
  for (const TaskColumns& r : rows) {
    f_hat.add(r.t_s, r.f_hat_W_N);
    f_true.add(r.t_s, r.f_true_W_N);
    offset.add(r.t_s, r.p_offset_W_m);
    if (r.t_s < task.start_s || r.t_s > task.end_s) continue;
    max_e = std::max(max_e, r.e_p_norm_m);
    if (r.t_s >= mid) {
      sum_e += r.e_p_norm_m;
      ++n;
    }
  }
  record["settled_window_s"] = {mid, task.end_s};
  record["mean_f_hat_W_N"] = vector_json(f_hat.mean());
  record["mean_f_true_W_N"] = vector_json(f_true.mean());
  record["mean_position_error_m"] = n > 0 ? sum_e / n : std::nan("");
  record["mean_position_offset_W_m"] = vector_json(offset.mean());
  record["max_position_error_m"] = max_e;
}

nlohmann::json physical_wrench_json(const PhysicalWrenchMetrics& m) {
  nlohmann::json sources = nlohmann::json::object();
  for (std::size_t i = 0; i < runtime::kWrenchSourceCount; ++i) {
    sources[std::string(runtime::kWrenchSourceNames[i])] = {
        {"force_rms_N", m.sources[i].force_rms_N}, {"moment_rms_Nm", m.sources[i].moment_rms_Nm}};
  }
  return {
      {"sources", sources},
      {"external",
       {{"force_rms_N", m.external.force_rms_N}, {"moment_rms_Nm", m.external.moment_rms_Nm}}},
      {"balance_force_max_N", m.balance_force_max_N},
      {"balance_moment_max_Nm", m.balance_moment_max_Nm},
      {"balance_force_rms_N", m.balance_force_rms_N},
      {"balance_moment_rms_Nm", m.balance_moment_rms_Nm},
      {"estimator_force_rms_error_vs_external_N", m.estimator_force_rms_error_vs_external_N},
      {"estimator_moment_rms_error_vs_external_Nm", m.estimator_moment_rms_error_vs_external_Nm}};
}

// summary.json's metrics (metrics.hpp) and energy balance (passivity_metrics.hpp) keys.
void add_metrics_json(nlohmann::json& j, const RunMetrics& m, const PassivityMetrics& e) {
  j["mean_position_error_m"] = m.mean_position_error_m;
  j["rms_position_error_m"] = m.rms_position_error_m;
  j["max_position_error_m"] = m.max_position_error_m;
  j["mean_attitude_error_deg"] = m.mean_attitude_error_deg;
  j["max_attitude_error_deg"] = m.max_attitude_error_deg;
  j["estimator_force_rms_error_N"] = m.estimator_force_rms_error_N;
  j["estimator_moment_rms_error_Nm"] = m.estimator_moment_rms_error_Nm;
  j["estimator_fidelity_rms"] = m.estimator_fidelity_rms;
  j["estimator_fidelity_rel_rms"] = m.estimator_fidelity_rel_rms;
  j["saturation_fraction"] = m.saturation_fraction;
  j["rows_in_metrics_window"] = m.rows_in_window;
  j["passivity_port_energy_J"] = e.port_energy_J;
  j["passivity_wrench_energy_J"] = e.wrench_energy_J;
  j["passivity_dissipated_energy_J"] = e.dissipated_energy_J;
  j["passivity_residual_energy_J"] = e.residual_energy_J;
  j["passivity_residual_rms_W"] = e.residual_rms_W;
  j["passivity_residual_worst_W"] = e.residual_worst_W;
  j["passivity_residual_worst_t_s"] = e.residual_worst_t_s;
  j["passivity_residual_ratio"] = e.residual_ratio;
}

// summary.json `fan_passes` (fan_passes.hpp).
nlohmann::json fan_passes_json(const std::vector<FanPass>& fan_passes) {
  nlohmann::json passes = nlohmann::json::array();
  for (const FanPass& p : fan_passes) {
    passes.push_back({{"fan", p.fan}, {"t_begin_s", p.t_begin_s}, {"t_end_s", p.t_end_s}});
  }
  return passes;
}

// summary.json `tasks`, `tasks_ok` and the grasp keys of a run with tasks.
void add_tasks_json(nlohmann::json& j, const runtime::RunStatus& status,
                    const std::vector<TaskColumns>& rows) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const runtime::TaskRecord& t : status.tasks) {
    tasks.push_back({{"name", t.name},
                     {"kind", std::string(runtime::to_string(t.kind))},
                     {"status", std::string(runtime::to_string(t.status))},
                     {"start_s", t.start_s},
                     {"end_s", t.end_s},
                     {"message", t.message}});
    add_task_means(tasks.back(), rows, t);
  }
  j["tasks"] = tasks;
  j["tasks_ok"] = status.tasks_ok;
  j["max_grasp_drift_m"] = status.max_grasp_drift_m;
  j["grasp_slip_s"] = status.grasp_slip_s;
  j["object_final_position_m"] = vector_json(status.object_final_p_W_m);
}

// summary.json `faults` and `fault_events` of a run with faults.
void add_faults_json(nlohmann::json& j, const runtime::RunStatus& status) {
  nlohmann::json faults = nlohmann::json::array();
  for (const runtime::FaultRecord& f : status.faults) {
    faults.push_back(
        {{"kind", std::string(f.fault->kind())},
         {"target", f.fault->target()},
         {"start_s", f.fault->start_s},
         {"end_s",
          std::isfinite(f.fault->end_s) ? nlohmann::json(f.fault->end_s) : nlohmann::json()},
         {"detected", f.detected},
         {"detected_at_s", f.detected ? nlohmann::json(f.detected_at_s) : nlohmann::json()},
         {"detector", f.detector}});
  }
  j["faults"] = faults;
  nlohmann::json events = nlohmann::json::array();
  for (const runtime::FaultEvent& e : status.fault_events) {
    events.push_back({{"kind", std::string(runtime::to_string(e.kind))},
                      {"target", e.target},
                      {"t_s", e.t_s},
                      {"message", e.message}});
  }
  j["fault_events"] = events;
}

}  // namespace

std::pair<double, double> open_metrics_window(const Scenario& scenario) {
  const Trajectory& trajectory = scenario.trajectory;
  double begin = 0.0, end = std::numeric_limits<double>::infinity();
  if (const auto i = trajectory.find_segment(scenario.metrics.from_segment);
      !scenario.metrics.from_segment.empty() && i) {
    begin = trajectory.segments()[*i].t_begin_s;
  }
  if (const auto i = trajectory.find_segment(scenario.metrics.to_segment);
      !scenario.metrics.to_segment.empty() && i) {
    end = trajectory.segments()[*i].t_end_s;
  }
  return {begin + scenario.metrics.skip_s, end};
}

std::pair<double, double> metrics_window(const Scenario& s, double sim_time_s) {
  const auto [begin, end] = open_metrics_window(s);
  // A run that stopped before the window has an empty one (metrics NaN, null in the JSON).
  return {begin, std::max(begin, std::min(end, sim_time_s))};
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

RunOutcome run_scenario(const Scenario& scenario, const RunOptions& options) {
  ScenarioRun run(scenario, options);
  const auto wall_start = std::chrono::steady_clock::now();
  const runtime::RunStatus status =
      run.co_simulation().run(run.duration_s(), run.reference(), run.sink());
  const double wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return run.finish(status, wall_time_s);
}

ScenarioRun::ScenarioRun(const Scenario& input, const RunOptions& options)
    : scenario_(input), options_(options) {
  Scenario& scenario = scenario_;
  if (options.compensation) {
    scenario.sim.controller.controller.compensate_estimated_wrench = *options.compensation;
  }
  gain_input_ = gain_check_input(scenario);
  gains_ = check_gains(scenario, gain_input_);
  scenario.sim.fault_sensors = scenario.sensors;
  scenario.sim.fault_seed = scenario.seed;
  if (options.cpus > 0) scenario.sim.cpus = options.cpus;

  co_simulation_ = std::make_unique<runtime::CoSimulation>(
      scenario.sim, build_disturbances(scenario.disturbances, scenario.seed),
      build_sensor(scenario.sensors, scenario.seed));
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    if (scenario.write_log) {
      const runtime::LogLayout layout{
          co_simulation_->rotor_count(), co_simulation_->logged_joint_names(),
          co_simulation_->logs_tool_position(), scenario.sim.physical_wrench};
      if (scenario.log_format == "binary") {
        log_ = std::make_unique<runtime::BinaryLogWriter>(options.out_dir / "log.bin", layout,
                                                          binary_log_header(layout));
      } else {
        log_ = std::make_unique<runtime::CsvLogWriter>(
            options.out_dir / "log.csv", layout.rotor_count, layout.joint_names,
            layout.tool_columns, layout.physical_wrench_columns);
      }
    }
    if (writes_pose_log(scenario, *co_simulation_)) {
      poses_ = std::make_unique<runtime::PoseLogWriter>(
          options.out_dir / "poses.bin", pose_log_header(scenario, *co_simulation_),
          static_cast<int>(co_simulation_->pose_bodies().size()));
      co_simulation_->set_pose_sink(pose_log_every_periods(scenario),
                                    [this](double t_s, const std::vector<Eigen::Isometry3d>& X_W) {
                                      poses_->write(t_s, X_W);
                                    });
    }
  }
  duration_s_ = scenario.duration_s > 0 ? scenario.duration_s : scenario.trajectory.duration_s();
  // The co-simulation refuses a run longer than runtime::kMaxRunPeriods periods: the cast is safe.
  runtime::check_run_length("duration_s", duration_s_, scenario.sim.controller.period_s);
  summary_ = std::make_unique<SummaryAccumulator>(scenario);
  if (options.keep_rows) {
    rows_.reserve(static_cast<std::size_t>(duration_s_ / scenario.sim.controller.period_s) + 2);
  }
}

ScenarioRun::~ScenarioRun() = default;

runtime::ReferenceFunction ScenarioRun::reference() const {
  return [this](double t_s) { return reference_at(scenario_.trajectory, t_s); };
}

runtime::CoSimulation::RowSink ScenarioRun::sink() {
  return [this](const runtime::LogRow& row) {
    if (log_) log_->write(row);
    summary_->add(row);
    if (options_.keep_rows) rows_.push_back(row);
  };
}

RunOutcome ScenarioRun::finish(const runtime::RunStatus& status, double wall_time_s) {
  const Scenario& scenario = scenario_;
  const RunOptions& options = options_;
  const control::GainCheckInput& gain_input = gain_input_;
  const control::GainCheckReport& gains = gains_;
  RunOutcome outcome;
  outcome.status = status;
  outcome.wall_time_s = wall_time_s;
  if (log_) log_->close();
  if (poses_) poses_->close();

  std::tie(outcome.metrics_begin_s, outcome.metrics_end_s) =
      metrics_window(scenario, outcome.status.sim_time_s);
  // Summed over the rows as they came, with the window open at its end: no row lies past it.
  outcome.metrics = summary_->metrics();
  outcome.metrics.t_begin_s = outcome.metrics_begin_s;
  outcome.metrics.t_end_s = outcome.metrics_end_s;
  outcome.passivity = summary_->passivity();

  nlohmann::json& j = outcome.summary;
  j["status"] = outcome.status.status;
  j["reason"] = outcome.status.reason;
  j["sim_time_s"] = outcome.status.sim_time_s;
  j["wall_time_s"] = outcome.wall_time_s;
  j["real_time_factor"] =
      outcome.wall_time_s > 0 ? outcome.status.sim_time_s / outcome.wall_time_s : 0.0;
  j["metrics_window_s"] = {outcome.metrics_begin_s, outcome.metrics_end_s};
  j["joints"] =
      logged_joints_json(co_simulation_->robot_model(), co_simulation_->logged_joint_names());
  add_metrics_json(j, outcome.metrics, outcome.passivity);
  if (scenario.sim.physical_wrench) {
    outcome.physical_wrench = summary_->physical_wrench();
    j["physical_wrench"] = physical_wrench_json(*outcome.physical_wrench);
  }
  if (scenario.disturbances.count("fan") > 0) {
    j["fan_passes"] = fan_passes_json(summary_->fan_passes());
  }
  if (const auto hold = summary_->hold_means()) {
    outcome.hold_mean_f_hat_W_N = hold->f_hat_W_N;
    outcome.hold_mean_f_true_W_N = hold->f_true_W_N;
    j["hold_window_s"] = {hold->a_s, hold->b_s};
    j["hold_mean_f_hat_N"] = vector_json(*outcome.hold_mean_f_hat_W_N);
    j["hold_mean_f_true_N"] = vector_json(*outcome.hold_mean_f_true_W_N);
  }
  if (!scenario.sim.tasks.empty()) add_tasks_json(j, outcome.status, summary_->task_columns());
  if (!scenario.sim.faults.empty()) add_faults_json(j, outcome.status);
  j["seed"] = scenario.seed;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file.string();
  j["scenario_sha256"] = scenario.sha256;
  const InputsDigest inputs = inputs_digest(scenario);
  j["inputs_sha256"] = inputs.sha256;
  nlohmann::json files = nlohmann::json::array();
  for (const InputFile& f : inputs.files) {
    files.push_back({{"role", f.role}, {"file", f.path.string()}, {"sha256", f.sha256}});
  }
  j["inputs"] = files;
  j["controller_handoff"] = outcome.status.controller_handoff;
  j["git_commit"] = kGitCommit;
  j["bullet_version"] = sim::bullet_version();
  j["compensation"] = scenario.sim.controller.controller.compensate_estimated_wrench;
  j["gain_time_scale"] = scenario.gain_time_scale;
  j["gain_check"] = gain_check_json(gains, gain_input.timing, scenario.min_damping_ratio);
  j["version"] = kVersion;
  if (!options.out_dir.empty()) {
    write_file_atomically(options.out_dir / "summary.json", j.dump(2) + "\n");
  }
  return outcome;
}

}  // namespace aerowrench::experiment
