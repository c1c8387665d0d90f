// A bounded single-producer/single-consumer queue, for handing samples between
// the real-time navigator's threads (tracker to controller, controller to
// logger), and WakeSignal, for a consumer that would rather sleep than spin.
//
// One thread pushes and one thread pops; that is what lets both sides get by
// with a load and a store each, without a compare-exchange. Two producers or
// two consumers on one queue are a data race.
//
// The producer never blocks, never waits for the consumer and never
// allocates: the ring is allocated once, in the constructor, and a full queue
// answers false at once, so the producer decides what to drop. Copying a T
// into the ring may still allocate (a std::string past its small buffer); a
// producer with a deadline should push types whose copy does not, or move in
// values it built outside the deadline.
//
// Header-only and std-only, so that the VTK-free core, its tests and the
// ThreadSanitizer build (make test-tsan) all see the same code.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <utility>

namespace mrnav {

// 64 rather than std::hardware_destructive_interference_size: GCC warns that
// the latter may change between compiler versions (-Winterference-size), and
// 64 bytes is the line of the x86-64 and arm64 cores this runs on.
inline constexpr std::size_t kSpscCacheLine = 64;

template<class T>
class SpscQueue
{
public:
  using value_type = T;

  // The capacity is minCapacity rounded up to a power of two, so that an
  // index maps to its slot with a mask instead of a division.
  explicit SpscQueue(std::size_t minCapacity)
    : mask_(roundUpToPowerOfTwo(minCapacity) - 1), slots_(new Slot[mask_ + 1])
  {
  }

  ~SpscQueue()
  {
    // Both threads are done with the queue by now (they must be, for it to be
    // destroyed), so relaxed loads see the final indices.
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    for (std::size_t i = head_.load(std::memory_order_relaxed); i != tail; ++i) {
      slotAt(i)->~T();
    }
  }

  // The threads hold references to one queue; a copy or a move would leave one
  // of them on a ring the other no longer uses.
  SpscQueue(const SpscQueue&) = delete;
  SpscQueue& operator=(const SpscQueue&) = delete;

  // Producer only. False when full; then the argument is left untouched (a
  // moved-from value is never lost to a failed push).
  bool tryPush(const T& value) { return tryEmplace(value); }
  bool tryPush(T&& value) { return tryEmplace(std::move(value)); }

  // Producer only. Constructs the element in its slot; false when full, and
  // then nothing is constructed. If T's constructor throws, the queue is
  // unchanged.
  template<class... Args>
  bool tryEmplace(Args&&... args)
  {
    // Relaxed: only this thread writes tail_.
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - headCache_ > mask_) {
      // Full by the last head this thread saw. Only now read the consumer's
      // cache line: while there is room, the producer never touches it.
      // Acquire: the consumer has finished moving out of and destroying the
      // slot before it published the head that frees it.
      headCache_ = head_.load(std::memory_order_acquire);
      if (tail - headCache_ > mask_) {
        return false;
      }
    }
    ::new (static_cast<void*>(slots_[tail & mask_].bytes)) T(std::forward<Args>(args)...);
    // Release: a consumer that sees this tail sees the constructed element.
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer only. Moves the oldest element into out and destroys it in the
  // ring (so that what it owns, a string's buffer say, is released now, not
  // when the slot is reused). False when empty. If T's move assignment
  // throws, the element stays at the front of the queue.
  bool tryPop(T& out)
  {
    // Relaxed: only this thread writes head_.
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tailCache_) {
      // Empty by the last tail this thread saw: read the producer's line.
      // Acquire: pairs with the producer's release, so the element is
      // fully constructed before it is read.
      tailCache_ = tail_.load(std::memory_order_acquire);
      if (head == tailCache_) {
        return false;
      }
    }
    T* item = slotAt(head);
    out = std::move(*item);
    item->~T();
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Any thread; a snapshot that may be out of date by the time it returns.
  std::size_t size() const noexcept
  {
    // Head first, with acquire: the consumer read a tail at least this head
    // before it published it, so the tail read after this is no smaller and
    // the difference never wraps. It can exceed the capacity when both sides
    // moved between the two loads, hence the clamp.
    const std::size_t head = head_.load(std::memory_order_acquire);
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    return std::min(tail - head, capacity());
  }

  bool empty() const noexcept { return size() == 0; }

  std::size_t capacity() const noexcept { return mask_ + 1; }

private:
  // Raw storage: T need not be default constructible, and a slot holds a live
  // T exactly while it is between head and tail.
  struct alignas(T) Slot
  {
    unsigned char bytes[sizeof(T)];
  };

  static std::size_t roundUpToPowerOfTwo(std::size_t n)
  {
    if (n == 0) {
      throw std::invalid_argument("SpscQueue: the capacity must be at least 1");
    }
    if (n > std::numeric_limits<std::size_t>::max() / 2 + 1) {
      throw std::length_error("SpscQueue: capacity too large");
    }
    std::size_t capacity = 1;
    while (capacity < n) {
      capacity <<= 1;
    }
    return capacity;
  }

  T* slotAt(std::size_t index) const noexcept
  {
    return std::launder(reinterpret_cast<T*>(slots_[index & mask_].bytes));
  }

  // The indices count every push and pop and are masked only to address a
  // slot: tail - head is then the size even across wrap-around of size_t,
  // and full (tail - head == capacity) is told apart from empty without a
  // spare slot.
  //
  // The producer's line: what it writes on every push, and its last view of
  // head_, so that it reads the consumer's line only when the ring looks full.
  alignas(kSpscCacheLine) std::atomic<std::size_t> tail_{ 0 };
  std::size_t headCache_ = 0;
  // The consumer's line, the mirror image.
  alignas(kSpscCacheLine) std::atomic<std::size_t> head_{ 0 };
  std::size_t tailCache_ = 0;
  // Written once, then only read: on a line of their own, so that neither
  // side's stores invalidate them for the other.
  alignas(kSpscCacheLine) const std::size_t mask_;
  const std::unique_ptr<Slot[]> slots_;
};

// Lets the consumer of an SpscQueue sleep until the producer has pushed, for
// at most a timeout, while the producer never waits for the consumer.
//
// The producer calls notify() after a successful push; it takes no mutex.
// The price is that a wake-up can be lost: a notify() that falls between the
// consumer's last look at the queue and its going to sleep wakes nobody, and
// the consumer then sleeps for its whole timeout before it looks again. So
// the timeout is the worst-case extra latency, and waitFor is meant to be
// called in a loop that drains the queue after each return.
//
// notify_one is pthread_cond_signal: with no thread waiting it returns after
// one load (no system call, no lock); with the consumer asleep it takes the
// condition variable's internal lock for a few instructions and wakes it.
//
// One waiting thread (the queue's consumer); notify() from any thread.
class WakeSignal
{
public:
  void notify() noexcept { cv_.notify_one(); }

  // Returns ready() as last evaluated: true when it held on entry or became
  // true after a wake-up, false when the timeout passed first. ready() should
  // read the queue (e.g. !queue.empty()), never state that only the mutex
  // protects: the producer does not take it.
  template<class Rep, class Period, class Ready>
  bool waitFor(const std::chrono::duration<Rep, Period>& timeout, Ready ready)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, ready);
  }

private:
  // Only the consumer locks it; condition_variable needs one.
  std::mutex mutex_;
  std::condition_variable cv_;
};

} // namespace mrnav
