// The navigator's single-producer/single-consumer queue. The two-thread tests
// carry the ctest label "threads" (tests/core/CMakeLists.txt), so that
// make test-tsan runs them under ThreadSanitizer; there a missing
// acquire/release pair is reported even when the values happen to arrive
// right on this machine.
#include "SpscQueue.h"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

namespace {

using mrnav::SpscQueue;
using mrnav::WakeSignal;
using Clock = std::chrono::steady_clock;

// Generous: the 2 million hand-overs take about a second under
// ThreadSanitizer on two busy cores; the limit only turns a hang (a lost
// element, a livelock) into a failure instead of a ctest timeout.
constexpr auto kStressLimit = std::chrono::seconds(120);

TEST(SpscQueue, CapacityIsRoundedUpToAPowerOfTwo)
{
  EXPECT_EQ(SpscQueue<int>(1).capacity(), 1u);
  EXPECT_EQ(SpscQueue<int>(2).capacity(), 2u);
  EXPECT_EQ(SpscQueue<int>(5).capacity(), 8u);
  EXPECT_EQ(SpscQueue<int>(8).capacity(), 8u);
  EXPECT_EQ(SpscQueue<int>(1000).capacity(), 1024u);
  EXPECT_THROW(SpscQueue<int>(0), std::invalid_argument);
}

TEST(SpscQueue, IndicesAreOnCacheLinesOfTheirOwn)
{
  // The layout the producer/consumer split relies on: the object is aligned
  // to a line, so its three lines are not shared with neighbours either.
  EXPECT_GE(alignof(SpscQueue<int>), mrnav::kSpscCacheLine);
  EXPECT_GE(sizeof(SpscQueue<int>), 3 * mrnav::kSpscCacheLine);
  static_assert(!std::is_copy_constructible_v<SpscQueue<int>>);
  static_assert(!std::is_move_constructible_v<SpscQueue<int>>);
}

TEST(SpscQueue, PopsInPushOrder)
{
  SpscQueue<int> queue(8);
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(queue.tryPush(i));
  }
  EXPECT_EQ(queue.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    int value = -1;
    ASSERT_TRUE(queue.tryPop(value));
    EXPECT_EQ(value, i);
  }
  EXPECT_TRUE(queue.empty());
}

TEST(SpscQueue, EmptyQueueLeavesTheOutputAlone)
{
  SpscQueue<int> queue(4);
  int value = 42;
  EXPECT_FALSE(queue.tryPop(value));
  EXPECT_EQ(value, 42);
  ASSERT_TRUE(queue.tryPush(1));
  ASSERT_TRUE(queue.tryPop(value));
  EXPECT_FALSE(queue.tryPop(value));
  EXPECT_EQ(value, 1);
}

TEST(SpscQueue, FullQueueRefusesUntilAPopMakesRoom)
{
  SpscQueue<int> queue(4);
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(queue.tryPush(i));
  }
  EXPECT_EQ(queue.size(), queue.capacity());
  EXPECT_FALSE(queue.tryPush(99));
  EXPECT_FALSE(queue.tryEmplace(99));
  int value = -1;
  ASSERT_TRUE(queue.tryPop(value));
  EXPECT_EQ(value, 0);
  EXPECT_TRUE(queue.tryPush(4));
  EXPECT_FALSE(queue.tryPush(5));
  // The refused values never entered: what comes out is 1, 2, 3, 4.
  for (int expected = 1; expected <= 4; ++expected) {
    ASSERT_TRUE(queue.tryPop(value));
    EXPECT_EQ(value, expected);
  }
  EXPECT_FALSE(queue.tryPop(value));
}

TEST(SpscQueue, CapacityOneAlternates)
{
  SpscQueue<int> queue(1);
  int value = 0;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(queue.tryPush(i));
    EXPECT_FALSE(queue.tryPush(i));
    ASSERT_TRUE(queue.tryPop(value));
    EXPECT_EQ(value, i);
    EXPECT_FALSE(queue.tryPop(value));
  }
}

TEST(SpscQueue, KeepsOrderAcrossManyWrapArounds)
{
  // Slots are reused about 250 times; the count and the order are those of a
  // queue that never wraps.
  SpscQueue<int> queue(4);
  int next = 0;
  int expected = 0;
  for (int round = 0; round < 1000; ++round) {
    const int burst = 1 + round % 4;
    for (int i = 0; i < burst; ++i) {
      ASSERT_TRUE(queue.tryPush(next++));
    }
    EXPECT_EQ(queue.size(), static_cast<std::size_t>(burst));
    int value = -1;
    while (queue.tryPop(value)) {
      ASSERT_EQ(value, expected++);
    }
  }
  EXPECT_EQ(expected, next);
}

