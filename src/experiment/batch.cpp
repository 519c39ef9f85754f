#include "experiment/batch.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>

#include "aerowrench/version.hpp"
#include "experiment/results_table.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "experiment/yaml_reader.hpp"
#include "runtime/lockstep_worker.hpp"

namespace aerowrench::experiment {
namespace {

using Clock = std::chrono::steady_clock;

// A process running runs: a worker (a fork of this process that runs one run after another,
// told which over `commands`) or, with BatchOptions::executable, one exec'd `batch-run`. Either
// reports on `reports`: a worker writes one byte per finished run (its exit code); the end of
// the pipe is the end of the process.
struct Process {
  pid_t pid = -1;
  int commands = -1;  // write end, workers only
  int reports = -1;   // read end
  int runs = 0;       // runs started in it
};

struct Child {
  Process process;
  const SweepRun* run = nullptr;
  Clock::time_point deadline;
  bool timed_out = false;
};

// A worker runs at most this many runs, then a fresh fork takes over: what one run leaves in
// the process (heap fragmentation, caches) stays bounded in the number of runs.
constexpr int kRunsPerWorker = 100;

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

Finished finished_child(const Child& child, int wait_status, double timeout_s,
                        const std::filesystem::path& dir) {
  if (child.timed_out) {
    return {"timeout",
            "no result after the per-run timeout of " + format_number(timeout_s) + " s; killed",
            nullptr};
  }
  if (WIFSIGNALED(wait_status)) {
    const int signal = WTERMSIG(wait_status);
    return {"crashed_process",
            "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")", nullptr};
  }
  if (const auto summary = read_summary(dir)) return from_summary(*summary);
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  return {"error", "exit code " + std::to_string(code) + ": " + last_output_line(dir / "run.log"),
          nullptr};
}

// read(2) of exactly `size` bytes, retried when a signal interrupts it; false at the end of the
// pipe (or an error).
bool read_exactly(int fd, void* data, std::size_t size) {
  for (;;) {
    const ssize_t n = ::read(fd, data, size);
    if (n == static_cast<ssize_t>(size)) return true;
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
}

// Sends stdout and stderr of this process to `log` (created or truncated). False if it cannot.
bool redirect_output(const std::filesystem::path& log) {
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) return false;
  ::dup2(out, STDOUT_FILENO);
  ::dup2(out, STDERR_FILENO);
  ::close(out);
  return true;
}

// Forks a child with stdin from /dev/null, SIGPIPE's default action and death with the parent,
// that closes `parent_fds` (the parent's ends of the other children's pipes: a copy held here
// would hide their end) and runs `body(commands, reports)` (its ends of its two pipes; commands
// is -1 without `with_commands`), which must not return. Called from a single-threaded process
// (the batch parent starts no threads).
Process spawn(const std::function<void(int, int)>& body, bool with_commands,
              const std::vector<int>& parent_fds) {
  int reports[2], commands[2] = {-1, -1};
  if (::pipe2(reports, O_CLOEXEC) != 0 || (with_commands && ::pipe2(commands, O_CLOEXEC) != 0))
    throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  std::cout.flush();  // the child would write the parent's buffered output again
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    for (const int fd : parent_fds) ::close(fd);
    ::close(reports[0]);
    if (with_commands) ::close(commands[1]);
    if (in >= 0) ::dup2(in, STDIN_FILENO);
    ::signal(SIGPIPE, SIG_DFL);
    body(commands[0], reports[1]);
    ::_exit(127);
  }
  ::close(reports[1]);
  if (with_commands) ::close(commands[0]);
  if (in >= 0) ::close(in);
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  return {pid, with_commands ? commands[1] : -1, reports[0], 0};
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

// A worker's life: for each run index read from `commands`, that run with its output to its
// run.log, then its exit code written to `reports`; exits at the end of `commands`.
[[noreturn]] void work(int commands, int reports, const std::function<int(std::uint32_t)>& run) {
  std::uint32_t index = 0;
  while (read_exactly(commands, &index, sizeof index)) {
    const auto code = static_cast<unsigned char>(run(index));
    if (::write(reports, &code, 1) != 1) ::_exit(127);
  }
  ::_exit(0);
}

// An exec'd run: `reports` stays open across the exec, so that its end is the run's end.
[[noreturn]] void exec_child(int reports, const std::filesystem::path& log,
                             const std::vector<std::string>& argv) {
  if (!redirect_output(log) || ::fcntl(reports, F_SETFD, 0) != 0) ::_exit(127);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  std::cerr << "aerowrench batch: cannot exec " << argv[0] << ": " << std::strerror(errno) << "\n";
  std::cerr.flush();
  ::_exit(127);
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

// Ignores SIGPIPE for the lifetime of the object: a run sent to a worker that died since its
// last run then fails with EPIPE instead of killing the batch.
class SigpipeIgnored {
 public:
  SigpipeIgnored() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &previous_);
  }
  ~SigpipeIgnored() { sigaction(SIGPIPE, &previous_, nullptr); }
  SigpipeIgnored(const SigpipeIgnored&) = delete;
  SigpipeIgnored& operator=(const SigpipeIgnored&) = delete;

 private:
  struct sigaction previous_ {};
};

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

