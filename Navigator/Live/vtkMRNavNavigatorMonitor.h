/**
 * @class vtkMRNavNavigatorMonitor
 * @brief Live source: the state of a running navigation, from the navigator's
 * OpenIGTLink monitor server (`mrnav navigate ... --monitor-port 18945`).
 *
 * A background thread connects to Host:Port as an OpenIGTLink v2 client and
 * receives into a mutex-protected buffer; it retries with a back-off (0.1 s
 * doubling to 1 s) while nobody listens and reconnects after the navigator
 * leaves. Nothing the pipeline calls waits on the network: GetNeedsUpdate()
 * and RequestData() only take the buffer's lock (microseconds) and copy it.
 * The destructor stops the thread (it waits at most for one connect attempt,
 * ConnectTimeout, 0.2 s by default).
 *
 * The protocol (what a monitor receives; every client gets all of it):
 *   - on connect, a STRING, device "MRNavPath": CSV with the header
 *     abscissa_mm,x_mm,y_mm,z_mm,lumen_radius_mm,corridor_radius_mm and one
 *     line per point of the planned path (patient LPS mm);
 *   - per controller update, a POSITION "Sphere" (tracked sphere, LPS mm; the
 *     header time is the measurement time) and an NDARRAY "Gradient" (3 float64,
 *     the command in mT/m on the patient LPS axes);
 *   - STATUS "Navigator": "running" once, "stopped: <reason>: <why>" at the end.
 * A new connection is a new run: the buffer is emptied when it is made. After
 * the navigator leaves, the outputs keep its last run until a navigator
 * connects again or Reset() is called.
 *
 * Outputs (all empty until a navigator is reached):
 *   0. the sphere's path so far: a polyline of the tracked positions (LPS mm)
 *      whose last point is the latest position (also a vertex cell), point data
 *      Time (s since the run's first position), Deviation (mm, distance to the
 *      planned path) and Abscissas (mm, abscissa of the closest path point);
 *   1. the planned path: a polyline with point data MaximumInscribedSphereRadius
 *      (lumen radius, mm), CorridorRadius (mm) and Abscissas (mm) — a Tube with
 *      the radius "By Absolute Scalar" CorridorRadius draws the corridor;
 *   2. a vtkTable of the gradient commands: Time (s, same origin as output 0),
 *      Gx, Gy, Gz (mT/m).
 * The field data of outputs 0 and 1 carry NavigatorStatus (the last STATUS
 * text) and NavigatorConnection (what the client is doing: connected,
 * waiting, ...). Not the table's: while it has no rows ParaView would find
 * only field arrays in it, and its line chart would plot field data.
 *
 * ParaView 5.11 drives it through the <LiveSource interval="..."/> hint:
 * pqLiveSourceBehavior (GUI only) calls GetNeedsUpdate() on the data-server
 * root every interval ms while no server work is pending, and when it returns
 * true marks the proxy modified and renders all views. GetNeedsUpdate() also
 * calls Modified() (once per new batch of data) so that the next update
 * re-executes. pvpython/pvbatch have no such timer: call Poll() (property
 * Poll), mark the proxy modified and update the pipeline yourself.
 *
 * Only piece 0 (rank 0) connects; other pieces are empty.
 */
#ifndef vtkMRNavNavigatorMonitor_h
#define vtkMRNavNavigatorMonitor_h

#include "MRNavLiveModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class MRNAVLIVE_EXPORT vtkMRNavNavigatorMonitor : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavNavigatorMonitor* New();
  vtkTypeMacro(vtkMRNavNavigatorMonitor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The monitor server's address (numeric addresses keep connects bounded;
  /// default 127.0.0.1:18945). A change drops the connection and the buffer.
  /// The proxy's properties are Host and MonitorPort: paraview.simple keeps a
  /// proxy's output port index in an attribute named Port.
  void SetHost(const char* host);
  const char* GetHost() const { return this->Host.c_str(); }
  void SetPort(int port);
  int GetPort() const { return this->Port; }

  /// How long one connect attempt may take, s (default 0.2; loopback refusals
  /// return at once). The destructor may wait this long.
  void SetConnectTimeout(double seconds);
  double GetConnectTimeout() const;

  /// At most this many positions and gradient samples are kept (the oldest go
  /// first); default 100000, about 2.8 h at 10 Hz.
  void SetMaximumSamples(int samples);
  int GetMaximumSamples() const;

  /// Empties the buffer and reconnects: the outputs start over from now.
  void Reset();

  /// For ParaView's live-source timer: true when data arrived (or the status
  /// or connection changed) since the last RequestData; calls Modified() then.
  /// Starts the client thread on its first call. Never waits on the network.
  bool GetNeedsUpdate();
  /// GetNeedsUpdate() without the result, for scripts (the Poll property).
  void Poll();

  /// The last STATUS text of the navigator, and the connection's state, as
  /// the last RequestData saw them.
  const char* GetNavigatorStatus() const { return this->NavigatorStatus.c_str(); }
  const char* GetConnectionState() const { return this->ConnectionState.c_str(); }

  /// Names of the planned path's point arrays (VMTK's where they exist).
  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  vtkSetStdStringFromCharMacro(CorridorRadiusArrayName);
  vtkGetCharFromStdStringMacro(CorridorRadiusArrayName);
  vtkSetStdStringFromCharMacro(AbscissaArrayName);
  vtkGetCharFromStdStringMacro(AbscissaArrayName);

protected:
  vtkMRNavNavigatorMonitor();
  ~vtkMRNavNavigatorMonitor() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavNavigatorMonitor(const vtkMRNavNavigatorMonitor&) = delete;
  void operator=(const vtkMRNavNavigatorMonitor&) = delete;

  void StartClient();

  std::string Host = "127.0.0.1";
  int Port = 18945;
  std::string NavigatorStatus;
  std::string ConnectionState;
  std::string RadiusArrayName = "MaximumInscribedSphereRadius";
  std::string CorridorRadiusArrayName = "CorridorRadius";
  std::string AbscissaArrayName = "Abscissas";

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
