/**
 * @class vtkMRNavVesselRoutes
 * @brief The routes a sphere can take through a vessel network to a target, ranked.
 *
 * Input: MRNav Vessel Network's output (one polyline per branch, junction
 * points shared, MaximumInscribedSphereRadius as point data, FlowRate in
 * ml/s as cell data, InletFlowRate as field data), in patient LPS mm.
 *
 * The source and the target are the network's nodes (junctions and ends)
 * nearest SourcePoint and TargetPoint, each refused farther than
 * SnapTolerance; with a TargetRadius, the targets are every end of the
 * network within it of TargetPoint. Up to NumberOfRoutes loopless routes
 * from the source to the target (or to any of the targets), by the
 * cost of mrnav::rankedRoutes: length weighted by the gradient each branch
 * needs to hold the sphere at BaseSpeed against its flow and gravity, by
 * its bends, doubled against the flow, plus each junction's steering
 * demand; branches without room for the sphere and SafetyMargin are never
 * taken.
 *
 * Output: one polyline per route, cheapest first, each ready for MRNav
 * Centerline Path and the plan chain. Point data MaximumInscribedSphereRadius
 * (mm), Abscissas (mm along the route) and FlowShare (each branch's share of
 * InletFlowRate, signed along the route: the simulator scales the flow by
 * it). Cell data RouteRank (1 first), Cost (mm), Length (mm), MinClearance
 * (mm), MaxCurvature (1/mm), AgainstFlowLength (mm), MaxRequiredGradient
 * (mT/m per axis), WorstJunctionMargin (mT/m; G_max − the largest lateral
 * gradient of its junctions), Steerable (every junction within G_max) and
 * RouteTarget (its end, mm). With ChosenRoute N, route N alone; the field
 * array RouteTable (JSON, one object per route) lists them all whatever the
 * choice, for the GUI's routes panel. Field data RouteBranches (per route,
 * the network's BranchIds, spaces
 * between) and RouteJunctions (per route, a JSON list of its junctions:
 * point_mm, angle_deg, away_share, lateral_mT_per_m, margin_mT_per_m,
 * steerable), SourceNode and TargetNode points.
 */
#ifndef vtkMRNavVesselRoutes_h
#define vtkMRNavVesselRoutes_h

#include "MRNavFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class MRNAVFILTERS_EXPORT vtkMRNavVesselRoutes : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavVesselRoutes* New();
  vtkTypeMacro(vtkMRNavVesselRoutes, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum
  {
    PAPER = 0,
    PHYSICAL = 1,
    FROM_PRESET = -1
  };

  /// The injection site and the target, patient LPS mm.
  vtkSetVector3Macro(SourcePoint, double);
  vtkGetVector3Macro(SourcePoint, double);
  vtkSetVector3Macro(TargetPoint, double);
  vtkGetVector3Macro(TargetPoint, double);
  /// A source or target farther than this (mm) from every junction and end
  /// is refused.
  vtkSetMacro(SnapTolerance, double);
  vtkGetMacro(SnapTolerance, double);
  /// 0: the target is the node nearest TargetPoint; R > 0 (mm): every end
  /// of the network within R of it (a territory to reach by any branch).
  vtkSetMacro(TargetRadius, double);
  vtkGetMacro(TargetRadius, double);
  /// Routes at most.
  vtkSetClampMacro(NumberOfRoutes, int, 1, 100);
  vtkGetMacro(NumberOfRoutes, int);
  /// 0: every route found; N: route N alone (1 the cheapest), the input
  /// MRNav Centerline Path and the plan chain take (the GUI's choice).
  vtkSetClampMacro(ChosenRoute, int, 0, 100);
  vtkGetMacro(ChosenRoute, int);

  /// The model the demands are judged with, as the simulator's properties.
  vtkSetClampMacro(Preset, int, PAPER, PHYSICAL);
  vtkGetMacro(Preset, int);
  vtkSetMacro(SphereRadius, double);
  vtkGetMacro(SphereRadius, double);
  vtkSetMacro(Magnetisation, double);
  vtkGetMacro(Magnetisation, double);
  vtkSetMacro(SphereDensity, double);
  vtkGetMacro(SphereDensity, double);
  vtkSetMacro(BaseSpeed, double);
  vtkGetMacro(BaseSpeed, double);
  vtkSetMacro(MaximumGradient, double);
  vtkGetMacro(MaximumGradient, double);
  vtkSetMacro(SafetyMargin, double);
  vtkGetMacro(SafetyMargin, double);
  vtkSetClampMacro(Gravity, int, FROM_PRESET, 1);
  vtkGetMacro(Gravity, int);
  /// Patient LPS; (0, 0, 0): from PatientPosition (mrnav::PatientPosition).
  vtkSetVector3Macro(GravityDirection, double);
  vtkGetVector3Macro(GravityDirection, double);
  vtkSetClampMacro(PatientPosition, int, 0, 7);
  vtkGetMacro(PatientPosition, int);

  /// Why the last run failed (empty after success).
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }
  /// The enumerations' names and labels (NamedValues.h).
  const char* GetEnumerationTable() const { return this->EnumerationTable.c_str(); }

protected:
  vtkMRNavVesselRoutes();
  ~vtkMRNavVesselRoutes() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavVesselRoutes(const vtkMRNavVesselRoutes&) = delete;
  void operator=(const vtkMRNavVesselRoutes&) = delete;

  double SourcePoint[3] = { 0.0, 0.0, 0.0 };
  double TargetPoint[3] = { 0.0, 0.0, 0.0 };
  double SnapTolerance = 10.0;
  double TargetRadius = 0.0;
  int NumberOfRoutes = 3;
  int ChosenRoute = 0;
  int Preset = PHYSICAL;
  double SphereRadius;
  double Magnetisation;
  double SphereDensity;
  double BaseSpeed;
  double MaximumGradient;
  double SafetyMargin;
  int Gravity = FROM_PRESET;
  double GravityDirection[3] = { 0.0, 0.0, 0.0 };
  int PatientPosition = 0;
  std::string LastErrorMessage;
  std::string EnumerationTable;
};

#endif
