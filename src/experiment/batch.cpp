#include "experiment/batch.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <set>

#include "aerowrench/version.hpp"
#include "experiment/results_table.hpp"
#include "experiment/run_pool.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "experiment/yaml_reader.hpp"
#include "runtime/lockstep_worker.hpp"

namespace aerowrench::experiment {
namespace {

using Clock = std::chrono::steady_clock;

// The overrides a run's scenario gets: the sweep's fixed ones, then the run's settings.
std::vector<std::string> run_overrides(const Sweep& sweep, const SweepRun& run,
                                       bool drop_test_fault) {
  std::vector<std::string> out = sweep.fixed_overrides;
  for (const auto& s : run.settings) {
    if (drop_test_fault && s.key == kTestFaultKey) continue;
    out.push_back(s.key + "=" + s.text);
  }
  return out;
}

nlohmann::json make_manifest(const Sweep& sweep, const BatchOptions& options,
                             const std::vector<std::string>& columns, std::size_t shard_runs) {
  nlohmann::json j;
  j["name"] = sweep.name;
  j["description"] = sweep.description;
  j["sweep_file"] = sweep.file.string();
  j["sweep_sha256"] = sweep.sha256;
  j["base"] = sweep.base.string();
  j["fixed_overrides"] = sweep.fixed_overrides;
  j["parameters"] = sweep.parameters;
  j["columns"] = columns;
  j["total_runs"] = sweep.runs.size();
  j["shard"] = {{"index", options.shard_index}, {"count", options.shard_count}};
  j["shard_runs"] = shard_runs;
  j["version"] = kVersion;
  return j;
}

// What a finished child left: its status, reason and summary.json (null without one).
struct Finished {
  std::string status;
  std::string reason;
  nlohmann::json summary;
};

std::string last_output_line(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return last;
}

std::optional<nlohmann::json> read_summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json", std::ios::binary);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

Finished from_summary(const nlohmann::json& summary) {
  Finished f;
  f.status = summary.value("status", std::string("error"));
  f.reason = summary.value("reason", std::string());
  f.summary = summary;
  return f;
}

// The row's status of a run that ended in the pool (docs/batch.md), `dir` its directory.
Finished finished_run(const RunPool::Ended& ended, double timeout_s,
                      const std::filesystem::path& dir) {
  if (ended.timed_out) {
    return {"timeout",
            "no result after the per-run timeout of " + format_number(timeout_s) + " s; killed",
            nullptr};
  }
  if (WIFSIGNALED(ended.wait_status)) {
    const int signal = WTERMSIG(ended.wait_status);
    return {"crashed_process",
            "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")", nullptr};
  }
  if (const auto summary = read_summary(dir)) return from_summary(*summary);
  const int code = WIFEXITED(ended.wait_status) ? WEXITSTATUS(ended.wait_status) : -1;
  return {"error", "exit code " + std::to_string(code) + ": " + last_output_line(dir / "run.log"),
          nullptr};
}

// One run in this process, on `cpus` CPUs: the exit code of `aerowrench run` (0 ok, 1 failed
// run, 2 bad input).
int run_here(const Sweep& sweep, const SweepRun& run, const std::filesystem::path& dir, int cpus) {
  int code = 1;
  try {
    std::vector<std::string> overrides = run_overrides(sweep, run, false);
    apply_test_fault(overrides);
    const Scenario scenario = load_scenario(sweep.base, overrides);
    RunOptions run_options;
    run_options.out_dir = dir;
    run_options.cpus = cpus;
    const RunOutcome outcome = run_scenario(scenario, run_options);
    std::cout << outcome.status.status
              << (outcome.status.reason.empty() ? "" : ": " + outcome.status.reason) << "\n";
    code = outcome.status.status == "ok" ? 0 : 1;
  } catch (const ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    code = 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    code = 2;
  } catch (const std::exception& e) {
    std::cerr << "aerowrench: " << e.what() << "\n";
  }
  std::cout.flush();
  std::cerr.flush();
  return code;
}

std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  }
  return buffer;
}

}  // namespace

