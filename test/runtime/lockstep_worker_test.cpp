#include "runtime/lockstep_worker.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace aerowrench::runtime {
namespace {

// A stateful step, like the controller: its output depends on the whole request history, so any
// reordering, loss or duplicate of a request changes every later response.
struct HistoryHash {
  std::uint64_t state = 1469598103934665603ull;
  std::uint64_t operator()(std::uint64_t request) {
    state = (state ^ request) * 1099511628211ull;
    return state;
  }
};

std::vector<std::uint64_t> expected_responses(int count) {
  HistoryHash hash;
  std::vector<std::uint64_t> out;
  for (int k = 0; k < count; ++k) out.push_back(hash(static_cast<std::uint64_t>(k) * 7919u));
  return out;
}

// Runs `count` requests keeping `delay` in flight, as the runtime does with a compute delay.
// `steps_on_caller`, if given, counts the steps that ran on the calling (sim) thread.
std::vector<std::uint64_t> run_pipeline(HandoffMode mode, int delay, int count, bool random_sleeps,
                                        int cpus = 2, int* steps_on_caller = nullptr) {
  HistoryHash hash;
  std::mt19937 jitter(12345);
  const std::thread::id caller = std::this_thread::get_id();
  LockstepWorker<std::uint64_t, std::uint64_t> worker(
      [&](const std::uint64_t& request) {
        if (random_sleeps && jitter() % 4 == 0) {
          std::this_thread::sleep_for(std::chrono::microseconds(jitter() % 200));
        }
        if (steps_on_caller != nullptr && std::this_thread::get_id() == caller) {
          ++*steps_on_caller;
        }
        return hash(request);
      },
      mode, delay + 1, 200, cpus);
  std::vector<std::uint64_t> out;
  for (int k = 0; k < count; ++k) {
    worker.submit(static_cast<std::uint64_t>(k) * 7919u);
    if (worker.in_flight() > delay) out.push_back(worker.receive());
  }
  while (worker.in_flight() > 0) out.push_back(worker.receive());
  return out;
}

class LockstepWorkerModes : public ::testing::TestWithParam<HandoffMode> {};

TEST_P(LockstepWorkerModes, ResponsesArriveInOrderWithoutDelay) {
  EXPECT_EQ(run_pipeline(GetParam(), 0, 2000, false), expected_responses(2000));
}

TEST_P(LockstepWorkerModes, ResponsesArriveInOrderWithComputeDelay) {
  for (int delay : {1, 2, 5}) {
    EXPECT_EQ(run_pipeline(GetParam(), delay, 2000, false), expected_responses(2000))
        << "delay " << delay;
  }
}

TEST_P(LockstepWorkerModes, RandomWorkerStallsDoNotChangeResults) {
  EXPECT_EQ(run_pipeline(GetParam(), 0, 300, true), expected_responses(300));
  EXPECT_EQ(run_pipeline(GetParam(), 2, 300, true), expected_responses(300));
}

INSTANTIATE_TEST_SUITE_P(AllModes, LockstepWorkerModes,
                         ::testing::Values(HandoffMode::kSpin, HandoffMode::kFutex,
                                           HandoffMode::kHybrid),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// With one CPU a second thread can only add context switches: the hybrid hand-off starts no
// worker thread, and every step runs on the sim thread, in order.
TEST(LockstepWorker, HybridOnOneCpuRunsEveryStepOnTheSimThread) {
  for (int delay : {0, 2}) {
    int on_caller = 0;
    EXPECT_EQ(run_pipeline(HandoffMode::kHybrid, delay, 1000, false, 1, &on_caller),
              expected_responses(1000));
    EXPECT_EQ(on_caller, 1000) << "delay " << delay;
  }
}

// Spins for `cost` of wall time, as a costly controller step would take.
void busy_for(std::chrono::microseconds cost) {
  const auto until = std::chrono::steady_clock::now() + cost;
  while (std::chrono::steady_clock::now() < until) {
  }
}

// With 2 CPUs and a compute delay the hybrid hand-off leaves cheap steps (the shipped controller:
// ~1 µs, less than any hand-off) on the sim thread, and without compute delay every step.
TEST(LockstepWorker, HybridRunsCheapStepsOnTheSimThread) {
  for (int delay : {0, 1, 2}) {
    int on_caller = 0;
    EXPECT_EQ(run_pipeline(HandoffMode::kHybrid, delay, 1000, false, 2, &on_caller),
              expected_responses(1000));
    EXPECT_EQ(on_caller, 1000) << "delay " << delay;
  }
}

// Costly steps with a compute delay go to the worker thread (it is started; which thread runs
// each step then depends on the load: the sim thread takes those the worker has not started),
// cheap ones come back to the sim thread: the same responses, in order, through both switches.
TEST(LockstepWorker, HybridMovesCostlyStepsToItsThreadAndBack) {
  constexpr int kCostly = 400, kCount = 1200;
  HistoryHash hash;
  const std::thread::id caller = std::this_thread::get_id();
  int cheap_tail_on_caller = 0;
  LockstepWorker<std::uint64_t, std::uint64_t> worker(
      [&](const std::uint64_t& request) {
        const auto k = static_cast<int>(request / 7919u);
        if (k < kCostly) busy_for(std::chrono::microseconds(80));
        if (k >= kCount - 200 && std::this_thread::get_id() == caller) ++cheap_tail_on_caller;
        return hash(request);
      },
      HandoffMode::kHybrid, 2, 200, 2);
  std::vector<std::uint64_t> out;
  for (int k = 0; k < kCount; ++k) {
    worker.submit(static_cast<std::uint64_t>(k) * 7919u);
    if (worker.in_flight() > 1) out.push_back(worker.receive());
  }
  while (worker.in_flight() > 0) out.push_back(worker.receive());
  EXPECT_EQ(out, expected_responses(kCount));
  EXPECT_FALSE(worker.steps_on_sim_thread());
  EXPECT_EQ(cheap_tail_on_caller, 200);
}

// Futex mode never spins, so a lost wake-up in WaitableWord would hang this test.
TEST(LockstepWorker, FutexHandOffsAtTwoCpusAndOneKeepResults) {
  for (int cpus : {1, 2}) {
    EXPECT_EQ(run_pipeline(HandoffMode::kFutex, 0, 5000, false, cpus), expected_responses(5000));
  }
}

TEST(CpusOfThisProcess, FollowsTheAffinityMask) {
  cpu_set_t all;
  ASSERT_EQ(sched_getaffinity(0, sizeof all, &all), 0);
  EXPECT_EQ(cpus_of_this_process(), CPU_COUNT(&all));
  int in_pinned_thread = 0;
  std::thread pinned([&] {
    cpu_set_t one;
    CPU_ZERO(&one);
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
      if (CPU_ISSET(cpu, &all)) {
        CPU_SET(cpu, &one);
        break;
      }
    }
    if (sched_setaffinity(0, sizeof one, &one) == 0) in_pinned_thread = cpus_of_this_process();
  });
  pinned.join();
  EXPECT_EQ(in_pinned_thread, 1);
}

// Slurm's allocation without an affinity mask (task/none): the environment caps the count.
TEST(CpusOfThisProcess, AtMostTheSlurmAllocation) {
  cpu_set_t all;
  ASSERT_EQ(sched_getaffinity(0, sizeof all, &all), 0);
  const int mask = CPU_COUNT(&all);
  std::vector<std::pair<const char*, std::optional<std::string>>> saved;
  for (const char* name : {"SLURM_CPUS_PER_TASK", "SLURM_CPUS_ON_NODE"}) {
    const char* value = std::getenv(name);
    saved.emplace_back(name, value ? std::optional<std::string>(value) : std::nullopt);
    unsetenv(name);
  }
  EXPECT_EQ(cpus_of_this_process(), mask);
  setenv("SLURM_CPUS_ON_NODE", "1", 1);
  EXPECT_EQ(cpus_of_this_process(), 1);
  setenv("SLURM_CPUS_PER_TASK", "1000", 1);  // more than the mask: the mask
  EXPECT_EQ(cpus_of_this_process(), mask);
  setenv("SLURM_CPUS_PER_TASK", "x", 1);  // not a count: ignored, the next variable counts
  EXPECT_EQ(cpus_of_this_process(), 1);
  for (const auto& [name, value] : saved) {
    if (value) {
      setenv(name, value->c_str(), 1);
    } else {
      unsetenv(name);
    }
  }
}

TEST(LockstepWorker, ExceptionInStepIsRethrownOnReceive) {
  LockstepWorker<int, int> worker(
      [](const int& request) {
        if (request == 3) throw std::runtime_error("controller failed at request 3");
        return request;
      },
      HandoffMode::kHybrid, 1);
  for (int k = 0; k < 3; ++k) {
    worker.submit(k);
    EXPECT_EQ(worker.receive(), k);
  }
  worker.submit(3);
  EXPECT_THROW(worker.receive(), std::runtime_error);
}

TEST(LockstepWorker, RejectsMoreRequestsThanItsDepth) {
  LockstepWorker<int, int> worker([](const int& r) { return r; }, HandoffMode::kFutex, 2);
  worker.submit(0);
  worker.submit(1);
  EXPECT_THROW(worker.submit(2), std::logic_error);
  EXPECT_EQ(worker.receive(), 0);
  EXPECT_EQ(worker.receive(), 1);
  EXPECT_THROW(worker.receive(), std::logic_error);
}

TEST(HandoffMode, ParsesNamesAndRejectsOthers) {
  EXPECT_EQ(parse_handoff_mode("spin"), HandoffMode::kSpin);
  EXPECT_EQ(parse_handoff_mode("futex"), HandoffMode::kFutex);
  EXPECT_EQ(parse_handoff_mode("hybrid"), HandoffMode::kHybrid);
  EXPECT_THROW(parse_handoff_mode("yield"), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::runtime
