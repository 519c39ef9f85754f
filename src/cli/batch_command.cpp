// `aerowrench batch SWEEP.yaml --out DIR [--jobs N] [--shard I/N] [--resume [--retry failed]]
// [--timeout S] [--progress-every S] [--set key.path=value]...`: every run of a sweep
// (experiment/sweep.hpp), each in a child process (experiment/batch.hpp), rows in DIR/results.csv.
// Exit code 0 when every run of the shard has its row (failed runs are results, not errors), 2 for
// bad input, 1 otherwise (a SIGTERM that stopped it included: the runs it stopped have timeout
// rows).
//
// Also the hidden `aerowrench batch-run SCENARIO --out DIR [--set k=v]...` that the batch execs
// for one run with --exec-per-run: `run` without the printout, plus the test-only fault hook
// (docs/batch.md). By default the batch forks itself per run instead.

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "experiment/batch.hpp"
#include "experiment/runner.hpp"
#include "experiment/sweep.hpp"
#include "runtime/lockstep_worker.hpp"

namespace aerowrench::cli {
namespace {

struct BatchCommandOptions {
  std::string sweep;
  std::string out_dir;
  std::size_t jobs = 0;
  std::string shard = "1/1";
  bool resume = false;
  std::string retry;
  bool exec_per_run = false;
  double timeout_s = -1.0;
  double progress_every_s = 10.0;
  std::vector<std::string> overrides;
};

struct BatchRunOptions {
  std::string scenario;
  std::string out_dir;
  std::vector<std::string> overrides;
  int cpus = 0;  // the run's share of the CPUs (the batch passes it)
};

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t used_i = 0, used_n = 0;
      const std::string i_text = text.substr(0, slash), n_text = text.substr(slash + 1);
      const unsigned long i = std::stoul(i_text, &used_i), n = std::stoul(n_text, &used_n);
      if (used_i == i_text.size() && used_n == n_text.size() && n >= 1 && i >= 1 && i <= n)
        return {i, n};
    }
  } catch (const std::logic_error&) {
  }
  throw experiment::ScenarioError("--shard '" + text + "': expected I/N with 1 <= I <= N");
}

void add_batch_run_command(CLI::App& app) {
  auto options = std::make_shared<BatchRunOptions>();
  CLI::App* run = app.add_subcommand("batch-run", "One run of a batch (internal)");
  run->group("");  // hidden from --help
  run->add_option("scenario", options->scenario)->required();
  run->add_option("--out", options->out_dir)->required();
  run->add_option("--set", options->overrides);
  run->add_option("--cpus", options->cpus);
  run->callback([options] {
    const int code = guarded([&] {
      experiment::apply_test_fault(options->overrides);
      const experiment::Scenario scenario =
          experiment::load_scenario(options->scenario, options->overrides);
      experiment::RunOptions run_options;
      run_options.out_dir = options->out_dir;
      run_options.cpus = options->cpus;
      const experiment::RunOutcome outcome = experiment::run_scenario(scenario, run_options);
      std::cout << outcome.status.status
                << (outcome.status.reason.empty() ? "" : ": " + outcome.status.reason) << "\n";
      return outcome.status.status == "ok" ? kExitOk : kExitRunFailed;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto options = std::make_shared<BatchCommandOptions>();
  CLI::App* batch = app.add_subcommand(
      "batch", "Run every run of a sweep, each in its own process; rows in DIR/results.csv");
  batch->add_option("sweep", options->sweep, "Sweep YAML (docs/batch.md)")->required();
  batch->add_option("--out", options->out_dir, "Output directory")->required();
  batch->add_option("--jobs", options->jobs, "Runs at once (default: one per core)");
  batch->add_option("--shard", options->shard,
                    "Run only shard I of N: the runs with index % N == I - 1 (default 1/1)");
  batch->add_flag("--resume", options->resume,
                  "Continue a batch in DIR: keep its rows, run only what has none");
  batch->add_option("--retry", options->retry,
                    "With --resume: 'failed' runs again the runs whose process crashed, timed out "
                    "or left no summary (their rows are replaced)");
  batch->add_option("--timeout", options->timeout_s,
                    "Per-run timeout [s] (default: the sweep's timeout_s, 600; 0: none)");
  batch->add_option("--progress-every", options->progress_every_s,
                    "Seconds between progress lines on stderr when it is not a terminal (default "
                    "10); a terminal's line is redrawn every 0.25 s");
  batch->add_option("--set", options->overrides,
                    "Override a scenario key in every run: key.path=value (repeatable)");
  batch->add_flag("--exec-per-run", options->exec_per_run,
                  "Start a fresh aerowrench per run (exec) instead of a fork of the batch");
  batch->callback([options] {
    const int code = guarded([&] {
      const auto [shard_index, shard_count] = parse_shard(options->shard);
      const experiment::Sweep sweep = experiment::load_sweep(options->sweep, options->overrides);
      experiment::BatchOptions batch_options;
      batch_options.out_dir = options->out_dir;
      if (options->exec_per_run)
        batch_options.executable = std::filesystem::read_symlink("/proc/self/exe");
      batch_options.jobs = options->jobs > 0
                               ? options->jobs
                               : static_cast<std::size_t>(runtime::cpus_of_this_process());
      batch_options.shard_index = shard_index;
      batch_options.shard_count = shard_count;
      batch_options.resume = options->resume;
      if (!options->retry.empty()) {
        if (options->retry != "failed") {
          throw experiment::ScenarioError("--retry '" + options->retry + "': expected failed");
        }
        if (!options->resume) {
          throw experiment::ScenarioError("--retry failed: needs --resume (it continues a batch)");
        }
        batch_options.retry_failed = true;
      }
      if (options->timeout_s >= 0.0) batch_options.timeout_s = options->timeout_s;
      batch_options.progress = ::isatty(STDERR_FILENO) == 1
                                   ? experiment::BatchOptions::Progress::terminal
                                   : experiment::BatchOptions::Progress::lines;
      batch_options.progress_interval_s = options->progress_every_s;
      const experiment::BatchResult result = experiment::run_batch(sweep, batch_options);
      std::cout << sweep.name << ": " << result.total << " runs";
      if (shard_count > 1) std::cout << " in shard " << shard_index << "/" << shard_count;
      std::cout << " (" << result.ran << " run now, " << result.skipped << " already recorded, "
                << result.recovered << " recovered";
      if (batch_options.retry_failed) std::cout << ", " << result.retried << " retried";
      std::cout << "), " << result.failed << " not ok; "
                << (std::filesystem::path(options->out_dir) / "results.csv").string() << "\n";
      if (result.stopped) {
        std::cerr << "batch: stopped by SIGTERM; the runs it stopped have status timeout: "
                     "--resume --retry failed runs them\n";
        return kExitRunFailed;
      }
      return kExitOk;
    });
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
  add_batch_run_command(app);
}

}  // namespace aerowrench::cli
