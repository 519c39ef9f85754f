// `aerowrench paper [--out DIR] [--no-plots]`: the paper's case studies A, B and C (Section 7.2),
// each with and without compensation, as shipped and in the variant of
// experiments/paper/variants/realistic.yaml (the motion capture over WiFi). Writes
// DIR/<scenario>/{compensated,uncompensated}/ and DIR/<scenario>_realistic/… (log.csv,
// summary.json), DIR/paper_table.md (our figures beside the paper's, and the targets), and the
// plots of Fig. 3, 5 and 6 as DIR/case_<x>_{errors,rotors,wrench}.png and the energy balance of
// (20) as DIR/case_<x>_passivity.png (docs/passivity.md), drawn by
// scripts/plot_run.py with Debian's /usr/bin/python3 (matplotlib), for the shipped cases. Exit
// code 0 when all twelve runs complete, 1 when one fails, 2 for bad input.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/data_dir.hpp"
#include "experiment/paper_table.hpp"
#include "experiment/paper_variant.hpp"

namespace aerowrench::cli {
namespace {

struct PaperOptions {
  std::string out_dir = "out/paper";
  bool plots = true;
  std::string plot_format = "png";  // png | pdf | svg
};

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// Flies one case with and without compensation into out/<directory>/; false when a run failed.
bool run_case(const experiment::Scenario& s, const std::filesystem::path& out,
              const std::string& directory, const std::string& label,
              experiment::PaperCaseRuns& runs) {
  bool ok = true;
  for (const bool compensate : {true, false}) {
    experiment::RunOptions run_options;
    run_options.compensation = compensate;
    run_options.out_dir = out / directory / (compensate ? "compensated" : "uncompensated");
    experiment::RunOutcome outcome = experiment::run_scenario(s, run_options);
    std::cout << label << (compensate ? " with   " : " without")
              << " compensation: " << outcome.status.status << ", mean |e_p| "
              << 100.0 * outcome.metrics.mean_position_error_m << " cm, mean |e_eta| "
              << outcome.metrics.mean_attitude_error_deg << " deg (" << outcome.wall_time_s
              << " s)\n";
    ok = ok && outcome.status.status == "ok";
    (compensate ? runs.compensated : runs.uncompensated) = std::move(outcome);
  }
  return ok;
}

// Draws the case's figures; returns false (and says why) when they could not be drawn.
bool plot_case(const experiment::PaperCaseRuns& runs, const std::filesystem::path& out,
               const std::string& format) {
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
                              runs.case_name + " (" + runs.scenario + ")' --format " + format;
  std::cout << "paper: plotting case " << runs.case_name << " (scripts/plot_run.py) ...\n";
  std::cout.flush();  // before the script's own output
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
  paper->add_flag("!--no-plots", options->plots, "Skip the plots");
  paper->add_option("--plot-format", options->plot_format, "File format of the plots")
      ->check(CLI::IsMember({"png", "pdf", "svg"}))
      ->capture_default_str();
  paper->callback([options] {
    const int code = guarded([&] {
      const std::filesystem::path out(options->out_dir);
      std::filesystem::create_directories(out);
      const std::filesystem::path paper_dir = experiment::data_dir() / "experiments" / "paper";
      experiment::PaperVariant variant =
          experiment::load_paper_variant(paper_dir / "variants" / "realistic.yaml");
      std::vector<experiment::PaperCaseRuns> all, realistic;
      bool all_ok = true;
      for (const auto& [letter, scenario] :
           {std::pair{"A", "case_a_circle"}, std::pair{"B", "case_b_pendulum"},
            std::pair{"C", "case_c_fan"}}) {
        const std::filesystem::path file = paper_dir / (std::string(scenario) + ".yaml");
        experiment::PaperCaseRuns& ideal = all.emplace_back();
        ideal.case_name = letter;
        ideal.scenario = scenario;
        all_ok = run_case(experiment::load_scenario(file, {kPhysicalWrench}), out, scenario,
                          std::string("case ") + letter, ideal) &&
                 all_ok;
        experiment::PaperCaseRuns& gap = realistic.emplace_back();
        gap.case_name = letter;
        gap.scenario = std::string(scenario) + "_" + variant.name;
        std::vector<std::string> gap_overrides = variant.overrides;
        gap_overrides.push_back(kPhysicalWrench);
        all_ok = run_case(experiment::load_scenario(file, gap_overrides), out, gap.scenario,
                          std::string("case ") + letter + " " + variant.name, gap) &&
                 all_ok;
      }
      const std::string table = experiment::paper_table_markdown(all, realistic, variant);
      experiment::write_file_atomically(out / "paper_table.md", table);
      std::cout << "\n" << table << "\nwrote " << (out / "paper_table.md").string() << "\n";
      if (options->plots) {
        for (const auto& runs : all) {
          if (plot_case(runs, out, options->plot_format)) {
            std::cout << "wrote " << (out / "case_").string()
                      << "*_{errors,rotors,wrench,passivity,sources}." << options->plot_format
                      << " for case " << runs.case_name << "\n";
          }
        }
      }
      return all_ok ? kExitOk : kExitRunFailed;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
