#pragma once
// Runs the runs of a sweep (experiment/sweep.hpp), each in its own child process, and records
// one row per run in DIR/results.csv (experiment/results_table.hpp). docs/batch.md.
//
// Isolation: the parent (single-threaded) forks up to `jobs` workers that each run one run after
// another, told which over a pipe (at most 100, then a fresh fork takes over); or, with
// `executable`, forks one child per run that execs the binary's hidden `batch-run` subcommand (`EXE
// batch-run BASE --out DIR/runs/<id> --set k=v...`). A run's stdout and stderr go to
// DIR/runs/<id>/run.log. A process whose run outlives the timeout is killed (status "timeout"); one
// killed by a signal gets status "crashed_process" and the signal as reason; one that exits without
// a summary.json gets "error" and the last line of its output; otherwise the row has the run's own
// status (ok, nan, diverged, crashed, saturated) and metrics from its summary.json. Children die
// with the parent (PR_SET_PDEATHSIG), so a killed batch leaves no run behind. The processes:
// experiment/run_pool.hpp.
//
// DIR/batch.json records what the directory holds (sweep hash, shard, columns, run count); a
// second batch into the same DIR must be a --resume of the same sweep and shard. --resume keeps
// every row of results.csv, drops a partial last line, records the runs whose summary.json was
// written after the last row (without running them again) and runs the rest. With
// retry_failed as well, the rows of runs whose process failed — status crashed_process, timeout
// or error — are dropped first (and their summary.json, if any), so those runs run again; the
// other rows, a run's own verdict (ok, nan, diverged, crashed, saturated) included, stay. At the
// end the file is rewritten sorted by run index.
//
// SIGTERM (a scheduler's time limit or cancel: Slurm sends it to every process of the job, then
// SIGKILL after KillWait) stops the batch: the runs in progress are killed and they and the runs
// not started get status "timeout" (reason: the SIGTERM), so the shard still has a row per run;
// --resume --retry failed runs them again. The children ignore SIGTERM (run_pool.hpp).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiment/sweep.hpp"

namespace aerowrench::experiment {

struct BatchOptions {
  std::filesystem::path out_dir;  // required
  // "" (default): runs in workers, forks of this process (docs/batch.md). Else the aerowrench
  // binary that a fork per run execs as `batch-run` (a fresh program per run, at the cost of
  // its start, ~20 ms).
  std::filesystem::path executable;
  std::size_t jobs = 1;         // children at once, >= 1
  std::size_t shard_index = 1;  // 1-based: runs with index % shard_count == shard_index - 1
  std::size_t shard_count = 1;
  bool resume = false;
  bool retry_failed = false;        // with resume: run again the runs whose process failed
  std::optional<double> timeout_s;  // [s] overrides the sweep's timeout_s; 0: none
  // Progress on stderr, `NAME: done/total done, F failed, R running, ETA ...`: terminal, one
  // line redrawn every 250 ms (the CLI, when stderr is a terminal); lines, a new line every
  // progress_interval_s (Slurm logs, pipes: the CLI otherwise); both end with a line with the
  // time taken.
  enum class Progress { none, terminal, lines };
  Progress progress = Progress::none;
  double progress_interval_s = 10.0;  // [s] for lines, > 0
};

struct BatchResult {
  std::size_t total = 0;      // runs of this shard
  std::size_t skipped = 0;    // already in results.csv (--resume)
  std::size_t recovered = 0;  // finished before a kill but not yet recorded (--resume)
  std::size_t retried = 0;    // rows of failed processes dropped to run again (--retry failed)
  std::size_t ran = 0;        // run now
  std::size_t failed = 0;     // rows with a status other than ok, over the whole shard
  bool stopped = false;       // by SIGTERM: the runs it stopped have timeout rows
};

// Throws ScenarioError for bad input (a run whose scenario does not parse, a DIR that holds
// another batch) before any run starts.
BatchResult run_batch(const Sweep& sweep, const BatchOptions& options);

// The test-only fault hook (docs/batch.md): with AEROWRENCH_TEST_FAULTS=1, removes an override
// debug.test_fault=VALUE and, for crash, kills the process with SIGSEGV, for hang, never
// returns. Without the variable it does nothing (the scenario parser then rejects the key).
void apply_test_fault(std::vector<std::string>& overrides);

// Whether a row's status says that the run's process failed, not the run: crashed_process,
// timeout, error (the rows --retry failed runs again).
bool process_failure(const std::string& status);

// The per-run directory of a run.
std::filesystem::path run_directory(const std::filesystem::path& out_dir, const std::string& id);

// Reads DIR/batch.json (throws ScenarioError when absent or unreadable).
nlohmann::json read_batch_manifest(const std::filesystem::path& out_dir);

}  // namespace aerowrench::experiment
