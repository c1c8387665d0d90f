// The navigator's latency budget, piece by piece (issue: compute per update,
// the queue hand-off, the OpenIGTLink loopback round trip). The loop's own
// end-to-end latency and deadline misses come from the navigator's report
// (`mrnav-navigator --demo --repeat N --json`, `mrnav bench`).

#include "Controller.h"
#include "IgtlLink.h"
#include "ModelParameters.h"
#include "NavigationSimulator.h"
#include "SimulatedLoop.h"
#include "SpscQueue.h"
#include "Tracker.h"
#include "VesselPhantom.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>
#include <thread>

namespace {

using namespace mrnav;

// One controller update as the navigator's control thread makes it: the
// tracker's estimate from a tracked position, then the setpoint and the PID
// with feed-forward (closest point, derivatives, flow look-ahead). The
// positions walk along the S-curve phantom at 10 mm/s, 0.1 mm off its axis.
void BM_NavigatorUpdate(benchmark::State& state)
{
  const VesselPhantomResult phantom = MakeVesselPhantom(VesselPhantomParameters());
  const PhantomCenterlinePath& centre = phantom.centerline.front();
  const PathInterpolant path(centre.points_m, centre.radius_m);
  NavigationOptions options;
  options.flow.waveform = FlowWaveform::constant(0.4e-6);
  options.safetyMargin_m = 0.1e-3;
  options.tracking.filter =
    state.range(0) == 0 ? TrackingFilter::FiniteDifference : TrackingFilter::Kalman;
  const NavigationModel model(path, makeModelParameters(Preset::Physical), options);
  Tracker tracker(trackerConfig(model));
  Controller controller(model);
  const double period = model.parameters().timing.samplePeriod_s;
  const double length = path.length_m();
  long k = 0;
  tracker.reset(Eigen::Vector3d::Zero());
  controller.reset();
  for (auto _ : state) {
    const double t = k * period;
    const double s = std::fmod(10e-3 * t, length);
    const Eigen::Vector3d position = path.position(s) + Eigen::Vector3d(0.0, 1e-4, 0.0);
    const TrackedState tracked = tracker.update(t, position);
    CommandHold hold;
    hold.start_s = t;
    hold.duration_s = period;
    const ControllerCommand command = controller.update(t, tracked, hold);
    controller.advanceSetpoint(command.seenAbscissa_m);
    benchmark::DoNotOptimize(command);
    if (++k % 500 == 0) { // a lap: the setpoint starts again
      tracker.reset(Eigen::Vector3d::Zero());
      controller.reset();
    }
  }
  state.SetLabel(trackingFilterName(options.tracking.filter));
}
BENCHMARK(BM_NavigatorUpdate)->Arg(0)->Arg(1);

// A value to another thread and back through two SPSC queues (both spin):
// what one hand-off between pipeline stages costs when neither sleeps.
void BM_SpscRoundTrip(benchmark::State& state)
{
  SpscQueue<long> there(64), back(64);
  std::atomic<bool> done{ false };
  std::thread echo([&] {
    long value = 0;
    while (!done.load(std::memory_order_relaxed)) {
      if (there.tryPop(value)) {
        while (!back.tryPush(value)) {
        }
      }
    }
  });
  long n = 0, got = 0;
  for (auto _ : state) {
    while (!there.tryPush(n)) {
    }
    while (!back.tryPop(got)) {
    }
    ++n;
  }
  done.store(true);
  echo.join();
  benchmark::DoNotOptimize(got);
}
BENCHMARK(BM_SpscRoundTrip)->UseRealTime();

// A TRANSFORM to a loopback peer that answers with an NDARRAY: the link the
// loop rides on (two sends, two receives, two thread wake-ups).
void BM_IgtlLoopbackRoundTrip(benchmark::State& state)
{
  std::string error;
  std::unique_ptr<link::Listener> listener = link::Listener::listen("127.0.0.1", 0, &error);
  if (!listener) {
    state.SkipWithError(error.c_str());
    return;
  }
  std::atomic<bool> done{ false };
  std::thread peer([&] {
    std::unique_ptr<link::Connection> c = listener->accept(5.0);
    while (c && !done.load()) {
      const std::optional<link::Received> m = c->receive(0.1);
      if (m && m->kind == link::MessageKind::Position)
        c->sendGradient("Gradient", m->timestamp_s, Eigen::Vector3d(1.0, 2.0, 3.0));
    }
  });
  std::unique_ptr<link::Connection> client =
    link::Connection::connect("127.0.0.1", listener->port(), 5.0, &error);
  if (!client) {
    done.store(true);
    peer.join();
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto _ : state) {
    client->sendPosition("Sphere", link::wallClock_s(), Eigen::Vector3d(1.0, 2.0, 3.0));
    std::optional<link::Received> answer;
    while (!(answer = client->receive(1.0))) {
    }
    benchmark::DoNotOptimize(answer);
  }
  done.store(true);
  client->close();
  peer.join();
}
BENCHMARK(BM_IgtlLoopbackRoundTrip)->UseRealTime();

} // namespace
