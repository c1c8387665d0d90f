#include "vtkMRNavVesselRoutes.h"

#include "MRNavCenterlineFile.h"
#include "MRNavFailure.h"
#include "MRNavFieldData.h"
#include "MRNavNetworkArrays.h"
#include "MRNavPieces.h"

#include "ModelParameters.h"
#include "NamedValues.h"
#include "PatientFrame.h"
#include "PhysicalConstants.h"
#include "RouteAssessment.h"
#include "VesselNetworkBuilder.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMRNavVesselRoutes);

namespace {

constexpr double kMillimetresPerMetre = 1e3;
constexpr double kMillilitresPerCubicMetre = 1e6;
constexpr double kMilliteslaPerTesla = 1e3;

using mrnav::MillimetresText;
using mrnav::NamedDoubleArray;
using mrnav::NamedIntArray;

/// MRNav Vessel Network's output as the core's network, in metres: the
/// cells' end points are its nodes, each cell a branch. `flow` gets each
/// branch's FlowRate (m³/s along its points).
mrnav::VesselNetwork ReadNetwork(vtkPolyData* input,
                                 vtkDataArray* radius,
                                 vtkDataArray* flowRate,
                                 std::vector<double>& flow)
{
  mrnav::VesselNetwork network;
  std::map<vtkIdType, int> nodeOf;
  const auto node = [&](vtkIdType id) {
    const auto found = nodeOf.find(id);
    if (found != nodeOf.end())
      return found->second;
    double p[3];
    input->GetPoint(id, p);
    network.nodePositions.push_back(Eigen::Vector3d(p) / kMillimetresPerMetre);
    return nodeOf[id] = static_cast<int>(network.nodePositions.size()) - 1;
  };
  vtkCellArray* lines = input->GetLines();
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  for (vtkIdType cell = 0; lines->GetNextCell(ids); ++cell) {
    if (ids->GetNumberOfIds() < 2 || ids->GetId(0) == ids->GetId(ids->GetNumberOfIds() - 1)) {
      throw std::invalid_argument("branch " + std::to_string(cell) +
                                  " has fewer than two points or closes on itself: the input "
                                  "is not MRNav Vessel Network's output");
    }
    std::vector<Eigen::Vector3d> points;
    std::vector<double> radii;
    double length = 0.0, weighted = 0.0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double p[3];
      input->GetPoint(ids->GetId(k), p);
      points.push_back(Eigen::Vector3d(p) / kMillimetresPerMetre);
      radii.push_back(radius->GetTuple1(ids->GetId(k)) / kMillimetresPerMetre);
      if (!(std::isfinite(radii.back()) && radii.back() > 0.0)) {
        throw std::invalid_argument("branch " + std::to_string(cell) +
                                    " has a lumen radius that is not a positive number");
      }
      if (k > 0) {
        const double step = (points[k] - points[k - 1]).norm();
        length += step;
        weighted += 0.5 * step * (radii[k] + radii[k - 1]);
      }
    }
    if (!(length > 0.0)) {
      throw std::invalid_argument("branch " + std::to_string(cell) + " has no length");
    }
    mrnav::VesselBranch branch;
    branch.from = node(ids->GetId(0));
    branch.to = node(ids->GetId(ids->GetNumberOfIds() - 1));
    branch.length_m = length;
    branch.radius_m = weighted / length;
    network.graph.branches.push_back(branch);
    network.branchPoints.push_back(points);
    network.branchRadii.push_back(radii);
    flow.push_back(flowRate->GetTuple1(cell) / kMillilitresPerCubicMetre);
    if (!std::isfinite(flow.back())) {
      throw std::invalid_argument("branch " + std::to_string(cell) +
                                  " has a FlowRate that is "
                                  "not a number");
    }
  }
  network.graph.nodes = static_cast<int>(network.nodePositions.size());
  mrnav::checkVesselGraph(network.graph);
  return network;
}

/// The node nearest `point` (m); throws, naming `what`, when it is farther
/// than `tolerance` (m).
int NearestNode(const mrnav::VesselNetwork& network,
                const Eigen::Vector3d& point,
                double tolerance,
                const char* what)
{
  int nearest = 0;
  for (int n = 1; n < network.graph.nodes; ++n) {
    if ((network.nodePositions[static_cast<std::size_t>(n)] - point).norm() <
        (network.nodePositions[static_cast<std::size_t>(nearest)] - point).norm())
      nearest = n;
  }
  const double distance = (network.nodePositions[static_cast<std::size_t>(nearest)] - point).norm();
  if (distance > tolerance) {
    throw std::invalid_argument(std::string("the ") + what + " is " + MillimetresText(distance) +
                                " from the nearest junction or end of the network (at most " +
                                MillimetresText(tolerance) + "): put it on the network, in LPS mm");
  }
  return nearest;
}

