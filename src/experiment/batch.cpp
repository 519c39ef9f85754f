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
#include "experiment/sigterm_stop.hpp"
#include "experiment/yaml_reader.hpp"
#include "runtime/lockstep_worker.hpp"

namespace aerowrench::experiment {
namespace {

using Clock = std::chrono::steady_clock;

// The overrides a run's scenario gets: the sweep's fixed ones, then the run's settings.
std::vector<std::string> run_overrides(const Sweep& sweep, const SweepRun& run,
                                       bool drop_test_fault) {
  std::vector<std::string> out = sweep.fixed_overrides;
  for (const auto& s : sweep.settings(run)) {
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
  j["parameters"] = sweep.parameters();
  j["columns"] = columns;
  j["total_runs"] = sweep.runs.size();
  j["shard"] = {{"index", options.shard_index}, {"count", options.shard_count}};
  j["shard_runs"] = shard_runs;
  j["version"] = kVersion;
  return j;
}

// What a finished run left: its status, reason and summary.json (null without one).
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

// The progress of BatchOptions::progress on stderr.
class Progress {
 public:
  using Style = BatchOptions::Progress;
  Progress(const std::string& name, const BatchResult& result, Style style, double interval_s)
      : name_(name),
        result_(result),
        style_(style),
        lines_interval_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(interval_s))) {
    // A terminal's line is drawn at once; the first of the lines comes after an interval.
    last_ = style == Style::terminal ? start_ - interval() : start_;
  }

  void update(std::size_t running) {
    const Clock::time_point now = Clock::now();
    if (style_ == Style::none || now - last_ < interval()) return;
    print(running, false);
    last_ = now;
  }
  void finish() const {
    if (style_ != Style::none) print(0, true);
  }

 private:
  void print(std::size_t running, bool final_line) const {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const std::size_t done = result_.skipped + result_.recovered + result_.ran;
    std::string eta = "?";
    if (result_.ran > 0) {
      eta = duration_text(elapsed / static_cast<double>(result_.ran) *
                          static_cast<double>(result_.total - done));
    }
    const bool terminal = style_ == Style::terminal;
    std::cerr << (terminal ? "\r\x1b[K" : "") << name_ << ": " << done << "/" << result_.total
              << " done, " << result_.failed << " failed, " << running << " running, "
              << (final_line ? "took " + duration_text(elapsed) : "ETA " + eta)
              << (final_line || !terminal ? "\n" : "") << std::flush;
  }
  Clock::duration interval() const {
    if (style_ == Style::terminal) return std::chrono::milliseconds(250);
    return lines_interval_;
  }

  const std::string& name_;
  const BatchResult& result_;
  Style style_;
  Clock::duration lines_interval_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_;
};

// Appends a run's row to results.csv (created with its header when absent) and counts the
// failed ones into result.failed.
class Recorder {
 public:
  Recorder(const Sweep& sweep, const std::filesystem::path& results,
           const std::vector<std::string>& columns, BatchResult& result)
      : sweep_(sweep), appender_(results, columns), columns_(columns), result_(result) {}

  void operator()(const SweepRun& run, const Finished& f) {
    appender_.append(result_row(columns_, run.index, run.id, f.status, f.reason,
                                sweep_.settings(run), f.summary));
    if (f.status != "ok") ++result_.failed;
  }

