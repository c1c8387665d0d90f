#include "vtkMRNavImageWriter.h"

#include "MRNavAtomicFile.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageFlip.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <unistd.h>

vtkStandardNewMacro(vtkMRNavImageWriter);

namespace {

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), ::tolower);
  return text;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  const std::string lower = Lower(text);
  return lower.size() >= suffix.size() &&
         lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const char* MetaElementType(int vtkType)
{
  switch (vtkType) {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return "MET_CHAR";
    case VTK_UNSIGNED_CHAR:
      return "MET_UCHAR";
    case VTK_SHORT:
      return "MET_SHORT";
    case VTK_UNSIGNED_SHORT:
      return "MET_USHORT";
    case VTK_INT:
      return "MET_INT";
    case VTK_UNSIGNED_INT:
      return "MET_UINT";
    case VTK_FLOAT:
      return "MET_FLOAT";
    case VTK_DOUBLE:
      return "MET_DOUBLE";
    default:
      return nullptr;
  }
}

} // namespace

vtkMRNavImageWriter::vtkMRNavImageWriter() = default;

int vtkMRNavImageWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkMRNavImageWriter::WriteData()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image || !image->GetPointData()->GetScalars()) {
    vtkErrorMacro(<< "nothing to write: the input image has no point scalars");
    this->SetErrorCode(1);
    return;
  }
  if (this->FileName.empty()) {
    vtkErrorMacro(<< "no file name set");
    this->SetErrorCode(1);
    return;
  }
  const bool metaImage = EndsWith(this->FileName, ".mha");
  const bool nifti = EndsWith(this->FileName, ".nii") || EndsWith(this->FileName, ".nii.gz");
  if (!metaImage && !nifti) {
    vtkErrorMacro(<< "'" << this->FileName
                  << "': unsupported extension (expected .mha, .nii or .nii.gz)");
    this->SetErrorCode(1);
    return;
  }
  const std::string partial = mrnav::TemporaryPath(this->FileName);
  const bool written =
    metaImage ? this->WriteMetaImage(image, partial) : this->WriteNIFTI(image, partial);
  if (!written || std::rename(partial.c_str(), this->FileName.c_str()) != 0) {
    std::remove(partial.c_str());
    vtkErrorMacro(<< "could not write '" << this->FileName << "'");
    this->SetErrorCode(1);
  }
}

bool vtkMRNavImageWriter::WriteMetaImage(vtkImageData* image, const std::string& path)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const char* elementType = MetaElementType(scalars->GetDataType());
  if (!elementType) {
    vtkErrorMacro(<< "MetaImage cannot store scalars of type " << scalars->GetDataTypeAsString());
    return false;
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  vtkMatrix3x3* direction = image->GetDirectionMatrix();

  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) {
    return false;
  }
  file << std::setprecision(17);
  file << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
       << "CompressedData = False\n";
  file << "TransformMatrix =";
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row) {
      file << ' ' << direction->GetElement(row, column);
    }
  }
  file << "\nOffset = " << origin[0] << ' ' << origin[1] << ' ' << origin[2] << "\n";
  file << "CenterOfRotation = 0 0 0\nAnatomicalOrientation = ???\n";
  file << "ElementSpacing = " << spacing[0] << ' ' << spacing[1] << ' ' << spacing[2] << "\n";
  file << "DimSize = " << dimensions[0] << ' ' << dimensions[1] << ' ' << dimensions[2] << "\n";
  if (scalars->GetNumberOfComponents() > 1) {
    file << "ElementNumberOfChannels = " << scalars->GetNumberOfComponents() << "\n";
  }
  file << "ElementType = " << elementType << "\nElementDataFile = LOCAL\n";
  const std::size_t bytes = static_cast<std::size_t>(scalars->GetNumberOfValues()) *
                            static_cast<std::size_t>(scalars->GetDataTypeSize());
  file.write(static_cast<const char*>(scalars->GetVoidPointer(0)),
             static_cast<std::streamsize>(bytes));
  return static_cast<bool>(file.flush());
}

bool vtkMRNavImageWriter::WriteNIFTI(vtkImageData* image, const std::string& path)
{
  // NIfTI's qform must be right-handed; a left-handed direction is stored by
  // reversing the slice order, which describes the same voxels in space.
  vtkNew<vtkImageData> local;
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  double axes[3][3];
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      axes[column][row] = direction->GetElement(row, column);
    }
  }
  double origin[3];
  image->GetOrigin(origin);
  if (direction->Determinant() < 0.0) {
    vtkNew<vtkImageFlip> flip;
    flip->SetInputData(image);
    flip->SetFilteredAxis(2);
    flip->Update();
    local->ShallowCopy(flip->GetOutput());
    int extent[6];
    image->GetExtent(extent);
    const double far = image->GetSpacing()[2] * (extent[5] - extent[4]);
    for (int row = 0; row < 3; ++row) {
      origin[row] += far * axes[2][row];
      axes[2][row] = -axes[2][row];
    }
  } else {
    local->ShallowCopy(image);
  }
  local->SetOrigin(0.0, 0.0, 0.0);
  local->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);

  vtkNew<vtkMatrix4x4> toRAS;
  const double flipLPS[3] = { -1.0, -1.0, 1.0 };
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      toRAS->SetElement(row, column, flipLPS[row] * axes[column][row]);
    }
    toRAS->SetElement(row, 3, flipLPS[row] * origin[row]);
  }
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(local);
  writer->SetFileName(path.c_str());
  writer->SetQFormMatrix(toRAS);
  writer->SetSFormMatrix(toRAS);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

void vtkMRNavImageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