TEST(SpscQueue, TakesMoveOnlyTypes)
{
  SpscQueue<std::unique_ptr<int>> queue(2);
  ASSERT_TRUE(queue.tryPush(std::make_unique<int>(1)));
  ASSERT_TRUE(queue.tryEmplace(new int(2)));
  // A refused push must not swallow the value it was given.
  auto third = std::make_unique<int>(3);
  EXPECT_FALSE(queue.tryPush(std::move(third)));
  ASSERT_NE(third, nullptr);
  EXPECT_EQ(*third, 3);

  std::unique_ptr<int> out;
  ASSERT_TRUE(queue.tryPop(out));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(*out, 1);
  ASSERT_TRUE(queue.tryPush(std::move(third)));
  EXPECT_EQ(third, nullptr);
  ASSERT_TRUE(queue.tryPop(out));
  EXPECT_EQ(*out, 2);
  ASSERT_TRUE(queue.tryPop(out));
  EXPECT_EQ(*out, 3);
}

// Counts live instances: the ring must construct an element only on push and
// destroy it on pop or with the queue, never hold default-constructed spares.
struct Tracked
{
  static inline int live = 0;
  explicit Tracked(int v) : value(v) { ++live; }
  Tracked(const Tracked& other) : value(other.value) { ++live; }
  Tracked& operator=(const Tracked&) = default;
  ~Tracked() { --live; }
  int value;
};

TEST(SpscQueue, ConstructsOnPushAndDestroysOnPopOrWithTheQueue)
{
  Tracked::live = 0;
  {
    SpscQueue<Tracked> queue(16);
    EXPECT_EQ(Tracked::live, 0); // no default construction (Tracked has none)
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(queue.tryEmplace(i));
    }
    EXPECT_EQ(Tracked::live, 5);
    Tracked out(-1);
    ASSERT_TRUE(queue.tryPop(out));
    EXPECT_EQ(out.value, 0);
    EXPECT_EQ(Tracked::live, 5); // four in the ring, plus out
  }
  EXPECT_EQ(Tracked::live, 0); // the four left in the ring were destroyed
}

TEST(SpscQueue, PopReleasesWhatTheElementOwned)
{
  auto shared = std::make_shared<int>(7);
  SpscQueue<std::shared_ptr<int>> queue(4);
  ASSERT_TRUE(queue.tryPush(shared));
  ASSERT_TRUE(queue.tryPush(shared));
  EXPECT_EQ(shared.use_count(), 3);
  std::shared_ptr<int> out;
  ASSERT_TRUE(queue.tryPop(out));
  EXPECT_EQ(shared.use_count(), 3); // moved out, not copied
  out.reset();
  EXPECT_EQ(shared.use_count(), 2);
}

TEST(SpscQueue, TakesStrings)
{
  SpscQueue<std::string> queue(4);
  const std::string longText(100, 'x'); // past the small-string buffer
  ASSERT_TRUE(queue.tryPush(longText));
  ASSERT_TRUE(queue.tryPush(std::string("short")));
  std::string out;
  ASSERT_TRUE(queue.tryPop(out));
  EXPECT_EQ(out, longText);
  ASSERT_TRUE(queue.tryPop(out));
  EXPECT_EQ(out, "short");
}

// Sequence numbers through a small ring, so that both the full and the empty
// path are taken many times. Every value must arrive once and in order.
TEST(SpscQueue, TwoThreadsHandOverEverySequenceNumberInOrder)
{
  constexpr std::uint64_t kCount = 2'000'000;
  SpscQueue<std::uint64_t> queue(1024);
  const auto deadline = Clock::now() + kStressLimit;
  std::atomic<bool> timedOut{ false };

  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      while (!queue.tryPush(i)) {
        if (timedOut.load(std::memory_order_relaxed) || Clock::now() > deadline) {
          timedOut = true;
          return;
        }
        // Two cores, and ctest -j2 may run another test on the second.
        std::this_thread::yield();
      }
    }
  });

  std::uint64_t received = 0;
  std::uint64_t outOfOrder = 0;
  std::uint64_t firstBad = 0;
  std::uint64_t value = 0;
  while (received < kCount) {
    if (queue.tryPop(value)) {
      if (value != received && outOfOrder++ == 0) {
        firstBad = received;
      }
      ++received;
    } else {
      if (timedOut.load(std::memory_order_relaxed) || Clock::now() > deadline) {
        timedOut = true;
        break;
      }
      std::this_thread::yield();
    }
  }
  producer.join();

  EXPECT_FALSE(timedOut.load()) << "received " << received << " of " << kCount;
  EXPECT_EQ(received, kCount);
  EXPECT_EQ(outOfOrder, 0u) << "first at position " << firstBad;
  EXPECT_FALSE(queue.tryPop(value));
}

