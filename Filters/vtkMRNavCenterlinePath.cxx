#include "vtkMRNavCenterlinePath.h"

#include "MRNavCenterlineFile.h"
#include "MRNavFailure.h"
#include "MRNavFieldData.h"
#include "MRNavPieces.h"

#include "CenterlineNetwork.h"
#include "CurvatureFit.h"
#include "CurveGeometry.h"
#include "PathInterpolant.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMRNavCenterlinePath);

namespace {

constexpr double kMillimetresPerMetre = 1e3;

vtkSmartPointer<vtkDoubleArray> NamedArray(const char* name, int components)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  return array;
}

std::string PointText(const Eigen::Vector3d& p)
{
  char text[96];
  std::snprintf(text, sizeof text, "%.1f,%.1f,%.1f", p.x(), p.y(), p.z());
  return text;
}

std::string MillimetreText(double mm)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", mm);
  return text;
}

/// Throws when `target` (LPS mm) lies farther than `tolerance` lumen radii
/// from the end of path `nearest`, the path ending nearest it.
void CheckTargetNearEnd(const std::vector<Eigen::Vector3d>& points,
                        const std::vector<double>& radii,
                        const mrnav::CenterlinePaths& found,
                        std::size_t nearest,
                        const Eigen::Vector3d& target,
                        double tolerance,
                        bool inputIsRAS)
{
  if (!(tolerance > 0.0)) {
    return;
  }
  const std::size_t end = found.paths[nearest].back();
  const double distance = (points[end] - target).norm();
  const double allowed = tolerance * radii[end];
  if (distance <= allowed) {
    return;
  }
  // In the frame and unit the target was given in (mm after UnitScale).
  const double flip = inputIsRAS ? -1.0 : 1.0;
  const Eigen::Vector3d given(flip * points[end].x(), flip * points[end].y(), points[end].z());
  char radiiText[32];
  std::snprintf(radiiText, sizeof radiiText, "%g", tolerance);
  throw std::invalid_argument(
    "the target " + PointText(target.cwiseProduct(Eigen::Vector3d(flip, flip, 1.0))) + " is " +
    MillimetreText(distance) + " from the nearest path end (path " + std::to_string(nearest) +
    ", ending at " + PointText(given) + ", lumen radius " + MillimetreText(radii[end]) +
    " there); a target must lie within " + radiiText + " lumen radii (" + MillimetreText(allowed) +
    ") of a path's end (" + (inputIsRAS ? "RAS" : "LPS") +
    " mm): check its frame and unit, or choose the path by number");
}

/// The path to follow: the one ending nearest the target point, else the
/// one numbered, else the first. Throws std::invalid_argument for a target
/// far from every end or a number the file does not have.
std::size_t ChoosePath(vtkMRNavCenterlinePath* filter,
                       const mrnav::CenterlineFile& file,
                       const mrnav::CenterlinePaths& found)
{
  if (filter->GetUseTargetPoint()) {
    const Eigen::Vector3d target = mrnav::ToLPS(filter->GetTargetPoint(), filter->GetInputIsRAS());
    const std::size_t nearest = mrnav::pathEndingNearest(file.points, found, target);
    CheckTargetNearEnd(file.points,
                       file.radii,
                       found,
                       nearest,
                       target,
                       filter->GetTargetTolerance(),
                       filter->GetInputIsRAS());
    return nearest;
  }
  const int index = filter->GetPathIndex();
  if (index < 0) {
    return 0;
  }
  if (static_cast<std::size_t>(index) >= found.paths.size()) {
    std::ostringstream text;
    text << "path " << index << " was asked for; the centerline has " << found.paths.size()
         << " (0 to " << found.paths.size() - 1 << ")";
    throw std::invalid_argument(text.str());
  }
  return static_cast<std::size_t>(index);
}

/// One path in metres with its geometry at its own points: arc length,
/// and curvature, torsion and frame from the smooth fit.
struct PathGeometry
{
  std::vector<Eigen::Vector3d> path_m;
  std::vector<double> radius_m;
  /// The input's equivalent radius, never below the lumen radius.
  bool hasEquivalent = false;
  std::vector<double> equivalent_m;
  /// The input's FlowShare (a route through a vessel network), passed on.
  std::vector<double> flowShare;
  std::vector<double> knots_m;
  std::vector<mrnav::CurveGeometrySample> geometry;
  double curvatureWidth_m = 0.0;
};

