#include "vtkMRNavVesselNetwork.h"

#include "MRNavCenterlineFile.h"
#include "MRNavFailure.h"
#include "MRNavFieldData.h"
#include "MRNavNetworkArrays.h"
#include "MRNavPieces.h"

#include "CenterlineNetwork.h"
#include "CenterlineTracts.h"
#include "FlowWaveform.h"
#include "ModelParameters.h"
#include "NetworkFlow.h"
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

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMRNavVesselNetwork);

namespace {

constexpr double kMillimetresPerMetre = 1e3;
constexpr double kMillilitresPerCubicMetre = 1e6;
constexpr double kMillipascalsPerPascal = 1e3;

using mrnav::MillimetresText;
using mrnav::NamedDoubleArray;
using mrnav::NamedIntArray;

/// The network end nearest `source` (m); throws when it lies farther than
/// `tolerance` lumen radii from it.
int NearestEnd(const mrnav::VesselNetwork& network, const Eigen::Vector3d& source, double tolerance)
{
  const std::vector<int> ends = network.graph.ends();
  if (ends.empty())
    throw std::invalid_argument("the network has no ends: it is all loops");
  int nearest = ends.front();
  for (const int end : ends) {
    if ((network.nodePositions[static_cast<std::size_t>(end)] - source).norm() <
        (network.nodePositions[static_cast<std::size_t>(nearest)] - source).norm())
      nearest = end;
  }
  // The lumen radius there: of the one branch that ends at it.
  double radius = 0.0;
  for (std::size_t b = 0; b < network.graph.branches.size(); ++b) {
    const mrnav::VesselBranch& branch = network.graph.branches[b];
    if (branch.from == nearest)
      radius = network.branchRadii[b].front();
    if (branch.to == nearest)
      radius = network.branchRadii[b].back();
  }
  const double distance =
    (network.nodePositions[static_cast<std::size_t>(nearest)] - source).norm();
  if (tolerance > 0.0 && distance > tolerance * radius) {
    throw std::invalid_argument("the source is " + MillimetresText(distance) +
                                " from the nearest end of the network (lumen radius " +
                                MillimetresText(radius) +
                                " there): put it at an end, in the file's frame and unit");
  }
  return nearest;
}

/// "x y z R ..." (mm in the input's frame, Pa·s/m³) as resistances of the
/// network ends nearest each point; throws naming a point farther than
/// `reach` mm from every end, one at the inlet, a resistance that is not
/// positive, or a count that is not a multiple of four.
std::map<int, double> OutletResistanceOf(const mrnav::VesselNetwork& network,
                                         const std::string& text,
                                         bool inputIsRAS,
                                         double unitScale,
                                         int inlet,
                                         double reach)
{
  std::istringstream in(text);
  std::vector<double> numbers;
  for (double v; in >> v;)
    numbers.push_back(v);
  if (!in.eof() || numbers.size() % 4 != 0) {
    throw std::invalid_argument("the outlet resistances must be 'x y z R' per outlet, numbers");
  }
  std::map<int, double> resistances;
  const std::vector<int> ends = network.graph.ends();
  for (std::size_t k = 0; k < numbers.size(); k += 4) {
    const double point[3] = { numbers[k], numbers[k + 1], numbers[k + 2] };
    const Eigen::Vector3d at = mrnav::ToLPS(point, inputIsRAS) * unitScale / kMillimetresPerMetre;
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for (const int end : ends) {
      const double d = (network.nodePositions[static_cast<std::size_t>(end)] - at).norm();
      if (d < best) {
        best = d;
        nearest = end;
      }
    }
    std::ostringstream where;
    where << "the outlet resistance at " << point[0] << ", " << point[1] << ", " << point[2];
    if (nearest < 0 || best * kMillimetresPerMetre > reach)
      throw std::invalid_argument(where.str() + " is " + MillimetresText(best) +
                                  " from the nearest end of the network");
    if (nearest == inlet)
      throw std::invalid_argument(where.str() + " is at the inlet, not an outlet");
    if (!(numbers[k + 3] > 0.0) || !std::isfinite(numbers[k + 3]))
      throw std::invalid_argument(where.str() + " must be a positive number of Pa s/m^3");
    if (!resistances.emplace(nearest, numbers[k + 3]).second)
      throw std::invalid_argument(where.str() + " names an outlet named before");
  }
  return resistances;
}

} // namespace

