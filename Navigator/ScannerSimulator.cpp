#include "ScannerSimulator.h"

#include "IgtlLink.h"
#include "Plant.h"
#include "ScannerSafety.h"
#include "TrackingSensor.h"
#include "WaveformGenerator.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace mrnav {

ScannerFault parseScannerFault(const std::string& name)
{
  return parseNamed(kScannerFaultNames, name, "fault");
}

std::string scannerFaultName(ScannerFault fault)
{
  return namedEntry(kScannerFaultNames, fault, "fault").name;
}

struct ScannerSimulator::Server
{
  std::unique_ptr<link::Listener> listener;
};

ScannerSimulator::ScannerSimulator(const NavigationModel& model, ScannerSimulatorOptions options)
  : model_(model), options_(std::move(options)), server_(new Server)
{
}

ScannerSimulator::~ScannerSimulator()
{
  if (thread_.joinable())
    stop();
}

bool ScannerSimulator::start(std::string* error)
{
  server_->listener = link::Listener::listen("127.0.0.1", options_.port, error);
  if (!server_->listener)
    return false;
  port_ = server_->listener->port();
  thread_ = std::thread([this] { run(); });
  return true;
}

ScannerReport ScannerSimulator::stop()
{
  stop_.store(true);
  if (server_->listener)
    server_->listener->close();
  if (thread_.joinable())
    thread_.join();
  return report_;
}

