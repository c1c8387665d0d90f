#include "NavigationSession.h"

#include "IgtlMonitorServer.h"
#include "NavigationSimulator.h"
#include "NavigatorReport.h"
#include "PatientFrame.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <thread>

namespace mrnav {

namespace {

// The operator's abort from the terminal. One flag for the process: a
// signal handler can reach nothing else, and one session flies at a time.
std::atomic<bool> interrupted{ false };

extern "C" void onInterrupt(int)
{
  interrupted.store(true);
}

// SIGINT and SIGTERM to onInterrupt while it lives; the handlers before it
// afterwards, so a host program (pvbatch) keeps its own.
class InterruptScope
{
public:
  explicit InterruptScope(bool active) : active_(active)
  {
    interrupted.store(false);
    if (!active_)
      return;
    struct sigaction action = {};
    action.sa_handler = onInterrupt;
    sigaction(SIGINT, &action, &previousInt_);
    sigaction(SIGTERM, &action, &previousTerm_);
  }
  ~InterruptScope()
  {
    if (!active_)
      return;
    sigaction(SIGINT, &previousInt_, nullptr);
    sigaction(SIGTERM, &previousTerm_, nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

private:
  bool active_;
  struct sigaction previousInt_ = {};
  struct sigaction previousTerm_ = {};
};

} // namespace

NavigationSession::NavigationSession(const NavigationModel& model, NavigationSessionOptions options)
  : model_(model), options_(std::move(options))
{
}

NavigationSessionResult NavigationSession::run()
{
  NavigationSessionResult result;
  const auto say = [&](const std::string& line) {
    if (options_.say)
      options_.say(line);
  };
  const Eigen::Matrix3d frame = scannerFromPatient(model_.parameters().operation.patientPosition);
  RealtimeOptions realtime = options_.realtime;
  realtime.scannerFromPatient = frame;

  std::string error;
  IgtlMonitorServer monitor(model_);
  if (options_.monitorPort >= 0) {
    if (!monitor.start(options_.monitorPort, &error)) {
      result.error = "the operator view's server cannot listen on 127.0.0.1:" +
                     std::to_string(options_.monitorPort) + ": " + error;
      return result;
    }
    realtime.observer = &monitor;
    say("operator view on 127.0.0.1:" + std::to_string(monitor.port()));
    if (options_.monitorWait_s > 0.0 && !monitor.waitForMonitor(options_.monitorWait_s))
      say("no monitor connected within " + std::to_string(options_.monitorWait_s) +
          " s; starting without one");
  }

  const InterruptScope interrupts(options_.handleInterrupts);
  std::vector<RealtimeReport> reports;
  ScannerReport scannerReport;
  const int laps = std::max(1, options_.laps);
  for (int lap = 0; lap < laps && !interrupted.load(); ++lap) {
    std::unique_ptr<ScannerSimulator> scanner;
    IgtlLinkOptions link = options_.link;
    if (options_.builtInScanner) {
      ScannerSimulatorOptions scannerOptions = options_.scanner;
      scannerOptions.scannerFromPatient = frame;
      scanner = std::make_unique<ScannerSimulator>(model_, scannerOptions);
      if (!scanner->start(&error)) {
        result.error = "the built-in scanner simulator cannot listen: " + error;
        break;
      }
      link.host = "127.0.0.1";
      link.port = scanner->port();
      link.listen = false;
    }
    const std::unique_ptr<IgtlScannerLink> connection = IgtlScannerLink::open(link, &error);
    if (!connection) {
      result.error = (options_.builtInScanner ? "cannot reach the built-in scanner simulator: "
                                              : "the scanner link: ") +
                     error;
      break;
    }
    RealtimeNavigator navigator(model_, *connection, realtime);
    reports.push_back(navigator.run(&interrupted));
    if (scanner) {
      // The coils' last ramp, or the scanner's downtime after a drop.
      std::this_thread::sleep_for(
        std::chrono::milliseconds(options_.scanner.fault == ScannerFault::Disconnect ? 600 : 100));
      const ScannerReport lapReport = scanner->stop();
      result.coilsLeftOn = result.coilsLeftOn || lapReport.finalCoils_T_per_m.norm() >= 1e-12;
      const double worst = std::max(scannerReport.maxDeviation_m, lapReport.maxDeviation_m);
      scannerReport = lapReport;
      scannerReport.maxDeviation_m = worst;
    }
    if (laps > 1)
      say("run " + std::to_string(lap + 1) + " of " + std::to_string(laps) + ": " +
          terminationReasonName(reports.back().stoppedReason));
    if (!reports.back().reachedTarget)
      break;
  }
  monitor.stop();
  if (reports.empty()) {
    if (result.error.empty())
      result.error = "interrupted before the first run";
    return result;
  }
  // A lap that could not start after others flew is said, and the laps
  // that flew are reported.
  if (!result.error.empty())
    say(result.error);
  result.error.clear();
  result.report = combinedReport(reports);
  if (options_.builtInScanner)
    result.scanner = scannerReport;
  // Every run that connected is accounted for, one that stopped (or was
  // refused) before its first update too: the report says why.
  result.offlineMaxDeviation_m = NavigationSimulator(model_).run().summary.maxDeviation_m;
  result.json = navigatorReportJson(
    result.report,
    result.scanner ? &*result.scanner : nullptr,
    result.offlineMaxDeviation_m,
    options_.builtInScanner ? scannerFaultName(options_.scanner.fault) : std::string("none"),
    trackingFilterName(model_.options().tracking.filter));
  const int status = navigatorExitStatus(result.report);
  result.exitStatus = status == 0 && result.coilsLeftOn ? 1 : status;
  return result;
}

} // namespace mrnav
