#include "vtkMRNavCorridorTube.h"
#include "MRNavPieces.h"

#include "MRNavFailure.h"
#include "MRNavFieldData.h"

#include "Corridor.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkTubeFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMRNavCorridorTube);

namespace {
constexpr double kMetresPerMillimetre = 1e-3;
constexpr double kMillimetresPerMetre = 1e3;
// vtkTubeFilter needs a positive radius; a closed corridor is drawn this thin.
constexpr double kClosedDrawingRadius_mm = 1e-3;

/// One cell of the centerline as the core reads it, in metres: the arc
/// length (the abscissa array when there is one, else measured along the
/// points) and the lumen radius at each point.
void ReadCell(vtkPolyData* input,
              vtkIdList* ids,
              vtkDataArray* radius,
              vtkDataArray* abscissa,
              std::vector<double>& s,
              std::vector<double>& r)
{
  double arc = 0.0;
  double previous[3], here[3];
  for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
    const vtkIdType id = ids->GetId(n);
    input->GetPoint(id, here);
    if (n > 0) {
      arc += std::sqrt(vtkMath::Distance2BetweenPoints(previous, here));
    }
    std::copy(here, here + 3, previous);
    s.push_back((abscissa ? abscissa->GetTuple1(id) : arc) * kMetresPerMillimetre);
    r.push_back(radius->GetTuple1(id) * kMetresPerMillimetre);
  }
}

/// Output 0: a capped tube of the corridor's radius around the centerline
/// (a closed corridor drawn thin), coloured by the corridor radius.
void DrawTube(vtkPolyData* centerline,
              vtkDataArray* drawingRadius,
              int sides,
              const char* corridorRadiusName,
              vtkPolyData* tube)
{
  vtkNew<vtkPolyData> scaled;
  scaled->ShallowCopy(centerline);
  scaled->GetPointData()->SetScalars(drawingRadius);
  vtkNew<vtkTubeFilter> tuber;
  tuber->SetInputData(scaled);
  tuber->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
  tuber->SetNumberOfSides(sides);
  tuber->CappingOn();
  tuber->Update();
  tube->ShallowCopy(tuber->GetOutput());
  tube->GetPointData()->RemoveArray(drawingRadius->GetName());
  tube->GetPointData()->SetActiveScalars(corridorRadiusName);
}
} // namespace

vtkMRNavCorridorTube::vtkMRNavCorridorTube()
{
  this->SetNumberOfOutputPorts(3);
  const mrnav::CorridorParameters corridor;
  this->SphereRadius = corridor.sphereRadius_m * kMillimetresPerMetre;
  this->SafetyMargin = corridor.safetyMargin_m * kMillimetresPerMetre;
}

