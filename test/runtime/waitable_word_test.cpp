#include "runtime/waitable_word.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

namespace aerowrench::runtime {
namespace {

// Two threads pass a token back and forth by sleeping on one word each: a wake-up lost between
// a waiter's check and its sleep would leave both asleep and hang the test.
TEST(WaitableWord, PingPongWithoutSpinningLosesNoWakeUp) {
  constexpr std::uint32_t kRounds = 20000;
  WaitableWord ping, pong;
  std::thread echo([&] {
    for (std::uint32_t k = 1; k <= kRounds; ++k) {
      while (ping.load() != k) ping.wait(k - 1);
      pong.store_and_notify(k);
    }
  });
  for (std::uint32_t k = 1; k <= kRounds; ++k) {
    ping.store_and_notify(k);
    while (pong.load() != k) pong.wait(k - 1);
  }
  echo.join();
  EXPECT_EQ(pong.load(), kRounds);
}

TEST(WaitableWord, CompareExchangeSucceedsOnlyOnTheExpectedValue) {
  WaitableWord word;
  word.store_quietly(4);
  EXPECT_FALSE(word.compare_exchange(3, 5));
  EXPECT_EQ(word.load(), 4u);
  EXPECT_TRUE(word.compare_exchange(4, 5));
  EXPECT_EQ(word.load(), 5u);
}

}  // namespace
}  // namespace aerowrench::runtime
