#include "vtkMRNavNavigation.h"

#include "vtkMRNavTrajectorySimulator.h"

#include "NamedValues.h"
#include "NavigationSession.h"

#include "vtkObjectFactory.h"

#include <exception>

vtkStandardNewMacro(vtkMRNavNavigation);
vtkCxxSetObjectMacro(vtkMRNavNavigation, Simulator, vtkMRNavTrajectorySimulator);

vtkMRNavNavigation::vtkMRNavNavigation()
{
  const mrnav::IgtlLinkOptions link;
  this->ScannerHost = link.host;
  this->ScannerPort = link.port;
  this->ScannerListen = link.listen ? 1 : 0;
  this->PositionDevice = link.positionDevice;
  this->PositionsInRAS = link.ras ? 1 : 0;
  this->ConnectTimeout = link.connectTimeout_s;
  const mrnav::ScannerSimulatorOptions scanner;
  this->ScannerFault = mrnav::scannerFaultName(scanner.fault);
  this->FaultTime = scanner.faultAt_s;
  this->MonitorPort = mrnav::NavigationSessionOptions().monitorPort;
  mrnav::appendEnumeration(this->EnumerationTable, "ScannerFault", mrnav::kScannerFaultNames);
}

vtkMRNavNavigation::~vtkMRNavNavigation()
{
  this->SetSimulator(nullptr);
}

vtkMRNavTrajectorySimulator* vtkMRNavNavigation::GetSimulator()
{
  return this->Simulator;
}

void vtkMRNavNavigation::Fly()
{
  this->Report.clear();
  this->Error.clear();
  this->ExitStatus = 2;
  if (!this->Simulator) {
    this->Error = "no simulator to fly: set the Simulator (MRNav Trajectory Simulator)";
    return;
  }
  this->Simulator->Update();
  const std::shared_ptr<const mrnav::NavigationModel> model = this->Simulator->GetNavigationModel();
  if (!model) {
    this->Error = "the simulator has no run to fly (its output says why)";
    return;
  }
  try {
    mrnav::NavigationSessionOptions options;
    options.link.host = this->ScannerHost;
    options.link.port = this->ScannerPort;
    options.link.listen = this->ScannerListen != 0;
    options.link.positionDevice = this->PositionDevice;
    options.link.ras = this->PositionsInRAS != 0;
    if (this->ConnectTimeout > 0.0)
      options.link.connectTimeout_s = this->ConnectTimeout;
    options.builtInScanner = this->BuiltInScanner != 0;
    options.scanner.fault = mrnav::parseScannerFault(this->ScannerFault);
    options.scanner.faultAt_s = this->FaultTime;
    options.scanner.seed = model->options().tracking.seed;
    options.realtime.safetyOverride = this->SafetyOverride;
    options.monitorPort = this->MonitorPort;
    const mrnav::NavigationSessionResult flown = mrnav::NavigationSession(*model, options).run();
    this->Error = flown.error;
    this->Report = flown.json;
    this->ExitStatus = flown.exitStatus;
  } catch (const std::exception& error) {
    this->Error = error.what();
  }
}

void vtkMRNavNavigation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scanner: " << (this->BuiltInScanner ? "built-in simulator" : this->ScannerHost)
     << ":" << this->ScannerPort << (this->ScannerListen ? " (listening)" : "") << "\n";
  os << indent << "ExitStatus: " << this->ExitStatus << "\n";
}
