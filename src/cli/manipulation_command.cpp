// `aerowrench manipulation [--out DIR] [--no-plots]`: the manipulation experiments of issue 5
// (experiments/manipulation/{arm_swing, pick_and_place, payload_drop}.yaml), each with and
// without compensation. Writes DIR/<experiment>/{with,without}/ (log.csv, summary.json),
// DIR/manipulation_table.md (experiment/manipulation_table.hpp: our figures beside the targets,
// read back from the summaries) and per experiment the plots DIR/<experiment>_{path,joints,
// wrench}.png, drawn by scripts/plot_manipulation.py with Debian's /usr/bin/python3
// (matplotlib). Exit code 0 when all six runs complete, 1 when one fails, 2 for bad input.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/data_dir.hpp"
#include "experiment/manipulation_table.hpp"
#include "experiment/runner.hpp"

namespace aerowrench::cli {
namespace {

struct ManipulationOptions {
  std::string out_dir = "out/manipulation";
  bool plots = true;
  std::string plot_format = "png";  // png | pdf | svg
};

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// Draws the experiment's figures; returns false (and says why) when they could not be drawn.
bool plot_experiment(const std::string& name, const std::filesystem::path& out,
                     const std::string& format) {
  const std::filesystem::path python = "/usr/bin/python3";
  const std::filesystem::path script = experiment::data_dir() / "scripts" / "plot_manipulation.py";
  if (!std::filesystem::exists(python)) {
    std::cerr << "manipulation: " << python << " not found (scripts/install-deps.sh installs it); "
              << "no plots\n";
    return false;
  }
  const std::string command = quoted(python) + " " + quoted(script) + " --with " +
                              quoted(out / name / "with") + " --without " +
                              quoted(out / name / "without") + " --out " + quoted(out / name) +
                              " --title '" + name + "' --format " + format;
  std::cout << "manipulation: plotting " << name << " (scripts/plot_manipulation.py) ...\n";
  std::cout.flush();  // before the script's own output
  if (std::system(command.c_str()) != 0) {
    std::cerr << "manipulation: plotting " << name << " failed: " << command << "\n";
    return false;
  }
  return true;
}

}  // namespace

void add_manipulation_command(CLI::App& app) {
  auto options = std::make_shared<ManipulationOptions>();
  CLI::App* command = app.add_subcommand(
      "manipulation",
      "Run the manipulation experiments with and without compensation; table, plots");
  command->add_option("--out", options->out_dir, "Output directory")->capture_default_str();
  command->add_flag("!--no-plots", options->plots, "Skip the plots");
  command->add_option("--plot-format", options->plot_format, "File format of the plots")
      ->check(CLI::IsMember({"png", "pdf", "svg"}))
      ->capture_default_str();
  command->callback([options] {
    const int code = guarded([&] {
      const std::filesystem::path out(options->out_dir);
      std::filesystem::create_directories(out);
      std::vector<experiment::ManipulationCase> cases;
      bool all_ok = true;
      for (const std::string name : {"arm_swing", "pick_and_place", "payload_drop"}) {
        const experiment::Scenario s = experiment::load_scenario(
            experiment::data_dir() / "experiments" / "manipulation" / (name + ".yaml"),
            {kPhysicalWrench});
        for (const bool compensate : {true, false}) {
          experiment::RunOptions run_options;
          run_options.compensation = compensate;
          run_options.out_dir = out / name / (compensate ? "with" : "without");
          const experiment::RunOutcome outcome = experiment::run_scenario(s, run_options);
          std::cout << name << (compensate ? " with   " : " without")
                    << " compensation: " << outcome.status.status << ", tasks "
                    << (outcome.status.tasks_ok ? "ok" : "not all ok") << ", mean |e_p| "
                    << 100.0 * outcome.metrics.mean_position_error_m << " cm ("
                    << outcome.wall_time_s << " s)\n";
          all_ok = all_ok && outcome.status.status == "ok";
        }
        cases.push_back(experiment::read_manipulation_case(name, out / name,
                                                           experiment::manipulation_targets(s)));
      }
      const std::string table = experiment::manipulation_table_markdown(cases);
      experiment::write_file_atomically(out / "manipulation_table.md", table);
      std::cout << "\n" << table << "\nwrote " << (out / "manipulation_table.md").string() << "\n";
      if (options->plots) {
        for (const auto& c : cases) {
          if (plot_experiment(c.name, out, options->plot_format)) {
            std::cout << "wrote " << (out / c.name).string() << "_{path,joints,wrench}."
                      << options->plot_format << "\n";
          }
        }
      }
      return all_ok ? kExitOk : kExitRunFailed;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
