#pragma once

// The navigation loop on the wall clock (DESIGN.md, "One loop, two clocks"):
// the same Tracker, Controller, FixtureMonitor and WaveformGenerator as the
// offline simulator (SimulatedLoop.h), with the plant replaced by a scanner
// behind a ScannerLink. The critical path of an update runs to completion on
// one thread, with no hand-off; the other threads take copies through
// bounded single-producer/single-consumer queues (SpscQueue.h) and never
// hold it up:
//
//   link ─▶ control thread (mrnav-control) ─────────────────────────▶ link
//           position received → tracker → controller → waveform step
//           → interlock → command written
//              │ copies (after the write)             ▲ stop flag
//              ├──tracked states, acks──▶ monitor ────┘ (+ acks, STATUS out)
//              └──written commands─────▶ observer (the operator view)
//
// - control (mrnav-control), the critical path: blocks on the link's
//   receive; drops stale positions (older than staleAfter_s on arrival) and
//   counts garbled messages. Timestamps follow the OpenIGTLink specification:
//   a header timestamp of 0 is "not measured", so the receive time stands in
//   (counted: positionsWithoutTimestamp) and no staleness applies; a
//   timestamp later than the receive time (the sender's clock runs ahead) is
//   taken as the receive time too, counted (futureTimestamps, the largest lead
//   in maxClockLead_ms). Per position: the tracker, the setpoint and PID +
//   feed-forward; the waveform step (one command per gradient update period
//   at most); the interlock (amplitude within G_max, the ramp within the slew
//   and nerve-stimulation limits: coilRampTime_s), which refuses any command
//   the scanner's limits would not allow: such a command is never sent and
//   stops the run; patient LPS → scanner axes; the write. The control latency
//   of a command is from its position's arrival (fully received) to the end of
//   its write. The first position must lie within the corridor radius (at
//   s = 0) of the path's start; otherwise the run is refused (RefusedStart):
//   no command but the zero one leaves. Operator commands are applied here in
//   the order they arrive. The thread never allocates and never logs (its
//   queues and its record are preallocated; a full queue counts as an
//   overrun) and waits for no other thread: it only reads the stop flag
//   before each write.
// - monitor (mrnav-monitor): the fixture monitor on a copy of every tracked
//   state, taken after its command was written: the corridor check first
//   (outside is a corridor exit, whatever its abscissa, beyond either end of
//   the path too), then the target (inside the corridor, past target −
//   tolerance and within the corridor radius of the target point), the
//   setpoint's progress, the tracking watchdog (no position for more than
//   2·T_p), the time limit and the interrupt flag. It sends the
//   acknowledgements and the STATUS at the end. A stop it decides is a flag
//   the control thread reads before its next write: it reaches the command
//   stream at the next update at the latest, or within kReceiveTimeout_s
//   (5 ms) when no position comes. An update whose previous copy the monitor
//   had not judged yet is counted (monitorBehind).
// - observer (with RealtimeOptions::observer only): hands each written
//   command and its position to the operator view (LoopObserver).
//
// Messages: a stop records its reason, a cause code and its numbers (the
// control thread never allocates); the monitor, the observer and the report
// make the text from them, whole.
//
// Stops (the first one wins): the target reached, tracking lost, the sphere
// out of the corridor, the link dropped, the operator's Abort (or an
// interrupt flag: Ctrl-C), an interlock refusal, the setpoint left behind or
// stalled, the time limit. On a stop the control thread ramps every axis to
// zero within the slew limit (coilRampTime_s from where the coils are): it
// sends the zero command, after a dropped link reconnecting with back-off to
// deliver it; then the monitor says why in a STATUS message.
//
// Waits: the control thread waits only in the link's receive (at most
// kReceiveTimeout_s at a time); the monitor and the observer sleep on a
// condition variable that the control thread notifies after its write, with
// a bounded timeout (a notification may be lost; nothing waits forever).

#include "NavigationModel.h"
#include "NavigationResult.h"
#include "ScannerLink.h"

#include <Eigen/Core>

#include <atomic>
#include <string>
#include <vector>

