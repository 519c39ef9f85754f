#pragma once
// A worker thread that computes Response = step(Request) strictly in submission order, handing
// data over through a fixed ring of slots (docs/design.md "Timing and the controller thread").
//
// The sim thread submit()s request k and later receive()s response k; with a compute delay of d
// control periods it submits up to d + 1 requests before it waits for the first response. Which
// thread runs when never changes the result: the worker sees the same request sequence and
// responses are consumed in order, so the run is bit-identical whatever the scheduling.
//
// Waiting (HandoffMode):
//   kSpin   both threads busy-wait: the cheapest hand-off while each thread has a core of its
//           own, ruinous when they share one (the waiter burns the other's time slice).
//   kFutex  both block at once in std::atomic::wait (a futex on Linux); every hand-off pays a
//           wake-up, and the woken thread may wait for a core.
//   kHybrid the steps run on the sim thread (no hand-off at all) unless they are costly enough for
//           a thread to pay: with no compute delay (depth 1) the sim thread waits for the response
//           at once, so a thread can only add hand-offs; with fewer than 2 CPUs (`cpus`: a
//           one-CPU affinity mask, or a batch with a job per core) two threads can only add
//           context switches. With a compute delay and 2 CPUs the steps' cost is measured (the
//           mean over windows of kCostWindow steps, whoever ran them): from kEngageStepCost
//           (50 µs) on, the worker thread is started and takes the steps, overlapping them with
//           the physics; below half that it stops taking them. While it takes them, it spins
//           for the next request for up to kLinger (250 µs of wall time) after each step, then
//           sleeps; the sim thread, waiting for a response, spins up to spin_iterations; if by
//           then the worker has not started the request (asleep, or waiting for a core), the
//           sim thread runs the step itself; if the worker has, it spins up to
//           kClaimedStepSpin (50 µs) and then blocks until it is done. A claim (turn_) decides
//           who runs each step, so the steps still run once each and in order: same results
//           whoever runs them and whenever the choice changes.
//           Why: a control step of the shipped controller costs ~1 µs (bench/controller_bench.cpp)
//           and a hand-off more than that (a futex wake ~5–13 µs, a spinning worker a core), so
//           with a cheap step a thread costs CPU and wall time in every case (issue 21's table
//           below: +12–57 % wall, up to +73 % CPU, on 2 CPUs, the old hybrid).
//
// Measurement, before issue 21 (the old hybrid: worker always on its own thread with 2 CPUs; its
// prepare() woke it a physics step ahead) — bench/co_simulation_bench.cpp, case B end-to-end, 39.85
// s simulated, idle 2-core VM, wall ms, medians of 5 with random interleaving, two sets;
// 2026-12-15):
//
//   CPUs          delay | inline  | spin      | futex   | hybrid
//   one (taskset)   0   | 114–119 | 31 927    | 150–154 | 113–116  (before: 148–150)
//   one (taskset)   1   | 115–116 | 15 980    | 140–143 | 114–118
//   two, free       0   | 113–116 | 119–121   | 169–171 | 121–123  (before: 213–218)
//   two, free       1   | 112–113 | 115–117   | 146–150 | 115–116
//   two, 2 jobs     0   | 137     | 921       | 200     | 126      (one run's share: 1 CPU)
//
// "before" is this hybrid without the linger, the one-CPU rule and WaitableWord: on one CPU it
// paid two context switches and two wakes per period (~7.5 µs over ~30 µs of physics), on two
// a wake-up per period (~13 µs: prepare() rang only a physics step ahead). Spin collapses as
// soon as threads outnumber cores, futex pays two wake-ups per period on the critical path with
// no compute delay; hybrid stays within 2–7 % of inline in every row, so it is the default
// (co_simulation_config.hpp). With delay 0 there is no parallelism to gain (the sim thread waits
// for the response at once); with delay ≥ 1 the controller works while the physics runs on.
//
// Issue 21, timed as whole processes (scripts/bench_handoff.sh build/release 5: `aerowrench run`
// with the log off, the variants of a scenario alternated, 5 rounds, medians; wall and CPU = user
// + sys; 2026-12-24, 2-core VM). Default mode over inline, wall / CPU; the old hybrid at load 7-8
// (/usr/bin/time, 10 ms resolution), this one at load 2.2-2.7 (at load 8-10 its CPU ratios were
// 0.98-1.03 too, its wall times ~6x the CPU and noisy):
//
//   scenario         CPUs delay | old hybrid  | this hybrid
//   case_b_pendulum   1     0   | 0.96 / 0.93 | 0.89 / 0.99
//   case_b_pendulum   1     1   | 1.00 / 1.00 | 0.98 / 1.00
//   case_b_pendulum   2     0   | 1.57 / 1.39 | 1.02 / 1.01
//   case_b_pendulum   2     1   | 1.36 / 1.23 | 0.94 / 0.99
//   arm_swing         1     0   | 0.88 / 1.00 | 1.00 / 0.99
//   arm_swing         1     1   | 0.97 / 1.00 | 1.00 / 1.01
//   arm_swing         2     0   | 1.14 / 1.14 | 1.00 / 0.99
//   arm_swing         2     1   | 1.38 / 1.73 | 1.01 / 1.00  (7 rounds; 5 gave 1.14 / 0.99)
//   pick_and_place    1     0   | 1.02 / 1.00 | 0.84 / 0.98
//   pick_and_place    1     1   | 0.95 / 1.00 | 1.01 / 1.01
//   pick_and_place    2     0   | 1.15 / 1.12 | 0.95 / 1.00
//   pick_and_place    2     1   | 1.12 / 1.14 | 0.93 / 0.99
//
// Why delay 1 collapsed on 2 CPUs: with a compute delay the old worker lingered (spun) through
// the whole period, beside the physics, after every ~1 µs step: a second busy thread per run
// (+73 % CPU on arm_swing) that on a loaded machine takes the sim thread's core, and the steps it
// saved were worth ~1 µs a period. Now such cheap steps never leave the sim thread; the worker
// thread is started only for steps of kEngageStepCostNs or more, where overlapping them with the
// physics gains more than the hand-off costs.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "runtime/waitable_word.hpp"