vtkMRNavVesselNetwork::vtkMRNavVesselNetwork()
{
  const mrnav::NetworkFlowOptions flow;
  const mrnav::ModelParameters model;
  // The plan's default mean flow.
  this->InletFlowRate =
    mrnav::FlowWaveform::kPaperConstantFlowRate_m3_per_s * kMillilitresPerCubicMetre;
  this->FlowSplit = static_cast<int>(flow.rule);
  this->BloodViscosity = model.blood.viscosity_Pa_s * kMillipascalsPerPascal;
  mrnav::appendEnumeration(this->EnumerationTable, "FlowSplit", mrnav::kFlowSplitRuleNames);
}

int vtkMRNavVesselNetwork::RequestData(vtkInformation*,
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
      this, this->LastErrorMessage, "the input has no polylines: a centerline is needed");
  }
  vtkDataArray* radius = input->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  if (!radius) {
    return mrnav::ReportFailure(this,
                                this->LastErrorMessage,
                                "the centerline has no 'MaximumInscribedSphereRadius' point "
                                "array (the lumen radius)");
  }
  if (!(std::isfinite(this->UnitScale) && this->UnitScale > 0.0)) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "the unit scale must be a positive number");
  }
  if (!(std::isfinite(this->InletFlowRate) && this->InletFlowRate >= 0.0)) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "the inlet flow rate must be a number of ml/s, not negative");
  }

  // The file in patient LPS mm, into metres for the core.
  mrnav::CenterlineFile file =
    mrnav::ReadCenterlineFile(input, radius, this->UnitScale, this->InputIsRAS);
  std::vector<Eigen::Vector3d>& points = file.points;
  std::vector<double>& radii = file.radii;
  std::vector<std::vector<std::size_t>>& cells = file.cells;
  for (Eigen::Vector3d& p : points)
    p /= kMillimetresPerMetre;
  for (double& r : radii) {
    // A traced centerline's point that its wall does not enclose has no
    // radius; it is given the floor (a file's zero radius stays an error).
    if (this->MinimumRadius > 0.0 && std::isfinite(r))
      r = std::max(r, this->MinimumRadius);
    r /= kMillimetresPerMetre;
  }
  const double flip = this->InputIsRAS ? -1.0 : 1.0;

  mrnav::VesselNetwork network;
  mrnav::NetworkFlow flow;
  int inlet = -1;
  const auto rule = static_cast<mrnav::FlowSplitRule>(this->FlowSplit);
  try {
    const double tolerance = this->MergeTolerance / kMillimetresPerMetre;
    // VMTK's branch extraction: each centerline cut into tracts at its
    // bifurcations (the tracts inside a bifurcation blanked, and kept:
    // they carry the centerline through it), each tract repeating the
    // joint point. Laid end to end again they are the centerlines, paths
    // sharing their start.
    std::vector<double> centerlineIds, tractIds;
    if (mrnav::ReadTractIds(input, centerlineIds, tractIds)) {
      // VMTK copies the joint (to within its float tolerance, far below
      // a centerline's point spacing).
      constexpr double kSameJoint_m = 1e-5;
      cells = mrnav::centerlinesFromTracts(points, cells, centerlineIds, tractIds, kSameJoint_m);
    }
    // vmtkcenterlines' cells (and MRNav's centerline to several targets,
    // or to every end) are whole source-target paths, the trunk repeated:
    // laid once each. Their cells start at the source seed; MRNav's first
    // points are each centred on its own way, apart by less than half the
    // lumen's radius there (or the merge tolerance): one start.
    const bool oneStart = cells.size() > 1 && !cells.front().empty() &&
                          std::all_of(cells.begin(), cells.end(), [&](const auto& cell) {
                            const std::size_t start = cells.front().front();
                            return !cell.empty() && (points[cell.front()] - points[start]).norm() <=
                                                      std::max(tolerance, 0.5 * radii[start]);
                          });
    if (oneStart) {
      for (auto& cell : cells)
        cell.front() = cells.front().front();
    }
    constexpr double kSamePoint_m = 1e-6;
    const mrnav::CenterlinePaths found =
      mrnav::findCenterlinePaths(points, cells, {}, radii, kSamePoint_m);
    if (found.layout == "paths sharing their start" && found.paths.size() > 1) {
      cells = mrnav::sharedPathsAsBranches(points, found.paths, radii, tolerance);
    }
    network = mrnav::buildVesselNetwork(points, cells, radii, tolerance);
    const Eigen::Vector3d source =
      mrnav::ToLPS(this->SourcePoint, this->InputIsRAS) * this->UnitScale / kMillimetresPerMetre;
    inlet = NearestEnd(network, source, this->SourceTolerance);
    mrnav::NetworkFlowOptions options;
    options.rule = rule;
    options.viscosity_Pa_s = this->BloodViscosity / kMillipascalsPerPascal;
    options.outletResistance_Pa_s_per_m3 = OutletResistanceOf(network,
                                                              this->OutletResistances,
                                                              this->InputIsRAS,
                                                              this->UnitScale,
                                                              inlet,
                                                              this->MergeTolerance * 10.0);
    flow = mrnav::splitNetworkFlow(
      network.graph, inlet, this->InletFlowRate / kMillilitresPerCubicMetre, options);
  } catch (const std::exception& error) {
    return mrnav::ReportFailure(this, this->LastErrorMessage, error.what());
  }

  // Every branch away from the inlet, numbered from it outwards.
  std::vector<int> arriving;
  const std::vector<double> distance = network.graph.distancesFrom(inlet, &arriving);
  const std::size_t count = network.graph.branches.size();
  for (std::size_t b = 0; b < count; ++b) {
    mrnav::VesselBranch& branch = network.graph.branches[b];
    if (distance[static_cast<std::size_t>(branch.from)] >
        distance[static_cast<std::size_t>(branch.to)]) {
      std::swap(branch.from, branch.to);
      std::reverse(network.branchPoints[b].begin(), network.branchPoints[b].end());
      std::reverse(network.branchRadii[b].begin(), network.branchRadii[b].end());
      flow.branchFlow_m3_per_s[b] = -flow.branchFlow_m3_per_s[b];
    }
  }
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& x = network.graph.branches[static_cast<std::size_t>(a)];
    const auto& y = network.graph.branches[static_cast<std::size_t>(b)];
    return std::make_pair(distance[static_cast<std::size_t>(x.from)],
                          distance[static_cast<std::size_t>(x.to)]) <
           std::make_pair(distance[static_cast<std::size_t>(y.from)],
                          distance[static_cast<std::size_t>(y.to)]);
  });
  std::vector<int> idOf(count);
  for (std::size_t k = 0; k < count; ++k)
    idOf[static_cast<std::size_t>(order[k])] = static_cast<int>(k);

  vtkNew<vtkPoints> out;
  out->SetDataTypeToDouble();
  auto radiusOut = NamedDoubleArray("MaximumInscribedSphereRadius");
  auto abscissa = NamedDoubleArray("Abscissas");
  auto pointBranch = NamedIntArray("BranchId");
  const int nodes = network.graph.nodes;
  // The junctions and ends first, one point each.
  std::vector<double> nodeRadius(static_cast<std::size_t>(nodes), 0.0);
  std::vector<int> nodeBranch(static_cast<std::size_t>(nodes), -1);
  for (std::size_t b = 0; b < count; ++b) {
    const mrnav::VesselBranch& branch = network.graph.branches[b];
    nodeRadius[static_cast<std::size_t>(branch.from)] = network.branchRadii[b].front();
    if (nodeRadius[static_cast<std::size_t>(branch.to)] == 0.0 ||
        arriving[static_cast<std::size_t>(branch.to)] == static_cast<int>(b))
      nodeRadius[static_cast<std::size_t>(branch.to)] = network.branchRadii[b].back();
    if (branch.from == inlet)
      nodeBranch[static_cast<std::size_t>(inlet)] = idOf[b];
  }
  for (int n = 0; n < nodes; ++n) {
    const Eigen::Vector3d p =
      network.nodePositions[static_cast<std::size_t>(n)] * kMillimetresPerMetre;
    out->InsertNextPoint(flip * p.x(), flip * p.y(), p.z());
    radiusOut->InsertNextValue(nodeRadius[static_cast<std::size_t>(n)] * kMillimetresPerMetre);
    abscissa->InsertNextValue(distance[static_cast<std::size_t>(n)] * kMillimetresPerMetre);
    const int through = arriving[static_cast<std::size_t>(n)];
    pointBranch->InsertNextValue(through >= 0 ? idOf[static_cast<std::size_t>(through)]
                                              : nodeBranch[static_cast<std::size_t>(n)]);
  }
  vtkNew<vtkCellArray> lines;
  auto branchId = NamedIntArray("BranchId");
  auto parentId = NamedIntArray("ParentBranchId");
  auto length = NamedDoubleArray("Length");
  auto meanRadius = NamedDoubleArray("MeanRadius");
  auto flowRate = NamedDoubleArray("FlowRate");
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t b = static_cast<std::size_t>(order[k]);
    const mrnav::VesselBranch& branch = network.graph.branches[b];
    const std::vector<Eigen::Vector3d>& chain = network.branchPoints[b];
    std::vector<vtkIdType> cell{ branch.from };
    double along = distance[static_cast<std::size_t>(branch.from)];
    for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
      along += (chain[i] - chain[i - 1]).norm();
      const Eigen::Vector3d p = chain[i] * kMillimetresPerMetre;
      cell.push_back(out->InsertNextPoint(flip * p.x(), flip * p.y(), p.z()));
      radiusOut->InsertNextValue(network.branchRadii[b][i] * kMillimetresPerMetre);
      abscissa->InsertNextValue(along * kMillimetresPerMetre);
      pointBranch->InsertNextValue(static_cast<int>(k));
    }
    cell.push_back(branch.to);
    lines->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    branchId->InsertNextValue(static_cast<int>(k));
    const int parent = arriving[static_cast<std::size_t>(branch.from)];
    parentId->InsertNextValue(parent >= 0 ? idOf[static_cast<std::size_t>(parent)] : -1);
    length->InsertNextValue(branch.length_m * kMillimetresPerMetre);
    meanRadius->InsertNextValue(branch.radius_m * kMillimetresPerMetre);
    flowRate->InsertNextValue(flow.branchFlow_m3_per_s[b] * kMillilitresPerCubicMetre);
  }
  output->SetPoints(out);
  output->SetLines(lines);
  output->GetPointData()->AddArray(radiusOut);
  output->GetPointData()->AddArray(abscissa);
  output->GetPointData()->AddArray(pointBranch);
  for (vtkDataArray* array :
       std::initializer_list<vtkDataArray*>{ branchId, parentId, length, meanRadius, flowRate }) {
    output->GetCellData()->AddArray(array);
  }
  vtkFieldData* field = output->GetFieldData();
  mrnav::AddFieldString(
    field, "FlowSplit", mrnav::namedEntry(mrnav::kFlowSplitRuleNames, rule, "flow split").name);
  mrnav::AddFieldValue(field, "InletFlowRate", this->InletFlowRate);
  const Eigen::Vector3d at =
    network.nodePositions[static_cast<std::size_t>(inlet)] * kMillimetresPerMetre;
  const double inletPoint[3] = { flip * at.x(), flip * at.y(), at.z() };
  mrnav::AddFieldVector(field, "InletPoint", inletPoint);
  const std::vector<std::vector<int>> incidence = network.graph.incidence();
  int junctions = 0;
  for (const auto& branches : incidence)
    junctions += branches.size() > 2 ? 1 : 0;
  mrnav::AddFieldValue(field, "NumberOfJunctions", junctions);
  mrnav::AddFieldValue(field, "NumberOfEnds", static_cast<double>(network.graph.ends().size()));
  mrnav::AddFieldValue(field, "Loops", network.graph.loopsFrom(inlet));
  return 1;
}

void vtkMRNavVesselNetwork::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UnitScale: " << this->UnitScale << "\n";
  os << indent << "InputIsRAS: " << this->InputIsRAS << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "InletFlowRate: " << this->InletFlowRate << "\n";
  os << indent << "FlowSplit: " << this->FlowSplit << "\n";
  os << indent << "BloodViscosity: " << this->BloodViscosity << "\n";
  os << indent << "MinimumRadius: " << this->MinimumRadius << "\n";
}
