/**
 * @class vtkMRNavNavigation
 * @brief The real-time navigator on a planned path: flies the model of a
 * vtkMRNavTrajectorySimulator's last run against a scanner (or the built-in
 * scanner simulator) through mrnav::NavigationSession.
 *
 * Not a pipeline filter: the offline simulator plans, this object flies.
 * `navigate --plan DIR` rebuilds the plan's pipeline in pvbatch, updates the
 * simulator (whose offline run the report compares with), and calls Fly()
 * through the proxy MRNavNavigation (command property Fly). Fly() blocks
 * until the navigation stops; while it runs, Ctrl-C or SIGTERM is the
 * operator's abort (the gradients ramp to zero), and the process's own
 * handlers are restored after. The report (CLI.md, `navigate --json`) and
 * the exit status are read back from GetReport() and GetExitStatus(); a
 * navigation that could not start says why in GetError().
 */
#ifndef vtkMRNavNavigation_h
#define vtkMRNavNavigation_h

#include "MRNavLiveModule.h"
#include "vtkObject.h"

#include <string> // for std::string

class vtkMRNavTrajectorySimulator;

class MRNAVLIVE_EXPORT vtkMRNavNavigation : public vtkObject
{
public:
  static vtkMRNavNavigation* New();
  vtkTypeMacro(vtkMRNavNavigation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The simulator whose last run's model is flown (updated by Fly()).
  void SetSimulator(vtkMRNavTrajectorySimulator* simulator);
  vtkMRNavTrajectorySimulator* GetSimulator();

  /// The scanner's OpenIGTLink server (with ScannerListen: where the
  /// navigator listens for the scanner).
  vtkSetStdStringFromCharMacro(ScannerHost);
  vtkGetCharFromStdStringMacro(ScannerHost);
  vtkSetClampMacro(ScannerPort, int, 0, 65535);
  vtkGetMacro(ScannerPort, int);
  vtkSetMacro(ScannerListen, int);
  vtkGetMacro(ScannerListen, int);
  /// The tracked positions' device name (empty: any), and whether they come
  /// in RAS (3D Slicer) rather than LPS.
  vtkSetStdStringFromCharMacro(PositionDevice);
  vtkGetCharFromStdStringMacro(PositionDevice);
  vtkSetMacro(PositionsInRAS, int);
  vtkGetMacro(PositionsInRAS, int);
  /// How long to wait for the scanner's connection, s.
  vtkSetMacro(ConnectTimeout, double);
  vtkGetMacro(ConnectTimeout, double);
  /// Non-empty when the plan's verdict is not safe and the operator
  /// overrode it: the reasons, said in the first STATUS message and in the
  /// report.
  vtkSetStdStringFromCharMacro(SafetyOverride);
  vtkGetCharFromStdStringMacro(SafetyOverride);
  /// Drive the built-in scanner simulator (the plant behind a loopback
  /// server) instead of a real scanner, with an optional fault ("none",
  /// "tracking-loss", "disconnect", "abort", "corridor-exit", "garbled",
  /// "late") from FaultTime s on.
  vtkSetMacro(BuiltInScanner, int);
  vtkGetMacro(BuiltInScanner, int);
  vtkSetStdStringFromCharMacro(ScannerFault);
  vtkGetCharFromStdStringMacro(ScannerFault);
  vtkSetMacro(FaultTime, double);
  vtkGetMacro(FaultTime, double);
  /// Serve the operator view (MRNavNavigatorMonitor) on this loopback port;
  /// -1: none.
  vtkSetClampMacro(MonitorPort, int, -1, 65535);
  vtkGetMacro(MonitorPort, int);

  /// Updates the simulator and flies its model; blocks until the stop.
  void Fly();
  /// The navigator's JSON report of the last Fly() (empty if it did not fly).
  const char* GetReport() const { return this->Report.c_str(); }
  /// CLI.md: 0 at the target, 1 after any other stop, 2 for a refused start
  /// or nothing flown.
  vtkGetMacro(ExitStatus, int);
  /// Why the last Fly() flew nothing (one line); empty when it flew.
  const char* GetError() const { return this->Error.c_str(); }
  /// "Property<TAB>value<TAB>name<TAB>label" per entry (NamedValues.h).
  const char* GetEnumerationTable() const { return this->EnumerationTable.c_str(); }

protected:
  vtkMRNavNavigation();
  ~vtkMRNavNavigation() override;

private:
  vtkMRNavNavigation(const vtkMRNavNavigation&) = delete;
  void operator=(const vtkMRNavNavigation&) = delete;

  vtkMRNavTrajectorySimulator* Simulator = nullptr;
  // Defaults from the navigator's option structs (the constructor).
  std::string ScannerHost;
  int ScannerPort = 0;
  int ScannerListen = 0;
  std::string PositionDevice;
  int PositionsInRAS = 0;
  double ConnectTimeout = 0.0;
  std::string SafetyOverride;
  int BuiltInScanner = 0;
  std::string ScannerFault;
  double FaultTime = 0.0;
  int MonitorPort = -1;

  std::string Report;
  std::string Error;
  int ExitStatus = 2;
  std::string EnumerationTable;
};

#endif
