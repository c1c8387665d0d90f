#include "vtkMRNavCenterlinePath.h"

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

/// An arc length from the inlet, when the file has one (its order is all
/// that is used, so its unit does not matter).
vtkDataArray* InletHintArray(vtkPolyData* input)
{
  for (const char* name : { "Path", "Abscissas" }) {
    vtkDataArray* array = input->GetPointData()->GetArray(name);
    if (array && array->GetNumberOfComponents() == 1) {
      return array;
    }
  }
  return nullptr;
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

  // Patient LPS (x and y negated from RAS); the file's points also scaled
  // into mm. (Eigen::Vector3d, not an expression outliving its operand.)
  const double flip = this->InputIsRAS ? -1.0 : 1.0;
  const auto toLPS = [&](const double p[3]) -> Eigen::Vector3d {
    return Eigen::Vector3d(flip * p[0], flip * p[1], p[2]);
  };
  const auto toPatient = [&](const double p[3]) -> Eigen::Vector3d {
    return toLPS(p) * this->UnitScale;
  };
  // The lumen's area-equivalent radius (MRNav Vessel Centerline's), passed
  // on for the flow where the file has it.
  vtkDataArray* equivalent =
    input->GetPointData()->GetArray(this->EquivalentRadiusArrayName.c_str());
  std::vector<Eigen::Vector3d> points(input->GetNumberOfPoints());
  std::vector<double> radii(points.size()), hint;
  vtkDataArray* hintArray = InletHintArray(input);
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i) {
    double p[3];
    input->GetPoint(i, p);
    points[i] = toPatient(p);
    radii[i] = radius->GetTuple1(i) * this->UnitScale;
    if (hintArray) {
      hint.push_back(hintArray->GetTuple1(i));
    }
  }
  std::vector<std::vector<std::size_t>> cells;
  vtkNew<vtkIdList> ids;
  input->GetLines()->InitTraversal();
  while (input->GetLines()->GetNextCell(ids)) {
    std::vector<std::size_t> cell;
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      cell.push_back(static_cast<std::size_t>(ids->GetId(n)));
    }
    cells.push_back(cell);
  }

  mrnav::CenterlinePaths found;
  std::size_t chosen = 0;
  try {
    found = mrnav::findCenterlinePaths(points, cells, hint, radii, this->MergeTolerance);
    if (found.paths.empty()) {
      throw std::invalid_argument("the centerline's pieces do not connect to its inlet");
    }
    if (this->UseTargetPoint) {
      const Eigen::Vector3d target = toLPS(this->TargetPoint);
      chosen = mrnav::pathEndingNearest(points, found, target);
      CheckTargetNearEnd(
        points, radii, found, chosen, target, this->TargetTolerance, this->InputIsRAS);
    } else if (this->PathIndex >= 0) {
      if (static_cast<std::size_t>(this->PathIndex) >= found.paths.size()) {
        std::ostringstream text;
        text << "path " << this->PathIndex << " was asked for; the centerline has "
             << found.paths.size() << " (0 to " << found.paths.size() - 1 << ")";
        throw std::invalid_argument(text.str());
      }
      chosen = static_cast<std::size_t>(this->PathIndex);
    }
  } catch (const std::exception& error) {
    return mrnav::ReportFailure(this, this->LastErrorMessage, error.what());
  }

  const std::vector<std::size_t>& path = found.paths[chosen];
  std::vector<Eigen::Vector3d> path_m;
  std::vector<double> radius_m, equivalent_m;
  for (std::size_t id : path) {
    path_m.push_back(points[id] / kMillimetresPerMetre);
    radius_m.push_back(radii[id] / kMillimetresPerMetre);
    if (equivalent) {
      equivalent_m.push_back(std::max(equivalent->GetTuple1(static_cast<vtkIdType>(id)) *
                                        this->UnitScale / kMillimetresPerMetre,
                                      radius_m.back()));
    }
  }
  auto equivalentOut = NamedArray(this->EquivalentRadiusArrayName.c_str(), 1);
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  auto radiusOut = NamedArray(this->RadiusArrayName.c_str(), 1);
  auto abscissa = NamedArray(this->AbscissaArrayName.c_str(), 1);
  auto curvature = NamedArray(this->CurvatureArrayName.c_str(), 1);
  auto torsion = NamedArray(this->TorsionArrayName.c_str(), 1);
  auto tangent = NamedArray(this->FrenetTangentArrayName.c_str(), 3);
  auto normal = NamedArray(this->FrenetNormalArrayName.c_str(), 3);
  auto binormal = NamedArray(this->FrenetBinormalArrayName.c_str(), 3);
  double curvatureWidth_m = 0.0;
  try {
    mrnav::PathInterpolant interpolant(path_m, radius_m);
    if (equivalent) {
      interpolant.setFlowRadii(equivalent_m);
    }
    std::vector<double> knots;
    double chord = 0.0;
    for (std::size_t k = 0; k < path_m.size(); ++k) {
      chord += k > 0 ? (path_m[k] - path_m[k - 1]).norm() : 0.0;
      knots.push_back(interpolant.abscissaAtChordParameter(chord));
    }
    curvatureWidth_m = this->CurvatureWidth > 0.0 ? this->CurvatureWidth / kMillimetresPerMetre
                                                  : mrnav::defaultCurvatureWidth_m(interpolant);
    const std::vector<mrnav::CurveGeometrySample> geometry =
      mrnav::sampleCurveGeometry(mrnav::CurvatureFit(interpolant, curvatureWidth_m), knots);
    for (std::size_t k = 0; k < path_m.size(); ++k) {
      const Eigen::Vector3d p = path_m[k] * kMillimetresPerMetre;
      outPoints->InsertNextPoint(p.data());
      radiusOut->InsertNextValue(radius_m[k] * kMillimetresPerMetre);
      if (equivalent) {
        equivalentOut->InsertNextValue(equivalent_m[k] * kMillimetresPerMetre);
      }
      abscissa->InsertNextValue(knots[k] * kMillimetresPerMetre);
      curvature->InsertNextValue(geometry[k].curvature_per_m / kMillimetresPerMetre);
      torsion->InsertNextValue(geometry[k].torsion_per_m / kMillimetresPerMetre);
      tangent->InsertNextTuple(geometry[k].frame.tangent.data());
      normal->InsertNextTuple(geometry[k].frame.normal.data());
      binormal->InsertNextTuple(geometry[k].frame.binormal.data());
    }
  } catch (const std::exception& error) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "path " + std::to_string(chosen) + ": " + error.what());
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(path.size()));
  for (vtkIdType n = 0; n < static_cast<vtkIdType>(path.size()); ++n) {
    lines->InsertCellPoint(n);
  }
  output->SetPoints(outPoints);
  output->SetLines(lines);
  for (vtkDoubleArray* array : { radiusOut.Get(),
                                 abscissa.Get(),
                                 curvature.Get(),
                                 torsion.Get(),
                                 tangent.Get(),
                                 normal.Get(),
                                 binormal.Get() }) {
    output->GetPointData()->AddArray(array);
  }
  if (equivalent) {
    output->GetPointData()->AddArray(equivalentOut);
  }
  output->GetPointData()->SetActiveScalars(this->RadiusArrayName.c_str());

  vtkFieldData* field = output->GetFieldData();
  // The output's frame, recorded as MRNav Vessel Centerline records it.
  vtkNew<vtkIntArray> frame;
  frame->SetName("CoordinateSystemIsRAS");
  frame->InsertNextValue(0);
  field->AddArray(frame);
  mrnav::AddFieldString(field, "PathLayout", found.layout);
  mrnav::AddFieldValue(field, "NumberOfPaths", static_cast<double>(found.paths.size()));
  mrnav::AddFieldValue(field, "ChosenPath", static_cast<double>(chosen));
  auto ends = NamedArray(this->PathEndsArrayName.c_str(), 3);
  auto lengths = NamedArray(this->PathLengthsArrayName.c_str(), 1);
  for (const auto& p : found.paths) {
    ends->InsertNextTuple(points[p.back()].data());
    lengths->InsertNextValue(mrnav::pathLength(points, p));
  }
  field->AddArray(ends);
  field->AddArray(lengths);
  mrnav::AddFieldValue(field, "CurvatureWidth", curvatureWidth_m * kMillimetresPerMetre);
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
