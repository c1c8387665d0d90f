#include "IgtlMonitorServer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrnav {

IgtlMonitorServer::IgtlMonitorServer(const NavigationModel& model)
{
  const PathInterpolant& path = model.path();
  const double length = path.length_m();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.5e-3)));
  pathCsv_ = "abscissa_mm,x_mm,y_mm,z_mm,lumen_radius_mm,corridor_radius_mm\n";
  char line[160];
  for (int i = 0; i <= steps; ++i) {
    const double s = length * i / steps;
    const Eigen::Vector3d p = path.position(s) * 1e3;
    std::snprintf(line,
                  sizeof line,
                  "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n",
                  s * 1e3,
                  p.x(),
                  p.y(),
                  p.z(),
                  path.radius_m(s) * 1e3,
                  std::max(0.0, model.corridorRadius_m(s)) * 1e3);
    pathCsv_ += line;
  }
}

IgtlMonitorServer::~IgtlMonitorServer()
{
  stop();
}

bool IgtlMonitorServer::start(int port, std::string* error)
{
  listener_ = link::Listener::listen("127.0.0.1", port, error);
  if (!listener_)
    return false;
  port_ = listener_->port();
  acceptor_ = std::thread([this] { acceptLoop(); });
  return true;
}

void IgtlMonitorServer::stop()
{
  stop_.store(true);
  if (listener_)
    listener_->close();
  if (acceptor_.joinable())
    acceptor_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& c : clients_)
    c->close();
  clients_.clear();
}

bool IgtlMonitorServer::waitForMonitor(double timeout_s)
{
  const double until = link::wallClock_s() + timeout_s;
  while (link::wallClock_s() < until) {
    if (served_.load() > 0)
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return served_.load() > 0;
}

bool IgtlMonitorServer::send(link::Connection& c, const Update& u)
{
  return c.sendPosition("Sphere", u.measuredAt_s, u.position_m * 1e3) &&
         c.sendGradient("Gradient", u.measuredAt_s, u.gradient_T_per_m * 1e3);
}

bool IgtlMonitorServer::send(link::Connection& c, const Status& s)
{
  return c.sendStatus("Navigator",
                      link::wallClock_s(),
                      s.error ? 2 : 1,
                      s.state.substr(0, 19),
                      s.state + ": " + s.message);
}

void IgtlMonitorServer::acceptLoop()
{
  while (!stop_.load()) {
    std::shared_ptr<link::Connection> client(listener_->accept(0.2));
    if (!client)
      continue;
    // A monitor's sends must not hold the navigator's observer for long.
    client->setSendTimeout(0.05);
    std::lock_guard<std::mutex> lock(mutex_);
    bool ok = client->sendString("MRNavPath", link::wallClock_s(), pathCsv_);
    for (const Update& u : history_)
      ok = ok && send(*client, u);
    for (const Status& s : statuses_)
      ok = ok && send(*client, s);
    if (ok) {
      clients_.push_back(client);
      served_.fetch_add(1);
    }
  }
}

void IgtlMonitorServer::onUpdate(double,
                                 double measuredAt_s,
                                 const Eigen::Vector3d& trackedPosition_m,
                                 const Eigen::Vector3d& gradient_T_per_m)
{
  const Update u{ measuredAt_s, trackedPosition_m, gradient_T_per_m };
  std::lock_guard<std::mutex> lock(mutex_);
  history_.push_back(u);
  clients_.erase(std::remove_if(clients_.begin(),
                                clients_.end(),
                                [&](const std::shared_ptr<link::Connection>& c) {
                                  return !c->open() || !send(*c, u);
                                }),
                 clients_.end());
}

void IgtlMonitorServer::onStatus(bool error, const std::string& state, const std::string& message)
{
  const Status s{ error, state, message };
  std::lock_guard<std::mutex> lock(mutex_);
  statuses_.push_back(s);
  clients_.erase(std::remove_if(clients_.begin(),
                                clients_.end(),
                                [&](const std::shared_ptr<link::Connection>& c) {
                                  return !c->open() || !send(*c, s);
                                }),
                 clients_.end());
}

} // namespace mrnav
