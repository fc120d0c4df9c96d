#include "common/parallel.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hexbench {
namespace {

// Every index exactly once, on at most the threads asked for, the calling thread among them.
TEST(ParallelFor, RunsEveryIndexOnceOnTheThreadsAsked) {
  for (const int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> seen(100);
    std::mutex mutex;
    std::set<std::thread::id> ids;
    std::set<int> slots;
    parallelFor(10, 110, threads, [&](std::size_t i, int slot) {
      ++seen[i - 10];
      const std::lock_guard<std::mutex> lock(mutex);
      ids.insert(std::this_thread::get_id());
      slots.insert(slot);
    });
    for (const auto& n : seen) EXPECT_EQ(n.load(), 1) << threads;
    EXPECT_LE(int(ids.size()), threads);
    EXPECT_LE(int(slots.size()), threads);
    EXPECT_GE(*slots.begin(), 0);
    EXPECT_LT(*slots.rbegin(), threads);
  }
  // Fewer indices than threads: no thread without work; none at all: nothing runs.
  std::atomic<int> calls{0};
  parallelFor(0, 2, 8, [&](std::size_t, int slot) {
    EXPECT_LT(slot, 2);
    ++calls;
  });
  EXPECT_EQ(calls.load(), 2);
  parallelFor(5, 5, 4, [&](std::size_t, int) { ADD_FAILURE() << "an empty range ran"; });
  parallelFor(0, 3, 0, [&](std::size_t, int) { ++calls; });  // zero threads: the calling one
  EXPECT_EQ(calls.load(), 5);
}

// The first exception ends the loop, and it is the one rethrown once every thread has stopped:
// on one thread exactly the indices up to the throwing one ran; on two, the exception comes out
// with its own type and message.
TEST(ParallelFor, AnExceptionStopsTheLoopAndIsRethrown) {
  std::vector<std::size_t> ran;
  EXPECT_THAT(
      [&] {
        parallelFor(0, 1000, 1, [&](std::size_t i, int) {
          ran.push_back(i);
          if (i == 10) throw std::runtime_error("sample 10 failed");
        });
      },
      ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("sample 10 failed")));
  ASSERT_EQ(ran.size(), 11u);
  EXPECT_EQ(ran.back(), 10u);
  EXPECT_THAT([&] { parallelFor(0, 100, 2, [&](std::size_t i, int) { if (i == 50) throw std::out_of_range("index 50"); }); },
              ::testing::ThrowsMessage<std::out_of_range>(::testing::HasSubstr("index 50")));
}

}  // namespace
}  // namespace hexbench