/// Throws std::exception when the path has no geometry (too few points,
/// or repeated ones).
PathGeometry ComputeGeometry(const mrnav::CenterlineFile& file,
                             const std::vector<std::size_t>& path,
                             vtkDataArray* equivalent,
                             vtkDataArray* flowShare,
                             double unitScale,
                             double curvatureWidth_mm)
{
  PathGeometry result;
  result.hasEquivalent = equivalent != nullptr;
  for (std::size_t id : path) {
    result.path_m.push_back(file.points[id] / kMillimetresPerMetre);
    result.radius_m.push_back(file.radii[id] / kMillimetresPerMetre);
    if (equivalent) {
      result.equivalent_m.push_back(std::max(equivalent->GetTuple1(static_cast<vtkIdType>(id)) *
                                               unitScale / kMillimetresPerMetre,
                                             result.radius_m.back()));
    }
    if (flowShare) {
      result.flowShare.push_back(flowShare->GetTuple1(static_cast<vtkIdType>(id)));
    }
  }
  mrnav::PathInterpolant interpolant(result.path_m, result.radius_m);
  if (equivalent) {
    interpolant.setFlowRadii(result.equivalent_m);
  }
  double chord = 0.0;
  for (std::size_t k = 0; k < result.path_m.size(); ++k) {
    chord += k > 0 ? (result.path_m[k] - result.path_m[k - 1]).norm() : 0.0;
    result.knots_m.push_back(interpolant.abscissaAtChordParameter(chord));
  }
  result.curvatureWidth_m = curvatureWidth_mm > 0.0 ? curvatureWidth_mm / kMillimetresPerMetre
                                                    : mrnav::defaultCurvatureWidth_m(interpolant);
  result.geometry = mrnav::sampleCurveGeometry(
    mrnav::CurvatureFit(interpolant, result.curvatureWidth_m), result.knots_m);
  return result;
}

/// The output's points, line and point data, in LPS mm.
void WritePath(vtkMRNavCenterlinePath* filter, const PathGeometry& path, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto radius = NamedArray(filter->GetRadiusArrayName(), 1);
  auto equivalent = NamedArray(filter->GetEquivalentRadiusArrayName(), 1);
  auto abscissa = NamedArray(filter->GetAbscissaArrayName(), 1);
  auto curvature = NamedArray(filter->GetCurvatureArrayName(), 1);
  auto torsion = NamedArray(filter->GetTorsionArrayName(), 1);
  auto tangent = NamedArray(filter->GetFrenetTangentArrayName(), 3);
  auto normal = NamedArray(filter->GetFrenetNormalArrayName(), 3);
  auto binormal = NamedArray(filter->GetFrenetBinormalArrayName(), 3);
  for (std::size_t k = 0; k < path.path_m.size(); ++k) {
    const Eigen::Vector3d p = path.path_m[k] * kMillimetresPerMetre;
    points->InsertNextPoint(p.data());
    radius->InsertNextValue(path.radius_m[k] * kMillimetresPerMetre);
    if (path.hasEquivalent) {
      equivalent->InsertNextValue(path.equivalent_m[k] * kMillimetresPerMetre);
    }
    abscissa->InsertNextValue(path.knots_m[k] * kMillimetresPerMetre);
    curvature->InsertNextValue(path.geometry[k].curvature_per_m / kMillimetresPerMetre);
    torsion->InsertNextValue(path.geometry[k].torsion_per_m / kMillimetresPerMetre);
    tangent->InsertNextTuple(path.geometry[k].frame.tangent.data());
    normal->InsertNextTuple(path.geometry[k].frame.normal.data());
    binormal->InsertNextTuple(path.geometry[k].frame.binormal.data());
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(path.path_m.size()));
  for (vtkIdType n = 0; n < static_cast<vtkIdType>(path.path_m.size()); ++n) {
    lines->InsertCellPoint(n);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  for (vtkDoubleArray* array : { radius.Get(),
                                 abscissa.Get(),
                                 curvature.Get(),
                                 torsion.Get(),
                                 tangent.Get(),
                                 normal.Get(),
                                 binormal.Get() }) {
    output->GetPointData()->AddArray(array);
  }
  if (path.hasEquivalent) {
    output->GetPointData()->AddArray(equivalent);
  }
  if (!path.flowShare.empty()) {
    auto share = NamedArray(mrnav::kFlowShareArrayName, 1);
    for (double value : path.flowShare)
      share->InsertNextValue(value);
    output->GetPointData()->AddArray(share);
  }
  output->GetPointData()->SetActiveScalars(filter->GetRadiusArrayName());
}

/// The output's field data: its frame (recorded as MRNav Vessel Centerline
/// records it), the file's layout, every path's end and length so that a
/// user can see the others, and the curvature width used.
void WritePathsReport(vtkMRNavCenterlinePath* filter,
                      const mrnav::CenterlineFile& file,
                      const mrnav::CenterlinePaths& found,
                      std::size_t chosen,
                      double curvatureWidth_m,
                      vtkFieldData* field)
{
  vtkNew<vtkIntArray> frame;
  frame->SetName("CoordinateSystemIsRAS");
  frame->InsertNextValue(0);
  field->AddArray(frame);
  mrnav::AddFieldString(field, "PathLayout", found.layout);
  mrnav::AddFieldValue(field, "NumberOfPaths", static_cast<double>(found.paths.size()));
  mrnav::AddFieldValue(field, "ChosenPath", static_cast<double>(chosen));
  auto ends = NamedArray(filter->GetPathEndsArrayName(), 3);
  auto lengths = NamedArray(filter->GetPathLengthsArrayName(), 1);
  for (const auto& p : found.paths) {
    ends->InsertNextTuple(file.points[p.back()].data());
    lengths->InsertNextValue(mrnav::pathLength(file.points, p));
  }
  field->AddArray(ends);
  field->AddArray(lengths);
  mrnav::AddFieldValue(field, "CurvatureWidth", curvatureWidth_m * kMillimetresPerMetre);
}

} // namespace

