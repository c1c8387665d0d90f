#include "vtkMRNavVesselPhantom.h"
#include "MRNavPieces.h"

#include "VesselPhantom.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

vtkStandardNewMacro(vtkMRNavVesselPhantom);

namespace {
constexpr double kMetresPerMillimetre = 1e-3;
constexpr double kMillimetresPerMetre = 1e3;
}

vtkMRNavVesselPhantom::vtkMRNavVesselPhantom()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
  // The core's defaults, in millimetres and degrees.
  const mrnav::VesselPhantomParameters phantom;
  this->Shape = static_cast<int>(phantom.shape);
  for (int axis = 0; axis < 3; ++axis) {
    this->Dimensions[axis] = phantom.dimensions[axis];
    this->Spacing[axis] = phantom.spacing_m[axis] * kMillimetresPerMetre;
    this->Origin[axis] = phantom.origin_m[axis] * kMillimetresPerMetre;
    for (int column = 0; column < 3; ++column) {
      this->Direction[3 * axis + column] = phantom.direction(axis, column);
    }
  }
  this->Radius = phantom.radius_m * kMillimetresPerMetre;
  this->EndRadius = phantom.endRadius_m * kMillimetresPerMetre;
  this->HelixRadius = phantom.helixRadius_m * kMillimetresPerMetre;
  this->HelixPitch = phantom.helixPitch_m * kMillimetresPerMetre;
  this->BranchAngle = phantom.branchAngle_rad * (180.0 / M_PI);
  this->LumenIntensity = phantom.lumenIntensity;
  this->TissueIntensity = phantom.tissueIntensity;
  this->NoiseSigma = phantom.noiseSigma;
  this->BiasAmplitude = phantom.biasAmplitude;
  this->Seed = static_cast<int>(phantom.seed);
  this->CenterlineSpacing = phantom.centerlineSpacing_m * kMillimetresPerMetre;
  mrnav::appendEnumeration(this->EnumerationTable, "Shape", mrnav::kPhantomShapeNames);
}

void vtkMRNavVesselPhantom::SetDirection(double e00,
                                         double e01,
                                         double e02,
                                         double e10,
                                         double e11,
                                         double e12,
                                         double e20,
                                         double e21,
                                         double e22)
{
  const double elements[9] = { e00, e01, e02, e10, e11, e12, e20, e21, e22 };
  this->SetDirection(elements);
}

void vtkMRNavVesselPhantom::SetDirection(const double elements[9])
{
  if (std::equal(elements, elements + 9, this->Direction)) {
    return;
  }
  std::copy(elements, elements + 9, this->Direction);
  this->Modified();
}

int vtkMRNavVesselPhantom::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkMRNavVesselPhantom::RequestInformation(vtkInformation*,
                                              vtkInformationVector**,
                                              vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1,
                          0, this->Dimensions[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->Direction, 9);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

int vtkMRNavVesselPhantom::RequestData(vtkInformation*,
                                       vtkInformationVector**,
                                       vtkInformationVector* outputVector)
{
  if (mrnav::IsLaterPiece(outputVector)) {
    return 1; // rank 0 holds the whole result (MRNavPieces.h)
  }
  vtkImageData* image = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* centerline = vtkPolyData::GetData(outputVector, 1);

  mrnav::VesselPhantomParameters parameters;
  parameters.shape = static_cast<mrnav::PhantomShape>(this->Shape);
  for (int axis = 0; axis < 3; ++axis) {
    parameters.dimensions[axis] = this->Dimensions[axis];
    parameters.spacing_m[axis] = this->Spacing[axis] * kMetresPerMillimetre;
    parameters.origin_m[axis] = this->Origin[axis] * kMetresPerMillimetre;
    for (int column = 0; column < 3; ++column) {
      parameters.direction(axis, column) = this->Direction[3 * axis + column];
    }
  }
  parameters.radius_m = this->Radius * kMetresPerMillimetre;
  parameters.aneurysmRadius_m = 1.5 * parameters.radius_m;
  parameters.endRadius_m = this->EndRadius * kMetresPerMillimetre;
  parameters.helixRadius_m = this->HelixRadius * kMetresPerMillimetre;
  parameters.helixPitch_m = this->HelixPitch * kMetresPerMillimetre;
  parameters.branchAngle_rad = this->BranchAngle * M_PI / 180.0;
  parameters.lumenIntensity = this->LumenIntensity;
  parameters.tissueIntensity = this->TissueIntensity;
  parameters.noiseSigma = this->NoiseSigma;
  parameters.biasAmplitude = this->BiasAmplitude;
  parameters.seed = static_cast<std::uint64_t>(this->Seed);
  parameters.centerlineSpacing_m = this->CenterlineSpacing * kMetresPerMillimetre;

  mrnav::VesselPhantomResult phantom;
  try {
    phantom = mrnav::MakeVesselPhantom(parameters);
  } catch (const std::exception& error) {
    vtkErrorMacro(<< error.what());
    return 0;
  }

  image->SetExtent(
    0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0, this->Dimensions[2] - 1);
  image->SetSpacing(this->Spacing);
  image->SetOrigin(this->Origin);
  image->SetDirectionMatrix(this->Direction);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName(this->ScalarArrayName.c_str());
  scalars->SetNumberOfValues(static_cast<vtkIdType>(phantom.intensities.size()));
  std::memcpy(
    scalars->GetPointer(0), phantom.intensities.data(), phantom.intensities.size() * sizeof(float));
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName(this->RadiusArrayName.c_str());
  vtkNew<vtkDoubleArray> abscissa;
  abscissa->SetName(this->AbscissaArrayName.c_str());
  for (const mrnav::PhantomCenterlinePath& path : phantom.centerline) {
    lines->InsertNextCell(static_cast<vtkIdType>(path.points_m.size()));
    double s = 0.0;
    for (std::size_t n = 0; n < path.points_m.size(); ++n) {
      if (n > 0) {
        s += (path.points_m[n] - path.points_m[n - 1]).norm();
      }
      const Eigen::Vector3d p = path.points_m[n] / kMetresPerMillimetre;
      lines->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
      radius->InsertNextValue(path.radius_m[n] / kMetresPerMillimetre);
      abscissa->InsertNextValue(s / kMetresPerMillimetre);
    }
  }
  centerline->SetPoints(points);
  centerline->SetLines(lines);
  centerline->GetPointData()->AddArray(radius);
  centerline->GetPointData()->AddArray(abscissa);
  centerline->GetPointData()->SetActiveScalars(radius->GetName());
  return 1;
}

void vtkMRNavVesselPhantom::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Shape: " << mrnav::PhantomShapeName(static_cast<mrnav::PhantomShape>(this->Shape)) << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Spacing (mm): " << this->Spacing[0] << " " << this->Spacing[1] << " "
     << this->Spacing[2] << "\n";
  os << indent << "Radius (mm): " << this->Radius << "\n";
  os << indent << "NoiseSigma: " << this->NoiseSigma << "\n";
}
