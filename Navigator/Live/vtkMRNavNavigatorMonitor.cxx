#include "vtkMRNavNavigatorMonitor.h"

#include "IgtlLink.h"

#include "vtkCellArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>
#include <vector>

namespace {

// The devices of the navigator's monitor protocol.
const char* const kPathDevice = "MRNavPath";
const char* const kSphereDevice = "Sphere";
const char* const kGradientDevice = "Gradient";
const char* const kStatusDevice = "Navigator";

const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PathPoint
{
  double abscissa, x[3], lumen, corridor;
};

struct PositionSample
{
  double time, x[3], deviation, abscissa;
};

struct GradientSample
{
  double time, g[3];
};

std::string trimmed(const std::string& s)
{
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos)
    return std::string();
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ','))
    fields.push_back(trimmed(field));
  if (!line.empty() && line.back() == ',')
    fields.emplace_back();
  return fields;
}

bool toNumber(const std::string& text, double* value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && std::isfinite(*value);
}

// The MRNavPath body: a header naming the columns, then one point per line.
// Lines that do not parse are skipped; without x_mm, y_mm and z_mm columns
// the path is empty. A missing abscissa column is made from the chord lengths,
// missing radii are NaN.
std::vector<PathPoint> parsePath(const std::string& csv)
{
  std::vector<PathPoint> path;
  std::stringstream in(csv);
  std::string line;
  std::map<std::string, std::size_t> column;
  bool haveHeader = false;
  while (std::getline(in, line)) {
    line = trimmed(line);
    if (line.empty() || line[0] == '#')
      continue;
    const auto fields = splitCsv(line);
    if (!haveHeader) {
      for (std::size_t i = 0; i < fields.size(); ++i)
        column[fields[i]] = i;
      haveHeader = true;
      if (!column.count("x_mm") || !column.count("y_mm") || !column.count("z_mm"))
        return path;
      continue;
    }
    auto field = [&](const char* name, double* value) {
      const auto it = column.find(name);
      return it != column.end() && it->second < fields.size() &&
             toNumber(fields[it->second], value);
    };
    PathPoint p{ kNaN, { 0, 0, 0 }, kNaN, kNaN };
    if (!field("x_mm", &p.x[0]) || !field("y_mm", &p.x[1]) || !field("z_mm", &p.x[2]))
      continue;
    if (!field("abscissa_mm", &p.abscissa))
      p.abscissa = kNaN;
    if (!field("lumen_radius_mm", &p.lumen))
      p.lumen = kNaN;
    if (!field("corridor_radius_mm", &p.corridor))
      p.corridor = kNaN;
    path.push_back(p);
  }
  double s = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0)
      s += std::sqrt(std::pow(path[i].x[0] - path[i - 1].x[0], 2) +
                     std::pow(path[i].x[1] - path[i - 1].x[1], 2) +
                     std::pow(path[i].x[2] - path[i - 1].x[2], 2));
    if (!std::isfinite(path[i].abscissa))
      path[i].abscissa = s;
  }
  return path;
}

// Distance from x to the path polyline and the abscissa of the closest point
// (NaN, NaN without a path).
void closestOnPath(const std::vector<PathPoint>& path,
                   const double x[3],
                   double* distance,
                   double* abscissa)
{
  *distance = kNaN;
  *abscissa = kNaN;
  if (path.empty())
    return;
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const double q[3], double s) {
    const double d2 =
      (x[0] - q[0]) * (x[0] - q[0]) + (x[1] - q[1]) * (x[1] - q[1]) + (x[2] - q[2]) * (x[2] - q[2]);
    if (d2 < best) {
      best = d2;
      *abscissa = s;
    }
  };
  if (path.size() == 1)
    consider(path[0].x, path[0].abscissa);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto& a = path[i - 1];
    const auto& b = path[i];
    double ab[3], ax[3];
    double ab2 = 0, dot = 0;
    for (int k = 0; k < 3; ++k) {
      ab[k] = b.x[k] - a.x[k];
      ax[k] = x[k] - a.x[k];
      ab2 += ab[k] * ab[k];
      dot += ab[k] * ax[k];
    }
    const double t = ab2 > 0 ? std::clamp(dot / ab2, 0.0, 1.0) : 0.0;
    const double q[3] = { a.x[0] + t * ab[0], a.x[1] + t * ab[1], a.x[2] + t * ab[2] };
    consider(q, a.abscissa + t * (b.abscissa - a.abscissa));
  }
  *distance = std::sqrt(best);
}

