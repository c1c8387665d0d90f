// mrnav-navigator: the real-time navigator (`./mrnav navigate`). With --demo
// it drives the built-in S-curve phantom's centre line against the scanner
// simulator over a loopback OpenIGTLink connection, the whole loop on the
// wall clock; --fault injects a fault to watch the stop. Ctrl-C is an abort:
// the gradients ramp to zero before the program exits.

#include "Corridor.h"
#include "ModelParameters.h"
#include "NavigationModel.h"
#include "NavigationSession.h"
#include "NavigatorReport.h"
#include "PatientFrame.h"
#include "VesselPhantom.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace mrnav;

[[noreturn]] void fail(const std::string& message)
{
  std::cerr << "mrnav navigate: " << message << "\n";
  std::exit(2);
}

const char* kUsage =
  "usage: mrnav navigate --demo [--fault "
  "tracking-loss|disconnect|abort|corridor-exit|garbled|late]\n"
  "                      [--fault-at S] [--tracking-filter none|kalman] [--tracking-noise MM]\n"
  "                      [--flow-rate ML_PER_S] [--seed N] [--json FILE] [--quiet]\n"
  "                      [--monitor-port P [--monitor-wait S]] [--repeat N]\n"
  "       mrnav navigate --plan DIR [--host H] [--port P] [--listen] [--json FILE]\n"
  "\n"
  "The closed loop on the wall clock: tracked positions in, gradient commands out,\n"
  "over OpenIGTLink. --demo runs it against the built-in scanner simulator on\n"
  "127.0.0.1 with the S-curve phantom's centre line. --monitor-port P serves the\n"
  "operator view (ParaView's MRNavNavigatorMonitor live source) on 127.0.0.1:P;\n"
  "--monitor-wait S waits up to S seconds for a monitor before the release.\n"
  "--repeat N flies the demo N times (a fresh scanner each time) and reports\n"
  "them as one: latency and deadline misses over every update (a benchmark).\n";

double number(const std::string& option, const char* text)
{
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !std::isfinite(value))
    fail(option + " must be a finite number (got " + text + ")");
  return value;
}

} // namespace

