// `aerowrench report DIR [--no-plots]`: DIR/report.md, the per-value statistics of a batch
// (experiment/batch_report.hpp), and DIR/plots/*.png drawn by scripts/plot_batch.py with Debian's
// /usr/bin/python3 (which has matplotlib). Exit code 0, 2 when DIR is not a batch.

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/batch.hpp"
#include "experiment/batch_report.hpp"
#include "experiment/data_dir.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "experiment/yaml_reader.hpp"

namespace aerowrench::cli {
namespace {

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto no_plots = std::make_shared<bool>(false);
  auto plot_format = std::make_shared<std::string>("png");
  CLI::App* report = app.add_subcommand("report", "Summarize a batch: DIR/report.md and plots");
  report->add_option("dir", *dir, "Batch directory (or the output of merge)")->required();
  report->add_flag("--no-plots", *no_plots, "Only the Markdown, no plots");
  report->add_option("--plot-format", *plot_format, "File format of the plots")
      ->check(CLI::IsMember({"png", "pdf", "svg"}))
      ->capture_default_str();
  report->callback([dir, no_plots, plot_format] {
    const int code = guarded([&] {
      const std::filesystem::path root(*dir);
      const nlohmann::json manifest = experiment::read_batch_manifest(root);
      experiment::ResultsTable table;
      try {
        table = experiment::read_results(root / "results.csv");
      } catch (const std::runtime_error& e) {
        throw experiment::ScenarioError(e.what());
      }
      std::vector<std::string> plots;
      if (!*no_plots) {
        const std::filesystem::path script = experiment::data_dir() / "scripts" / "plot_batch.py";
        const std::string command = "/usr/bin/python3 " + shell_quote(script.string()) + " " +
                                    shell_quote(root.string()) + " --format " + *plot_format;
        std::cout << "report: plotting " << root.string() << "/plots (scripts/plot_batch.py) ...\n";
        std::cout.flush();  // before the script's own output
        if (std::system(command.c_str()) != 0)
          std::cerr << "report: plotting failed (" << command << "); report without plots\n";
        if (std::filesystem::is_directory(root / "plots")) {
          for (const auto& entry : std::filesystem::directory_iterator(root / "plots")) {
            if (entry.path().extension() == "." + *plot_format)
              plots.push_back("plots/" + entry.path().filename().string());
          }
        }
        std::sort(plots.begin(), plots.end());
      }
      experiment::write_file_atomically(root / "report.md",
                                        experiment::batch_report_markdown(manifest, table, plots));
      std::cout << "wrote " << (root / "report.md").string() << " (" << table.rows.size()
                << " runs, " << plots.size() << " plots)\n";
      return kExitOk;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace aerowrench::cli