  const SigpipeIgnored sigpipe_ignored;
  std::vector<Child> running;
  std::size_t next = 0;
  const Clock::time_point start = Clock::now();
  Clock::time_point last_progress = start - std::chrono::seconds(1);
  const auto print_progress = [&](bool final_line) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const std::size_t done = result.skipped + result.recovered + result.ran;
    std::string eta = "?";
    if (result.ran > 0) {
      eta = duration_text(elapsed / static_cast<double>(result.ran) *
                          static_cast<double>(result.total - done));
    }
    std::cerr << "\r\x1b[K" << sweep.name << ": " << done << "/" << result.total << " done, "
              << result.failed << " failed, " << running.size() << " running, "
              << (final_line ? "took " + duration_text(elapsed) : "ETA " + eta)
              << (final_line ? "\n" : "") << std::flush;
  };
  // Each run's share of the CPUs: with a job per core, the controller thread of a run has no
  // core of its own (lockstep_worker.hpp).
  const int cpus_per_run =
      std::max(1, runtime::cpus_of_this_process() / static_cast<int>(options.jobs));
  const auto run_in_worker = [&](std::uint32_t index) {
    const SweepRun& run = *to_run[index];
    const std::filesystem::path dir = run_directory(options.out_dir, run.id);
    if (!redirect_output(dir / "run.log")) return 127;
    return run_here(sweep, run, dir, cpus_per_run);
  };
  std::vector<Process> idle;  // workers waiting for a run
  const auto parent_fds = [&] {
    std::vector<int> fds;
    for (const Process& p : idle) fds.insert(fds.end(), {p.commands, p.reports});
    for (const Child& c : running) fds.insert(fds.end(), {c.process.commands, c.process.reports});
    return fds;
  };
  // Closes the parent's ends of `p`'s pipes and waits for it to end (a worker reads the end of
  // its commands and exits).
  const auto retire = [](const Process& p, int* wait_status) {
    if (p.commands >= 0) ::close(p.commands);
    ::close(p.reports);
    ::waitpid(p.pid, wait_status, 0);
  };
  // An idle worker (a fresh one if none) that has been sent run `index`. One that died since
  // its last run (killed from outside, say) fails the write and a fresh one takes the run.
  const auto hand_to_worker = [&](std::uint32_t index) {
    for (;;) {
      if (idle.empty()) {
        idle.push_back(
            spawn([&](int commands, int reports) { work(commands, reports, run_in_worker); }, true,
                  parent_fds()));
      }
      const Process worker = idle.back();
      idle.pop_back();
      if (::write(worker.commands, &index, sizeof index) == sizeof index) return worker;
      retire(worker, nullptr);
      if (worker.runs == 0) {
        throw std::runtime_error(std::string("batch: cannot reach a new worker: ") +
                                 std::strerror(errno));
      }
    }
  };
  while (next < to_run.size() || !running.empty()) {
    while (running.size() < options.jobs && next < to_run.size()) {
      const auto index = static_cast<std::uint32_t>(next++);
      const SweepRun& run = *to_run[index];
      const std::filesystem::path dir = run_directory(options.out_dir, run.id);
      std::filesystem::create_directories(dir);
      Child child;
      child.run = &run;
      if (options.executable.empty()) {
        child.process = hand_to_worker(index);
      } else {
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
        child.process = spawn([&](int, int reports) { exec_child(reports, dir / "run.log", argv); },
                              false, parent_fds());
      }
      ++child.process.runs;
      child.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(timeout_s));
      running.push_back(child);
    }
    // Sleep until a run ends, the nearest deadline or the next progress line.
    auto wake = Clock::now() + std::chrono::milliseconds(250);
    if (timeout_s > 0) {
      for (const auto& c : running) {
        if (!c.timed_out) wake = std::min(wake, c.deadline);
      }
    }
    std::vector<pollfd> fds;
    for (const Child& c : running) fds.push_back({c.process.reports, POLLIN, 0});
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::max(Clock::duration::zero(), wake - Clock::now()));
    ::poll(fds.data(), fds.size(), static_cast<int>(wait_ms.count()) + 1);
    const Clock::time_point now = Clock::now();
    std::vector<Child> still_running;
    for (std::size_t i = 0; i < running.size(); ++i) {
      Child& c = running[i];
      if (fds[i].revents == 0) {
        if (timeout_s > 0 && !c.timed_out && now >= c.deadline) {
          ::kill(c.process.pid, SIGKILL);
          c.timed_out = true;
        }
        still_running.push_back(c);
        continue;
      }
      unsigned char code = 0;
      const bool reported = !c.timed_out && read_exactly(c.process.reports, &code, 1);
      int wait_status = 0;
      if (reported) {
        wait_status = W_EXITCODE(code, 0);
        if (c.process.runs < kRunsPerWorker) {
          idle.push_back(c.process);
        } else {
          retire(c.process, nullptr);
        }
      } else {
        retire(c.process, &wait_status);
      }
      const std::filesystem::path dir = run_directory(options.out_dir, c.run->id);
      record(*c.run, finished_child(c, wait_status, timeout_s, dir));
      ++result.ran;
    }
    running = std::move(still_running);
    if (options.progress && now - last_progress > std::chrono::milliseconds(250)) {
      print_progress(false);
      last_progress = now;
    }
  }
  for (const Process& p : idle) retire(p, nullptr);
  if (options.progress) print_progress(true);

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
