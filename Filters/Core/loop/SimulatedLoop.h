#pragma once

// The navigation loop on a simulated clock (NavigationSimulator::run): the
// plant in-process, stepped every dt; the tracking sensor, the tracker and
// the controller every T_p; the waveform generator at every update tick; the
// fixture monitor after every physics step. Deterministic: counted steps, no
// threads, no wall clock. The navigator (RealtimeNavigator.h) wires the same
// components to the wall clock.

#include "Controller.h"
#include "FixtureMonitor.h"
#include "NavigationModel.h"
#include "NavigationResult.h"
#include "Plant.h"
#include "Tracker.h"
#include "TrackingSensor.h"
#include "WaveformGenerator.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrnav {

/// The tracker a model's options ask for.
TrackerConfig trackerConfig(const NavigationModel& model);

/// What a loop knows of the sphere at a controller sample: the true state
/// in the simulated loop, the tracker's estimate in the navigator.
struct SampleState
{
  double time_s = 0.0;
  double abscissa_m = 0.0;      ///< the sphere's projection, as recorded
  double lumenAbscissa_m = 0.0; ///< where the lumen, curvature and corridor are taken
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX(); ///< unit tangent there
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d measuredPosition_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double setpointAbscissa_m = 0.0;
  double setpointSpeed_m_per_s = 0.0;
  double deviation_m = 0.0;
  double vesselRadius_m = 0.0;
  double corridorRadius_m = 0.0;
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero(); ///< the command of this update
  /// The controller clamped the command at G_max (ControllerOutput::saturated).
  bool saturated = false;
  /// The fixture monitor's verdict on the latest observation (FixtureMonitor::outside).
  bool insideCorridor = true;
};

/// The time-series row of a sample, for both loops: the state as given and
/// what follows from the model (speed along the tangent, curvature, flow
/// rate, the magnetic force of the command). The simulated loop adds the
/// blood, the drag and the wall contact, which only the plant knows.
NavigationSample sampleRow(const NavigationModel& model, const SampleState& state);

/// The trajectory point of a row (the fields they share).
TrajectoryPoint trajectoryPointOf(const NavigationSample& row);

class SimulatedLoop
{
public:
  /// The plant with the options' mismatch, or with `mismatch`.
  SimulatedLoop(const NavigationModel& model, std::uint64_t seed);
  SimulatedLoop(const NavigationModel& model, std::uint64_t seed, const PlantMismatch& mismatch);
  /// Once per loop.
  NavigationResult run();

private:
  void sample(long n);
  void recordTrajectoryPoint(double t_s);
  void finish(TerminationReason reason, const std::string& message);

  const NavigationModel& model_;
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