int vtkMRNavCorridorTube::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkMRNavCorridorTube::RequestData(vtkInformation*,
                                      vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector)
{
  if (mrnav::IsLaterPiece(outputVector)) {
    return 1; // rank 0 holds the whole result (MRNavPieces.h)
  }
  this->LastErrorMessage.clear();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* tube = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* centerline = vtkPolyData::GetData(outputVector, 1);
  vtkTable* closed = vtkTable::GetData(outputVector, 2);

  if (!input || input->GetNumberOfLines() == 0) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "the input has no polyline: a centerline is needed");
  }
  vtkDataArray* radius = input->GetPointData()->GetArray(this->RadiusArrayName.c_str());
  if (!radius) {
    return mrnav::ReportFailure(
      this,
      this->LastErrorMessage,
      "the centerline has no '" + this->RadiusArrayName +
        "' point array (the lumen radius in mm): run MRNav Vessel Centerline or name the array");
  }
  if (!(this->SphereRadius > 0.0) || !std::isfinite(this->SphereRadius) ||
      !(this->SafetyMargin >= 0.0) || !std::isfinite(this->SafetyMargin)) {
    return mrnav::ReportFailure(this,
                                this->LastErrorMessage,
                                "the sphere radius must be positive and the safety margin >= 0");
  }
  vtkDataArray* abscissaIn = input->GetPointData()->GetArray(this->AbscissaArrayName.c_str());

  const mrnav::CorridorParameters parameters{ this->SphereRadius * kMetresPerMillimetre,
                                              this->SafetyMargin * kMetresPerMillimetre };
  const vtkIdType count = input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> corridorRadius, clearance;
  corridorRadius->SetName(this->CorridorRadiusArrayName.c_str());
  clearance->SetName(this->ClearanceArrayName.c_str());
  vtkNew<vtkUnsignedCharArray> navigable;
  navigable->SetName(this->NavigableArrayName.c_str());
  vtkNew<vtkDoubleArray> drawingRadius;
  drawingRadius->SetName("TubeRadius");
  for (vtkDoubleArray* array : { corridorRadius.Get(), clearance.Get(), drawingRadius.Get() }) {
    array->SetNumberOfValues(count);
  }
  navigable->SetNumberOfValues(count);

  vtkNew<vtkDoubleArray> from, to, shortfall, line;
  from->SetName("FromAbscissa");
  to->SetName("ToAbscissa");
  shortfall->SetName("WorstShortfall");
  line->SetName("Path");

  vtkCellArray* lines = input->GetLines();
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  for (vtkIdType cell = 0; lines->GetNextCell(ids); ++cell) {
    std::vector<double> s, r;
    ReadCell(input, ids, radius, abscissaIn, s, r);
    mrnav::CorridorProfile profile;
    try {
      profile = mrnav::ComputeCorridor(s, r, parameters);
    } catch (const std::exception& error) {
      std::ostringstream text;
      text << "path " << cell << ": " << error.what();
      return mrnav::ReportFailure(this, this->LastErrorMessage, text.str());
    }
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      const vtkIdType id = ids->GetId(n);
      corridorRadius->SetValue(id, profile.corridorRadius_m[n] / kMetresPerMillimetre);
      clearance->SetValue(id, profile.clearance_m[n] / kMetresPerMillimetre);
      navigable->SetValue(id, profile.navigable[n] ? 1 : 0);
      drawingRadius->SetValue(
        id, std::max(kClosedDrawingRadius_mm, profile.corridorRadius_m[n] / kMetresPerMillimetre));
    }
    for (const mrnav::ClosedSegment& segment : profile.closedSegments) {
      from->InsertNextValue(segment.from_m / kMetresPerMillimetre);
      to->InsertNextValue(segment.to_m / kMetresPerMillimetre);
      shortfall->InsertNextValue(segment.worstShortfall_m / kMetresPerMillimetre);
      line->InsertNextValue(static_cast<double>(cell));
    }
  }

  centerline->ShallowCopy(input);
  centerline->GetPointData()->AddArray(corridorRadius);
  centerline->GetPointData()->AddArray(clearance);
  centerline->GetPointData()->AddArray(navigable);
  // What the corridor was made for, so that the simulator can refuse to
  // simulate a different sphere in it.
  mrnav::AddFieldValue(centerline->GetFieldData(), "CorridorSphereRadius", this->SphereRadius);
  mrnav::AddFieldValue(centerline->GetFieldData(), "CorridorSafetyMargin", this->SafetyMargin);

  DrawTube(
    centerline, drawingRadius, this->NumberOfSides, this->CorridorRadiusArrayName.c_str(), tube);

  closed->AddColumn(line);
  closed->AddColumn(from);
  closed->AddColumn(to);
  closed->AddColumn(shortfall);
  return 1;
}

void vtkMRNavCorridorTube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SphereRadius (mm): " << this->SphereRadius << "\n";
  os << indent << "SafetyMargin (mm): " << this->SafetyMargin << "\n";
  os << indent << "RadiusArrayName: " << this->RadiusArrayName << "\n";
}