 private:
  const Sweep& sweep_;
  ResultsAppender appender_;
  const std::vector<std::string>& columns_;
  BatchResult& result_;
};

void check_options(const BatchOptions& options) {
  if (options.out_dir.empty()) throw ScenarioError("batch: an output directory is required");
  if (options.jobs < 1) throw ScenarioError("batch: --jobs must be >= 1");
  if (!(options.progress_interval_s > 0.0 && options.progress_interval_s <= 86400.0)) {
    throw ScenarioError("batch: --progress-every " + std::to_string(options.progress_interval_s) +
                        ": expected seconds in (0, 86400]");
  }
  if (options.shard_count < 1 || options.shard_index < 1 ||
      options.shard_index > options.shard_count) {
    throw ScenarioError("batch: --shard " + std::to_string(options.shard_index) + "/" +
                        std::to_string(options.shard_count) + ": expected I/N with 1 <= I <= N");
  }
}

// Whether DIR already holds a batch; throws unless it holds none or this is a --resume of the
// same sweep and shard (its batch.json has our manifest's sweep hash, shard and columns).
bool holds_this_batch(const BatchOptions& options, const nlohmann::json& manifest) {
  const std::filesystem::path manifest_file = options.out_dir / "batch.json";
  const bool existing = std::filesystem::exists(manifest_file) ||
                        std::filesystem::exists(options.out_dir / "results.csv");
  if (existing && !options.resume) {
    throw ScenarioError(options.out_dir.string() +
                        " already holds a batch; use --resume to continue it, or another --out");
  }
  if (!existing) return false;
  const nlohmann::json old = read_batch_manifest(options.out_dir);
  for (const char* key : {"sweep_sha256", "shard", "columns"}) {
    if (old.value(key, nlohmann::json()) != manifest[key]) {
      throw ScenarioError(manifest_file.string() + ": '" + key + "' is " +
                          old.value(key, nlohmann::json()).dump() + ", this batch has " +
                          manifest[key].dump() + ": --resume needs the same sweep and shard");
    }
  }
  return true;
}

// DIR/results.csv as recorded, a partial last line dropped; a file that does not read is bad
// input (ScenarioError).
ResultsTable read_recorded_table(const std::filesystem::path& results) {
  try {
    return read_results(results, /*repair=*/true);
  } catch (const std::runtime_error& e) {
    throw ScenarioError(e.what());
  }
}

// --retry failed: drops the rows of runs whose process failed, and any summary.json they left,
// so that they run again; returns how many.
std::size_t drop_failed_rows(const std::filesystem::path& results,
                             const std::filesystem::path& out_dir) {
  ResultsTable table = read_recorded_table(results);
  const std::size_t status = table.column("status");
  std::vector<std::vector<std::string>> kept;
  for (auto& row : table.rows) {
    if (process_failure(row[status])) {
      std::filesystem::remove(run_directory(out_dir, row[1]) / "summary.json");
    } else {
      kept.push_back(std::move(row));
    }
  }
  const std::size_t dropped = table.rows.size() - kept.size();
  if (dropped > 0) {
    table.rows = std::move(kept);
    write_results_sorted(results, std::move(table));
  }
  return dropped;
}

// The ids of the runs in `results` (dropping a partial last line), counting the failed ones
// into result.failed.
std::set<std::string> read_recorded(const std::filesystem::path& results,
                                    const std::vector<std::string>& columns, BatchResult& result) {
  ResultsTable table = read_recorded_table(results);
  if (table.header != columns)
    throw ScenarioError(results.string() + ": its header is not this batch's columns");
  const std::size_t status = table.column("status");
  std::set<std::string> recorded;
  for (const auto& row : table.rows) {
    if (!recorded.insert(row[1]).second)
      throw ScenarioError(results.string() + ": run " + row[1] + " appears twice");
    if (row[status] != "ok") ++result.failed;
  }
  return recorded;
}

// The runs not yet recorded (counting the others into result.skipped), each checked to parse:
// bad input stops the batch before anything runs (exit code 2).
std::vector<const SweepRun*> parse_unrecorded(const Sweep& sweep, const std::vector<SweepRun>& runs,
                                              const std::set<std::string>& recorded,
                                              BatchResult& result) {
  const bool drop_fault = test_faults_enabled();
  std::vector<const SweepRun*> pending;
  for (const auto& run : runs) {
    if (recorded.count(run.id)) {
      ++result.skipped;
      continue;
    }
    try {
      load_scenario(sweep.base, run_overrides(sweep, run, drop_fault));
    } catch (const ScenarioError& e) {
      std::string settings;
      for (const auto& o : sweep.overrides(run)) settings += " --set " + o;
      throw ScenarioError(sweep.file.string() + ": run " + std::to_string(run.index) + " (id " +
                          run.id + (settings.empty() ? "" : "," + settings) + "): " + e.what());
    }
    pending.push_back(&run);
  }
  return pending;
}

// Records the runs that finished after the last row was written (the batch was killed in
// between: --resume finds their summary.json) and returns the others, still to run.
std::vector<const SweepRun*> recover_finished(const std::vector<const SweepRun*>& pending,
                                              const BatchOptions& options, Recorder& record,
                                              BatchResult& result) {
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
  return to_run;
}

// The command line of an exec'd run: `EXE batch-run BASE --out DIR --cpus N --set k=v...`.
std::vector<std::string> batch_run_argv(const Sweep& sweep, const SweepRun& run,
                                        const std::filesystem::path& executable,
                                        const std::filesystem::path& dir, int cpus) {
  std::vector<std::string> argv = {executable.string(), "batch-run", sweep.base.string(), "--out",
                                   dir.string(),        "--cpus",    std::to_string(cpus)};
  for (const auto& o : run_overrides(sweep, run, false)) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  return argv;
}

// The rows of the runs a SIGTERM stopped: those it killed and those it never started.
Finished stopped_run(bool started) {
  return {"timeout",
          std::string(started ? "killed: " : "not started: ") +
              "the batch got SIGTERM (a scheduler's time limit or cancel)",
          nullptr};
}

// Runs `to_run`, options.jobs at a time, and records each run as it ends. On SIGTERM, records
// the runs that have ended, kills the others in progress and records them and the runs not
// started as timeouts; returns whether it did.
bool run_all(const Sweep& sweep, const BatchOptions& options, double timeout_s,
             const std::vector<const SweepRun*>& to_run, Recorder& record, BatchResult& result,
             Progress& progress) {
  // Each run's share of the CPUs: with a job per core, the controller thread of a run has no
  // core of its own (lockstep_worker.hpp).
  const int cpus_per_run =
      std::max(1, runtime::cpus_of_this_process() / static_cast<int>(options.jobs));
  const auto dir_of = [&](std::uint32_t index) {
    return run_directory(options.out_dir, to_run[index]->id);
  };
  RunPool pool(options.jobs, timeout_s, [&](std::uint32_t index) {
    const std::filesystem::path dir = dir_of(index);
    if (!redirect_output(dir / "run.log")) return 127;
    return run_here(sweep, *to_run[index], dir, cpus_per_run);
  });
  const auto record_ended = [&](const std::vector<RunPool::Ended>& runs) {
    for (const RunPool::Ended& ended : runs) {
      record(*to_run[ended.index], finished_run(ended, timeout_s, dir_of(ended.index)));
      ++result.ran;
    }
  };
  std::uint32_t next = 0;
  while ((next < to_run.size() || pool.running() > 0) && !SigtermStop::requested()) {
    for (; !pool.full() && next < to_run.size(); ++next) {
      const std::filesystem::path dir = dir_of(next);
      std::filesystem::create_directories(dir);
      if (options.executable.empty()) {
        pool.start_in_worker(next);
      } else {
        pool.start_exec(next,
                        batch_run_argv(sweep, *to_run[next], options.executable, dir, cpus_per_run),
                        dir / "run.log");
      }
    }
    // Until a run ends, a deadline passes or it is time for the next progress line.
    record_ended(pool.wait(std::chrono::milliseconds(250)));
    progress.update(pool.running());
  }
  if (!SigtermStop::requested()) return false;
  record_ended(pool.wait(RunPool::Clock::duration::zero()));  // they ended: their own rows
  for (const std::uint32_t index : pool.kill_all()) {
    record(*to_run[index], stopped_run(true));
    ++result.ran;
  }
  for (; next < to_run.size(); ++next) {
    record(*to_run[next], stopped_run(false));
    ++result.ran;
  }
  return true;
}

// Rewrites results.csv sorted by run index, so that the file does not depend on the order the
// runs finished in; throws if a run of the shard has no row.
void sort_results(const std::filesystem::path& results, const std::vector<SweepRun>& runs) {
  ResultsTable table = read_results(results);
  std::set<std::string> ids;
  for (const auto& row : table.rows) ids.insert(row[1]);
  for (const auto& run : runs) {
    if (!ids.count(run.id))
      throw std::runtime_error(results.string() + ": run " + run.id + " has no row");
  }
  write_results_sorted(results, std::move(table));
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

bool process_failure(const std::string& status) {
  return status == "crashed_process" || status == "timeout" || status == "error";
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
  const SigtermStop sigterm;
  check_options(options);
  const double timeout_s = options.timeout_s.value_or(sweep.timeout_s);
  const std::vector<SweepRun> runs = shard_runs(sweep, options.shard_index, options.shard_count);
  const std::vector<std::string> columns = result_columns(sweep.parameters());
  const std::filesystem::path results = options.out_dir / "results.csv";
  const nlohmann::json manifest = make_manifest(sweep, options, columns, runs.size());
  BatchResult result;
  result.total = runs.size();

  // The directory (new, or a --resume of the same sweep and shard), what it has recorded, and
  // every other run's scenario parsed before anything runs.
  const bool existing = holds_this_batch(options, manifest);
  std::set<std::string> recorded;
  if (existing && std::filesystem::exists(results)) {
    if (options.retry_failed) result.retried = drop_failed_rows(results, options.out_dir);
    recorded = read_recorded(results, columns, result);
  }
  const std::vector<const SweepRun*> pending = parse_unrecorded(sweep, runs, recorded, result);
  std::filesystem::create_directories(options.out_dir / "runs");
  if (!existing) write_file_atomically(options.out_dir / "batch.json", manifest.dump(2) + "\n");

  Recorder record(sweep, results, columns, result);
  const std::vector<const SweepRun*> to_run = recover_finished(pending, options, record, result);
  Progress progress(sweep.name, result, options.progress, options.progress_interval_s);
  result.stopped = run_all(sweep, options, timeout_s, to_run, record, result, progress);
  progress.finish();
  sort_results(results, runs);
  return result;
}

}  // namespace aerowrench::experiment