void addString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

vtkSmartPointer<vtkDoubleArray> newArray(const std::string& name, vtkIdType n, int components = 1)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

} // namespace

//------------------------------------------------------------------------------
// Shared by the pipeline (GUI) thread and the client thread; everything below
// Mutex is guarded by it. The client thread touches nothing else.
struct vtkMRNavNavigatorMonitor::Internals
{
  std::mutex Mutex;
  std::condition_variable Wake;
  std::thread Thread;
  bool Started = false; // pipeline thread only

  bool Stop = false;
  std::string Host = "127.0.0.1";
  int Port = 18945;
  double ConnectTimeout = 0.2;
  std::size_t MaximumSamples = 100000;
  // Bumped by an address change and by Reset: the client drops what it has.
  std::uint64_t Target = 0;
  mrnav::link::Connection* Current = nullptr; // owned by the client thread

  // The buffer.
  std::vector<PathPoint> Path;
  std::deque<PositionSample> Positions;
  std::deque<GradientSample> Gradients;
  double Origin = kNaN; // header time of the run's first sample, s since the epoch
  std::string Status;
  std::string Connection;
  std::uint64_t Generation = 0; // bumped by every change of the buffer
  std::uint64_t Delivered = 0;  // the Generation the last RequestData copied
  std::uint64_t Signalled = 0;  // the Generation GetNeedsUpdate last called Modified for

  std::string address() const { return this->Host + ":" + std::to_string(this->Port); }

  // Under the lock.
  void clearBuffer()
  {
    this->Path.clear();
    this->Positions.clear();
    this->Gradients.clear();
    this->Origin = kNaN;
    this->Status.clear();
    ++this->Generation;
  }

  void setConnection(const std::string& text)
  {
    if (text != this->Connection) {
      this->Connection = text;
      ++this->Generation;
    }
  }

  // Under the lock: a new address or a reset. The client thread closes the
  // connection it has and starts over.
  void retarget()
  {
    ++this->Target;
    this->clearBuffer();
    this->setConnection("connecting to " + this->address());
    if (this->Current)
      this->Current->close();
    this->Wake.notify_all();
  }

  void trim()
  {
    while (this->Positions.size() > this->MaximumSamples)
      this->Positions.pop_front();
    while (this->Gradients.size() > this->MaximumSamples)
      this->Gradients.pop_front();
  }

  // Under the lock.
  void handle(const mrnav::link::Received& m)
  {
    using mrnav::link::MessageKind;
    const double time = m.timestamp_s > 0 ? m.timestamp_s : m.receivedAt_s;
    if (m.kind == MessageKind::String && m.deviceName == kPathDevice) {
      this->Path = parsePath(m.text);
      for (auto& p : this->Positions)
        closestOnPath(this->Path, p.x, &p.deviation, &p.abscissa);
    } else if (m.kind == MessageKind::Position && m.deviceName == kSphereDevice) {
      if (!std::isfinite(this->Origin))
        this->Origin = time;
      PositionSample p{
        time, { m.position_mm[0], m.position_mm[1], m.position_mm[2] }, kNaN, kNaN
      };
      closestOnPath(this->Path, p.x, &p.deviation, &p.abscissa);
      this->Positions.push_back(p);
    } else if (m.kind == MessageKind::Gradient && m.deviceName == kGradientDevice) {
      if (!std::isfinite(this->Origin))
        this->Origin = time;
      this->Gradients.push_back(
        { time, { m.gradient_mT_per_m[0], m.gradient_mT_per_m[1], m.gradient_mT_per_m[2] } });
    } else if (m.kind == MessageKind::Status && m.deviceName == kStatusDevice) {
      this->Status = m.text;
    } else {
      return; // other devices and kinds are not part of the monitor protocol
    }
    this->trim();
    ++this->Generation;
  }

