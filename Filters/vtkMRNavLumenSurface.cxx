#include "vtkMRNavLumenSurface.h"
#include "MRNavPieces.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMRNavLumenSurface);

int vtkMRNavLumenSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMRNavLumenSurface::RequestData(vtkInformation*,
                                      vtkInformationVector** inputVector,
                                      vtkInformationVector* outputVector)
{
  if (mrnav::IsLaterPiece(outputVector)) {
    return 1; // rank 0 holds the whole result (MRNavPieces.h)
  }
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars) {
    vtkErrorMacro(<< "the input image has no point scalars");
    return 0;
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  if (dimensions[0] < 2 || dimensions[1] < 2 || dimensions[2] < 2) {
    vtkErrorMacro(<< "the lumen surface needs a 3D image, got " << dimensions[0] << " x "
                  << dimensions[1] << " x " << dimensions[2] << " voxels");
    return 0;
  }
  double range[2];
  scalars->GetRange(range, 0);
  if (!(range[1] > range[0])) {
    vtkErrorMacro(<< "the input image is constant (" << range[0] << "): no lumen to extract");
    return 0;
  }
  this->IsovalueUsed = this->UseIsovalue ? this->Isovalue : 0.5 * (range[0] + range[1]);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, this->IsovalueUsed);
  contour->ComputeNormalsOn();
  contour->ComputeScalarsOff();
  contour->Update();
  output->ShallowCopy(contour->GetOutput());

  vtkNew<vtkDoubleArray> isovalue;
  isovalue->SetName("Isovalue");
  isovalue->InsertNextValue(this->IsovalueUsed);
  output->GetFieldData()->AddArray(isovalue);
  return 1;
}

void vtkMRNavLumenSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseIsovalue: " << this->UseIsovalue << "\n";
  os << indent << "Isovalue: " << this->Isovalue << "\n";
}