/// The route search's targets: the node nearest `point` (m), or with a
/// radius every end within it, nearest first. Throws when there is none or
/// the only one is the source.
std::vector<int> Targets(const mrnav::VesselNetwork& network,
                         const Eigen::Vector3d& point,
                         double radius,
                         double tolerance,
                         int source)
{
  if (!(std::isfinite(radius) && radius >= 0.0))
    throw std::invalid_argument("the target radius must be a number of mm, not negative");
  if (radius == 0.0) {
    const int target = NearestNode(network, point, tolerance, "target");
    if (target == source)
      throw std::invalid_argument("the source and the target are the same node of the network");
    return { target };
  }
  std::vector<int> ends = mrnav::endsWithin(network, point, radius, source);
  if (ends.empty()) {
    const std::vector<int> all =
      mrnav::endsWithin(network, point, std::numeric_limits<double>::infinity(), source);
    std::string nearest = "the network has no end but the source";
    if (!all.empty()) {
      nearest = "the nearest is " +
                MillimetresText(
                  (network.nodePositions[static_cast<std::size_t>(all.front())] - point).norm()) +
                " away";
    }
    throw std::invalid_argument("no end of the network lies within the target radius (" +
                                MillimetresText(radius) + ") of the target: " + nearest);
  }
  return ends;
}

/// Why no route was found: none joins the two, or the shortest way's
/// narrowest point, so that the user sees how much room is missing where.
std::string NoRoomMessage(const mrnav::VesselNetwork& network,
                          int source,
                          int target,
                          const mrnav::RouteAssessmentOptions& options)
{
  const auto byLength = [&network](int b, bool) {
    return network.graph.branches[static_cast<std::size_t>(b)].length_m;
  };
  const std::vector<mrnav::VesselRoute> shortest =
    mrnav::cheapestRoutes(network.graph, source, target, 1, byLength);
  if (shortest.empty())
    return "no way through the network joins the source and the target";
  // The narrowest point of the shortest way.
  double narrowest = std::numeric_limits<double>::infinity();
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  for (const int b : shortest.front().branches) {
    const auto& radii = network.branchRadii[static_cast<std::size_t>(b)];
    for (std::size_t k = 0; k < radii.size(); ++k) {
      if (radii[k] < narrowest) {
        narrowest = radii[k];
        where = network.branchPoints[static_cast<std::size_t>(b)][k];
      }
    }
  }
  const mrnav::ModelParameters& p = options.parameters;
  std::ostringstream text;
  text << "no route leads from the source to the target with room for the sphere (radius "
       << MillimetresText(p.sphere.radius_m) << ", margin "
       << MillimetresText(options.safetyMargin_m) << "): the shortest way ("
       << MillimetresText(shortest.front().cost) // by length: its cost is its length
       << ") narrows to a lumen radius of " << MillimetresText(narrowest) << " at " << std::fixed
       << std::setprecision(1) << where.x() * 1e3 << ", " << where.y() * 1e3 << ", "
       << where.z() * 1e3 << " mm";
  return text.str();
}

/// The network's BranchIds along `route`, spaces between.
std::string BranchIdsText(const mrnav::RouteAssessment& route, vtkDataArray* branchIds)
{
  std::ostringstream ids;
  for (std::size_t i = 0; i < route.route.branches.size(); ++i) {
    const int b = route.route.branches[i];
    ids << (i ? " " : "") << (branchIds ? static_cast<int>(branchIds->GetTuple1(b)) : b);
  }
  return ids.str();
}

