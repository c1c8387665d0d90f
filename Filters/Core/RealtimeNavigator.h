#pragma once

// The navigation loop on the wall clock (DESIGN.md, "One loop, two clocks"):
// the same Tracker, Controller, FixtureMonitor and WaveformGenerator as the
// offline simulator (SimulatedLoop.h), with the plant replaced by a scanner
// behind a ScannerLink. Five threads pass plain data through bounded
// single-producer/single-consumer queues (SpscQueue.h):
//
//   receiver ──positions──▶ controller ──commands──▶ waveform ──▶ sender
//       │                       │ tracked states                   ▲
//       └──operator commands──▶ │──────────▶ fixture monitor       │
//                               └──────acknowledgements────────────┘
//
// - receiver: blocks on the link; drops stale positions (older than
//   staleAfter_s on arrival) and counts garbled messages. Timestamps follow
//   the OpenIGTLink specification: a header timestamp of 0 is "not measured",
//   so the receive time stands in (counted: positionsWithoutTimestamp) and no
//   staleness applies; a timestamp later than the receive time (the sender's
//   clock runs ahead) is taken as the receive time too, counted
//   (futureTimestamps, the largest lead in maxClockLead_ms).
// - controller: one update per tracked position (every T_p): tracker, setpoint
//   and PID + feed-forward. The first position must lie within the corridor
//   radius (at s = 0) of the path's start; otherwise the run is refused
//   (RefusedStart): no command but the zero one leaves. It never blocks on I/O, never allocates and
//   never logs: its queues are preallocated and full queues count as overruns.
// - fixture monitor: the corridor check of every tracked position first (outside
//   is a corridor exit, whatever its abscissa, beyond either end of the path
//   too), then the target: inside the corridor, past target − tolerance and
//   within the corridor radius of the target point,
//   the setpoint's progress, and the tracking watchdog (no position for
//   more than 2·T_p).
// - waveform: one command per gradient update period at most; the interlock
//   (amplitude within G_max, the ramp within the slew and nerve-stimulation
//   limits: coilRampTime_s) refuses any command the scanner's limits would
//   not allow: such a command is never sent and stops the run; patient LPS →
//   scanner axes.
// - sender: writes to the link; the control latency of a command is from its
//   position's arrival (fully received) to its write.
// - observer (with RealtimeOptions::observer only): hands each written
//   command and its position to the operator view (LoopObserver).
//
// Messages: a stop records its reason, a cause code and its numbers (the
// controller thread never allocates); the sender, the observer and the report
// make the text from them, whole.
//
// Stops (the first one wins): the target reached, tracking lost, the sphere
// out of the corridor, the link dropped, the operator's Abort (or an
// interrupt flag: Ctrl-C), an interlock refusal, the setpoint left behind or
// stalled, the time limit. On a stop the waveform thread ramps every axis to
// zero within the slew limit (coilRampTime_s from where the coils are) and
// says why in a STATUS message; after a dropped link the sender reconnects
// with back-off to deliver the zero command.
//
// Waits: a thread with nothing to do sleeps on a condition variable with a
// bounded timeout (notifications may be lost; nothing waits forever). Around
// the expected arrival of the next position (T_p after the last) the three
// pipeline threads poll instead (yielding), so the hand-offs cost
// microseconds rather than the wake-up of a sleeping thread.

#include "NavigationSimulator.h"
#include "ScannerLink.h"

#include <Eigen/Core>

#include <atomic>
#include <string>
#include <vector>