  // The client thread: connect, receive into the buffer until the peer goes,
  // wait, connect again; until Stop.
  void run()
  {
    mrnav::link::Backoff backoff(0.1, 1.0);
    std::unique_lock<std::mutex> lock(this->Mutex);
    while (!this->Stop) {
      const std::uint64_t target = this->Target;
      const std::string host = this->Host;
      const int port = this->Port;
      const double timeout = this->ConnectTimeout;
      const std::string where = this->address();
      auto changed = [&] { return this->Stop || this->Target != target; };

      std::unique_ptr<mrnav::link::Connection> connection;
      std::string error;
      if (port < 1 || port > 65535) {
        error = "no such port";
      } else {
        lock.unlock();
        connection = mrnav::link::Connection::connect(host, port, timeout, &error);
        lock.lock();
      }
      if (changed())
        continue; // dropped: the address changed meanwhile
      if (!connection) {
        // Only the state's text changes, once; nothing is logged per attempt.
        this->setConnection("no navigator at " + where + (error.empty() ? "" : " (" + error + ")"));
        this->Wake.wait_for(lock, std::chrono::duration<double>(backoff.next_s()), changed);
        continue;
      }

      // A new connection is a new run.
      backoff.reset();
      this->clearBuffer();
      this->setConnection("connected to " + where);
      this->Current = connection.get();
      while (!changed()) {
        lock.unlock();
        auto message = connection->receive(0.25);
        lock.lock();
        if (message) {
          if (!changed())
            this->handle(*message);
        } else if (!connection->open()) {
          break;
        }
      }
      this->Current = nullptr;
      if (!changed()) {
        this->setConnection("the navigator at " + where + " left");
        this->Wake.wait_for(lock, std::chrono::duration<double>(backoff.next_s()), changed);
      }
      lock.unlock();
      connection.reset(); // no other thread can reach it any more
      lock.lock();
    }
  }
};

vtkStandardNewMacro(vtkMRNavNavigatorMonitor);

//------------------------------------------------------------------------------
vtkMRNavNavigatorMonitor::vtkMRNavNavigatorMonitor() : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(3);
}

//------------------------------------------------------------------------------
vtkMRNavNavigatorMonitor::~vtkMRNavNavigatorMonitor()
{
  {
    std::lock_guard<std::mutex> lock(this->Internal->Mutex);
    this->Internal->Stop = true;
    if (this->Internal->Current)
      this->Internal->Current->close();
    this->Internal->Wake.notify_all();
  }
  if (this->Internal->Thread.joinable())
    this->Internal->Thread.join();
}