/// One route of RouteTable, in mm and mT/m: what the routes panel lists
/// (rank, length, clearance, the worst junction) for every route found.
nlohmann::json RouteRecord(const mrnav::RouteAssessment& route,
                           int rank,
                           const mrnav::VesselNetwork& network,
                           vtkDataArray* branchIds)
{
  const Eigen::Vector3d end =
    network.nodePositions[static_cast<std::size_t>(route.route.nodes.back())] *
    kMillimetresPerMetre;
  nlohmann::json record = {
    { "rank", rank },
    { "branches", BranchIdsText(route, branchIds) },
    { "cost_mm", route.cost_m * kMillimetresPerMetre },
    { "length_mm", route.length_m * kMillimetresPerMetre },
    { "min_clearance_mm", route.minClearance_m * kMillimetresPerMetre },
    { "max_curvature_per_mm", route.maxCurvature_per_m / kMillimetresPerMetre },
    { "against_flow_mm", route.againstFlow_m * kMillimetresPerMetre },
    { "max_required_mT_per_m", route.maxRequiredGradient_T_per_m * kMilliteslaPerTesla },
    { "worst_junction_margin_mT_per_m", route.worstJunctionMargin_T_per_m * kMilliteslaPerTesla },
    { "junctions", route.junctions.size() },
    { "target_mm", { end.x(), end.y(), end.z() } },
  };
  bool steerable = true;
  const mrnav::JunctionDemand* worst = nullptr;
  for (const mrnav::JunctionDemand& j : route.junctions) {
    steerable = steerable && j.steerable();
    if (!worst || j.margin_T_per_m < worst->margin_T_per_m)
      worst = &j;
  }
  record["steerable"] = steerable;
  if (worst) {
    const Eigen::Vector3d at = worst->position_m * kMillimetresPerMetre;
    record["worst_junction_mm"] = { at.x(), at.y(), at.z() };
  }
  return record;
}

const mrnav::NamedValue<int> kOffOn[] = {
  { vtkMRNavVesselRoutes::FROM_PRESET, "preset", "preset" },
  { 0, "off", "off" },
  { 1, "on", "on" },
};

} // namespace

vtkMRNavVesselRoutes::vtkMRNavVesselRoutes()
{
  mrnav::appendEnumeration(this->EnumerationTable, "Preset", mrnav::kPresetNames);
  mrnav::appendEnumeration(this->EnumerationTable, "Gravity", kOffOn);
  mrnav::appendEnumeration(this->EnumerationTable, "PatientPosition", mrnav::kPatientPositionNames);
  const mrnav::ModelParameters model = mrnav::makeModelParameters(mrnav::Preset::Physical);
  const mrnav::RouteAssessmentOptions route;
  this->SphereRadius = model.sphere.radius_m * kMillimetresPerMetre;
  this->Magnetisation = model.sphere.magnetisation_A_per_m;
  this->SphereDensity = model.sphere.density_kg_per_m3;
  this->BaseSpeed = model.setpoint.baseSpeed_m_per_s * kMillimetresPerMetre;
  this->MaximumGradient = model.scanner.maxGradient_T_per_m * kMilliteslaPerTesla;
  this->SafetyMargin = route.safetyMargin_m * kMillimetresPerMetre;
}