namespace mrnav {

struct RealtimeSample;

/// Watches the loop from outside (the operator view). Called on a thread of
/// its own, fed through a queue by the sender after each command is written:
/// a slow observer loses updates (counted), it never delays the loop.
class LoopObserver
{
public:
  virtual ~LoopObserver() = default;
  /// A command was written: the tracked position it answered (measured at
  /// measuredAt_s, the link's clock) and the command (patient LPS, T/m).
  virtual void onUpdate(double time_s,
                        double measuredAt_s,
                        const Eigen::Vector3d& trackedPosition_m,
                        const Eigen::Vector3d& gradient_T_per_m) = 0;
  /// "running" at the first update; "stopped: <reason>" at the end.
  virtual void onStatus(bool error, const std::string& state, const std::string& message) = 0;
};

struct RealtimeOptions
{
  /// The operator view, or null.
  LoopObserver* observer = nullptr;
  /// Start on the first tracked position; otherwise wait for a Start command.
  bool autoStart = true;
  /// A position older than this when it arrives is dropped [s]; 0: T_p.
  double staleAfter_s = 0.0;
  /// Stop when the tracked sphere leaves the corridor.
  bool stopOnCorridorExit = true;
  /// Patient LPS → scanner axes (PatientFrame.h): commands leave in scanner axes.
  Eigen::Matrix3d scannerFromPatient = Eigen::Matrix3d::Identity();
  /// After a drop, how long the sender tries to reach the scanner again [s].
  double reconnectFor_s = 5.0;
  /// A command written later than this after its position arrived is a
  /// deadline miss [s].
  double deadline_s = 1e-3;
  /// Before the first position, how long to wait for one [s].
  double firstPositionTimeout_s = 10.0;
  /// Non-empty: the plan's verdict is not safe and the operator overrode it
  /// (--override-safety); said in the first STATUS message, before any command.
  std::string safetyOverride;
};

struct LatencySummary
{
  double median_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  long count = 0;
};

/// One controller update, as recorded (after the run) for the outputs.
struct RealtimeSample
{
  double time_s = 0.0; ///< since the start, of the tracked position
  Eigen::Vector3d trackedPosition_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d estimatedPosition_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d estimatedVelocity_m_per_s = Eigen::Vector3d::Zero();
  double setpointAbscissa_m = 0.0;
  double abscissa_m = 0.0;  ///< of the tracked position
  double deviation_m = 0.0; ///< of the tracked position from the centre line
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero(); ///< patient LPS command
  double latency_us = 0.0; ///< position received → command written
  double age_us = 0.0;     ///< position measured (its timestamp) → received
  double compute_ns = 0.0; ///< tracker + controller
};

struct RealtimeReport
{
  TerminationReason stoppedReason = TerminationReason::TimeLimit;
  std::string message;
  std::string safetyOverride; ///< RealtimeOptions::safetyOverride: flown against the verdict
  bool reachedTarget = false;
  double duration_s = 0.0;
  double maxDeviation_m = 0.0; ///< of the tracked positions
  double rmsDeviation_m = 0.0;
  int corridorViolations = 0;
  LatencySummary controlLatency;
  LatencySummary computeTime; ///< in µs as well
  /// The tracked positions' age on arrival (header timestamp → received):
  /// the scanner's latency plus the link's, on the scanner's clock.
  LatencySummary trackingAge;
  long deadlineMisses = 0;
  long messagesIn = 0;  ///< positions and commands received
  long messagesOut = 0; ///< gradients, statuses and acknowledgements sent
  long positionsUsed = 0;
  long stalePositions = 0;
  long positionsWithoutTimestamp = 0; ///< header timestamp 0: the receive time stood in
  long futureTimestamps = 0;          ///< stamped after their arrival: the receive time stood in
  double maxClockLead_ms = 0.0;       ///< the largest such lead of the sender's clock
  long garbledMessages = 0;
  long queueOverruns = 0;
  long observerDrops = 0; ///< updates the observer's queue had no room for
  double messageRateIn_hz = 0.0;
  double messageRateOut_hz = 0.0;
  double rampDown_ms = 0.0; ///< from the stop's detection to zero on every axis
  Eigen::Vector3d finalGradient_T_per_m = Eigen::Vector3d::Zero(); ///< last command sent (LPS)
  bool zeroDelivered = false; ///< the zero command reached the scanner
  std::vector<RealtimeSample> samples;
};

/// Several runs as one (a bench over many laps): the samples of all, counts
/// summed, latencies and compute times summarised over every update, the
/// worst deviation and ramp-down, the first stop that was not the target's
/// (else the last run's), and the last run's final command.
RealtimeReport combinedReport(const std::vector<RealtimeReport>& runs);

/// The run as the offline simulator reports one, from what the navigator
/// saw: per update the tracked estimate (as position and measurement), the
/// command, and the path quantities there; the summary from the report. The
/// trajectory is the tracked path, a point per update (the true sphere is
/// the scanner's to know).
NavigationResult navigationResultOf(const NavigationSimulator& model, const RealtimeReport& report);

class RealtimeNavigator
{
public:
  /// The model and the link must outlive the navigator.
  RealtimeNavigator(const NavigationSimulator& model,
                    ScannerLink& link,
                    RealtimeOptions options = {});
  /// Runs the loop until it stops; interrupt (may be null) is an abort.
  RealtimeReport run(const std::atomic<bool>* interrupt = nullptr);

private:
  const NavigationSimulator& model_;
  ScannerLink& link_;
  RealtimeOptions options_;
};

} // namespace mrnav
