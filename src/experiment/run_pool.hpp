#pragma once
// The child processes that run a batch's runs (experiment/batch.hpp, docs/batch.md). A run goes
// either to a worker, a fork of this process that runs one run after another (told which over a
// pipe, at most kRunsPerWorker, then it exits and a fresh fork takes over), or to a fork that
// execs a program. A run that outlives the timeout is killed with SIGKILL. Runs are named by an
// index of the caller's; the pool knows nothing else about them.
//
// The process that owns a pool must be single-threaded: the pool forks it. Children die with it
// (PR_SET_PDEATHSIG) and ignore SIGTERM, which a scheduler sends to every process of a job at its
// time limit or cancel: the owner decides what becomes of them (kill_all). SIGPIPE is ignored while
// the pool exists, so that a run handed to a worker that died since its last run fails the write (a
// fresh worker takes the run) instead of killing this process.

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace aerowrench::experiment {

class RunPool {
 public:
  using Clock = std::chrono::steady_clock;
  // Runs run `index` inside a worker and returns its exit code (0–255).
  using WorkerRun = std::function<int(std::uint32_t index)>;

  // How a run ended.
  struct Ended {
    std::uint32_t index = 0;
    int wait_status = 0;     // as waitpid(2) gives it; a worker's report is W_EXITCODE(code, 0)
    bool timed_out = false;  // killed at its deadline
  };

  // At most `jobs` runs at once, each killed timeout_s [s] after it started (0: never); workers
  // run their runs with `worker_run`.
  RunPool(std::size_t jobs, double timeout_s, WorkerRun worker_run);
  // Kills the runs still running and waits for every child (idle workers exit at the end of
  // their command pipe).
  ~RunPool();
  RunPool(const RunPool&) = delete;
  RunPool& operator=(const RunPool&) = delete;

  std::size_t running() const { return running_.size(); }
  bool full() const { return running_.size() >= jobs_; }

  // Starts run `index` in an idle worker, or a fresh one when none is idle or the idle one has
  // died. Throws std::runtime_error when a fresh worker cannot be forked or reached.
  void start_in_worker(std::uint32_t index);
  // Starts run `index` as a fork that execs argv[0] (a path) with `argv`, its stdout and stderr
  // in `log`. Throws std::runtime_error when it cannot fork.
  void start_exec(std::uint32_t index, const std::vector<std::string>& argv,
                  const std::filesystem::path& log);
  // Sleeps until a run ends, the nearest deadline or `longest` from now, kills the runs past
  // their deadline and returns the runs that ended, in the order they started.
  std::vector<Ended> wait(Clock::duration longest);
  // Kills the runs still running (SIGKILL), waits for them and returns their indices, in the
  // order they started.
  std::vector<std::uint32_t> kill_all();

 private:
  // A child: a worker (reads run indices from `commands`, writes one byte per finished run, its
  // exit code, to `reports`) or an exec'd run (`commands` -1). The end of `reports` is the end of
  // the process.
  struct Process {
    pid_t pid = -1;
    int commands = -1;  // write end, workers only
    int reports = -1;   // read end
    int runs = 0;       // runs started in it
  };
  struct Running {
    Process process;
    std::uint32_t index = 0;
    Clock::time_point deadline;
    bool timed_out = false;
  };

  Process spawn(const std::function<void(int, int)>& body, bool with_commands) const;
  Process hand_to_worker(std::uint32_t index);
  Clock::time_point wake_time(Clock::duration longest) const;
  Ended collect(const Running& r);
  void add_running(Process process, std::uint32_t index);
  std::vector<int> parent_fds() const;
  static void retire(const Process& process, int* wait_status);

  // Ignores SIGPIPE for its lifetime, then restores the previous action.
  class SigpipeIgnored {
   public:
    SigpipeIgnored();
    ~SigpipeIgnored();
    SigpipeIgnored(const SigpipeIgnored&) = delete;
    SigpipeIgnored& operator=(const SigpipeIgnored&) = delete;

   private:
    struct sigaction previous_ {};
  };

  std::size_t jobs_;
  double timeout_s_;
  WorkerRun worker_run_;
  SigpipeIgnored sigpipe_ignored_;
  std::vector<Process> idle_;  // workers waiting for a run
  std::vector<Running> running_;
};

// A worker runs at most this many runs, then a fresh fork takes over: what one run leaves in
// the process (heap fragmentation, caches) stays bounded in the number of runs.
inline constexpr int kRunsPerWorker = 100;

// Sends stdout and stderr of this process to `log` (created or truncated). False if it cannot.
// A WorkerRun calls it before its run; start_exec does it for an exec'd run.
bool redirect_output(const std::filesystem::path& log);

}  // namespace aerowrench::experiment