namespace aerowrench::runtime {

enum class HandoffMode { kSpin, kFutex, kHybrid };

HandoffMode parse_handoff_mode(const std::string& name);  // "spin", "futex", "hybrid"
const char* to_string(HandoffMode mode);

// The CPUs this process may run on: its affinity mask (taskset, a cgroup cpuset, a Slurm
// allocation with task/affinity or task/cgroup), 1 if the mask cannot be read; inside a Slurm job
// at most SLURM_CPUS_PER_TASK, or SLURM_CPUS_ON_NODE without it (a cluster with task/none sets no
// mask).
int cpus_of_this_process();

namespace detail {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace detail

template <class Request, class Response>
class LockstepWorker {
 public:
  using Step = std::function<Response(const Request&)>;

  // `depth` = how many requests may be in flight (compute delay + 1). `spin_iterations` bounds
  // the spin phases of kHybrid (about 30 ns each with pause on this VM's AMD EPYC: 200 ≈ 6 µs,
  // about one physics step). `cpus`: the CPUs the sim thread and the worker may count on; below
  // 2, kHybrid starts no worker thread (nor with depth 1).
  LockstepWorker(Step step, HandoffMode mode, int depth, int spin_iterations = 200, int cpus = 2)
      : step_(std::move(step)),
        mode_(mode),
        spin_iterations_(spin_iterations),
        may_engage_(mode == HandoffMode::kHybrid && cpus >= 2 && depth >= 2),
        requests_(static_cast<std::size_t>(depth)),
        responses_(static_cast<std::size_t>(depth)),
        step_cost_ns_(static_cast<std::size_t>(depth), 0) {
    if (depth < 1) throw std::invalid_argument("LockstepWorker depth must be >= 1");
    // kHybrid starts on the sim thread and its worker thread only once the steps are costly.
    if (mode_ == HandoffMode::kHybrid) {
      on_sim_thread_.store(true);
    } else {
      start_worker();
    }
  }

  LockstepWorker(const LockstepWorker&) = delete;
  LockstepWorker& operator=(const LockstepWorker&) = delete;

  ~LockstepWorker() {
    if (!thread_.joinable()) return;
    stop_.store(true, std::memory_order_release);
    ring(static_cast<std::uint32_t>(((submitted_count_ + 1) & kCountMask) << 1));
    thread_.join();
  }

  int in_flight() const { return static_cast<int>(submitted_count_ - received_count_); }
  // kHybrid: no worker thread was ever started, the sim thread ran every step so far.
  bool steps_on_sim_thread() const { return !thread_.joinable(); }
  // kHybrid: whether its worker thread may ever take steps (a compute delay and 2 CPUs).
  bool may_use_thread() const { return may_engage_; }

  // Sim thread only. Requires in_flight() < depth.
  void submit(const Request& request) {
    if (in_flight() >= static_cast<int>(requests_.size())) {
      throw std::logic_error("LockstepWorker::submit: more requests in flight than its depth");
    }
    requests_[submitted_count_ % requests_.size()] = request;
    ++submitted_count_;
    const auto bell = static_cast<std::uint32_t>((submitted_count_ & kCountMask) << 1);
    if (on_sim_thread_.load(std::memory_order_relaxed)) {
      submitted_.store_quietly(bell);  // no wake: receive() runs the step
    } else {
      ring(bell);
    }
  }

