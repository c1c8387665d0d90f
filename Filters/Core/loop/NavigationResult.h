#pragma once

// What a navigation run gives, offline or on the scanner: the rows of the
// time series, the dense trajectory, why the run ended and its summary. The
// fixture monitor (FixtureMonitor.h) decides every stop of both loops, so the
// navigator's stops (tracking loss, corridor exit, ...) are named here with
// the offline run's.

#include "NamedValues.h"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mrnav {

/// One row per controller sample: the columns of timeseries.csv (CLI.md) in SI.
struct NavigationSample
{
  double time_s = 0.0;
  double abscissa_m = 0.0;                                      ///< sphere's projection on the path
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();         ///< true centre
  Eigen::Vector3d measuredPosition_m = Eigen::Vector3d::Zero(); ///< what the controller got
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double speed_m_per_s = 0.0;         ///< v · T, signed along travel
  double setpointAbscissa_m = 0.0;    ///< s_sp
  double setpointSpeed_m_per_s = 0.0; ///< V(s_sp)
  double bloodSpeed_m_per_s = 0.0;    ///< u · T at the sphere; < 0 against travel
  double deviation_m = 0.0;           ///< centre to centre line
  double vesselRadius_m = 0.0;        ///< R at the sphere's abscissa
  double corridorRadius_m = 0.0;      ///< R_GC there
  double curvature_per_m = 0.0;       ///< K at the sphere's abscissa (of the C² fit)
  double flowRate_m3_per_s =
    0.0; ///< Q(t) at the sphere: the waveform times the path's flow share there
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero(); ///< command of this update
  Eigen::Vector3d magneticForce_N = Eigen::Vector3d::Zero();  ///< M V G of the command
  Eigen::Vector3d dragForce_N = Eigen::Vector3d::Zero();      ///< on the sphere, now
  double reynolds = 0.0;                                      ///< particle Re of the slip
  bool insideCorridor = true;
  bool saturated = false;   ///< the command was clamped at G_max
  bool wallContact = false; ///< the sphere touches the wall
};

/// The dense physics trajectory, decimated (NavigationOptions::trajectoryDecimation).
struct TrajectoryPoint
{
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double abscissa_m = 0.0;
  double deviation_m = 0.0;
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero(); ///< what the coils carry
  Eigen::Vector3d magneticForce_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d dragForce_N = Eigen::Vector3d::Zero();
  double reynolds = 0.0;
  bool insideCorridor = true;
};

enum class TerminationReason
{
  ReachedTarget,
  TimeLimit,
  FellBehind,      ///< too far behind the setpoint, or the setpoint waited too long
  SetpointStalled, ///< V(s_sp) = 0: the corridor closes (or the formula says stop)
  NonFinite,       ///< the state stopped being finite (a bug or absurd parameters)
  // The navigator's stops; the offline run never ends so.
  TrackingLoss, ///< no tracked position for more than 2·T_p
  CorridorExit, ///< the tracked sphere left the corridor
  Disconnect,   ///< the scanner link dropped
  Abort,        ///< the operator aborted (or Ctrl-C)
  Interlock,    ///< a command failed the safety verdict: it was not sent
  RefusedStart  ///< the first tracked position is not in the corridor at the path's start
};

inline constexpr NamedValue<TerminationReason> kTerminationReasonNames[] = {
  { TerminationReason::ReachedTarget, "reached-target", "reached the target" },
  { TerminationReason::TimeLimit, "time-limit", "time limit" },
  { TerminationReason::FellBehind, "fell-behind", "fell behind" },
  { TerminationReason::SetpointStalled, "setpoint-stalled", "setpoint stalled" },
  { TerminationReason::NonFinite, "non-finite", "non-finite state" },
  { TerminationReason::TrackingLoss, "tracking-loss", "tracking loss" },
  { TerminationReason::CorridorExit, "corridor-exit", "corridor exit" },
  { TerminationReason::Disconnect, "disconnect", "disconnect" },
  { TerminationReason::Abort, "abort", "abort" },
  { TerminationReason::Interlock, "interlock", "interlock" },
  { TerminationReason::RefusedStart, "refused-start", "refused start" },
};

/// The reason's name in kTerminationReasonNames ("reached-target", ...).
inline std::string terminationReasonName(TerminationReason reason)
{
  return namedEntry(kTerminationReasonNames, reason, "TerminationReason").name;
}

struct NavigationSummary
{
  bool reachedTarget = false;
  std::optional<double> transitTime_s; ///< when the target was reached
  TerminationReason termination = TerminationReason::TimeLimit;
  std::string message; ///< one line saying why the run ended
  double simulatedTime_s = 0.0;
  double pathLength_m = 0.0;
  double finalAbscissa_m = 0.0;
  double finalLag_m = 0.0; ///< s_sp − s at the end

  double maxDeviation_m = 0.0; ///< over physics steps
  double rmsDeviation_m = 0.0; ///< over physics steps (time average)

  int corridorViolations = 0; ///< exits from the corridor
  std::optional<double> firstViolationTime_s;
  std::optional<double> firstViolationAbscissa_m;
  double timeOutsideCorridor_s = 0.0;

  int wallContacts = 0; ///< times the sphere came into contact with the wall
  double wallContactTime_s = 0.0;

  Eigen::Vector3d maxAbsGradient_T_per_m = Eigen::Vector3d::Zero(); ///< of the commands
  double maxGradientNorm_T_per_m = 0.0;
  double saturationFraction = 0.0; ///< share of controller updates clamped at G_max
  double slewLimitedFraction = 0.0;
  /// The run failed while the command was clamped at G_max in at least half
  /// of the updates of its last stallTimeout_s: the scanner is too weak for
  /// the flow (or gravity) there.
  bool saturationLimited = false;

  std::size_t physicsSteps = 0;
  std::size_t controllerUpdates = 0;
  /// Tracked positions the Kalman filter's innovation gate rejected.
  int rejectedPositions = 0;
  /// The Kalman filter's innovations and their mean normalised square
  /// (Tracker::meanInnovationSquared; 3 when its noise model is right).
  long trackerInnovations = 0;
  double meanInnovationSquared = 0.0;
  /// How long the sphere was held to be localised before it was steered
  /// (NavigationOptions::localisationSpreadFraction) [s]; 0: at once.
  double localisationTime_s = 0.0;
};

struct NavigationResult
{
  std::vector<NavigationSample> samples;
  std::vector<TrajectoryPoint> trajectory;
  NavigationSummary summary;
};

} // namespace mrnav
