#pragma once
// A 32-bit atomic that threads can sleep on, whose notify makes a system call only while a
// thread sleeps on this very word.
//
// Why not std::atomic<uint32_t>::notify_all alone: libstdc++ 12 skips the futex wake when no
// thread waits, but counts waiters per bucket of a 16-entry table indexed by (address >> 2) % 16,
// so every 64-byte-aligned atomic lands in the same bucket. LockstepWorker's two words shared
// one: each publish of a response paid a futex wake while the worker slept on the other word
// (one CPU, case B: ~4 µs per control period, +10 % over inline).
//
// Protocol (sequentially consistent on both sides): a waiter announces itself, then sleeps if
// the value is unchanged; a writer stores, then wakes only if someone announced. Either the
// waiter sees the new value or the writer sees the waiter.

#include <atomic>
#include <cstdint>

namespace aerowrench::runtime {

class WaitableWord {
 public:
  std::uint32_t load() const { return value_.load(std::memory_order_seq_cst); }

  // No wake-up: for writes nobody can be waiting for.
  void store_quietly(std::uint32_t value) { value_.store(value, std::memory_order_seq_cst); }

  void store_and_notify(std::uint32_t value) {
    value_.store(value, std::memory_order_seq_cst);
    if (waiters_.load(std::memory_order_seq_cst) > 0) value_.notify_all();
  }

  bool compare_exchange(std::uint32_t expected, std::uint32_t desired) {
    return value_.compare_exchange_strong(expected, desired, std::memory_order_seq_cst);
  }

  // Blocks while the value equals `old` (it may return spuriously: callers loop).
  void wait(std::uint32_t old) {
    waiters_.fetch_add(1, std::memory_order_seq_cst);
    value_.wait(old, std::memory_order_seq_cst);
    waiters_.fetch_sub(1, std::memory_order_seq_cst);
  }

 private:
  std::atomic<std::uint32_t> value_{0};
  std::atomic<int> waiters_{0};
};

}  // namespace aerowrench::runtime