int vtkMRNavVesselRoutes::RequestData(vtkInformation*,
                                      vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector)
{
  if (mrnav::IsLaterPiece(outputVector)) {
    return 1; // rank 0 holds the whole result (MRNavPieces.h)
  }
  this->LastErrorMessage.clear();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || input->GetNumberOfLines() == 0) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "the input has no polylines: a vessel network is needed");
  }
  vtkDataArray* radius = input->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* flowRate = input->GetCellData()->GetArray("FlowRate");
  vtkDataArray* inletFlow = input->GetFieldData()->GetArray("InletFlowRate");
  if (!radius || !flowRate || !inletFlow || inletFlow->GetNumberOfTuples() < 1) {
    return mrnav::ReportFailure(this,
                                this->LastErrorMessage,
                                std::string("the network has no '") +
                                  (!radius     ? "MaximumInscribedSphereRadius' point"
                                   : !flowRate ? "FlowRate' cell"
                                               : "InletFlowRate' field") +
                                  " array: give MRNav Vessel Network's output");
  }
  const double inlet_m3_per_s = inletFlow->GetTuple1(0) / kMillilitresPerCubicMetre;

  mrnav::RouteAssessmentOptions options;
  mrnav::ModelParameters& p = options.parameters;
  p = mrnav::makeModelParameters(this->Preset == PAPER ? mrnav::Preset::Paper
                                                       : mrnav::Preset::Physical);
  p.sphere.radius_m = this->SphereRadius / kMillimetresPerMetre;
  p.sphere.magnetisation_A_per_m = this->Magnetisation;
  p.sphere.density_kg_per_m3 = this->SphereDensity;
  p.setpoint.baseSpeed_m_per_s = this->BaseSpeed / kMillimetresPerMetre;
  p.scanner.maxGradient_T_per_m = this->MaximumGradient / kMilliteslaPerTesla;
  if (this->Gravity != FROM_PRESET)
    p.gravity.enabled = this->Gravity == 1;
  Eigen::Vector3d down(this->GravityDirection);
  if (down.isZero())
    down =
      mrnav::gravityDirectionInPatient(static_cast<mrnav::PatientPosition>(this->PatientPosition));
  options.safetyMargin_m = this->SafetyMargin / kMillimetresPerMetre;

  mrnav::VesselNetwork network;
  std::vector<double> flow;
  std::vector<mrnav::RouteAssessment> routes;
  int source = -1;
  std::vector<int> targets;
  try {
    if (!(down.allFinite() && down.norm() > 0.0))
      throw std::invalid_argument("the gravity direction must be a finite vector");
    p.gravity.acceleration_m_per_s2 =
      mrnav::constants::standardGravity_m_per_s2 * down.normalized();
    p.validate();
    if (!(std::isfinite(this->SafetyMargin) && this->SafetyMargin >= 0.0))
      throw std::invalid_argument("the safety margin must be a number of mm, not negative");
    network = ReadNetwork(input, radius, flowRate, flow);
    const double tolerance = this->SnapTolerance / kMillimetresPerMetre;
    source = NearestNode(
      network, Eigen::Vector3d(this->SourcePoint) / kMillimetresPerMetre, tolerance, "source");
    targets = Targets(network,
                      Eigen::Vector3d(this->TargetPoint) / kMillimetresPerMetre,
                      this->TargetRadius / kMillimetresPerMetre,
                      tolerance,
                      source);
    routes = mrnav::rankedRoutes(network, flow, source, targets, this->NumberOfRoutes, options);
    if (routes.empty()) {
      throw std::invalid_argument(NoRoomMessage(network, source, targets.front(), options) +
                                  (targets.size() > 1
                                     ? " (the nearest of the " + std::to_string(targets.size()) +
                                         " ends within the target radius)"
                                     : std::string()));
    }
    if (this->ChosenRoute > static_cast<int>(routes.size())) {
      throw std::invalid_argument("route " + std::to_string(this->ChosenRoute) + " was chosen; " +
                                  std::to_string(routes.size()) + " route" +
                                  (routes.size() == 1 ? "" : "s") + " lead there");
    }
  } catch (const std::exception& error) {
    return mrnav::ReportFailure(this, this->LastErrorMessage, error.what());
  }

  // The network's branch ids: its cells in order.
  vtkDataArray* branchIds = input->GetCellData()->GetArray("BranchId");
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto radiusOut = NamedDoubleArray("MaximumInscribedSphereRadius");
  auto abscissa = NamedDoubleArray("Abscissas");
  auto share = NamedDoubleArray(mrnav::kFlowShareArrayName);
  vtkNew<vtkCellArray> lines;
  auto rank = NamedIntArray("RouteRank");
  auto cost = NamedDoubleArray("Cost");
  auto length = NamedDoubleArray("Length");
  auto clearance = NamedDoubleArray("MinClearance");
  auto curvature = NamedDoubleArray("MaxCurvature");
  auto against = NamedDoubleArray("AgainstFlowLength");
  auto required = NamedDoubleArray("MaxRequiredGradient");
  auto margin = NamedDoubleArray("WorstJunctionMargin");
  auto steerable = NamedIntArray("Steerable");
  auto routeTarget = NamedDoubleArray("RouteTarget");
  routeTarget->SetNumberOfComponents(3);
  vtkNew<vtkStringArray> branchesText, junctionsText;
  branchesText->SetName("RouteBranches");
  junctionsText->SetName("RouteJunctions");
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t r = 0; r < routes.size(); ++r) {
    const mrnav::RouteAssessment& route = routes[r];
    table.push_back(RouteRecord(route, static_cast<int>(r) + 1, network, branchIds));
    if (this->ChosenRoute > 0 && static_cast<int>(r) + 1 != this->ChosenRoute)
      continue;
    const mrnav::RoutePath path = mrnav::routePath(network, flow, route.route, inlet_m3_per_s);
    std::vector<vtkIdType> cell;
    double along = 0.0;
    for (std::size_t k = 0; k < path.points_m.size(); ++k) {
      along += k > 0 ? (path.points_m[k] - path.points_m[k - 1]).norm() : 0.0;
      const Eigen::Vector3d at = path.points_m[k] * kMillimetresPerMetre;
      cell.push_back(points->InsertNextPoint(at.data()));
      radiusOut->InsertNextValue(path.radii_m[k] * kMillimetresPerMetre);
      abscissa->InsertNextValue(along * kMillimetresPerMetre);
      share->InsertNextValue(path.flowShares[k]);
    }
    lines->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    rank->InsertNextValue(static_cast<int>(r) + 1);
    cost->InsertNextValue(route.cost_m * kMillimetresPerMetre);
    length->InsertNextValue(route.length_m * kMillimetresPerMetre);
    clearance->InsertNextValue(route.minClearance_m * kMillimetresPerMetre);
    curvature->InsertNextValue(route.maxCurvature_per_m / kMillimetresPerMetre);
    against->InsertNextValue(route.againstFlow_m * kMillimetresPerMetre);
    required->InsertNextValue(route.maxRequiredGradient_T_per_m * kMilliteslaPerTesla);
    margin->InsertNextValue(route.worstJunctionMargin_T_per_m * kMilliteslaPerTesla);
    nlohmann::json junctions = nlohmann::json::array();
    for (const mrnav::JunctionDemand& j : route.junctions) {
      const Eigen::Vector3d at = j.position_m * kMillimetresPerMetre;
      junctions.push_back(
        { { "point_mm", { at.x(), at.y(), at.z() } },
          { "angle_deg", j.angle_rad * 180.0 / mrnav::constants::pi },
          { "away_share", j.awayShare },
          { "lateral_mT_per_m", j.lateralGradient_T_per_m * kMilliteslaPerTesla },
          { "required_mT_per_m", j.requiredGradient_T_per_m * kMilliteslaPerTesla },
          { "margin_mT_per_m", j.margin_T_per_m * kMilliteslaPerTesla },
          { "steerable", j.steerable() } });
    }
    // Every junction within G_max, as the route's record says.
    steerable->InsertNextValue(table.back()["steerable"].get<bool>() ? 1 : 0);
    const Eigen::Vector3d end =
      network.nodePositions[static_cast<std::size_t>(route.route.nodes.back())] *
      kMillimetresPerMetre;
    routeTarget->InsertNextTuple(end.data());
    branchesText->InsertNextValue(BranchIdsText(route, branchIds));
    junctionsText->InsertNextValue(junctions.dump());
  }
  output->SetPoints(points);
  output->SetLines(lines);
  for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{ radiusOut, abscissa, share })
    output->GetPointData()->AddArray(array);
  output->GetPointData()->SetActiveScalars("MaximumInscribedSphereRadius");
  for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{ rank,
                                                                   cost,
                                                                   length,
                                                                   clearance,
                                                                   curvature,
                                                                   against,
                                                                   required,
                                                                   margin,
                                                                   steerable,
                                                                   routeTarget })
    output->GetCellData()->AddArray(array);
  vtkFieldData* field = output->GetFieldData();
  field->AddArray(branchesText);
  field->AddArray(junctionsText);
  vtkNew<vtkStringArray> tableText;
  tableText->SetName("RouteTable");
  tableText->InsertNextValue(table.dump());
  field->AddArray(tableText);
  const Eigen::Vector3d from =
    network.nodePositions[static_cast<std::size_t>(source)] * kMillimetresPerMetre;
  // The best route's end: the target, or the nearest end reached within
  // the target radius.
  const Eigen::Vector3d to =
    network.nodePositions[static_cast<std::size_t>(routes.front().route.nodes.back())] *
    kMillimetresPerMetre;
  mrnav::AddFieldVector(field, "SourceNode", from.data());
  mrnav::AddFieldVector(field, "TargetNode", to.data());
  mrnav::AddFieldValue(field, "InletFlowRate", inlet_m3_per_s * kMillilitresPerCubicMetre);
  return 1;
}

void vtkMRNavVesselRoutes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourcePoint: " << this->SourcePoint[0] << ", " << this->SourcePoint[1] << ", "
     << this->SourcePoint[2] << "\n";
  os << indent << "TargetPoint: " << this->TargetPoint[0] << ", " << this->TargetPoint[1] << ", "
     << this->TargetPoint[2] << "\n";
  os << indent << "TargetRadius: " << this->TargetRadius << "\n";
  os << indent << "NumberOfRoutes: " << this->NumberOfRoutes << "\n";
  os << indent << "ChosenRoute: " << this->ChosenRoute << "\n";
  os << indent << "SphereRadius: " << this->SphereRadius << "\n";
  os << indent << "MaximumGradient: " << this->MaximumGradient << "\n";
  os << indent << "SafetyMargin: " << this->SafetyMargin << "\n";
}