  // Sim thread, optional: a request follows shortly. In kHybrid the worker, asleep since its
  // last response, wakes now and spins for the request, so its wake-up latency overlaps the
  // sim thread's work instead of lying on the critical path. Other modes: no effect.
  void prepare() {
    if (mode_ != HandoffMode::kHybrid || on_sim_thread_.load(std::memory_order_relaxed)) return;
    ring(static_cast<std::uint32_t>(((submitted_count_ & kCountMask) << 1) | 1U));
  }

  // Sim thread only: the response to the oldest request not yet received. Rethrows what the
  // step threw.
  Response receive() {
    if (in_flight() == 0) throw std::logic_error("LockstepWorker::receive: nothing in flight");
    const auto wanted_turn = static_cast<std::uint32_t>(((received_count_ + 1) & kCountMask) << 1);
    std::uint32_t turn = turn_.load();
    int spins = on_sim_thread_.load(std::memory_order_relaxed) ? spin_iterations_ : 0;
    bool spun_on_claimed_step = false;
    while (before(turn, wanted_turn)) {
      if (mode_ == HandoffMode::kSpin ||
          (mode_ == HandoffMode::kHybrid && spins < spin_iterations_)) {
        detail::cpu_relax();
        ++spins;
      } else if (mode_ == HandoffMode::kHybrid && (turn & 1U) == 0 && claim(turn)) {
        // The worker has not started the request (asleep, or waiting for a core): run it here.
        step_and_publish(turn);
      } else if (mode_ == HandoffMode::kHybrid && !spun_on_claimed_step) {
        // The worker is computing it: a controller step takes a few µs, a futex wake-up more.
        spun_on_claimed_step = true;
        spin_until([&] { return turn_.load() != turn; }, kClaimedStepSpin);
      } else {
        turn_.wait(turn);
      }
      turn = turn_.load();
    }
    if (failure_) std::rethrow_exception(failure_);
    const std::size_t slot = received_count_ % responses_.size();
    Response response = responses_[slot];
    ++received_count_;
    if (may_engage_) observe_step_cost(step_cost_ns_[slot]);
    return response;
  }

 private:
  // submitted_ = (requests submitted mod 2^31) << 1 | (1 after prepare(), until the next submit).
  // turn_ = (requests completed mod 2^31) << 1 | (1 while the next one is being computed).
  // Whoever moves turn_ from even to odd (claim) computes that request: normally the worker; in
  // kHybrid the sim thread when the worker has not started it in time. The claim serializes the
  // steps, so they run once each, in order, and the run is the same whichever thread runs them.
  static constexpr std::uint64_t kCountMask = 0x7fffffffU;
  using Clock = std::chrono::steady_clock;
  // kHybrid spin budgets in wall time: the worker's wait for the next request after a step (a
  // control period of case B takes ~30 µs at 300x real time), and the sim thread's wait for a
  // step the worker has claimed (a few µs; beyond, it sleeps).
  static constexpr std::chrono::microseconds kLinger{250};
  static constexpr std::chrono::microseconds kClaimedStepSpin{50};
  // kHybrid with a compute delay: the mean step cost from which the worker takes the steps (the
  // parallelism then gains more than the hand-offs cost), over windows of kCostWindow steps.
  static constexpr std::int64_t kEngageStepCostNs = 50'000;
  static constexpr int kCostWindow = 64;

  // True when `turn` (completed count) has not reached `wanted` (both << 1), modulo 2^31.
  static bool before(std::uint32_t turn, std::uint32_t wanted) {
    return static_cast<std::int32_t>(((turn & ~1U) - wanted)) < 0;
  }

  void start_worker() {
    const std::uint64_t done = turn_.load() >> 1;  // no step is claimed: the sim thread calls
    thread_ = std::thread([this, done] { run(done); });
  }

  // Sim thread, kHybrid with a compute delay: the worker takes the steps from a window whose
  // mean cost reaches kEngageStepCostNs and leaves them to the sim thread below half of it.
  void observe_step_cost(std::int64_t cost_ns) {
    window_cost_ns_ += cost_ns;
    if (++window_steps_ < kCostWindow) return;
    const std::int64_t mean_ns = window_cost_ns_ / window_steps_;
    window_cost_ns_ = 0;
    window_steps_ = 0;
    const bool on_sim_thread = on_sim_thread_.load(std::memory_order_relaxed);
    if (on_sim_thread && mean_ns >= kEngageStepCostNs) {
      on_sim_thread_.store(false);
      if (!thread_.joinable()) start_worker();
    } else if (!on_sim_thread && mean_ns < kEngageStepCostNs / 2) {
      on_sim_thread_.store(true);
    }
  }

  void ring(std::uint32_t bell) {
    submitted_.store_and_notify(bell);  // a syscall only while the worker sleeps
  }

