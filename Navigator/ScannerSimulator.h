#pragma once

// A simulated scanner behind a loopback OpenIGTLink server: the core's Plant
// (the sphere in the vessel) stepped on the wall clock, its tracked position
// sent every T_p through the TrackingSensor (noise, latency, with the header
// timestamp of the measurement), and the gradient commands it receives
// played by coils that ramp at the slew limit. With it the whole loop runs
// over TCP in tests and in `./mrnav navigate --demo`. Faults, each from
// fault.at_s on: the tracking stops; the connection drops (the scanner's own
// watchdog ramps its coils to zero) and the scanner listens again; the
// operator console sends Abort; a run of garbled messages; late (stale)
// positions; a tracked position pushed out of the corridor. 127.0.0.1 only.

#include "NamedValues.h"
#include "NavigationModel.h"
#include "RealtimeNavigator.h"

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mrnav {

enum class ScannerFault
{
  None,
  TrackingLoss, ///< no more positions
  Disconnect,   ///< the connection drops; the scanner accepts a new one after `downtime_s`
  Abort,        ///< the operator console sends <Command Name="Abort"/>
  Garbled,      ///< `count` messages with a corrupted body, between the positions
  Late,         ///< `count` extra positions whose timestamps are 3 T_p old
  CorridorExit  ///< the tracked position jumps `offset_m` sideways
};

/// "none" | "tracking-loss" | "disconnect" | "abort" | "garbled" | "late" | "corridor-exit".
inline constexpr NamedValue<ScannerFault> kScannerFaultNames[] = {
  { ScannerFault::None, "none", "none" },
  { ScannerFault::TrackingLoss, "tracking-loss", "tracking-loss" },
  { ScannerFault::Disconnect, "disconnect", "disconnect" },
  { ScannerFault::Abort, "abort", "abort" },
  { ScannerFault::CorridorExit, "corridor-exit", "corridor-exit" },
  { ScannerFault::Garbled, "garbled", "garbled" },
  { ScannerFault::Late, "late", "late" },
};
ScannerFault parseScannerFault(const std::string& name);
std::string scannerFaultName(ScannerFault fault);

struct ScannerSimulatorOptions
{
  int port = 0; ///< 0: an ephemeral port (port() tells which)
  ScannerFault fault = ScannerFault::None;
  double faultAt_s = 2.0;
  int count = 3;
  double downtime_s = 0.3;
  double offset_m = 3e-3;
  std::uint64_t seed = 0;
  /// Patient LPS → scanner axes: commands arrive in scanner axes.
  Eigen::Matrix3d scannerFromPatient = Eigen::Matrix3d::Identity();
  double acceptTimeout_s = 10.0;
  /// The scanner stops on its own after this [s]: the navigation's own limit.
  double runLimit_s = NavigationOptions().timeLimit_s;
  /// The scanner's thread runs as a scanner's would: SCHED_FIFO at this
  /// priority (0: the default scheduler), the navigator's control thread's.
  /// A scanner starved by other work would step its physics late and take
  /// late commands for the navigator's.
  int priority = RealtimeOptions().controlPriority;
};

struct ScannerSample
{
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero(); ///< true
  double abscissa_m = 0.0;
  double deviation_m = 0.0;
};

struct ScannerReport
{
  std::vector<ScannerSample> samples;                           ///< the true sphere at each T_p
  Eigen::Vector3d finalCoils_T_per_m = Eigen::Vector3d::Zero(); ///< patient LPS, at the end
  /// Of the true sphere over every physics step (as the offline simulator's
  /// maximum), until the navigator stopped.
  double maxDeviation_m = 0.0;
  long commandsReceived = 0;
  long positionsSent = 0;
  long connections = 0;
  std::vector<std::string> statuses; ///< STATUS messages received
  std::vector<std::string> acks;     ///< ACK_ names received, "Name:SUCCESS|FAIL"
  std::string scheduling;            ///< how the scanner's thread ran (realtimeSchedulingText)
  std::string error;
};

class ScannerSimulator
{
public:
  ScannerSimulator(const NavigationModel& model, ScannerSimulatorOptions options);
  ~ScannerSimulator();

  /// Listens on 127.0.0.1 and starts the scanner's thread.
  bool start(std::string* error);
  int port() const { return port_; }
  /// Ends the thread (after the navigator is done) and returns what happened.
  ScannerReport stop();

private:
  void run();

  const NavigationModel& model_;
  ScannerSimulatorOptions options_;
  int port_ = 0;
  struct Server;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  std::atomic<bool> stop_{ false };
  ScannerReport report_; // the thread's until it is joined
};

} // namespace mrnav
