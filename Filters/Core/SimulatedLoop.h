#pragma once

// The navigation loop on a simulated clock (NavigationSimulator::run): the
// plant in-process, stepped every dt; the tracking sensor, the tracker and
// the controller every T_p; the waveform generator at every update tick; the
// fixture monitor after every physics step. Deterministic: counted steps, no
// threads, no wall clock. The navigator (RealtimeNavigator.h) wires the same
// components to the wall clock.

#include "Controller.h"
#include "FixtureMonitor.h"
#include "NavigationSimulator.h"
#include "Plant.h"
#include "Tracker.h"
#include "TrackingSensor.h"
#include "WaveformGenerator.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrnav {

/// The tracker a model's options ask for.
TrackerConfig trackerConfig(const NavigationSimulator& model);

class SimulatedLoop
{
public:
  SimulatedLoop(const NavigationSimulator& model, std::uint64_t seed);
  /// Once per loop.
  NavigationResult run();

private:
  void sample(long n);
  void recordTrajectoryPoint(double t_s);
  void finish(TerminationReason reason, const std::string& message);

  const NavigationSimulator& model_;
  const NavigationOptions& o_;
  Plant plant_;
  TrackingSensor sensor_;
  Tracker tracker_;
  Controller controller_;
  WaveformGenerator waveform_;
  FixtureMonitor monitor_;

  double dt_s_ = 0.0;
  double samplePeriod_s_ = 0.0;
  double length_m_ = 0.0;
  double moment_A_m2_ = 0.0;
  long maxSteps_ = 0;
  bool done_ = false;

  long saturatedUpdates_ = 0;
  long slewLimitedUpdates_ = 0;
  std::vector<char> recentSaturation_; // ring over the last stallTimeout_s
  long recentSaturated_ = 0;

  NavigationResult result_;
};

} // namespace mrnav