  bool claim(std::uint32_t even_turn) { return turn_.compare_exchange(even_turn, even_turn | 1U); }

  // Runs the claimed request of `even_turn` and publishes its response.
  void step_and_publish(std::uint32_t even_turn) {
    const std::size_t slot = static_cast<std::size_t>(even_turn >> 1) % requests_.size();
    const auto start = may_engage_ ? std::chrono::steady_clock::now() : Clock::time_point{};
    if (!failure_) {
      try {
        responses_[slot] = step_(requests_[slot]);
      } catch (...) {
        failure_ = std::current_exception();
      }
    }
    if (may_engage_) {
      step_cost_ns_[slot] = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::steady_clock::now() - start)
                                .count();
    }
    // A syscall only while the other thread sleeps.
    turn_.store_and_notify((even_turn + 2U) & static_cast<std::uint32_t>(kCountMask << 1));
  }

  // Spins until `ready()` or for `budget` of wall time.
  template <class Ready>
  static void spin_until(Ready ready, std::chrono::microseconds budget) {
    const auto deadline = std::chrono::steady_clock::now() + budget;
    for (int i = 1;; ++i) {
      if (ready()) return;
      if (i % 32 == 0 && std::chrono::steady_clock::now() >= deadline) return;
      detail::cpu_relax();
    }
  }

  // Worker: waits until a request beyond `done` is there and, in kHybrid, the worker takes the
  // steps (or the worker is stopping). In kHybrid with `linger` (a step was just done), it first
  // spins up to kLinger for the next request: while the run goes faster than one control period
  // per kLinger of wall time, the worker never sleeps and each hand-off costs what a spin costs.
  void wait_for_request(std::uint64_t done, bool linger) {
    const auto wanted = static_cast<std::uint32_t>(done & kCountMask);
    const auto takes_steps = [&] { return !on_sim_thread_.load(std::memory_order_relaxed); };
    if (linger && mode_ == HandoffMode::kHybrid) {
      spin_until([&] { return (submitted_.load() >> 1) != wanted || !takes_steps(); }, kLinger);
    }
    for (;;) {
      const std::uint32_t bell = submitted_.load();
      if (stop_.load(std::memory_order_acquire)) return;
      if ((bell >> 1) != wanted && takes_steps()) return;
      if (mode_ == HandoffMode::kSpin || (mode_ == HandoffMode::kHybrid && (bell & 1U) != 0)) {
        // Spin: always (kSpin), or for a bounded time after prepare() (kHybrid); then sleep on
        // the same value, so a spin that timed out is not repeated before the next ring.
        for (int i = 0; mode_ == HandoffMode::kSpin || i < spin_iterations_; ++i) {
          if (submitted_.load() != bell) break;
          detail::cpu_relax();
        }
        if (submitted_.load() != bell) continue;
      }
      submitted_.wait(bell);
    }
  }

  void run(std::uint64_t done) {
    for (bool linger = false;; linger = true) {
      wait_for_request(done, linger);
      if (stop_.load(std::memory_order_acquire)) return;
      const auto even_turn = static_cast<std::uint32_t>((done & kCountMask) << 1);
      if (claim(even_turn)) {
        step_and_publish(even_turn);
      } else {
        // The sim thread took this one: wait until it is done before the next. kHybrid spins
        // first, so that it is there for the next request (asleep, it would lose every race for
        // it to the sim thread's short spin).
        if (mode_ == HandoffMode::kHybrid) {
          spin_until([&] { return turn_.load() != (even_turn | 1U); }, kLinger);
        }
        std::uint32_t turn = turn_.load();
        while (turn == (even_turn | 1U)) {
          turn_.wait(turn);
          turn = turn_.load();
        }
      }
      ++done;
    }
  }

  Step step_;
  HandoffMode mode_;
  int spin_iterations_;
  bool may_engage_;  // kHybrid with a compute delay and 2 CPUs: its worker may take the steps
  std::vector<Request> requests_;
  std::vector<Response> responses_;
  std::vector<std::int64_t> step_cost_ns_;  // per slot, written by whoever ran the step
  std::int64_t window_cost_ns_ = 0;         // sim thread
  int window_steps_ = 0;                    // sim thread
  std::exception_ptr failure_;
  std::uint64_t submitted_count_ = 0;  // sim thread
  std::uint64_t received_count_ = 0;   // sim thread
  alignas(64) WaitableWord submitted_;
  alignas(64) WaitableWord turn_;
  std::atomic<bool> stop_{false};
  // kHybrid: the sim thread runs the steps (set by the sim thread, read by the worker). Other
  // modes: false.
  std::atomic<bool> on_sim_thread_{false};
  std::thread thread_;
};

}  // namespace aerowrench::runtime
