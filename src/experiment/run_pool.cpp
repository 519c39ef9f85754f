#include "experiment/run_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace aerowrench::experiment {
namespace {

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

// A worker's life: for each run index read from `commands`, that run, then its exit code
// written to `reports`; exits at the end of `commands`.
[[noreturn]] void work(int commands, int reports, const RunPool::WorkerRun& run) {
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

}  // namespace

bool redirect_output(const std::filesystem::path& log) {
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) return false;
  ::dup2(out, STDOUT_FILENO);
  ::dup2(out, STDERR_FILENO);
  ::close(out);
  return true;
}

RunPool::SigpipeIgnored::SigpipeIgnored() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &previous_);
}

RunPool::SigpipeIgnored::~SigpipeIgnored() { sigaction(SIGPIPE, &previous_, nullptr); }

RunPool::RunPool(std::size_t jobs, double timeout_s, WorkerRun worker_run)
    : jobs_(jobs), timeout_s_(timeout_s), worker_run_(std::move(worker_run)) {}

RunPool::~RunPool() {
  kill_all();
  for (const Process& p : idle_) retire(p, nullptr);
}

std::vector<std::uint32_t> RunPool::kill_all() {
  std::vector<std::uint32_t> killed;
  for (const Running& r : running_) {
    ::kill(r.process.pid, SIGKILL);
    retire(r.process, nullptr);
    killed.push_back(r.index);
  }
  running_.clear();
  return killed;
}

void RunPool::start_in_worker(std::uint32_t index) { add_running(hand_to_worker(index), index); }

void RunPool::start_exec(std::uint32_t index, const std::vector<std::string>& argv,
                         const std::filesystem::path& log) {
  add_running(spawn([&](int, int reports) { exec_child(reports, log, argv); }, false), index);
}

std::vector<RunPool::Ended> RunPool::wait(Clock::duration longest) {
  std::vector<pollfd> fds;
  for (const Running& r : running_) fds.push_back({r.process.reports, POLLIN, 0});
  const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::max(Clock::duration::zero(), wake_time(longest) - Clock::now()));
  ::poll(fds.data(), fds.size(), static_cast<int>(wait_ms.count()) + 1);

  // Kill the runs past their deadline; collect those whose pipe has news (a report or its end).
  const Clock::time_point now = Clock::now();
  std::vector<Ended> ended;
  std::vector<Running> still_running;
  for (std::size_t i = 0; i < running_.size(); ++i) {
    Running& r = running_[i];
    if (fds[i].revents != 0) {
      ended.push_back(collect(r));
      continue;
    }
    if (timeout_s_ > 0 && !r.timed_out && now >= r.deadline) {
      ::kill(r.process.pid, SIGKILL);
      r.timed_out = true;
    }
    still_running.push_back(r);
  }
  running_ = std::move(still_running);
  return ended;
}

// `longest` from now, or the nearest deadline of a run not yet killed if sooner.
RunPool::Clock::time_point RunPool::wake_time(Clock::duration longest) const {
  auto wake = Clock::now() + longest;
  if (timeout_s_ > 0) {
    for (const Running& r : running_) {
      if (!r.timed_out) wake = std::min(wake, r.deadline);
    }
  }
  return wake;
}

// How run `r`, whose pipe has news, ended. A worker that reported its exit code goes back to the
// idle ones (or retires after kRunsPerWorker runs); any other process has ended, and waitpid
// tells how.
RunPool::Ended RunPool::collect(const Running& r) {
  unsigned char code = 0;
  const bool reported = !r.timed_out && read_exactly(r.process.reports, &code, 1);
  int wait_status = 0;
  if (reported) {
    wait_status = W_EXITCODE(code, 0);
    if (r.process.runs < kRunsPerWorker) {
      idle_.push_back(r.process);
    } else {
      retire(r.process, nullptr);
    }
  } else {
    retire(r.process, &wait_status);
  }
  return {r.index, wait_status, r.timed_out};
}

// Forks a child with stdin from /dev/null, SIGPIPE's default action, SIGTERM ignored (an exec
// keeps that) and death with the parent,
// that closes the parent's ends of the other children's pipes (a copy held there would hide
// their end) and runs `body(commands, reports)` (its ends of its two pipes; commands is -1
// without `with_commands`), which must not return.
RunPool::Process RunPool::spawn(const std::function<void(int, int)>& body,
                                bool with_commands) const {
  const std::vector<int> other_fds = parent_fds();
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
    for (const int fd : other_fds) ::close(fd);
    ::close(reports[0]);
    if (with_commands) ::close(commands[1]);
    if (in >= 0) ::dup2(in, STDIN_FILENO);
    ::signal(SIGPIPE, SIG_DFL);
    ::signal(SIGTERM, SIG_IGN);
    body(commands[0], reports[1]);
    ::_exit(127);
  }
  ::close(reports[1]);
  if (with_commands) ::close(commands[0]);
  if (in >= 0) ::close(in);
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  return {pid, with_commands ? commands[1] : -1, reports[0], 0};
}

// An idle worker (a fresh one if none) that has been sent run `index`. One that died since its
// last run (killed from outside, say) fails the write and a fresh one takes the run.
RunPool::Process RunPool::hand_to_worker(std::uint32_t index) {
  for (;;) {
    if (idle_.empty()) {
      idle_.push_back(
          spawn([this](int commands, int reports) { work(commands, reports, worker_run_); }, true));
    }
    const Process worker = idle_.back();
    idle_.pop_back();
    if (::write(worker.commands, &index, sizeof index) == sizeof index) return worker;
    retire(worker, nullptr);
    if (worker.runs == 0) {
      throw std::runtime_error(std::string("batch: cannot reach a new worker: ") +
                               std::strerror(errno));
    }
  }
}

void RunPool::add_running(Process process, std::uint32_t index) {
  ++process.runs;
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(timeout_s_));
  running_.push_back({process, index, deadline, false});
}

// The parent's ends of every child's pipes.
std::vector<int> RunPool::parent_fds() const {
  std::vector<int> fds;
  for (const Process& p : idle_) fds.insert(fds.end(), {p.commands, p.reports});
  for (const Running& r : running_) fds.insert(fds.end(), {r.process.commands, r.process.reports});
  return fds;
}

// Closes the parent's ends of `process`'s pipes and waits for it to end (a worker reads the end
// of its commands and exits).
void RunPool::retire(const Process& process, int* wait_status) {
  if (process.commands >= 0) ::close(process.commands);
  ::close(process.reports);
  ::waitpid(process.pid, wait_status, 0);
}

}  // namespace aerowrench::experiment
