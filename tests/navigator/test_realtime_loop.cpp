// The closed loop over TCP: RealtimeNavigator (the critical path on one thread)
// scanner simulator (the core's plant behind a loopback OpenIGTLink server),
// on the wall clock. The same model, components and gains as the offline
// simulator; only timing and transport are added.

#include "IgtlMonitorServer.h"
#include "IgtlScannerLink.h"
#include "NavigationSimulator.h"
#include "RealtimeNavigator.h"
#include "ScannerSimulator.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace {

using namespace mrnav;

// 30 mm: straight, a 15 mm radius bend of 45°, straight; lumen radius 2 mm.
PathInterpolant bentVessel()
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i <= 10; ++i)
    points.emplace_back(i * 1e-3, 0.0, 0.0);
  const double bend = 15e-3, angle = M_PI / 4;
  for (int i = 1; i <= 12; ++i) {
    const double a = angle * i / 12;
    points.emplace_back(10e-3 + bend * std::sin(a), 0.0, bend * (1 - std::cos(a)));
  }
  const Eigen::Vector3d end = points.back();
  const Eigen::Vector3d direction(std::cos(angle), 0.0, std::sin(angle));
  for (int i = 1; i <= 8; ++i)
    points.push_back(end + i * 1e-3 * direction);
  radii.assign(points.size(), 2e-3);
  return PathInterpolant(points, radii);
}

NavigationOptions options()
{
  NavigationOptions o;
  o.safetyMargin_m = 0.1e-3;
  o.timeLimit_s = 20.0;
  o.flow.waveform = FlowWaveform::constant(0.5e-6);
  return o;
}

struct LoopRun
{
  RealtimeReport navigator;
  ScannerReport scanner;
};

LoopRun runLoop(const NavigationModel& model,
                ScannerFault fault,
                double faultAt_s = 1.0,
                LoopObserver* observer = nullptr)
{
  ScannerSimulatorOptions scannerOptions;
  scannerOptions.fault = fault;
  scannerOptions.faultAt_s = faultAt_s;
  ScannerSimulator scanner(model, scannerOptions);
  std::string error;
  EXPECT_TRUE(scanner.start(&error)) << error;
  IgtlLinkOptions linkOptions;
  linkOptions.port = scanner.port();
  linkOptions.connectTimeout_s = 5.0;
  std::unique_ptr<IgtlScannerLink> link = IgtlScannerLink::open(linkOptions, &error);
  EXPECT_TRUE(link) << error;
  LoopRun run;
  if (!link) {
    run.scanner = scanner.stop();
    return run;
  }
  RealtimeOptions realtime;
  realtime.reconnectFor_s = 3.0;
  realtime.observer = observer;
  RealtimeNavigator navigator(model, *link, realtime);
  run.navigator = navigator.run();
  // The coils finish their ramp to zero (ms) before the scanner is stopped;
  // after a drop the scanner is back only after its downtime.
  std::this_thread::sleep_for(
    std::chrono::milliseconds(fault == ScannerFault::Disconnect ? 600 : 100));
  run.scanner = scanner.stop();
  const RealtimeReport& r = run.navigator;
  std::cout << "fault " << scannerFaultName(fault) << ": " << terminationReasonName(r.stoppedReason)
            << " (" << r.message << "), " << r.positionsUsed << " updates, latency median "
            << r.controlLatency.median_us << " us, p99 " << r.controlLatency.p99_us << " us, max "
            << r.controlLatency.max_us << " us, compute median " << r.computeTime.median_us
            << " us, deadline misses " << r.deadlineMisses << ", ramp-down " << r.rampDown_ms
            << " ms, in " << r.messagesIn << " out " << r.messagesOut << ", stale "
            << r.stalePositions << ", garbled " << r.garbledMessages << "\n";
  return run;
}

void expectSafeStop(const LoopRun& run)
{
  EXPECT_EQ(run.navigator.finalGradient_T_per_m.norm(), 0.0);
  EXPECT_LT(run.scanner.finalCoils_T_per_m.norm(), 1e-12) << "the coils are still on";
  EXPECT_GE(run.navigator.rampDown_ms, 0.0);
  // Within 2 T_p of detection plus the slew-limited ramp (40 mT/m at 200 T/m/s: 0.2 ms).
  EXPECT_LT(run.navigator.rampDown_ms, 250.0);
}

