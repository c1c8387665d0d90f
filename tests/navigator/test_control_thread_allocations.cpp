// "The control thread never blocks on I/O, allocation or logging": every
// operator new of the thread named mrnav-control is counted over whole
// navigations (to the target, and one aborted by the operator's command).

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

void countIfControl()
{
  char name[16] = {};
  if (prctl(PR_GET_NAME, name, 0, 0, 0) == 0 && std::strcmp(name, "mrnav-control") == 0)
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

long allocationsOnTheControlThread(ScannerFault fault)
{
  const PathInterpolant path = shortVessel();
  NavigationOptions options;
  options.safetyMargin_m = 0.1e-3;
  options.flow.waveform = FlowWaveform::constant(0.5e-6);
  options.tracking.noise_m = 0.05e-3;
  const NavigationSimulator model(path, makeModelParameters(Preset::Physical), options);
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
  controlAllocations.store(0);
  RealtimeNavigator navigator(model, *link);
  const RealtimeReport report = navigator.run();
  const long counted = controlAllocations.load();
  scanner.stop();
  EXPECT_GT(report.positionsUsed, 5);
  EXPECT_EQ(report.stoppedReason,
            fault == ScannerFault::Abort ? TerminationReason::Abort
                                         : TerminationReason::ReachedTarget)
    << report.message;
  return counted;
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