int main(int argc, char** argv)
{
  bool demo = false, quiet = false;
  // The demo's scenario (a noisy tracker, a slow flow, seed 1); the fault's
  // and the tracker's defaults are the core's.
  std::string plan, json;
  std::string fault = scannerFaultName(ScannerSimulatorOptions().fault);
  std::string filter = trackingFilterName(TrackingParameters().filter);
  double faultAt = ScannerSimulatorOptions().faultAt_s;
  double noise_mm = 0.05, flow_ml = 0.4, monitorWait = 0.0;
  int monitorPort = -1;
  int repeat = 1;
  unsigned long long seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc)
        fail(a + " needs a value");
      return argv[++i];
    };
    if (a == "--demo")
      demo = true;
    else if (a == "--plan")
      plan = value();
    else if (a == "--json")
      json = value();
    else if (a == "--fault")
      fault = value();
    else if (a == "--fault-at")
      faultAt = number(a, value());
    else if (a == "--tracking-filter")
      filter = value();
    else if (a == "--tracking-noise")
      noise_mm = number(a, value());
    else if (a == "--flow-rate")
      flow_ml = number(a, value());
    else if (a == "--seed")
      seed = static_cast<unsigned long long>(number(a, value()));
    else if (a == "--monitor-port") {
      const double port = number(a, value());
      if (port < 0 || port > 65535 || port != std::floor(port))
        fail("--monitor-port must be a port number 0..65535");
      monitorPort = static_cast<int>(port);
    } else if (a == "--repeat") {
      const double n = number(a, value());
      if (n < 1 || n > 1000 || n != std::floor(n))
        fail("--repeat must be a whole number 1..1000");
      repeat = static_cast<int>(n);
    } else if (a == "--monitor-wait")
      monitorWait = number(a, value());
    else if (a == "--quiet")
      quiet = true;
    else if (a == "--host" || a == "--port")
      value();
    else if (a == "--listen")
      ;
    else if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else
      fail("unknown option '" + a + "'\n" + kUsage);
  }
  if (!plan.empty())
    fail("--plan DIR is run through the ./mrnav launcher (./mrnav navigate --plan DIR): it "
         "rebuilds the plan's pipeline in pvbatch");
  if (!demo)
    fail("give --demo (or --plan DIR)\n" + std::string(kUsage));
  if (noise_mm < 0.0)
    fail("--tracking-noise must be non-negative (got " + std::to_string(noise_mm) + ")");
  if (!(flow_ml >= 0.0))
    fail("--flow-rate must be non-negative");
  if (!(faultAt >= 0.0))
    fail("--fault-at must be non-negative");
  if (!json.empty()) {
    // Before any work: a report that cannot be written is known now.
    const std::string probe = json + ".part";
    std::FILE* file = std::fopen(probe.c_str(), "w");
    if (!file)
      fail("cannot write '" + json + "': " + std::strerror(errno));
    std::fclose(file);
    std::remove(probe.c_str());
  }

  ScannerSimulatorOptions scannerOptions;
  NavigationOptions options;
  try {
    scannerOptions.fault = parseScannerFault(fault);
    options.tracking.filter = parseTrackingFilter(filter);
  } catch (const std::exception& error) {
    fail(error.what());
  }
  scannerOptions.faultAt_s = faultAt;
  scannerOptions.seed = seed;

  // The demo's path: the S-curve phantom's exact centre line and lumen radius.
  const VesselPhantomResult phantom = MakeVesselPhantom(VesselPhantomParameters());
  const PhantomCenterlinePath& centre = phantom.centerline.front();
  const PathInterpolant path(centre.points_m, centre.radius_m);
  const ModelParameters parameters = makeModelParameters(Preset::Physical);
  options.flow.waveform = FlowWaveform::constant(flow_ml * 1e-6);
  options.safetyMargin_m = CorridorParameters().safetyMargin_m;
  options.tracking.noise_m = noise_mm * 1e-3;
  options.tracking.seed = seed;
  options.gravityDirection = gravityDirectionInPatient(parameters.operation.patientPosition);
  const NavigationModel model(path, parameters, options);

  if (!quiet) {
    std::cerr << "mrnav navigate: S-curve phantom, " << path.length_m() * 1e3 << " mm at "
              << flow_ml << " ml/s against the scanner simulator on 127.0.0.1, fault " << fault
              << (scannerOptions.fault != ScannerFault::None
                    ? " at " + std::to_string(faultAt) + " s"
                    : std::string())
              << ", tracking filter " << filter
              << (repeat > 1 ? ", " + std::to_string(repeat) + " runs" : std::string()) << "\n";
  }
  NavigationSessionOptions session;
  session.builtInScanner = true;
  session.scanner = scannerOptions;
  session.monitorPort = monitorPort;
  session.monitorWait_s = monitorWait;
  session.laps = repeat;
  if (!quiet)
    session.say = [](const std::string& line) { std::cerr << "mrnav navigate: " << line << "\n"; };
  const NavigationSessionResult flown = NavigationSession(model, session).run();
  if (!flown.error.empty())
    fail(flown.error);
  const RealtimeReport& report = flown.report;
  const ScannerReport& scannerReport = *flown.scanner;

  if (!quiet) {
    std::fprintf(stderr,
                 "mrnav navigate: stopped: %s (%s)\n"
                 "mrnav navigate: %ld updates in %.2f s; tracked deviation max %.3f mm (true %.3f "
                 "mm, offline %.3f mm)\n"
                 "mrnav navigate: control latency median %.1f us, p99 %.1f us, max %.1f us; "
                 "compute median %.2f us; %ld deadline misses\n"
                 "mrnav navigate: latency stages median / p99 us: link in %.2f / %.2f, compute "
                 "%.2f / %.2f, waveform and interlock %.2f / %.2f, link out %.2f / %.2f\n"
                 "mrnav navigate: control thread on %s\n"
                 "mrnav navigate: ramp-down %.2f ms; final gradient %.3g mT/m; scanner coils at "
                 "the end %.3g mT/m\n",
                 terminationReasonName(report.stoppedReason).c_str(),
                 report.message.c_str(),
                 report.positionsUsed,
                 report.duration_s,
                 report.maxDeviation_m * 1e3,
                 scannerReport.maxDeviation_m * 1e3,
                 flown.offlineMaxDeviation_m * 1e3,
                 report.controlLatency.median_us,
                 report.controlLatency.p99_us,
                 report.controlLatency.max_us,
                 report.computeTime.median_us,
                 report.deadlineMisses,
                 report.linkInTime.median_us,
                 report.linkInTime.p99_us,
                 report.computeTime.median_us,
                 report.computeTime.p99_us,
                 report.waveformTime.median_us,
                 report.waveformTime.p99_us,
                 report.linkOutTime.median_us,
                 report.linkOutTime.p99_us,
                 report.controlScheduling.c_str(),
                 report.rampDown_ms,
                 report.finalGradient_T_per_m.norm() * 1e3,
                 scannerReport.finalCoils_T_per_m.norm() * 1e3);
  }
  if (!json.empty()) {
    const std::string problem = writeFileAtomically(json, flown.json);
    if (!problem.empty())
      fail(problem);
  }
  return flown.exitStatus;
}