TEST(RealtimeLoop, SteersTheSphereToTheTargetLikeTheOfflineSimulator)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  const NavigationResult offline = NavigationSimulator(model).run();
  ASSERT_TRUE(offline.summary.reachedTarget) << offline.summary.message;

  const LoopRun run = runLoop(model, ScannerFault::None);
  EXPECT_EQ(run.navigator.stoppedReason, TerminationReason::ReachedTarget) << run.navigator.message;
  expectSafeStop(run);
  EXPECT_TRUE(run.navigator.zeroDelivered);
  EXPECT_EQ(run.navigator.garbledMessages, 0);
  EXPECT_GT(run.navigator.positionsUsed, 20);
  EXPECT_EQ(run.navigator.queueOverruns, 0);

  // The true path on the wall clock against the offline path at the same
  // times (its dense trajectory, every 1 ms, interpolated).
  const std::vector<TrajectoryPoint>& reference = offline.trajectory;
  double worst = 0.0;
  for (const ScannerSample& sample : run.scanner.samples) {
    if (sample.time_s > reference.back().time_s)
      break;
    const auto after = std::lower_bound(
      reference.begin(), reference.end(), sample.time_s, [](const TrajectoryPoint& p, double t) {
        return p.time_s < t;
      });
    if (after == reference.begin() || after == reference.end())
      continue;
    const auto before = after - 1;
    const double f = (sample.time_s - before->time_s) / (after->time_s - before->time_s);
    const Eigen::Vector3d expected =
      before->position_m + f * (after->position_m - before->position_m);
    worst = std::max(worst, (sample.position_m - expected).norm());
  }
  std::cout << "largest distance between the loopback path and the offline path: " << worst * 1e3
            << " mm over " << run.scanner.samples.size() << " samples; transit offline "
            << *offline.summary.transitTime_s << " s\n";
  // The loop adds the link's latency (~0.1 ms) and a sampling jitter of up
  // to 0.5 ms to the offline timing: at 10 mm/s that is a few micrometres,
  // and the controller's answer to it stays well below the tracking precision.
  EXPECT_LT(worst, 0.1e-3);
  EXPECT_LT(run.scanner.maxDeviation_m, offline.summary.maxDeviation_m + 0.05e-3);
}

// Whether this process may run a thread under SCHED_FIFO at `priority`,
// asked on a scratch thread.
bool realtimePermitted(int priority)
{
  int error = 0;
  std::thread probe([&] {
    sched_param param{};
    param.sched_priority = priority;
    error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  });
  probe.join();
  return error == 0;
}

TEST(RealtimeLoop, TheControlThreadRunsUnderRealTimePriorityWherePermitted)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  const LoopRun run = runLoop(model, ScannerFault::None);
  const std::string& said = run.navigator.controlScheduling;
  if (realtimePermitted(RealtimeOptions().controlPriority)) {
    EXPECT_EQ(said, "SCHED_FIFO 50");
  } else {
    EXPECT_EQ(said.rfind("the default scheduler (SCHED_FIFO 50 refused: ", 0), 0u) << said;
  }
  // The scanner's thread asks for the same, and is granted the same.
  EXPECT_EQ(run.scanner.scheduling, said);
  EXPECT_EQ(run.navigator.stoppedReason, TerminationReason::ReachedTarget) << run.navigator.message;

  ScannerSimulator scanner(model, ScannerSimulatorOptions{});
  std::string error;
  ASSERT_TRUE(scanner.start(&error)) << error;
  IgtlLinkOptions linkOptions;
  linkOptions.port = scanner.port();
  std::unique_ptr<IgtlScannerLink> link = IgtlScannerLink::open(linkOptions, &error);
  ASSERT_TRUE(link) << error;
  for (int priority : { -1, 100 }) {
    RealtimeOptions realtime;
    realtime.controlPriority = priority;
    EXPECT_THROW(RealtimeNavigator(model, *link, realtime), std::invalid_argument) << priority;
  }
  link->shutdown();
  scanner.stop();
}

TEST(RealtimeLoop, TrackingLossStopsAndRampsDown)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  const LoopRun run = runLoop(model, ScannerFault::TrackingLoss);
  EXPECT_EQ(run.navigator.stoppedReason, TerminationReason::TrackingLoss) << run.navigator.message;
  expectSafeStop(run);
  EXPECT_TRUE(run.navigator.zeroDelivered);
  ASSERT_FALSE(run.scanner.statuses.empty());
  EXPECT_NE(run.scanner.statuses.back().find("tracking-loss"), std::string::npos);
}

