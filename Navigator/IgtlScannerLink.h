#pragma once

// The navigator's ScannerLink (ScannerLink.h) over OpenIGTLink
// (IgtlLink.h): positions in as TRANSFORM or POSITION from the device
// `positionDevice` (any device when empty), or TDATA: the tool of that name
// (else the first tool of a message from that device, or of any with none),
// in mm, LPS (or RAS with `ras`: x and y negated, as 3D Slicer sends);
// gradients out as NDARRAY `Gradient`
// (3 float64, mT/m, scanner axes); STATUS `Navigator` on state changes;
// operator commands as STRING `CMD_<uid>` with <Command Name="Start|Pause|
// Resume|Abort|SetTarget" [Position="x,y,z" (mm)]/>, answered `ACK_<uid>`.
// The navigator is the scanner's client (host, port) or its server (listen).

#include "IgtlLink.h"
#include "ScannerLink.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

namespace mrnav {

/// How long the navigator waits for the scanner by default (to connect to
/// it, or for it to connect with --listen) [s]: the one owner of this
/// default (the simulator filter, its XML and `navigate --plan` take it from
/// here; tests/navigator/check_navigate_cli.py checks the XML says the same).
constexpr double kDefaultConnectTimeout_s = 30.0;

struct IgtlLinkOptions
{
  std::string host = "127.0.0.1";
  int port = 18944;
  bool listen = false;        ///< wait for the scanner to connect instead
  std::string positionDevice; ///< empty: any device
  std::string gradientDevice = "Gradient";
  std::string statusDevice = "Navigator";
  bool ras = false;
  double connectTimeout_s = kDefaultConnectTimeout_s;
};

class IgtlScannerLink : public ScannerLink
{
public:
  /// Connected (or accepted) link, or nullptr with *error set.
  static std::unique_ptr<IgtlScannerLink> open(const IgtlLinkOptions& options, std::string* error);
  ~IgtlScannerLink() override;

  std::optional<LinkEvent> receive(double timeout_s) override;
  bool sendGradient(double timestamp_s, const Eigen::Vector3d& gradient_T_per_m) override;
  bool sendStatus(double timestamp_s,
                  bool error,
                  const std::string& state,
                  const std::string& message) override;
  bool sendAck(const OperatorCommand& command, bool success, const std::string& message) override;
  bool reconnect(double timeout_s) override;
  void shutdown() override;
  double now_s() const override { return link::wallClock_s(); }

  std::string peer() const;

private:
  explicit IgtlScannerLink(const IgtlLinkOptions& options);
  std::shared_ptr<link::Connection> connection() const;

  IgtlLinkOptions options_;
  std::unique_ptr<link::Listener> listener_;
  mutable std::mutex mutex_; // guards connection_ (replaced on reconnect)
  std::shared_ptr<link::Connection> connection_;
  std::atomic<bool> reportedDrop_{ false };
};

/// The operator command in a CMD_ STRING, or nullopt with *why set.
std::optional<OperatorCommand> parseOperatorCommand(const link::Received& message,
                                                    std::string* why);

} // namespace mrnav