void apply_test_fault(std::vector<std::string>& overrides) {
  if (!test_faults_enabled()) return;
  const std::string prefix = std::string(kTestFaultKey) + "=";
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    if (it->rfind(prefix, 0) != 0) continue;
    const std::string fault = it->substr(prefix.size());
    overrides.erase(it);
    if (fault == "crash") {
      ::signal(SIGSEGV, SIG_DFL);
      ::raise(SIGSEGV);
    }
    if (fault == "hang") {
      for (;;) ::pause();
    }
    return;
  }
}

std::filesystem::path run_directory(const std::filesystem::path& out_dir, const std::string& id) {
  return out_dir / "runs" / id;
}

nlohmann::json read_batch_manifest(const std::filesystem::path& out_dir) {
  std::ifstream in(out_dir / "batch.json", std::ios::binary);
  if (!in) throw ScenarioError((out_dir / "batch.json").string() + ": no batch here (missing)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ScenarioError((out_dir / "batch.json").string() + ": not valid JSON: " + e.what());
  }
}

BatchResult run_batch(const Sweep& sweep, const BatchOptions& options) {
  if (options.out_dir.empty()) throw ScenarioError("batch: an output directory is required");
  if (options.jobs < 1) throw ScenarioError("batch: --jobs must be >= 1");
  if (options.shard_count < 1 || options.shard_index < 1 ||
      options.shard_index > options.shard_count) {
    throw ScenarioError("batch: --shard " + std::to_string(options.shard_index) + "/" +
                        std::to_string(options.shard_count) + ": expected I/N with 1 <= I <= N");
  }
  const double timeout_s = options.timeout_s.value_or(sweep.timeout_s);
  const std::vector<SweepRun> runs = shard_runs(sweep, options.shard_index, options.shard_count);
  const std::vector<std::string> columns = result_columns(sweep.parameters);
  const std::filesystem::path results = options.out_dir / "results.csv";
  const std::filesystem::path manifest_file = options.out_dir / "batch.json";
  const nlohmann::json manifest = make_manifest(sweep, options, columns, runs.size());

  // The directory: new, or a resume of the same sweep and shard.
  BatchResult result;
  result.total = runs.size();
  std::set<std::string> recorded;
  const bool existing = std::filesystem::exists(manifest_file) || std::filesystem::exists(results);
  if (existing && !options.resume) {
    throw ScenarioError(options.out_dir.string() +
                        " already holds a batch; use --resume to continue it, or another --out");
  }
  if (existing) {
    const nlohmann::json old = read_batch_manifest(options.out_dir);
    for (const char* key : {"sweep_sha256", "shard", "columns"}) {
      if (old.value(key, nlohmann::json()) != manifest[key]) {
        throw ScenarioError(manifest_file.string() + ": '" + key + "' is " +
                            old.value(key, nlohmann::json()).dump() + ", this batch has " +
                            manifest[key].dump() + ": --resume needs the same sweep and shard");
      }
    }
  }
  const bool drop_fault = test_faults_enabled();
  // Every scenario must parse before anything runs (bad input stops the batch, exit code 2).
  std::vector<const SweepRun*> pending;
  if (existing && std::filesystem::exists(results)) {
    ResultsTable table;
    try {
      table = read_results(results, /*repair=*/true);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(e.what());
    }
    if (table.header != columns)
      throw ScenarioError(results.string() + ": its header is not this batch's columns");
    const std::size_t status = table.column("status");
    for (const auto& row : table.rows) {
      if (!recorded.insert(row[1]).second)
        throw ScenarioError(results.string() + ": run " + row[1] + " appears twice");
      if (row[status] != "ok") ++result.failed;
    }
  }
  for (const auto& run : runs) {
    if (recorded.count(run.id)) {
      ++result.skipped;
      continue;
    }
    try {
      load_scenario(sweep.base, run_overrides(sweep, run, drop_fault));
    } catch (const ScenarioError& e) {
      std::string settings;
      for (const auto& o : run.overrides()) settings += " --set " + o;
      throw ScenarioError(sweep.file.string() + ": run " + std::to_string(run.index) + " (id " +
                          run.id + (settings.empty() ? "" : "," + settings) + "): " + e.what());
    }
    pending.push_back(&run);
  }
  std::filesystem::create_directories(options.out_dir / "runs");
  if (!existing) write_file_atomically(manifest_file, manifest.dump(2) + "\n");

  ResultsAppender appender(results, columns);
  const auto record = [&](const SweepRun& run, const Finished& f) {
    appender.append(
        result_row(columns, run.index, run.id, f.status, f.reason, run.settings, f.summary));
    if (f.status != "ok") ++result.failed;
  };
  // Runs that finished after the last row was written (the batch was killed in between).
  std::vector<const SweepRun*> to_run;
  for (const SweepRun* run : pending) {
    const auto summary =
        options.resume ? read_summary(run_directory(options.out_dir, run->id)) : std::nullopt;
    if (summary) {
      record(*run, from_summary(*summary));
      ++result.recovered;
    } else {
      to_run.push_back(run);
    }
  }

  const Clock::time_point start = Clock::now();
  Clock::time_point last_progress = start - std::chrono::seconds(1);
  const auto print_progress = [&](bool final_line, std::size_t running) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const std::size_t done = result.skipped + result.recovered + result.ran;
    std::string eta = "?";
    if (result.ran > 0) {
      eta = duration_text(elapsed / static_cast<double>(result.ran) *
                          static_cast<double>(result.total - done));
    }
    std::cerr << "\r\x1b[K" << sweep.name << ": " << done << "/" << result.total << " done, "
              << result.failed << " failed, " << running << " running, "
              << (final_line ? "took " + duration_text(elapsed) : "ETA " + eta)
              << (final_line ? "\n" : "") << std::flush;
  };
  {
    // Each run's share of the CPUs: with a job per core, the controller thread of a run has no
    // core of its own (lockstep_worker.hpp).
    const int cpus_per_run =
        std::max(1, runtime::cpus_of_this_process() / static_cast<int>(options.jobs));
    RunPool pool(options.jobs, timeout_s, [&](std::uint32_t index) {
      const SweepRun& run = *to_run[index];
      const std::filesystem::path dir = run_directory(options.out_dir, run.id);
      if (!redirect_output(dir / "run.log")) return 127;
      return run_here(sweep, run, dir, cpus_per_run);
    });
    std::uint32_t next = 0;
    while (next < to_run.size() || pool.running() > 0) {
      for (; !pool.full() && next < to_run.size(); ++next) {
        const SweepRun& run = *to_run[next];
        const std::filesystem::path dir = run_directory(options.out_dir, run.id);
        std::filesystem::create_directories(dir);
        if (options.executable.empty()) {
          pool.start_in_worker(next);
          continue;
        }
        std::vector<std::string> argv = {options.executable.string(),
                                         "batch-run",
                                         sweep.base.string(),
                                         "--out",
                                         dir.string(),
                                         "--cpus",
                                         std::to_string(cpus_per_run)};
        for (const auto& o : run_overrides(sweep, run, false)) {
          argv.push_back("--set");
          argv.push_back(o);
        }
        pool.start_exec(next, argv, dir / "run.log");
      }
      // Until a run ends, a deadline passes or it is time for the next progress line.
      for (const RunPool::Ended& ended : pool.wait(std::chrono::milliseconds(250))) {
        const SweepRun& run = *to_run[ended.index];
        record(run, finished_run(ended, timeout_s, run_directory(options.out_dir, run.id)));
        ++result.ran;
      }
      const Clock::time_point now = Clock::now();
      if (options.progress && now - last_progress > std::chrono::milliseconds(250)) {
        print_progress(false, pool.running());
        last_progress = now;
      }
    }
  }  // the pool retires its idle workers
  if (options.progress) print_progress(true, 0);

  // Sorted by run index, so the file does not depend on the order the runs finished in.
  ResultsTable table = read_results(results);
  std::set<std::string> ids;
  for (const auto& row : table.rows) ids.insert(row[1]);
  for (const auto& run : runs) {
    if (!ids.count(run.id))
      throw std::runtime_error(results.string() + ": run " + run.id + " has no row");
  }
  write_results_sorted(results, std::move(table));
  return result;
}

}  // namespace aerowrench::experiment
