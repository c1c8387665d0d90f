// vtkMRNavNavigatorMonitor against a fake monitor server (mrnav::link::Listener
// on an ephemeral loopback port) that speaks the navigator's monitor protocol:
// the MRNavPath STRING on connect, POSITION "Sphere" + NDARRAY "Gradient" per
// update, STATUS "Navigator" running / stopped. Every wait is bounded.

#include "vtkMRNavNavigatorMonitor.h"

#include "IgtlLink.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace mrnav::link;

double steady_s()
{
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

const double kT0 = 1.7e9 + 0.25; // the run's first measurement, s since the epoch
const double kDt = 0.1;          // 10 Hz

// A straight planned path along +x every 0.5 mm, with radii that vary so that
// each value is checked where it belongs.
struct PathRow
{
  double s, x, y, z, lumen, corridor;
};

std::vector<PathRow> plannedPath(int n, double yOffset = 0)
{
  std::vector<PathRow> rows;
  for (int i = 0; i < n; ++i)
    rows.push_back(
      { 0.5 * i, 10.0 + 0.5 * i, -5.0 + yOffset, 30.0, 2.0 + 0.01 * i, 1.5 + 0.01 * i });
  return rows;
}

std::string pathCsv(const std::vector<PathRow>& rows)
{
  std::ostringstream out;
  out.precision(17);
  out << "abscissa_mm,x_mm,y_mm,z_mm,lumen_radius_mm,corridor_radius_mm\n";
  for (const auto& r : rows)
    out << r.s << "," << r.x << "," << r.y << "," << r.z << "," << r.lumen << "," << r.corridor
        << "\n";
  return out.str();
}

// The i-th tracked position: 0.3 mm off the path in y and 0.4 mm in z (0.5 mm
// deviation), 1 mm further along per update.
Eigen::Vector3d position(int i)
{
  return { 10.0 + 1.0 * i, -5.0 + 0.3, 30.0 - 0.4 };
}

Eigen::Vector3d gradient(int i)
{
  return { 1.5 * i, -0.5 * i, 12.0 - 0.25 * i };
}

// The fake navigator's monitor server: serves `runs` connections one after
// the other, each with its own run; keeps the last one open until finish().
class FakeMonitorServer
{
public:
  struct Run
  {
    std::vector<PathRow> path;
    int updates = 20;
    std::string stopped = "stopped: target reached: within 0.1 mm of the target";
    bool closeAfter = false; // close the connection after the run
  };

  explicit FakeMonitorServer(std::vector<Run> runs) : runs_(std::move(runs))
  {
    std::string error;
    listener_ = Listener::listen("127.0.0.1", 0, &error);
    EXPECT_TRUE(listener_) << error;
    if (listener_)
      thread_ = std::thread([this] { serve(); });
  }

  ~FakeMonitorServer() { finish(); }

  int port() const { return listener_ ? listener_->port() : 0; }
  int served() const { return served_.load(); }
  bool failed() const { return failed_.load(); }

  void finish()
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (listener_)
      listener_->close();
    if (thread_.joinable())
      thread_.join();
  }

private:
  void serve()
  {
    for (const auto& run : runs_) {
      auto connection = listener_->accept(10.0);
      if (!connection)
        return;
      bool ok = connection->sendString("MRNavPath", wallClock_s(), pathCsv(run.path));
      ok = ok && connection->sendStatus("Navigator", kT0, 1, "OK", "running");
      for (int i = 0; ok && i < run.updates; ++i) {
        const double t = kT0 + kDt * i;
        ok = connection->sendPosition("Sphere", t, position(i), /*asTransform=*/false) &&
             connection->sendGradient("Gradient", t + 0.002, gradient(i));
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      ok = ok && connection->sendStatus("Navigator", kT0 + kDt * run.updates, 1, "OK", run.stopped);
      if (!ok)
        failed_ = true;
      ++served_;
      if (run.closeAfter) {
        connection->close();
        continue;
      }
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::seconds(20), [this] { return done_; });
      return;
    }
  }

  std::vector<Run> runs_;
  std::unique_ptr<Listener> listener_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::atomic<int> served_{ 0 };
  std::atomic<bool> failed_{ false };
};

std::string fieldString(vtkDataObject* data, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string("<missing>");
}