namespace mrnav {

struct RealtimeSample;

/// Watches the loop from outside (the operator view). Called on a thread of
/// its own, fed through a queue by the control thread after each command is written:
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
  /// After a drop, how long the control thread tries to reach the scanner again [s].
  double reconnectFor_s = 5.0;
  /// A command written later than this after its position arrived is a
  /// deadline miss [s].
  double deadline_s = 1e-3;
  /// Before the first position, how long to wait for one [s].
  double firstPositionTimeout_s = 10.0;
  /// Non-empty: the plan's verdict is not safe and the operator overrode it
  /// (--override-safety); said in the first STATUS message, before any command.
  std::string safetyOverride;
  /// The control thread's SCHED_FIFO priority (1..99; 0: the default
  /// scheduler). Under the default scheduler a thread it wakes (the scanner
  /// side of a loopback link, a compiler on a shared machine) may preempt it
  /// in the middle of its write; a real-time thread runs its update to the
  /// end. Where the system does not permit it (no CAP_SYS_NICE, RLIMIT_RTPRIO
  /// 0), the thread runs under the default scheduler and the report says so.
  int controlPriority = 50;
};

/// Asks for SCHED_FIFO at `priority` (1..99) for the calling thread; 0 asks
/// nothing. Returns pthread_setschedparam's error (0: granted). Allocates
/// nothing, so a real-time thread may call it first thing.
int requestRealtimePriority(int priority);
/// How a thread runs after requestRealtimePriority(priority) returned `error`:
/// "SCHED_FIFO 50", or the default scheduler and why.
std::string realtimeSchedulingText(int priority, int error);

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
  bool saturated = false;     ///< the controller clamped the command at G_max
  bool insideCorridor = true; ///< the fixture monitor's verdict on the tracked position
  double latency_us = 0.0;    ///< position received → command written (0: none written)
  double age_us = 0.0;        ///< position measured (its timestamp) → received
  // The latency's stages (timestamps on the control thread):
  double linkIn_us = 0.0;   ///< received (the link's stamp) → in the navigator's hands
  double compute_ns = 0.0;  ///< tracker + controller
  double waveform_ns = 0.0; ///< waveform step + interlock + scanner axes (when written)
  double linkOut_us = 0.0;  ///< the link's write of the command (when written)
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
  LatencySummary controlLatency; ///< over the commands written
  /// The control latency's stages (RealtimeSample), in µs as well.
  LatencySummary linkInTime;
  LatencySummary computeTime;
  LatencySummary waveformTime;
  LatencySummary linkOutTime;
  /// The tracked positions' age on arrival (header timestamp → received):
  /// the scanner's latency plus the link's, on the scanner's clock.
  LatencySummary trackingAge;
  long deadlineMisses = 0;
  /// Updates at which the monitor had not yet judged the previous one's copy
  /// (a stop it decided then would come an update late).
  long monitorBehind = 0;
  long messagesIn = 0;  ///< positions and commands received
  long messagesOut = 0; ///< gradients, statuses and acknowledgements sent
  long positionsUsed = 0;
  long stalePositions = 0;
  long positionsWithoutTimestamp = 0; ///< header timestamp 0: the receive time stood in
  long futureTimestamps = 0;          ///< stamped after their arrival: the receive time stood in
  /// The Kalman filter's outliers (its innovation gate) and the mean of its
  /// normalised innovation squared (3 when its noise model is right; 0
  /// without the filter).
  long rejectedPositions = 0;
  double meanInnovationSquared = 0.0;
  double maxClockLead_ms = 0.0; ///< the largest such lead of the sender's clock
  long garbledMessages = 0;
  long queueOverruns = 0;
  long observerDrops = 0; ///< updates the observer's queue had no room for
  double messageRateIn_hz = 0.0;
  double messageRateOut_hz = 0.0;
  double rampDown_ms = 0.0; ///< from the stop's detection to zero on every axis
  Eigen::Vector3d finalGradient_T_per_m = Eigen::Vector3d::Zero(); ///< last command sent (LPS)
  bool zeroDelivered = false; ///< the zero command reached the scanner
  /// The control thread's scheduling: "SCHED_FIFO 50", or the default
  /// scheduler and why (RealtimeOptions::controlPriority).
  std::string controlScheduling;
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
NavigationResult navigationResultOf(const NavigationModel& model, const RealtimeReport& report);

class RealtimeNavigator
{
public:
  /// The model and the link must outlive the navigator.
  RealtimeNavigator(const NavigationModel& model, ScannerLink& link, RealtimeOptions options = {});
  /// Runs the loop until it stops; interrupt (may be null) is an abort.
  RealtimeReport run(const std::atomic<bool>* interrupt = nullptr);

private:
  const NavigationModel& model_;
  ScannerLink& link_;
  RealtimeOptions options_;
};

} // namespace mrnav