//------------------------------------------------------------------------------
void vtkMRNavNavigatorMonitor::SetHost(const char* host)
{
  const std::string value = host ? host : "";
  if (value == this->Host)
    return;
  this->Host = value;
  {
    std::lock_guard<std::mutex> lock(this->Internal->Mutex);
    this->Internal->Host = value;
    this->Internal->retarget();
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMRNavNavigatorMonitor::SetPort(int port)
{
  if (port == this->Port)
    return;
  this->Port = port;
  {
    std::lock_guard<std::mutex> lock(this->Internal->Mutex);
    this->Internal->Port = port;
    this->Internal->retarget();
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMRNavNavigatorMonitor::SetConnectTimeout(double seconds)
{
  seconds = std::isfinite(seconds) ? std::clamp(seconds, 0.01, 10.0) : 0.2;
  {
    std::lock_guard<std::mutex> lock(this->Internal->Mutex);
    if (seconds == this->Internal->ConnectTimeout)
      return;
    this->Internal->ConnectTimeout = seconds;
  }
  this->Modified();
}

double vtkMRNavNavigatorMonitor::GetConnectTimeout() const
{
  std::lock_guard<std::mutex> lock(this->Internal->Mutex);
  return this->Internal->ConnectTimeout;
}

//------------------------------------------------------------------------------
void vtkMRNavNavigatorMonitor::SetMaximumSamples(int samples)
{
  const std::size_t value = static_cast<std::size_t>(std::max(samples, 2));
  {
    std::lock_guard<std::mutex> lock(this->Internal->Mutex);
    if (value == this->Internal->MaximumSamples)
      return;
    this->Internal->MaximumSamples = value;
    this->Internal->trim();
    ++this->Internal->Generation;
  }
  this->Modified();
}

int vtkMRNavNavigatorMonitor::GetMaximumSamples() const
{
  std::lock_guard<std::mutex> lock(this->Internal->Mutex);
  return static_cast<int>(this->Internal->MaximumSamples);
}

//------------------------------------------------------------------------------
void vtkMRNavNavigatorMonitor::Reset()
{
  {
    std::lock_guard<std::mutex> lock(this->Internal->Mutex);
    this->Internal->retarget();
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMRNavNavigatorMonitor::StartClient()
{
  Internals& in = *this->Internal;
  if (in.Started)
    return;
  in.Started = true;
  {
    std::lock_guard<std::mutex> lock(in.Mutex);
    in.setConnection("connecting to " + in.address());
  }
  try {
    in.Thread = std::thread([&in] { in.run(); });
  } catch (const std::system_error& e) {
    // Once: Started stays set, the outputs stay empty.
    vtkErrorMacro("cannot start the monitor's client thread: " << e.what());
  }
}

//------------------------------------------------------------------------------
bool vtkMRNavNavigatorMonitor::GetNeedsUpdate()
{
  this->StartClient();
  Internals& in = *this->Internal;
  bool needs = false, signal = false;
  {
    std::lock_guard<std::mutex> lock(in.Mutex);
    needs = in.Generation != in.Delivered;
    signal = needs && in.Generation != in.Signalled;
    in.Signalled = in.Generation;
  }
  if (signal)
    this->Modified();
  return needs;
}

void vtkMRNavNavigatorMonitor::Poll()
{
  this->GetNeedsUpdate();
}

//------------------------------------------------------------------------------
int vtkMRNavNavigatorMonitor::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 2) {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkMRNavNavigatorMonitor::RequestData(vtkInformation*,
                                          vtkInformationVector**,
                                          vtkInformationVector* outputVector)
{
  vtkPolyData* sphere = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* planned = vtkPolyData::GetData(outputVector, 1);
  vtkTable* table = vtkTable::GetData(outputVector, 2);
  if (!sphere || !planned || !table)
    return 0;

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
    return 1; // one client per pipeline: piece 0 holds it all

  this->StartClient(); // on the first update, if the live timer has not yet

  // A snapshot, taken under the lock; the outputs are built without it.
  std::vector<PathPoint> path;
  std::vector<PositionSample> positions;
  std::vector<GradientSample> gradients;
  double origin = kNaN;
  {
    std::lock_guard<std::mutex> lock(this->Internal->Mutex);
    path = this->Internal->Path;
    positions.assign(this->Internal->Positions.begin(), this->Internal->Positions.end());
    gradients.assign(this->Internal->Gradients.begin(), this->Internal->Gradients.end());
    origin = this->Internal->Origin;
    this->NavigatorStatus = this->Internal->Status;
    this->ConnectionState = this->Internal->Connection;
    this->Internal->Delivered = this->Internal->Generation;
    this->Internal->Signalled = this->Internal->Generation;
  }
  if (!std::isfinite(origin))
    origin = 0;

  // Output 0: the sphere's path so far.
  {
    const vtkIdType n = static_cast<vtkIdType>(positions.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    auto time = newArray("Time", n);
    auto deviation = newArray("Deviation", n);
    auto abscissa = newArray(this->AbscissaArrayName, n);
    for (vtkIdType i = 0; i < n; ++i) {
      const auto& p = positions[static_cast<std::size_t>(i)];
      points->SetPoint(i, p.x);
      time->SetValue(i, p.time - origin);
      deviation->SetValue(i, p.deviation);
      abscissa->SetValue(i, p.abscissa);
    }
    sphere->SetPoints(points);
    if (n >= 2) {
      vtkNew<vtkCellArray> lines;
      lines->InsertNextCell(n);
      for (vtkIdType i = 0; i < n; ++i)
        lines->InsertCellPoint(i);
      sphere->SetLines(lines);
    }
    if (n >= 1) {
      vtkNew<vtkCellArray> verts;
      verts->InsertNextCell(1);
      verts->InsertCellPoint(n - 1);
      sphere->SetVerts(verts);
    }
    sphere->GetPointData()->AddArray(time);
    sphere->GetPointData()->AddArray(deviation);
    sphere->GetPointData()->AddArray(abscissa);
  }

  // Output 1: the planned path.
  {
    const vtkIdType n = static_cast<vtkIdType>(path.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    auto radius = newArray(this->RadiusArrayName, n);
    auto corridor = newArray(this->CorridorRadiusArrayName, n);
    auto abscissa = newArray(this->AbscissaArrayName, n);
    for (vtkIdType i = 0; i < n; ++i) {
      const auto& p = path[static_cast<std::size_t>(i)];
      points->SetPoint(i, p.x);
      radius->SetValue(i, p.lumen);
      corridor->SetValue(i, p.corridor);
      abscissa->SetValue(i, p.abscissa);
    }
    planned->SetPoints(points);
    if (n >= 2) {
      vtkNew<vtkCellArray> lines;
      lines->InsertNextCell(n);
      for (vtkIdType i = 0; i < n; ++i)
        lines->InsertCellPoint(i);
      planned->SetLines(lines);
    }
    planned->GetPointData()->AddArray(radius);
    planned->GetPointData()->AddArray(corridor);
    planned->GetPointData()->AddArray(abscissa);
    planned->GetPointData()->SetActiveScalars(this->CorridorRadiusArrayName.c_str());
  }

  // Output 2: the gradient commands.
  {
    const vtkIdType n = static_cast<vtkIdType>(gradients.size());
    auto time = newArray("Time", n);
    vtkSmartPointer<vtkDoubleArray> g[3] = { newArray("Gx", n),
                                             newArray("Gy", n),
                                             newArray("Gz", n) };
    for (vtkIdType i = 0; i < n; ++i) {
      const auto& s = gradients[static_cast<std::size_t>(i)];
      time->SetValue(i, s.time - origin);
      for (int k = 0; k < 3; ++k)
        g[k]->SetValue(i, s.g[k]);
    }
    table->AddColumn(time);
    for (const auto& column : g)
      table->AddColumn(column);
  }

  // Not on the table: while it has no rows, field arrays would be the only
  // ones its data information reports, and ParaView's line chart would then
  // choose to plot field data, and keep that choice when rows come.
  for (vtkPolyData* output : { sphere, planned }) {
    vtkNew<vtkFieldData> fd;
    addString(fd, "NavigatorStatus", this->NavigatorStatus);
    addString(fd, "NavigatorConnection", this->ConnectionState);
    output->SetFieldData(fd);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMRNavNavigatorMonitor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Host: " << this->Host << "\n";
  os << indent << "Port: " << this->Port << "\n";
  os << indent << "ConnectTimeout: " << this->GetConnectTimeout() << "\n";
  os << indent << "MaximumSamples: " << this->GetMaximumSamples() << "\n";
  os << indent << "NavigatorStatus: " << this->NavigatorStatus << "\n";
  os << indent << "ConnectionState: " << this->ConnectionState << "\n";
  os << indent << "RadiusArrayName: " << this->RadiusArrayName << "\n";
  os << indent << "CorridorRadiusArrayName: " << this->CorridorRadiusArrayName << "\n";
  os << indent << "AbscissaArrayName: " << this->AbscissaArrayName << "\n";
}
