// `aerowrench paper [--out DIR] [--no-plots]`: the paper's case studies A, B and C (Section 7.2),
// each with and without compensation. Writes DIR/<scenario>/{compensated,uncompensated}/ (log.csv,
// summary.json), DIR/paper_table.md (our figures beside the paper's, and the targets), and the
// plots of Fig. 3, 5 and 6 as DIR/case_<x>_{errors,rotors,wrench}.png and the energy balance of
// (20) as DIR/case_<x>_passivity.png (docs/passivity.md), drawn by
// scripts/plot_run.py with Debian's /usr/bin/python3 (matplotlib). Exit code 0 when all six
// runs complete, 1 when one fails, 2 for bad input.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/data_dir.hpp"
#include "experiment/paper_table.hpp"

namespace aerowrench::cli {
namespace {

struct PaperOptions {
  std::string out_dir = "out/paper";
  bool plots = true;
};

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// Draws the case's figures; returns false (and says why) when they could not be drawn.
bool plot_case(const experiment::PaperCaseRuns& runs, const std::filesystem::path& out) {
  const std::filesystem::path python = "/usr/bin/python3";
  const std::filesystem::path script = experiment::data_dir() / "scripts" / "plot_run.py";
  if (!std::filesystem::exists(python)) {
    std::cerr << "paper: " << python << " not found (scripts/install-deps.sh installs it); "
              << "no plots\n";
    return false;
  }
  const std::filesystem::path dir = out / runs.scenario;
  std::string letter = runs.case_name;
  for (char& c : letter) c = static_cast<char>(std::tolower(c));
  const std::string command = quoted(python) + " " + quoted(script) + " --compensated " +
                              quoted(dir / "compensated") + " --uncompensated " +
                              quoted(dir / "uncompensated") + " --out " +
                              quoted(out / ("case_" + letter)) + " --title 'Case " +
                              runs.case_name + " (" + runs.scenario + ")'";
  if (std::system(command.c_str()) != 0) {
    std::cerr << "paper: plotting case " << runs.case_name << " failed: " << command << "\n";
    return false;
  }
  return true;
}

}  // namespace

void add_paper_command(CLI::App& app) {
  auto options = std::make_shared<PaperOptions>();
  CLI::App* paper = app.add_subcommand(
      "paper", "Run the paper's case studies A, B, C with and without compensation; table, plots");
  paper->add_option("--out", options->out_dir, "Output directory")->capture_default_str();
  paper->add_flag("!--no-plots", options->plots, "Skip the PNG plots");
  paper->callback([options] {
    const int code = guarded([&] {
      const std::filesystem::path out(options->out_dir);
      std::filesystem::create_directories(out);
      std::vector<experiment::PaperCaseRuns> all;
      bool all_ok = true;
      for (const auto& [letter, scenario] :
           {std::pair{"A", "case_a_circle"}, std::pair{"B", "case_b_pendulum"},
            std::pair{"C", "case_c_fan"}}) {
        const experiment::Scenario s = experiment::load_scenario(
            experiment::data_dir() / "experiments" / "paper" / (std::string(scenario) + ".yaml"));
        experiment::PaperCaseRuns runs{letter, scenario, {}, {}};
        for (const bool compensate : {true, false}) {
          experiment::RunOptions run_options;
          run_options.compensation = compensate;
          run_options.out_dir = out / scenario / (compensate ? "compensated" : "uncompensated");
          experiment::RunOutcome outcome = experiment::run_scenario(s, run_options);
          std::cout << "case " << letter << (compensate ? " with   " : " without")
                    << " compensation: " << outcome.status.status << ", mean |e_p| "
                    << 100.0 * outcome.metrics.mean_position_error_m << " cm, mean |e_eta| "
                    << outcome.metrics.mean_attitude_error_deg << " deg (" << outcome.wall_time_s
                    << " s)\n";
          all_ok = all_ok && outcome.status.status == "ok";
          (compensate ? runs.compensated : runs.uncompensated) = std::move(outcome);
        }
        all.push_back(std::move(runs));
      }
      const std::string table = experiment::paper_table_markdown(all);
      experiment::write_file_atomically(out / "paper_table.md", table);
      std::cout << "\n" << table << "\nwrote " << (out / "paper_table.md").string() << "\n";
      if (options->plots) {
        for (const auto& runs : all) {
          if (plot_case(runs, out)) {
            std::cout << "wrote " << (out / "case_").string()
                      << "*_{errors,rotors,wrench,passivity}.png for case " << runs.case_name
                      << "\n";
          }
        }
      }
      return all_ok ? kExitOk : kExitRunFailed;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