int vtkMRNavCenterlinePath::RequestData(vtkInformation*,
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
  if (!(this->UnitScale > 0.0) || !std::isfinite(this->UnitScale)) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "the unit scale must be a positive number");
  }
  if (!(this->CurvatureWidth >= 0.0) || !std::isfinite(this->CurvatureWidth)) {
    return mrnav::ReportFailure(this,
                                this->LastErrorMessage,
                                "the curvature width must be 0 (automatic) or a positive number "
                                "of mm");
  }
  vtkDataArray* radius = input->GetPointData()->GetArray(this->RadiusArrayName.c_str());
  if (!radius) {
    return mrnav::ReportFailure(this,
                                this->LastErrorMessage,
                                "the centerline has no '" + this->RadiusArrayName +
                                  "' point array (the lumen radius)");
  }

  // Input: the file in patient LPS mm, and the lumen's area-equivalent
  // radius (MRNav Vessel Centerline's), passed on for the flow where the
  // file has it.
  mrnav::CenterlineFile file =
    mrnav::ReadCenterlineFile(input, radius, this->UnitScale, this->InputIsRAS);
  vtkDataArray* equivalent =
    input->GetPointData()->GetArray(this->EquivalentRadiusArrayName.c_str());
  vtkDataArray* flowShare = input->GetPointData()->GetArray(mrnav::kFlowShareArrayName);

  // The file's paths (CenterlineNetwork.h), and the one to follow.
  mrnav::CenterlinePaths found;
  std::size_t chosen = 0;
  try {
    // VMTK's branch extraction: its tracts are the centerlines cut apart.
    mrnav::JoinBranchExtractorTracts(input, file);
    found = mrnav::findCenterlinePaths(
      file.points, file.cells, file.hint, file.radii, this->MergeTolerance);
    if (found.paths.empty()) {
      throw std::invalid_argument("the centerline's pieces do not connect to its inlet");
    }
    chosen = ChoosePath(this, file, found);
  } catch (const std::exception& error) {
    return mrnav::ReportFailure(this, this->LastErrorMessage, error.what());
  }
  PathGeometry path;
  try {
    path = ComputeGeometry(
      file, found.paths[chosen], equivalent, flowShare, this->UnitScale, this->CurvatureWidth);
  } catch (const std::exception& error) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "path " + std::to_string(chosen) + ": " + error.what());
  }

  WritePath(this, path, output);
  WritePathsReport(this, file, found, chosen, path.curvatureWidth_m, output->GetFieldData());
  return 1;
}

void vtkMRNavCenterlinePath::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UnitScale: " << this->UnitScale << "\n";
  os << indent << "InputIsRAS: " << this->InputIsRAS << "\n";
  os << indent << "PathIndex: " << this->PathIndex << "\n";
  os << indent << "UseTargetPoint: " << this->UseTargetPoint << "\n";
  os << indent << "TargetTolerance: " << this->TargetTolerance << "\n";
  os << indent << "CurvatureWidth: " << this->CurvatureWidth << "\n";
}
