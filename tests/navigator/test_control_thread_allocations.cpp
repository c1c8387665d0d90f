// "The critical path never allocates": every operator new of the thread
// named mrnav-control, the navigator's control thread, which runs the whole
// critical path (position received → tracker → controller → waveform step →
// interlock → command written), is counted over whole navigations (to the
// target, and one aborted by the operator's command). What the link does
// inside its own calls (OpenIGTLink's message objects, the decoded message)
// is the link's, as it was when a receiver and a sender thread made those
// calls: a wrapper marks them and they are left out. And the critical path is
// one thread: every receive and every gradient written is on that thread.

#include "IgtlScannerLink.h"
#include "NavigationSimulator.h"
#include "RealtimeNavigator.h"
#include "ScannerSimulator.h"

#include <gtest/gtest.h>

#include <sys/prctl.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <thread>

namespace {

std::atomic<long> controlAllocations{ 0 };
// Inside a call into the link (set by CountedLink below).
thread_local int inLink = 0;

bool onControlThread()
{
  char name[16] = {};
  return prctl(PR_GET_NAME, name, 0, 0, 0) == 0 && std::strcmp(name, "mrnav-control") == 0;
}

void countIfControl()
{
  if (inLink == 0 && onControlThread())
    controlAllocations.fetch_add(1, std::memory_order_relaxed);
}

} // namespace

void* operator new(std::size_t size)
{
  countIfControl();
  if (void* p = std::malloc(size ? size : 1))
    return p;
  throw std::bad_alloc();
}

void* operator new[](std::size_t size)
{
  return operator new(size);
}

// The nothrow forms too (std::stable_sort's temporary buffer uses them): a
// replaced delete must free only what a replaced new allocated.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
  countIfControl();
  return std::malloc(size ? size : 1);
}

void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
  countIfControl();
  return std::malloc(size ? size : 1);
}

void operator delete(void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}

void operator delete[](void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}

void operator delete(void* p) noexcept
{
  std::free(p);
}

void operator delete[](void* p) noexcept
{
  std::free(p);
}

void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}

void operator delete[](void* p, std::size_t) noexcept
{
  std::free(p);
}

namespace {

using namespace mrnav;

PathInterpolant shortVessel()
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i <= 20; ++i) {
    const double s = i * 1e-3;
    points.emplace_back(s, 2e-3 * std::sin(s / 6e-3), 0.0);
    radii.push_back(2e-3);
  }
  return PathInterpolant(points, radii);
}

// The link as the navigator sees it, with every call marked (its
// allocations are the link's) and the threads that receive and write
// gradients recorded.
class CountedLink : public ScannerLink
{
public:
  explicit CountedLink(ScannerLink& link) : link_(link) {}

  std::optional<LinkEvent> receive(double timeout_s) override
  {
    const Mark mark;
    note(receivers_);
    return link_.receive(timeout_s);
  }
  bool sendGradient(double timestamp_s, const Eigen::Vector3d& gradient_T_per_m) override
  {
    const Mark mark;
    note(gradientWriters_);
    return link_.sendGradient(timestamp_s, gradient_T_per_m);
  }
  bool sendStatus(double timestamp_s,
                  bool error,
                  const std::string& state,
                  const std::string& message) override
  {
    const Mark mark;
    return link_.sendStatus(timestamp_s, error, state, message);
  }
  bool sendAck(const OperatorCommand& command, bool success, const std::string& message) override
  {
    const Mark mark;
    return link_.sendAck(command, success, message);
  }
  bool reconnect(double timeout_s) override
  {
    const Mark mark;
    return link_.reconnect(timeout_s);
  }
  void shutdown() override
  {
    const Mark mark;
    link_.shutdown();
  }
  double now_s() const override { return link_.now_s(); }

  // Calls from a thread other than mrnav-control.
  long receivesElsewhere() const { return receivers_.elsewhere.load(); }
  long gradientsElsewhere() const { return gradientWriters_.elsewhere.load(); }
  long receivesOnControl() const { return receivers_.onControl.load(); }
  long gradientsOnControl() const { return gradientWriters_.onControl.load(); }

private:
  struct Mark
  {
    Mark() { ++inLink; }
    ~Mark() { --inLink; }
  };
  struct Threads
  {
    std::atomic<long> onControl{ 0 }, elsewhere{ 0 };
  };
  static void note(Threads& threads)
  {
    (onControlThread() ? threads.onControl : threads.elsewhere).fetch_add(1);
  }

  ScannerLink& link_;
  Threads receivers_, gradientWriters_;
};

long allocationsOnTheControlThread(ScannerFault fault)
{
  const PathInterpolant path = shortVessel();
  NavigationOptions options;
  options.safetyMargin_m = 0.1e-3;
  options.flow.waveform = FlowWaveform::constant(0.5e-6);
  options.tracking.noise_m = 0.05e-3;
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options);
  ScannerSimulatorOptions scannerOptions;
  scannerOptions.fault = fault;
  scannerOptions.faultAt_s = 0.8;
  ScannerSimulator scanner(model, scannerOptions);
  std::string error;
  EXPECT_TRUE(scanner.start(&error)) << error;
  IgtlLinkOptions linkOptions;
  linkOptions.port = scanner.port();
  std::unique_ptr<IgtlScannerLink> link = IgtlScannerLink::open(linkOptions, &error);
  EXPECT_TRUE(link) << error;
  if (!link)
    return -1;
  CountedLink counted(*link);
  controlAllocations.store(0);
  RealtimeNavigator navigator(model, counted);
  const RealtimeReport report = navigator.run();
  const long allocations = controlAllocations.load();
  scanner.stop();
  // One thread: it received every message and wrote every gradient (the
  // ramp-down's zero too).
  EXPECT_GT(counted.receivesOnControl(), 5);
  EXPECT_EQ(counted.receivesElsewhere(), 0);
  EXPECT_GT(counted.gradientsOnControl(), report.controlLatency.count);
  EXPECT_EQ(counted.gradientsElsewhere(), 0);
  EXPECT_GT(report.positionsUsed, 5);
  EXPECT_EQ(report.stoppedReason,
            fault == ScannerFault::Abort ? TerminationReason::Abort
                                         : TerminationReason::ReachedTarget)
    << report.message;
  return allocations;
}

TEST(ControlThread, TheCountSeesAnAllocationOnAThreadOfThatName)
{
  controlAllocations.store(0);
  std::thread([] {
    prctl(PR_SET_NAME, "mrnav-control", 0, 0, 0);
    // A call of operator new itself: a new-expression may be elided.
    void* p = ::operator new(64);
    ::operator delete(p);
  }).join();
  EXPECT_EQ(controlAllocations.load(), 1);
}

TEST(ControlThread, NeverAllocatesOnTheWayToTheTarget)
{
  EXPECT_EQ(allocationsOnTheControlThread(ScannerFault::None), 0);
}

TEST(ControlThread, NeverAllocatesWhenTheOperatorAborts)
{
  EXPECT_EQ(allocationsOnTheControlThread(ScannerFault::Abort), 0);
}

} // namespace
