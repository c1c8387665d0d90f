#include "IgtlScannerLink.h"

#include <chrono>
#include <cstdio>
#include <thread>

namespace mrnav {

std::optional<OperatorCommand> parseOperatorCommand(const link::Received& message, std::string* why)
{
  OperatorCommand command;
  command.uid = message.commandUid;
  command.name = message.commandName;
  const std::string& name = message.commandName;
  if (name == "Start" || name == "StartNavigation")
    command.action = OperatorAction::Start;
  else if (name == "Pause")
    command.action = OperatorAction::Pause;
  else if (name == "Resume")
    command.action = OperatorAction::Resume;
  else if (name == "Abort" || name == "Stop" || name == "StopNavigation")
    command.action = OperatorAction::Abort;
  else if (name == "SetTarget")
    command.action = OperatorAction::SetTarget;
  else {
    *why = "unknown command '" + name + "' (Start, Pause, Resume, Abort, SetTarget)";
    return std::nullopt;
  }
  if (command.action == OperatorAction::SetTarget) {
    const auto position = message.commandAttributes.find("Position");
    double x = 0, y = 0, z = 0;
    char tail = 0;
    if (position == message.commandAttributes.end() ||
        std::sscanf(position->second.c_str(), "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3) {
      *why = "SetTarget needs Position=\"x,y,z\" in mm";
      return std::nullopt;
    }
    command.target_m = Eigen::Vector3d(x, y, z) * 1e-3;
  }
  return command;
}

IgtlScannerLink::IgtlScannerLink(const IgtlLinkOptions& options) : options_(options) {}

IgtlScannerLink::~IgtlScannerLink()
{
  shutdown();
}

std::unique_ptr<IgtlScannerLink> IgtlScannerLink::open(const IgtlLinkOptions& options,
                                                       std::string* error)
{
  std::unique_ptr<IgtlScannerLink> link(new IgtlScannerLink(options));
  if (options.listen) {
    link->listener_ = link::Listener::listen(options.host, options.port, error);
    if (!link->listener_)
      return nullptr;
  }
  if (!link->reconnect(options.connectTimeout_s)) {
    if (error && error->empty()) {
      *error = options.listen ? "no scanner connected to " + options.host + ":" +
                                  std::to_string(options.port) + " within the timeout"
                              : "cannot reach the scanner at " + options.host + ":" +
                                  std::to_string(options.port);
    }
    return nullptr;
  }
  return link;
}

std::shared_ptr<link::Connection> IgtlScannerLink::connection() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return connection_;
}

std::string IgtlScannerLink::peer() const
{
  const auto c = connection();
  return c ? c->peer() : std::string();
}

bool IgtlScannerLink::reconnect(double timeout_s)
{
  const double deadline = link::wallClock_s() + timeout_s;
  link::Backoff backoff;
  for (;;) {
    std::unique_ptr<link::Connection> fresh;
    const double left = deadline - link::wallClock_s();
    if (left <= 0.0)
      return false;
    if (listener_) {
      fresh = listener_->accept(left);
    } else {
      std::string error;
      fresh = link::Connection::connect(options_.host, options_.port, std::min(left, 1.0), &error);
    }
    if (fresh) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (connection_)
        connection_->close();
      connection_ = std::move(fresh);
      reportedDrop_ = false;
      return true;
    }
    if (listener_)
      return false; // accept waited the whole time
    const double pause = std::min(backoff.next_s(), deadline - link::wallClock_s());
    if (pause <= 0.0)
      return false;
    std::this_thread::sleep_for(std::chrono::duration<double>(pause));
  }
}

std::optional<LinkEvent> IgtlScannerLink::receive(double timeout_s)
{
  const auto c = connection();
  if (!c || !c->open()) {
    if (!reportedDrop_) {
      reportedDrop_ = true;
      LinkEvent event;
      event.kind = LinkEvent::Kind::Disconnected;
      event.detail = "the connection is closed";
      return event;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(timeout_s));
    return std::nullopt;
  }
  const std::optional<link::Received> message = c->receive(timeout_s);
  if (!message) {
    if (!c->open() && !reportedDrop_) {
      reportedDrop_ = true;
      LinkEvent event;
      event.kind = LinkEvent::Kind::Disconnected;
      event.detail = "the scanner closed the connection";
      return event;
    }
    return std::nullopt;
  }
  LinkEvent event;
  switch (message->kind) {
    case link::MessageKind::Position: {
      Eigen::Vector3d position_mm = message->position_mm;
      const std::string& wanted = options_.positionDevice;
      if (!message->tools.empty()) {
        // TDATA: the tool named by the device (PLUS names its tools), or the
        // first tool of a message from that device, or with no device.
        const link::TrackedTool* tool = nullptr;
        for (const link::TrackedTool& t : message->tools)
          if (!tool && t.name == wanted)
            tool = &t;
        if (!tool && (wanted.empty() || wanted == message->deviceName))
          tool = &message->tools.front();
        if (!tool)
          return std::nullopt;
        position_mm = tool->position_mm;
      } else if (!wanted.empty() && message->deviceName != wanted) {
        return std::nullopt;
      }
      event.kind = LinkEvent::Kind::Position;
      event.position.measuredAt_s = message->timestamp_s;
      // OpenIGTLink: a timestamp of 0 means the sender did not measure it.
      event.position.hasTimestamp = message->timestamp_s != 0.0;
      event.position.receivedAt_s = message->receivedAt_s;
      event.position.position_m = position_mm * 1e-3;
      if (options_.ras) {
        event.position.position_m.x() = -event.position.position_m.x();
        event.position.position_m.y() = -event.position.position_m.y();
      }
      return event;
    }
    case link::MessageKind::Command: {
      std::string why;
      const std::optional<OperatorCommand> command = parseOperatorCommand(*message, &why);
      if (!command) {
        OperatorCommand bad;
        bad.uid = message->commandUid;
        bad.name = message->commandName;
        c->sendAck(bad.uid, bad.name, false, why);
        event.kind = LinkEvent::Kind::Garbled;
        event.detail = why;
        return event;
      }
      event.kind = LinkEvent::Kind::Command;
      event.command = *command;
      return event;
    }
    case link::MessageKind::Garbled:
      event.kind = LinkEvent::Kind::Garbled;
      event.detail = message->error;
      return event;
    default:
      return std::nullopt; // statuses, strings, other types: not for the navigator
  }
}

bool IgtlScannerLink::sendGradient(double timestamp_s, const Eigen::Vector3d& gradient_T_per_m)
{
  const auto c = connection();
  return c && c->sendGradient(options_.gradientDevice, timestamp_s, gradient_T_per_m * 1e3);
}

bool IgtlScannerLink::sendStatus(double timestamp_s,
                                 bool error,
                                 const std::string& state,
                                 const std::string& message)
{
  // OpenIGTLink status codes: 1 OK, 2 unknown error.
  const auto c = connection();
  return c && c->sendStatus(options_.statusDevice,
                            timestamp_s,
                            error ? 2 : 1,
                            state.substr(0, 19),
                            state + ": " + message);
}

bool IgtlScannerLink::sendAck(const OperatorCommand& command,
                              bool success,
                              const std::string& message)
{
  const auto c = connection();
  return c && c->sendAck(command.uid, command.name, success, message);
}

void IgtlScannerLink::shutdown()
{
  if (listener_)
    listener_->close();
  const auto c = connection();
  if (c)
    c->close();
}

} // namespace mrnav