TEST(RealtimeLoop, OperatorAbortStopsAndIsAcknowledged)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  const LoopRun run = runLoop(model, ScannerFault::Abort);
  EXPECT_EQ(run.navigator.stoppedReason, TerminationReason::Abort) << run.navigator.message;
  expectSafeStop(run);
  ASSERT_FALSE(run.scanner.acks.empty());
  EXPECT_EQ(run.scanner.acks.front(), "Abort:SUCCESS");
}

TEST(RealtimeLoop, DisconnectStopsAndReconnectsToSayZero)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  const LoopRun run = runLoop(model, ScannerFault::Disconnect);
  EXPECT_EQ(run.navigator.stoppedReason, TerminationReason::Disconnect) << run.navigator.message;
  expectSafeStop(run);
  EXPECT_TRUE(run.navigator.zeroDelivered) << "the navigator did not reach the scanner again";
  EXPECT_EQ(run.scanner.connections, 2);
}

TEST(RealtimeLoop, CorridorExitStops)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  const LoopRun run = runLoop(model, ScannerFault::CorridorExit);
  EXPECT_EQ(run.navigator.stoppedReason, TerminationReason::CorridorExit) << run.navigator.message;
  expectSafeStop(run);
}

TEST(RealtimeLoop, GarbledAndLateMessagesAreDroppedAndTheRunGoesOn)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  const LoopRun garbled = runLoop(model, ScannerFault::Garbled);
  EXPECT_EQ(garbled.navigator.stoppedReason, TerminationReason::ReachedTarget)
    << garbled.navigator.message;
  EXPECT_EQ(garbled.navigator.garbledMessages, 3);
  expectSafeStop(garbled);
  const LoopRun late = runLoop(model, ScannerFault::Late);
  EXPECT_EQ(late.navigator.stoppedReason, TerminationReason::ReachedTarget)
    << late.navigator.message;
  EXPECT_EQ(late.navigator.stalePositions, 3);
  expectSafeStop(late);
}

TEST(RealtimeLoop, TheOperatorViewGetsThePathEveryUpdateAndTheStop)
{
  const PathInterpolant path = bentVessel();
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options());
  IgtlMonitorServer monitor(model);
  std::string error;
  ASSERT_TRUE(monitor.start(0, &error)) << error;
  std::unique_ptr<link::Connection> view =
    link::Connection::connect("127.0.0.1", monitor.port(), 2.0, &error);
  ASSERT_TRUE(view) << error;
  ASSERT_TRUE(monitor.waitForMonitor(2.0));
  const LoopRun run = runLoop(model, ScannerFault::None, 1.0, &monitor);
  ASSERT_EQ(run.navigator.stoppedReason, TerminationReason::ReachedTarget);

  std::string pathCsv, lastStatus;
  long positions = 0, gradients = 0;
  Eigen::Vector3d lastPosition = Eigen::Vector3d::Zero();
  while (const std::optional<link::Received> m = view->receive(0.5)) {
    if (m->kind == link::MessageKind::String && m->deviceName == "MRNavPath")
      pathCsv = m->text;
    else if (m->kind == link::MessageKind::Position && m->deviceName == "Sphere") {
      ++positions;
      lastPosition = m->position_mm * 1e-3;
    } else if (m->kind == link::MessageKind::Gradient)
      ++gradients;
    else if (m->kind == link::MessageKind::Status)
      lastStatus = m->text;
  }
  EXPECT_EQ(pathCsv.rfind("abscissa_mm,x_mm,y_mm,z_mm,lumen_radius_mm,corridor_radius_mm\n", 0),
            0u);
  EXPECT_EQ(std::count(pathCsv.begin(), pathCsv.end(), '\n'),
            1 + 1 + static_cast<long>(std::ceil(path.length_m() / 0.5e-3)));
  // One update per command written: a position whose command the stop
  // overtook is not shown as steered.
  const long written = run.navigator.controlLatency.count;
  EXPECT_GE(written, run.navigator.positionsUsed - 1);
  EXPECT_EQ(positions, written);
  EXPECT_EQ(gradients, written);
  EXPECT_EQ(lastStatus.rfind("stopped: reached-target", 0), 0u) << lastStatus;
  // The last update is the tracked sphere near the target (float32 on the wire).
  ASSERT_GT(written, 0);
  EXPECT_NEAR(
    (lastPosition - run.navigator.samples[std::size_t(written - 1)].estimatedPosition_m).norm(),
    0.0,
    1e-6);
  EXPECT_LT((lastPosition - path.position(path.length_m())).norm(), 1.5e-3);
  monitor.stop();
}

} // namespace
