#pragma once

// The navigator's monitor server (the operator view's feed, for the ParaView
// live source MRNavNavigatorMonitor): a loopback OpenIGTLink server to which
// any number of monitors connect. Each gets, on connecting, the planned path
// as STRING `MRNavPath` (CSV: abscissa_mm, x_mm, y_mm, z_mm,
// lumen_radius_mm, corridor_radius_mm; every 0.5 mm) and the updates so far;
// then, per controller update, POSITION `Sphere` (the tracked sphere, mm,
// LPS, stamped with its measurement time) and NDARRAY `Gradient` (the
// command, mT/m, patient LPS axes); and STATUS `Navigator` ("running",
// "stopped: <reason>"). A monitor that cannot keep up is dropped.

#include "IgtlLink.h"
#include "NavigationModel.h"
#include "RealtimeNavigator.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mrnav {

class IgtlMonitorServer : public LoopObserver
{
public:
  IgtlMonitorServer(const NavigationModel& model);
  ~IgtlMonitorServer() override;

  /// Listens on 127.0.0.1:port (0: ephemeral).
  bool start(int port, std::string* error);
  int port() const { return port_; }
  /// Waits up to timeout_s for a first monitor; true when one is connected.
  bool waitForMonitor(double timeout_s);
  void stop();
  long monitorsServed() const { return served_.load(); }

  void onUpdate(double time_s,
                double measuredAt_s,
                const Eigen::Vector3d& trackedPosition_m,
                const Eigen::Vector3d& gradient_T_per_m) override;
  void onStatus(bool error, const std::string& state, const std::string& message) override;

private:
  struct Update
  {
    double measuredAt_s;
    Eigen::Vector3d position_m;
    Eigen::Vector3d gradient_T_per_m;
  };
  struct Status
  {
    bool error;
    std::string state, message;
  };
  void acceptLoop();
  static bool send(link::Connection& c, const Update& u);
  static bool send(link::Connection& c, const Status& s);

  std::string pathCsv_;
  std::unique_ptr<link::Listener> listener_;
  int port_ = 0;
  std::thread acceptor_;
  std::atomic<bool> stop_{ false };
  std::atomic<long> served_{ 0 };
  std::mutex mutex_; // guards the clients and the history
  std::vector<std::shared_ptr<link::Connection>> clients_;
  std::vector<Update> history_;
  std::vector<Status> statuses_;
};

} // namespace mrnav