vtkPolyData* sphereOutput(vtkMRNavNavigatorMonitor* m)
{
  return vtkPolyData::SafeDownCast(m->GetOutputDataObject(0));
}
vtkPolyData* pathOutput(vtkMRNavNavigatorMonitor* m)
{
  return vtkPolyData::SafeDownCast(m->GetOutputDataObject(1));
}
vtkTable* gradientOutput(vtkMRNavNavigatorMonitor* m)
{
  return vtkTable::SafeDownCast(m->GetOutputDataObject(2));
}

// Counts the monitor's errors and warnings (it must not print any).
struct MessageCounter
{
  int count = 0;
  vtkNew<vtkCallbackCommand> callback;
  explicit MessageCounter(vtkObject* object)
  {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      ++static_cast<MessageCounter*>(self)->count;
    });
    object->AddObserver(vtkCommand::ErrorEvent, callback);
    object->AddObserver(vtkCommand::WarningEvent, callback);
  }
};

// Polls as ParaView's live-source timer does (GetNeedsUpdate, then an update
// when it says so) until `done` holds after an update, for at most timeout_s.
// Returns whether `done` held; *slowest_s is the longest GetNeedsUpdate call.
template<typename Done>
bool pollUntil(vtkMRNavNavigatorMonitor* m, Done done, double timeout_s, double* slowest_s)
{
  const double deadline = steady_s() + timeout_s;
  *slowest_s = 0;
  while (steady_s() < deadline) {
    const double before = steady_s();
    const bool needs = m->GetNeedsUpdate();
    *slowest_s = std::max(*slowest_s, steady_s() - before);
    if (needs) {
      m->Update();
      if (done())
        return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

void expectRun(vtkMRNavNavigatorMonitor* monitor,
               const std::vector<PathRow>& path,
               int updates,
               const std::string& status)
{
  // Output 0: the sphere's path so far, the latest position last.
  vtkPolyData* sphere = sphereOutput(monitor);
  ASSERT_NE(sphere, nullptr);
  ASSERT_EQ(sphere->GetNumberOfPoints(), updates);
  ASSERT_EQ(sphere->GetNumberOfLines(), updates >= 2 ? 1 : 0);
  ASSERT_EQ(sphere->GetNumberOfVerts(), 1);
  vtkDataArray* time = sphere->GetPointData()->GetArray("Time");
  vtkDataArray* deviation = sphere->GetPointData()->GetArray("Deviation");
  vtkDataArray* along = sphere->GetPointData()->GetArray("Abscissas");
  ASSERT_TRUE(time && deviation && along);
  for (int i = 0; i < updates; ++i) {
    double x[3];
    sphere->GetPoint(i, x);
    const Eigen::Vector3d expected = position(i);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(x[k], expected[k], 1e-3) << "position " << i << " axis " << k;
    EXPECT_NEAR(time->GetTuple1(i), kDt * i, 1e-6) << i;
    EXPECT_NEAR(deviation->GetTuple1(i), 0.5, 1e-3) << i;
    EXPECT_NEAR(along->GetTuple1(i), std::min(1.0 * i, path.back().s), 1e-3) << i;
  }
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  sphere->GetVerts()->InitTraversal();
  ASSERT_TRUE(sphere->GetVerts()->GetNextCell(npts, ids));
  ASSERT_EQ(npts, 1);
  EXPECT_EQ(ids[0], updates - 1);

  // Output 1: the planned path.
  vtkPolyData* planned = pathOutput(monitor);
  ASSERT_NE(planned, nullptr);
  ASSERT_EQ(planned->GetNumberOfPoints(), static_cast<vtkIdType>(path.size()));
  ASSERT_EQ(planned->GetNumberOfLines(), 1);
  vtkDataArray* lumen = planned->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* corridor = planned->GetPointData()->GetArray("CorridorRadius");
  vtkDataArray* abscissa = planned->GetPointData()->GetArray("Abscissas");
  ASSERT_TRUE(lumen && corridor && abscissa);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto id = static_cast<vtkIdType>(i);
    double x[3];
    planned->GetPoint(id, x);
    EXPECT_NEAR(x[0], path[i].x, 1e-3);
    EXPECT_NEAR(x[1], path[i].y, 1e-3);
    EXPECT_NEAR(x[2], path[i].z, 1e-3);
    EXPECT_NEAR(lumen->GetTuple1(id), path[i].lumen, 1e-9);
    EXPECT_NEAR(corridor->GetTuple1(id), path[i].corridor, 1e-9);
    EXPECT_NEAR(abscissa->GetTuple1(id), path[i].s, 1e-9);
  }

  // Output 2: the gradient commands.
  vtkTable* table = gradientOutput(monitor);
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->GetNumberOfRows(), updates);
  const char* names[] = { "Time", "Gx", "Gy", "Gz" };
  for (const char* name : names)
    ASSERT_NE(table->GetColumnByName(name), nullptr) << name;
  for (int i = 0; i < updates; ++i) {
    EXPECT_NEAR(table->GetValueByName(i, "Time").ToDouble(), kDt * i + 0.002, 1e-6);
    const Eigen::Vector3d g = gradient(i);
    EXPECT_DOUBLE_EQ(table->GetValueByName(i, "Gx").ToDouble(), g[0]);
    EXPECT_DOUBLE_EQ(table->GetValueByName(i, "Gy").ToDouble(), g[1]);
    EXPECT_DOUBLE_EQ(table->GetValueByName(i, "Gz").ToDouble(), g[2]);
  }

  EXPECT_EQ(fieldString(sphere, "NavigatorStatus"), status);
  EXPECT_EQ(fieldString(planned, "NavigatorStatus"), status);
  // None on the table: ParaView's line chart would plot field data.
  EXPECT_EQ(table->GetFieldData()->GetNumberOfArrays(), 0);
  EXPECT_EQ(std::string(monitor->GetNavigatorStatus()), status);
}

void expectEmpty(vtkMRNavNavigatorMonitor* monitor)
{
  EXPECT_EQ(sphereOutput(monitor)->GetNumberOfPoints(), 0);
  EXPECT_EQ(sphereOutput(monitor)->GetNumberOfCells(), 0);
  EXPECT_EQ(pathOutput(monitor)->GetNumberOfPoints(), 0);
  EXPECT_EQ(gradientOutput(monitor)->GetNumberOfRows(), 0);
  EXPECT_EQ(fieldString(sphereOutput(monitor), "NavigatorStatus"), "");
}

bool stopped(vtkMRNavNavigatorMonitor* m)
{
  return std::string(m->GetNavigatorStatus()).rfind("stopped", 0) == 0;
}

TEST(NavigatorMonitor, ShowsARunAsItArrives)
{
  const auto path = plannedPath(41); // 20 mm every 0.5 mm
  FakeMonitorServer server({ { path, 20 } });
  ASSERT_NE(server.port(), 0);
  auto monitor = vtkSmartPointer<vtkMRNavNavigatorMonitor>::New();
  MessageCounter messages(monitor);
  monitor->SetPort(server.port());
  EXPECT_EQ(monitor->GetPort(), server.port());
  EXPECT_EQ(std::string(monitor->GetHost()), "127.0.0.1");

  double slowest_s = 0;
  ASSERT_TRUE(pollUntil(
    monitor, [&] { return stopped(monitor); }, 10.0, &slowest_s))
    << "no stopped STATUS within 10 s; status '" << monitor->GetNavigatorStatus()
    << "', connection '" << monitor->GetConnectionState() << "'";
  // The live timer runs on the GUI thread: GetNeedsUpdate only takes a lock.
  EXPECT_LT(slowest_s, 0.025) << "GetNeedsUpdate took " << slowest_s << " s";
  std::cout << "slowest GetNeedsUpdate: " << slowest_s * 1e3 << " ms\n";
  EXPECT_FALSE(server.failed());

  expectRun(monitor, path, 20, "stopped: target reached: within 0.1 mm of the target");
  EXPECT_EQ(fieldString(sphereOutput(monitor), "NavigatorConnection"),
            "connected to 127.0.0.1:" + std::to_string(server.port()));
  // Everything was delivered: nothing new until the server sends again.
  EXPECT_FALSE(monitor->GetNeedsUpdate());
  const auto executed = sphereOutput(monitor)->GetMTime();
  monitor->Update();
  EXPECT_EQ(sphereOutput(monitor)->GetMTime(), executed) << "re-executed without new data";
  EXPECT_EQ(messages.count, 0);

  // The destructor stops the client thread while it is connected, at once.
  const double before = steady_s();
  monitor = nullptr;
  EXPECT_LT(steady_s() - before, 0.5);
}

TEST(NavigatorMonitor, NobodyListening)
{
  // A port that was just free: bind an ephemeral one, then let it go.
  int port = 0;
  {
    std::string error;
    auto listener = Listener::listen("127.0.0.1", 0, &error);
    ASSERT_TRUE(listener) << error;
    port = listener->port();
  }
  auto monitor = vtkSmartPointer<vtkMRNavNavigatorMonitor>::New();
  MessageCounter messages(monitor);
  monitor->SetPort(port);

  double before = steady_s();
  monitor->Update();
  EXPECT_LT(steady_s() - before, 0.1) << "the update waited on the network";
  expectEmpty(monitor);

  // Several rounds of failed connects: still empty, quick, quiet; the
  // connection state says why.
  const double deadline = steady_s() + 1.0;
  double slowest_s = 0;
  while (steady_s() < deadline) {
    before = steady_s();
    const bool needs = monitor->GetNeedsUpdate();
    slowest_s = std::max(slowest_s, steady_s() - before);
    if (needs) {
      before = steady_s();
      monitor->Update();
      EXPECT_LT(steady_s() - before, 0.1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_LT(slowest_s, 0.025);
  monitor->Update();
  expectEmpty(monitor);
  const std::string state = fieldString(sphereOutput(monitor), "NavigatorConnection");
  EXPECT_EQ(state.rfind("no navigator at 127.0.0.1:" + std::to_string(port), 0), 0u) << state;
  EXPECT_EQ(messages.count, 0);

  before = steady_s();
  monitor = nullptr;
  EXPECT_LT(steady_s() - before, 0.5);
}

TEST(NavigatorMonitor, ResetEmptiesTheOutputs)
{
  const auto path = plannedPath(11);
  FakeMonitorServer server({ { path, 5 } });
  auto monitor = vtkSmartPointer<vtkMRNavNavigatorMonitor>::New();
  monitor->SetPort(server.port());
  double slowest_s = 0;
  ASSERT_TRUE(pollUntil(
    monitor, [&] { return stopped(monitor); }, 10.0, &slowest_s));
  expectRun(monitor, path, 5, "stopped: target reached: within 0.1 mm of the target");

  // The server serves one run only: after the reset nothing comes again.
  monitor->Reset();
  EXPECT_TRUE(monitor->GetNeedsUpdate());
  monitor->Update();
  expectEmpty(monitor);
}

TEST(NavigatorMonitor, TheNextRunReplacesTheLast)
{
  const auto first = plannedPath(41);
  const auto second = plannedPath(21, 0.0);
  FakeMonitorServer::Run a{ first, 12, "stopped: aborted: operator", /*closeAfter=*/true };
  FakeMonitorServer::Run b{ second, 4, "stopped: target reached: done" };
  FakeMonitorServer server({ a, b });
  auto monitor = vtkSmartPointer<vtkMRNavNavigatorMonitor>::New();
  monitor->SetPort(server.port());
  double slowest_s = 0;
  ASSERT_TRUE(pollUntil(
    monitor,
    [&] { return std::string(monitor->GetNavigatorStatus()) == b.stopped; },
    10.0,
    &slowest_s))
    << "status '" << monitor->GetNavigatorStatus() << "'";
  EXPECT_EQ(server.served(), 2);
  expectRun(monitor, second, 4, b.stopped);
}

TEST(NavigatorMonitor, ChangingThePortDropsTheRun)
{
  const auto path = plannedPath(11);
  FakeMonitorServer one({ { path, 6 } });
  FakeMonitorServer two({ { path, 3, "stopped: tracking lost: no position for 0.5 s" } });
  auto monitor = vtkSmartPointer<vtkMRNavNavigatorMonitor>::New();
  monitor->SetPort(one.port());
  double slowest_s = 0;
  ASSERT_TRUE(pollUntil(
    monitor, [&] { return stopped(monitor); }, 10.0, &slowest_s));
  expectRun(monitor, path, 6, "stopped: target reached: within 0.1 mm of the target");

  monitor->SetPort(two.port());
  ASSERT_TRUE(pollUntil(
    monitor,
    [&] {
      return std::string(monitor->GetNavigatorStatus()) ==
             "stopped: tracking lost: no position for 0.5 s";
    },
    10.0,
    &slowest_s));
  expectRun(monitor, path, 3, "stopped: tracking lost: no position for 0.5 s");
}

} // namespace
