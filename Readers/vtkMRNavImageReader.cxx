#include "vtkMRNavImageReader.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkMRNavImageReader);

namespace {

bool EndsWith(std::string text, const std::string& suffix)
{
  std::transform(text.begin(), text.end(), text.begin(), ::tolower);
  return text.size() >= suffix.size() &&
    text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsMetaImage(const std::string& name)
{
  return EndsWith(name, ".mha") || EndsWith(name, ".mhd");
}

bool IsNIFTI(const std::string& name)
{
  return EndsWith(name, ".nii") || EndsWith(name, ".nii.gz");
}

std::string Trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r");
  const auto last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

} // namespace

vtkMRNavImageReader::vtkMRNavImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMRNavImageReader::~vtkMRNavImageReader() = default;

int vtkMRNavImageReader::CanReadFile(const char* fileName)
{
  return fileName && (IsMetaImage(fileName) || IsNIFTI(fileName)) ? 1 : 0;
}

bool vtkMRNavImageReader::ReadMetaImageGeometry(const std::string& fileName)
{
  // The header is "Key = values" lines up to ElementDataFile; ITK writes the
  // direction cosines of index axis i as the i-th triple of TransformMatrix.
  std::ifstream header(fileName, std::ios::binary);
  if (!header) {
    vtkErrorMacro(<< "cannot open '" << fileName << "'");
    return false;
  }
  std::string line;
  while (std::getline(header, line)) {
    const auto equals = line.find('=');
    if (equals == std::string::npos) {
      continue;
    }
    const std::string key = Trim(line.substr(0, equals));
    std::istringstream values(line.substr(equals + 1));
    if (key == "TransformMatrix" || key == "Rotation" || key == "Orientation") {
      double m[9];
      for (double& v : m) {
        if (!(values >> v)) {
          vtkErrorMacro(<< "'" << fileName << "': " << key << " needs 9 numbers");
          return false;
        }
      }
      for (int column = 0; column < 3; ++column) {
        for (int row = 0; row < 3; ++row) {
          this->FileDirection[3 * row + column] = m[3 * column + row];
        }
      }
    } else if (key == "Offset" || key == "Position" || key == "Origin") {
      for (double& v : this->FileOrigin) {
        values >> v;
      }
    } else if (key == "ElementDataFile") {
      break;
    }
  }
  return true;
}

bool vtkMRNavImageReader::ReadNIFTIGeometry()
{
  // VTK's NIfTI matrices map VTK data coordinates (origin + spacing * index)
  // to RAS; patient LPS negates the first two axes.
  auto* nifti = vtkNIFTIImageReader::SafeDownCast(this->Delegate);
  vtkMatrix4x4* toRAS = nifti->GetSFormMatrix() ? nifti->GetSFormMatrix() : nifti->GetQFormMatrix();
  if (!toRAS) {
    return true;
  }
  const double flip[3] = { -1.0, -1.0, 1.0 };
  double dataOrigin[3];
  nifti->GetDataOrigin(dataOrigin);
  for (int column = 0; column < 3; ++column) {
    double axis[3];
    for (int row = 0; row < 3; ++row) {
      axis[row] = flip[row] * toRAS->GetElement(row, column);
    }
    vtkMath::Normalize(axis);
    for (int row = 0; row < 3; ++row) {
      this->FileDirection[3 * row + column] = axis[row];
    }
  }
  for (int row = 0; row < 3; ++row) {
    double value = toRAS->GetElement(row, 3);
    for (int column = 0; column < 3; ++column) {
      value += toRAS->GetElement(row, column) * dataOrigin[column];
    }
    this->FileOrigin[row] = flip[row] * value;
  }
  return true;
}

int vtkMRNavImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  std::fill(this->FileOrigin, this->FileOrigin + 3, 0.0);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::copy(identity, identity + 9, this->FileDirection);
  if (this->FileName.empty()) {
    vtkErrorMacro(<< "no file name set");
    return 0;
  }
  if (!std::ifstream(this->FileName)) {
    vtkErrorMacro(<< "cannot open '" << this->FileName << "': no such file or not readable");
    return 0;
  }
  if (IsMetaImage(this->FileName)) {
    if (!vtkMetaImageReader::SafeDownCast(this->Delegate)) {
      this->Delegate = vtkSmartPointer<vtkMetaImageReader>::New();
    }
  } else if (IsNIFTI(this->FileName)) {
    if (!vtkNIFTIImageReader::SafeDownCast(this->Delegate)) {
      this->Delegate = vtkSmartPointer<vtkNIFTIImageReader>::New();
    }
  } else {
    vtkErrorMacro(<< "'" << this->FileName
                  << "': unknown image format (expected .mha, .mhd, .nii or .nii.gz)");
    return 0;
  }
  this->Delegate->SetFileName(this->FileName.c_str());
  this->Delegate->UpdateInformation();
  if (this->Delegate->GetErrorCode() != 0) {
    vtkErrorMacro(<< "'" << this->FileName << "' could not be read as an image");
    return 0;
  }
  const bool geometryRead = IsMetaImage(this->FileName)
    ? this->ReadMetaImageGeometry(this->FileName)
    : this->ReadNIFTIGeometry();
  if (!geometryRead) {
    return 0;
  }

  vtkInformation* delegateInfo = this->Delegate->GetOutputInformation(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->CopyEntry(delegateInfo, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  outInfo->CopyEntry(delegateInfo, vtkDataObject::SPACING());
  outInfo->CopyEntry(delegateInfo, vtkDataObject::POINT_DATA_VECTOR(), 1);
  outInfo->Set(vtkDataObject::ORIGIN(), this->FileOrigin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->FileDirection, 9);
  return 1;
}

int vtkMRNavImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!this->Delegate) {
    return 0;
  }
  this->Delegate->Update();
  if (this->Delegate->GetErrorCode() != 0) {
    vtkErrorMacro(<< "'" << this->FileName << "': reading the voxels failed");
    return 0;
  }
  output->ShallowCopy(this->Delegate->GetOutput());
  output->SetOrigin(this->FileOrigin);
  output->SetDirectionMatrix(this->FileDirection);
  return 1;
}

void vtkMRNavImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
