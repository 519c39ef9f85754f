// `aerowrench run [SCENARIO.yaml] [--out DIR] [--set key.path=value]... [--no-compensation]`:
// one run of a scenario (experiment/runner.hpp). Without a scenario it runs the default one,
// the paper's case study A. Prints the summary; exit code 0 when the run is ok, 1 when it
// failed (diverged, crashed, NaN, saturated), 2 for bad input.

#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/runner.hpp"

namespace aerowrench::cli {
namespace {

struct RunCommandOptions {
  std::string scenario;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool no_compensation = false;
};

void print_summary(const experiment::RunOutcome& outcome, const std::string& out_dir) {
  const auto& j = outcome.summary;
  std::cout << std::fixed << std::setprecision(4) << "scenario            "
            << j["scenario"].get<std::string>() << " (compensation "
            << (j["compensation"].get<bool>() ? "on" : "off") << ")\n"
            << "status              " << outcome.status.status
            << (outcome.status.reason.empty() ? "" : ": " + outcome.status.reason) << "\n"
            << "sim time            " << outcome.status.sim_time_s << " s in "
            << outcome.wall_time_s << " s (" << std::setprecision(1)
            << j["real_time_factor"].get<double>() << "x real time)\n"
            << std::setprecision(4) << "metrics window      [" << outcome.metrics_begin_s << ", "
            << outcome.metrics_end_s << "] s\n"
            << "position error      mean " << outcome.metrics.mean_position_error_m << " m, max "
            << outcome.metrics.max_position_error_m << " m\n"
            << "attitude error      mean " << outcome.metrics.mean_attitude_error_deg
            << " deg, max " << outcome.metrics.max_attitude_error_deg << " deg\n"
            << "estimator error     force rms " << outcome.metrics.estimator_force_rms_error_N
            << " N, moment rms " << outcome.metrics.estimator_moment_rms_error_Nm << " N m\n"
            << "estimator fidelity  " << outcome.metrics.estimator_fidelity_rel_rms
            << " (relative rms vs truth through G(s))\n";
  if (outcome.hold_mean_f_hat_W_N) {
    std::cout << "hold window         mean f_hat = [" << outcome.hold_mean_f_hat_W_N->transpose()
              << "] N, true [" << outcome.hold_mean_f_true_W_N->transpose() << "] N\n";
  }
  if (!out_dir.empty())
    std::cout << "wrote               " << out_dir << "/{log.csv,summary.json}\n";
  if (outcome.status.handoff_fell_back) {
    std::cerr << "warning: runtime.handoff = spin needs 2 CPUs for the run: the controller steps "
                 "ran on the sim thread instead (same results; two threads spinning on one core "
                 "run 70-280x slower). summary.json controller_handoff: "
              << outcome.status.controller_handoff << "\n";
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one scenario and write log.csv and summary.json");
  run->add_option("scenario", options->scenario,
                  "Scenario YAML (default: " + experiment::default_scenario_path().string() + ")");
  run->add_option("--out", options->out_dir, "Output directory (default: out/<scenario name>)");
  run->add_option("--set", options->overrides,
                  "Override a scenario key: key.path=value (repeatable)");
  run->add_flag("--no-compensation", options->no_compensation,
                "Fly without compensating the estimated wrench (Remark 4)");
  run->callback([options] {
    const int code = guarded([&] {
      const std::filesystem::path file = options->scenario.empty()
                                             ? experiment::default_scenario_path()
                                             : std::filesystem::path(options->scenario);
      const experiment::Scenario scenario = experiment::load_scenario(file, options->overrides);
      experiment::RunOptions run_options;
      run_options.out_dir = options->out_dir.empty() ? std::filesystem::path("out") / scenario.name
                                                     : std::filesystem::path(options->out_dir);
      if (options->no_compensation) run_options.compensation = false;
      const experiment::RunOutcome outcome = experiment::run_scenario(scenario, run_options);
      print_summary(outcome, run_options.out_dir.string());
      return outcome.status.status == "ok" ? kExitOk : kExitRunFailed;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