// A non-trivial element: heap memory allocated by the producer and freed by
// the consumer, and an Eigen vector, so that ThreadSanitizer sees the whole
// object handed over, not just an integer.
struct Sample
{
  std::uint64_t seq = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::string tag;
};

std::string tagFor(std::uint64_t seq)
{
  return "tracker sample number " + std::to_string(seq) + " of the stress run";
}

TEST(SpscQueue, TwoThreadsHandOverStructsWithStringsAndEigenVectors)
{
  constexpr std::uint64_t kCount = 200'000;
  SpscQueue<Sample> queue(64);
  const auto deadline = Clock::now() + kStressLimit;
  std::atomic<bool> timedOut{ false };

  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      Sample sample;
      sample.seq = i;
      sample.position = Eigen::Vector3d(double(i), -double(i), 0.5 * double(i));
      sample.tag = tagFor(i);
      while (!queue.tryPush(std::move(sample))) {
        if (timedOut.load(std::memory_order_relaxed) || Clock::now() > deadline) {
          timedOut = true;
          return;
        }
        std::this_thread::yield();
      }
    }
  });

  std::uint64_t received = 0;
  std::uint64_t wrong = 0;
  Sample out;
  while (received < kCount) {
    if (queue.tryPop(out)) {
      const double d = double(received);
      if (out.seq != received || out.position != Eigen::Vector3d(d, -d, 0.5 * d) ||
          out.tag != tagFor(received)) {
        ++wrong;
      }
      ++received;
    } else {
      if (timedOut.load(std::memory_order_relaxed) || Clock::now() > deadline) {
        timedOut = true;
        break;
      }
      std::this_thread::yield();
    }
  }
  producer.join();

  EXPECT_FALSE(timedOut.load()) << "received " << received << " of " << kCount;
  EXPECT_EQ(received, kCount);
  EXPECT_EQ(wrong, 0u);
}

TEST(WakeSignal, WaitReturnsAtOnceWhenAlreadyReady)
{
  WakeSignal signal;
  const auto start = Clock::now();
  EXPECT_TRUE(signal.waitFor(std::chrono::seconds(30), [] { return true; }));
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(5));
}

TEST(WakeSignal, WaitIsBoundedByItsTimeout)
{
  WakeSignal signal;
  SpscQueue<int> queue(4);
  const auto start = Clock::now();
  EXPECT_FALSE(signal.waitFor(std::chrono::milliseconds(50), [&] { return !queue.empty(); }));
  const auto waited = Clock::now() - start;
  EXPECT_GE(waited, std::chrono::milliseconds(50));
  EXPECT_LT(waited, std::chrono::seconds(10));
}

// The intended use: the consumer sleeps when the queue is empty, the producer
// notifies after each push. A lost wake-up costs at most one timeout, so the
// run completes whatever the interleaving.
TEST(WakeSignal, SleepingConsumerReceivesEverythingInOrder)
{
  constexpr int kCount = 50'000;
  SpscQueue<int> queue(32);
  WakeSignal signal;
  const auto deadline = Clock::now() + kStressLimit;
  std::atomic<bool> timedOut{ false };

  std::thread producer([&] {
    for (int i = 0; i < kCount; ++i) {
      while (!queue.tryPush(i)) {
        if (timedOut.load(std::memory_order_relaxed) || Clock::now() > deadline) {
          timedOut = true;
          return;
        }
        std::this_thread::yield();
      }
      signal.notify();
      if (i % 1000 == 0) {
        // Let the consumer drain and fall asleep now and then, so that the
        // wait and its wake-up are exercised, not only the fast path.
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    }
  });

  int received = 0;
  int outOfOrder = 0;
  int value = -1;
  while (received < kCount) {
    if (queue.tryPop(value)) {
      outOfOrder += value != received;
      ++received;
      continue;
    }
    if (timedOut.load(std::memory_order_relaxed) || Clock::now() > deadline) {
      timedOut = true;
      break;
    }
    signal.waitFor(std::chrono::milliseconds(10), [&] { return !queue.empty(); });
  }
  producer.join();

  EXPECT_FALSE(timedOut.load()) << "received " << received << " of " << kCount;
  EXPECT_EQ(received, kCount);
  EXPECT_EQ(outOfOrder, 0);
}

} // namespace
