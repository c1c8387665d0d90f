#pragma once

// One navigation on the wall clock, set up and torn down in one place: the
// scanner (the built-in scanner simulator, or a real scanner's OpenIGTLink
// link), the operator view's server, Ctrl-C and SIGTERM as the operator's
// abort, the run of the control loop (RealtimeNavigator), the drain of the
// coils' last ramp, and the report. `mrnav-navigator --demo` and
// `navigate --plan` (through vtkMRNavNavigation) both fly through it.

#include "IgtlScannerLink.h"
#include "NavigationModel.h"
#include "RealtimeNavigator.h"
#include "ScannerSimulator.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrnav {

struct NavigationSessionOptions
{
  /// The scanner's link; host and port are the built-in scanner's when
  /// builtInScanner is set.
  IgtlLinkOptions link;
  bool builtInScanner = false;
  /// The built-in scanner simulator's fault, its time and its noise seed.
  ScannerSimulatorOptions scanner;
  /// The control loop's options; its observer and scannerFromPatient are
  /// the session's (the operator view's server, the model's patient position).
  RealtimeOptions realtime;
  int monitorPort = -1;       ///< the operator view on 127.0.0.1:port; < 0: not served
  double monitorWait_s = 0.0; ///< wait this long for an operator view before the release
  /// Runs flown in a row, each against a fresh built-in scanner (a latency
  /// benchmark); a run that misses the target ends the series.
  int laps = 1;
  /// SIGINT and SIGTERM abort the run (the gradients ramp to zero) while
  /// the session flies; the handlers before it are restored after.
  bool handleInterrupts = true;
  /// Progress lines for the operator (one per lap, the monitor); may be empty.
  std::function<void(const std::string&)> say;
};

struct NavigationSessionResult
{
  /// Why nothing was flown (no scanner, no link, no monitor port); empty
  /// when the loop ran, whatever its stop.
  std::string error;
  RealtimeReport report; ///< every lap's updates as one (combinedReport)
  /// The built-in scanner's own account (its worst true deviation over the
  /// laps, its coils at the end of the last).
  std::optional<ScannerReport> scanner;
  bool coilsLeftOn = false;            ///< the built-in scanner's coils were not at zero at the end
  double offlineMaxDeviation_m = -1.0; ///< the offline run of the same model
  std::string json;                    ///< navigatorReportJson (CLI.md, navigate --json)
  /// CLI.md: 0 at the target, 1 after any other stop (or coils left on), 2
  /// for a refused start or nothing flown.
  int exitStatus = 2;
};

class NavigationSession
{
public:
  /// The model must outlive the session.
  NavigationSession(const NavigationModel& model, NavigationSessionOptions options);
  NavigationSessionResult run();

private:
  const NavigationModel& model_;
  NavigationSessionOptions options_;
};

} // namespace mrnav
