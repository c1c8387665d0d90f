#pragma once

// What the navigator needs of its link to the scanner, whatever carries it
// (OpenIGTLink in Navigator/IgtlScannerLink.h, an in-process fake in tests).
// Positions arrive in patient LPS metres with the time they were measured,
// in the link's clock (now_s); gradient commands leave in the scanner's
// frame in T/m. One thread receives and sends the gradients (the
// navigator's control thread); another sends acknowledgements and statuses
// (its monitor): an implementation serialises the sends.

#include <Eigen/Core>

#include <optional>
#include <string>

namespace mrnav {

struct TrackedPosition
{
  double measuredAt_s = 0.0; ///< when the scanner measured it (message timestamp)
  double receivedAt_s = 0.0; ///< when it was fully received (now_s then)
  /// False: the sender did not measure the time (an OpenIGTLink header
  /// timestamp of 0, which the specification allows); measuredAt_s is then
  /// meaningless and the navigator takes the receive time.
  bool hasTimestamp = true;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero(); ///< patient LPS
};

enum class OperatorAction
{
  Start,
  Pause,
  Resume,
  Abort,
  SetTarget
};

struct OperatorCommand
{
  OperatorAction action = OperatorAction::Start;
  std::string name;                        ///< as sent ("Start", "Pause", ...)
  std::string uid;                         ///< for the acknowledgement
  std::optional<Eigen::Vector3d> target_m; ///< SetTarget: the new target, patient LPS
};

struct LinkEvent
{
  enum class Kind
  {
    Position,
    Command,
    Garbled,     ///< a message that could not be read (bad CRC, bad body, unknown command)
    Disconnected ///< the peer is gone
  };
  Kind kind = Kind::Position;
  TrackedPosition position;
  OperatorCommand command;
  std::string detail; ///< Garbled, Disconnected: why; Command: the uid of a bad one
};

class ScannerLink
{
public:
  virtual ~ScannerLink() = default;

  /// The next event within timeout_s, or nullopt (nothing came).
  virtual std::optional<LinkEvent> receive(double timeout_s) = 0;
  /// The coils' gradient command, scanner frame [T/m]; false: not sent.
  virtual bool sendGradient(double timestamp_s, const Eigen::Vector3d& gradient_T_per_m) = 0;
  /// The navigator's state ("running", "stopped: tracking-loss", ...).
  virtual bool sendStatus(double timestamp_s,
                          bool error,
                          const std::string& state,
                          const std::string& message) = 0;
  virtual bool sendAck(const OperatorCommand& command,
                       bool success,
                       const std::string& message) = 0;
  /// After a drop: try to reach the scanner again within timeout_s (with back-off).
  virtual bool reconnect(double timeout_s) = 0;
  /// Wakes a blocked receive; the link is unusable afterwards.
  virtual void shutdown() = 0;
  /// The clock of the timestamps [s].
  virtual double now_s() const = 0;
};

} // namespace mrnav