void ScannerSimulator::run()
{
  report_.scheduling =
    realtimeSchedulingText(options_.priority, requestRealtimePriority(options_.priority));
  const ModelParameters& p = model_.parameters();
  const double dt = p.timing.integrationStep_s;
  const long stepsPerSample = model_.stepsPerSample();
  const double period = p.timing.samplePeriod_s;
  const Eigen::Matrix3d patientFromScanner = options_.scannerFromPatient.transpose();

  Plant plant(model_);
  // The scanner's sequence interleaves imaging with propulsion when D < 1.
  const InterleaveGate gate(p.operation, p.scanner);
  TrackingSensor sensor(model_.options().tracking, dt, options_.seed, gate);
  const NavigationOptions& o = model_.options();
  const CurveDerivatives start = model_.path().derivatives(0.0);
  const Eigen::Vector3d initial = plant.reset(start.position + o.initialOffset_m,
                                              o.initialSpeed_m_per_s * start.first.normalized());
  sensor.reset(initial);
  CoilRamp coils;
  // What the sequence plays of the coils' command when interleaved: the
  // gate's stretch and switching ramp, anew whenever a command arrives.
  double stretch = 1.0, switchTime = 0.0;
  const auto switching = [&] {
    stretch = gate.stretch(coils.to);
    switchTime = gate.switchTime_s(stretch * coils.to);
  };

  std::shared_ptr<link::Connection> connection(server_->listener->accept(options_.acceptTimeout_s));
  const double releaseWait0 = link::wallClock_s();
  if (!connection) {
    report_.error = "no navigator connected within the timeout";
    return;
  }
  ++report_.connections;
  // The catheter holds the sphere until the navigator's first command: the
  // coils carry it at the release, so gravity does not pull the sphere off
  // the centre line while the first command is on its way (the offline
  // simulator's coilsStartAtFirstCommand). The first position goes out at
  // once; the clock starts at the release.
  if (connection->sendPosition("Sphere",
                               link::wallClock_s() - o.tracking.latency_s,
                               sensor.measure(0, plant.state().position_m) * 1e3))
    ++report_.positionsSent;
  bool released = false;
  while (!stop_.load() && !released && connection->open()) {
    const std::optional<link::Received> message = connection->receive(0.05);
    if (message && message->kind == link::MessageKind::Gradient) {
      ++report_.commandsReceived;
      coils.from = coils.to = patientFromScanner * (message->gradient_mT_per_m * 1e-3);
      switching();
      released = true;
    }
    if (link::wallClock_s() - releaseWait0 > options_.acceptTimeout_s)
      break;
  }
  if (!released) {
    report_.error = "the navigator sent no first command";
    return;
  }
  const double t0 = link::wallClock_s();
  long n = 0;
  long nextSample = stepsPerSample; // the first sample went out before the release
  long garbledLeft = options_.fault == ScannerFault::Garbled ? options_.count : 0;
  long lateLeft = options_.fault == ScannerFault::Late ? options_.count : 0;
  bool faultDone = false;
  bool finished = false;        // the plant reached the end of the path
  bool navigationEnded = false; // the navigator said it stopped
  while (!stop_.load()) {
    const double now = link::wallClock_s() - t0;
    if (now > options_.runLimit_s)
      break;
    // The plant catches up with the wall clock.
    const long due = static_cast<long>(now / dt);
    while (n < due && !finished) {
      const double t = n * dt;
      try {
        plant.step(
          n, (gate.meanFraction(t, t + dt, switchTime) * stretch) * coils.meanOver(t, t + dt));
      } catch (const std::exception& error) {
        report_.error = std::string("the plant failed: ") + error.what();
        finished = true;
        break;
      }
      ++n;
      sensor.record(plant.state().position_m);
      // Over every physics step, as the offline simulator's maximum is.
      if (!navigationEnded) {
        report_.maxDeviation_m =
          std::max(report_.maxDeviation_m, std::sqrt(plant.geometry().squaredDeviation_m2));
      }
      if (!plant.state().position_m.allFinite())
        finished = true;
    }
    const bool faultActive = options_.fault != ScannerFault::None && now >= options_.faultAt_s;
    if (n >= nextSample) {
      nextSample += stepsPerSample;
      const LumenGeometry& g = plant.geometry();
      ScannerSample sample;
      sample.time_s = n * dt;
      sample.position_m = plant.state().position_m;
      sample.abscissa_m = g.abscissa_m;
      sample.deviation_m = std::sqrt(g.squaredDeviation_m2);
      // What happens after the navigator's stop (the sphere sinks once the
      // coils are off) is not the navigation's.
      if (!navigationEnded)
        report_.samples.push_back(sample);
      Eigen::Vector3d measured = sensor.measure(n, plant.state().position_m);
      const double measuredAt = t0 + n * dt - o.tracking.latency_s;
      bool send = connection && connection->open();
      if (faultActive && options_.fault == ScannerFault::TrackingLoss)
        send = false;
      if (send && faultActive && garbledLeft > 0) {
        // A TRANSFORM header whose body fails its CRC.
        const unsigned char garbage[] = { 0x00, 0x01, 'T', 'R', 'A', 'N', 'S', 'F', 'O', 'R',
                                          'M',  0,    0,   0,   'S', 'p', 'h', 'e', 'r', 'e' };
        std::vector<unsigned char> bytes(58 + 48, 0);
        std::copy(std::begin(garbage), std::end(garbage), bytes.begin());
        bytes[49] = 48;   // body size (big-endian 64-bit at offset 42)
        bytes[57] = 0x5a; // CRC that the body will not have
        connection->sendRaw(bytes.data(), bytes.size());
        --garbledLeft;
      }
      if (send && faultActive && options_.fault == ScannerFault::CorridorExit) {
        const Eigen::Vector3d tangent = model_.path().derivatives(g.abscissa_m).first.normalized();
        Eigen::Vector3d side = tangent.unitOrthogonal();
        measured += options_.offset_m * side;
      }
      if (send && faultActive && lateLeft > 0) {
        // A position that arrives three periods late, before the fresh one.
        connection->sendPosition("Sphere", measuredAt - 3.0 * period, measured * 1e3);
        --lateLeft;
      }
      if (send && connection->sendPosition("Sphere", measuredAt, measured * 1e3))
        ++report_.positionsSent;
      if (plant.geometry().abscissa_m >= model_.path().length_m())
        finished = true;
    }
    if (faultActive && !faultDone) {
      if (options_.fault == ScannerFault::Abort && connection) {
        connection->sendCommand("console1", "Abort");
        faultDone = true;
      } else if (options_.fault == ScannerFault::Disconnect && connection) {
        connection->close();
        connection.reset();
        // The scanner's own watchdog: no navigator, no gradient.
        coils.restart(Eigen::Vector3d::Zero(), now, p.scanner);
        switching();
        std::this_thread::sleep_for(std::chrono::duration<double>(options_.downtime_s));
        connection.reset(server_->listener->accept(5.0).release());
        if (connection)
          ++report_.connections;
        faultDone = true;
        continue;
      }
    }
    // Commands until the next physics millisecond or sample.
    if (!connection || !connection->open()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const std::optional<link::Received> message = connection->receive(5e-4);
    if (!message)
      continue;
    if (message->kind == link::MessageKind::Gradient) {
      ++report_.commandsReceived;
      const double at = link::wallClock_s() - t0;
      coils.restart(patientFromScanner * (message->gradient_mT_per_m * 1e-3), at, p.scanner);
      switching();
    } else if (message->kind == link::MessageKind::Status) {
      report_.statuses.push_back(message->text);
      if (message->text.rfind("stopped", 0) == 0)
        navigationEnded = true;
    } else if (message->kind == link::MessageKind::Ack) {
      report_.acks.push_back(message->commandName + ":" +
                             (message->ackSuccess ? "SUCCESS" : "FAIL"));
    }
  }
  const double end = link::wallClock_s() - t0;
  report_.finalCoils_T_per_m = coils.valueAt(end);
  if (connection)
    connection->close();
}

} // namespace mrnav
