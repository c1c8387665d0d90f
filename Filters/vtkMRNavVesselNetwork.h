/**
 * @class vtkMRNavVesselNetwork
 * @brief The whole vessel network of a centerline file, with the flow in every branch.
 *
 * Input: centerline polylines as other tools write them, with the lumen
 * radius (MaximumInscribedSphereRadius) as point data: VMTK's network
 * extraction (one cell per branch, junction points not shared), VMTK's
 * centerlines (one cell per source-target path, the trunk repeated) or their
 * branch extraction (the paths cut into tracts, cell data CenterlineIds and
 * TractIds: laid end to end again, mrnav::centerlinesFromTracts), SimVascular
 * (a tree of two-point segments), or polylines with branches that start on
 * another's interior (mrnav::buildVesselNetwork). Coordinates and radii
 * times UnitScale are mm; with InputIsRAS the file is in RAS and is turned
 * to patient LPS.
 *
 * Output: one polyline per branch between junctions and ends, each junction
 * one point shared by the branches that meet there, every branch running
 * away from the inlet: the network end nearest SourcePoint (refused when
 * farther than SourceTolerance lumen radii from every end). Point data
 * MaximumInscribedSphereRadius (mm), Abscissas (mm from the inlet along the
 * network's shortest way) and BranchId (the branch arriving at a junction);
 * cell data BranchId, ParentBranchId (the branch its start is reached
 * through, -1 at the inlet), Length (mm), MeanRadius (mm, length-weighted)
 * and FlowRate (ml/s along the branch; negative where the flow in a loop
 * runs against it): InletFlowRate split by Murray's law or a Poiseuille
 * network solve (mrnav::splitNetworkFlow). Field data: FlowSplit,
 * InletFlowRate, InletPoint, NumberOfJunctions, NumberOfEnds, Loops.
 */
#ifndef vtkMRNavVesselNetwork_h
#define vtkMRNavVesselNetwork_h

#include "MRNavFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class MRNAVFILTERS_EXPORT vtkMRNavVesselNetwork : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavVesselNetwork* New();
  vtkTypeMacro(vtkMRNavVesselNetwork, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Input coordinates and radii times this are mm (10 for cm).
  vtkSetMacro(UnitScale, double);
  vtkGetMacro(UnitScale, double);
  /// The input is in RAS (x, y negated against patient LPS).
  vtkSetMacro(InputIsRAS, bool);
  vtkGetMacro(InputIsRAS, bool);
  vtkBooleanMacro(InputIsRAS, bool);
  /// Polyline ends closer than this (mm, after UnitScale) are one junction.
  vtkSetMacro(MergeTolerance, double);
  vtkGetMacro(MergeTolerance, double);
  /// The injection site (mm after UnitScale, in the input's frame): the
  /// network end nearest it is the inlet.
  vtkSetVector3Macro(SourcePoint, double);
  vtkGetVector3Macro(SourcePoint, double);
  /// A source farther than this many lumen radii from every end is refused
  /// (0: no check).
  vtkSetMacro(SourceTolerance, double);
  vtkGetMacro(SourceTolerance, double);
  /// The mean flow entering at the inlet, ml/s.
  vtkSetMacro(InletFlowRate, double);
  vtkGetMacro(InletFlowRate, double);
  /// mrnav::FlowSplitRule: 0 Murray's law, 1 Poiseuille network.
  vtkSetClampMacro(FlowSplit, int, 0, 1);
  vtkGetMacro(FlowSplit, int);
  /// Poiseuille: the blood's viscosity, mPa·s.
  vtkSetMacro(BloodViscosity, double);
  vtkGetMacro(BloodViscosity, double);
  /// Poiseuille: outlet resistances, "x y z R" per outlet (mm in the
  /// input's frame after UnitScale; R in Pa·s/m³), each the network end
  /// nearest its point; the other outlets are at the common pressure.
  vtkSetStdStringFromCharMacro(OutletResistances);
  vtkGetCharFromStdStringMacro(OutletResistances);
  /// Radii below this (mm, after UnitScale) are raised to it: a traced
  /// centerline's points its wall does not enclose. 0: a radius that is
  /// not positive is refused.
  vtkSetMacro(MinimumRadius, double);
  vtkGetMacro(MinimumRadius, double);

  /// Why the last run failed (empty after success).
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }
  /// The enumerations' names and labels (NamedValues.h).
  const char* GetEnumerationTable() const { return this->EnumerationTable.c_str(); }

protected:
  vtkMRNavVesselNetwork();
  ~vtkMRNavVesselNetwork() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavVesselNetwork(const vtkMRNavVesselNetwork&) = delete;
  void operator=(const vtkMRNavVesselNetwork&) = delete;

  double UnitScale = 1.0;
  bool InputIsRAS = false;
  double MergeTolerance = 1.0;
  double SourcePoint[3] = { 0.0, 0.0, 0.0 };
  double SourceTolerance = 3.0;
  double InletFlowRate;
  int FlowSplit;
  double BloodViscosity;
  double MinimumRadius = 0.0;
  std::string OutletResistances;
  std::string LastErrorMessage;
  std::string EnumerationTable;
};

#endif
