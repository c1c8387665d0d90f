#include "vtkMRNavImageReader.h"

#include "vtkDICOMImageReader.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "DICOMCallback.h"
#include "DICOMParser.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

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

bool IsFolder(const std::string& name)
{
  std::error_code error;
  return std::filesystem::is_directory(name, error);
}

// DICOM Part 10 files carry "DICM" after a 128-byte preamble; VTK's parser
// also accepts it at the very start and reads nothing else, so this is the
// test for "a DICOM file" that matches what VTK can decode.
bool HasDICOMMagic(const std::string& name)
{
  std::ifstream file(name, std::ios::binary);
  char head[132] = {};
  file.read(head, sizeof(head));
  const std::streamsize count = file.gcount();
  return (count >= 4 && std::memcmp(head, "DICM", 4) == 0) ||
         (count >= 132 && std::memcmp(head + 128, "DICM", 4) == 0);
}

// The regular files of a folder with the DICOM magic, by name (the order is
// only for reproducible messages: slices are sorted by position later).
std::vector<std::string> DICOMFilesIn(const std::string& folder, std::string& problem)
{
  std::vector<std::string> files;
  std::error_code error;
  std::filesystem::directory_iterator entry(folder, error), end;
  if (error) {
    problem = error.message();
    return files;
  }
  for (; entry != end; entry.increment(error)) {
    if (error) {
      problem = error.message();
      break;
    }
    std::error_code typeError;
    if (entry->is_regular_file(typeError) && HasDICOMMagic(entry->path().string())) {
      files.push_back(entry->path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Collects the text of the tags the geometry needs while VTK's DICOM parser
// walks a header. vtkDICOMImageReader keeps only float copies of them, reads
// PixelSpacing into (x, y) in the wrong order for non-square pixels, and
// cannot tell a missing ImagePositionPatient from a stale one.
class TagText : public DICOMCallback
{
public:
  void Execute(DICOMParser*,
               doublebyte group,
               doublebyte element,
               DICOMParser::VRTypes,
               unsigned char* value,
               quadbyte length) override
  {
    std::string text;
    if (value && length > 0) {
      text.assign(reinterpret_cast<const char*>(value), static_cast<std::size_t>(length));
    }
    // Values are padded to an even length with a space or a NUL.
    const auto last = text.find_last_not_of(std::string(" \t\r\n\0", 5));
    text.erase(last == std::string::npos ? 0 : last + 1);
    this->Values[{ group, element }] = text;
  }

  const std::string* Find(doublebyte group, doublebyte element) const
  {
    const auto found = this->Values.find({ group, element });
    return found == this->Values.end() ? nullptr : &found->second;
  }

private:
  std::map<std::pair<doublebyte, doublebyte>, std::string> Values;
};

// A DICOM decimal string with `count` backslash-separated numbers.
bool ParseNumbers(const std::string* text, int count, double* numbers)
{
  if (!text) {
    return false;
  }
  std::istringstream values(*text);
  std::string item;
  int n = 0;
  while (n < count && std::getline(values, item, '\\')) {
    item = Trim(item);
    char* end = nullptr;
    numbers[n] = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(numbers[n])) {
      return false;
    }
    ++n;
  }
  return n == count;
}

// What one slice's header says about its geometry and pixels.
struct DICOMSlice
{
  std::string FileName;
  int Columns = 0;
  int Rows = 0;
  int ScalarType = 0;
  int Components = 1;
  bool HasPosition = false;
  bool HasOrientation = false;
  bool HasPixelSpacing = false;
  double Position[3] = { 0, 0, 0 };
  double Orientation[6] = { 1, 0, 0, 0, 1, 0 };
  // DICOM order: the distance between rows, then between columns (mm).
  double PixelSpacing[2] = { 1, 1 };
  double SliceThickness = 0;
  double Along = 0; // dot(Position, slice normal)
};

// Reads a header with VTK's DICOM support: vtkDICOMImageReader for the
// image size and the pixel type it will decode to, VTK's DICOMParser for the
// geometry tags. False with an empty problem: the file holds no image (a
// DICOMDIR, a report) and is skipped; with a problem: it cannot be read.
bool ReadSliceHeader(const std::string& fileName, DICOMSlice& slice, std::string& problem)
{
  TagText tags;
  DICOMParser parser;
  if (!parser.OpenFile(fileName)) {
    problem = "cannot open '" + fileName + "'";
    return false;
  }
  const std::pair<doublebyte, doublebyte> wanted[] = { { 0x0002, 0x0010 },
                                                       { 0x0020, 0x0032 },
                                                       { 0x0020, 0x0037 },
                                                       { 0x0028, 0x0030 },
                                                       { 0x0018, 0x0050 } };
  for (const auto& tag : wanted) {
    parser.AddDICOMTagCallback(
      tag.first, tag.second, tag.first == 0x0002 ? DICOMParser::VR_UI : DICOMParser::VR_DS, &tags);
  }
  parser.ReadHeader();
  parser.CloseFile();
  parser.ClearAllDICOMTagCallbacks();

  const std::string* syntax = tags.Find(0x0002, 0x0010);
  if (syntax && !syntax->empty() && *syntax != "1.2.840.10008.1.2" &&
      *syntax != "1.2.840.10008.1.2.1" && *syntax != "1.2.840.10008.1.2.2" &&
      *syntax != "1.2.840.113619.5.2") {
    problem = "'" + fileName + "' uses transfer syntax " + *syntax +
              " (compressed), which VTK's DICOM parser cannot decode; decompress the series first "
              "(e.g. gdcmconv --raw or dcmdjpeg)";
    return false;
  }

  vtkNew<vtkDICOMImageReader> reader;
  reader->SetFileName(fileName.c_str());
  reader->UpdateInformation();
  slice.FileName = fileName;
  slice.Columns = reader->GetWidth();
  slice.Rows = reader->GetHeight();
  slice.ScalarType = reader->GetDataScalarType();
  slice.Components = reader->GetNumberOfScalarComponents();
  if (slice.Columns <= 0 || slice.Rows <= 0) {
    return false;
  }
  slice.HasPosition = ParseNumbers(tags.Find(0x0020, 0x0032), 3, slice.Position);
  slice.HasOrientation = ParseNumbers(tags.Find(0x0020, 0x0037), 6, slice.Orientation);
  slice.HasPixelSpacing = ParseNumbers(tags.Find(0x0028, 0x0030), 2, slice.PixelSpacing) &&
                          slice.PixelSpacing[0] > 0 && slice.PixelSpacing[1] > 0;
  if (!slice.HasPixelSpacing) {
    slice.PixelSpacing[0] = slice.PixelSpacing[1] = 1.0;
  }
  if (!ParseNumbers(tags.Find(0x0018, 0x0050), 1, &slice.SliceThickness)) {
    slice.SliceThickness = 0;
  }
  if (!slice.HasOrientation) {
    const double axial[6] = { 1, 0, 0, 0, 1, 0 };
    std::copy(axial, axial + 6, slice.Orientation);
  }
  return true;
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

} // namespace

vtkMRNavImageReader::vtkMRNavImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMRNavImageReader::~vtkMRNavImageReader() = default;

int vtkMRNavImageReader::CanReadFile(const char* fileName)
{
  if (!fileName) {
    return 0;
  }
  if (IsMetaImage(fileName) || IsNIFTI(fileName)) {
    return 1;
  }
  if (IsFolder(fileName)) {
    std::string problem;
    return DICOMFilesIn(fileName, problem).empty() ? 0 : 1;
  }
  return HasDICOMMagic(fileName) ? 1 : 0;
}

const char* vtkMRNavImageReader::GetSliceFileName(int k) const
{
  return k >= 0 && k < this->GetNumberOfSliceFiles() ? this->SliceFileNames[k].c_str() : nullptr;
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

int vtkMRNavImageReader::RequestInformation(vtkInformation*,
                                            vtkInformationVector**,
                                            vtkInformationVector* outputVector)
{
  std::fill(this->FileOrigin, this->FileOrigin + 3, 0.0);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::copy(identity, identity + 9, this->FileDirection);
  this->SliceFileNames.clear();
  if (this->FileName.empty()) {
    vtkErrorMacro(<< "no file name set");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (IsFolder(this->FileName)) {
    this->Delegate = nullptr;
    return this->ReadDICOMSeriesInformation(true, outInfo) ? 1 : 0;
  }
  if (!std::ifstream(this->FileName)) {
    vtkErrorMacro(<< "cannot open '" << this->FileName << "': no such file or not readable");
    return 0;
  }
  if (!IsMetaImage(this->FileName) && !IsNIFTI(this->FileName) && HasDICOMMagic(this->FileName)) {
    this->Delegate = nullptr;
    return this->ReadDICOMSeriesInformation(false, outInfo) ? 1 : 0;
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
                  << "': unknown image format (expected .mha, .mhd, .nii, .nii.gz, a DICOM "
                     "file or a folder holding a DICOM series)");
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
  outInfo->CopyEntry(delegateInfo, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  outInfo->CopyEntry(delegateInfo, vtkDataObject::SPACING());
  outInfo->CopyEntry(delegateInfo, vtkDataObject::POINT_DATA_VECTOR(), 1);
  outInfo->Set(vtkDataObject::ORIGIN(), this->FileOrigin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->FileDirection, 9);
  return 1;
}

int vtkMRNavImageReader::RequestData(vtkInformation*,
                                     vtkInformationVector**,
                                     vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!this->SliceFileNames.empty()) {
    return this->ReadDICOMSeriesData(output);
  }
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

bool vtkMRNavImageReader::ReadDICOMSeriesInformation(bool isFolder, vtkInformation* outInfo)
{
  const std::string& name = this->FileName;
  std::vector<std::string> candidates;
  if (isFolder) {
    std::string problem;
    candidates = DICOMFilesIn(name, problem);
    if (!problem.empty()) {
      vtkErrorMacro(<< "cannot list the folder '" << name << "': " << problem);
      return false;
    }
    if (candidates.empty()) {
      vtkErrorMacro(<< "'" << name
                    << "': no DICOM files in this folder (a folder is read as one DICOM series)");
      return false;
    }
  } else {
    candidates.push_back(name);
  }

  std::vector<DICOMSlice> slices;
  for (const std::string& file : candidates) {
    DICOMSlice slice;
    std::string problem;
    if (ReadSliceHeader(file, slice, problem)) {
      slices.push_back(slice);
    } else if (!problem.empty()) {
      vtkErrorMacro(<< problem);
      return false;
    } else {
      vtkDebugMacro(<< "skipping '" << file << "': a DICOM file without an image");
    }
  }
  if (slices.empty()) {
    vtkErrorMacro(<< "'" << name
                  << "': no DICOM image (only DICOM files without pixel data, such as DICOMDIR)");
    return false;
  }

  // All slices must share one frame: size, orientation, pixel spacing.
  const DICOMSlice& first = slices.front();
  for (const DICOMSlice& slice : slices) {
    if (slice.Columns != first.Columns || slice.Rows != first.Rows) {
      vtkErrorMacro(<< "'" << slice.FileName << "' is " << slice.Columns << " x " << slice.Rows
                    << " pixels but '" << first.FileName << "' is " << first.Columns << " x "
                    << first.Rows << ": the slices of one series must have one size");
      return false;
    }
    if (slice.Components != first.Components) {
      vtkErrorMacro(<< "'" << slice.FileName << "' has " << slice.Components
                    << " samples per pixel but '" << first.FileName << "' has "
                    << first.Components);
      return false;
    }
    double difference = slice.HasOrientation == first.HasOrientation ? 0.0 : 1.0;
    for (int n = 0; n < 6; ++n) {
      difference = std::max(difference, std::abs(slice.Orientation[n] - first.Orientation[n]));
    }
    if (difference > 1e-4) {
      vtkErrorMacro(<< "'" << slice.FileName << "' and '" << first.FileName
                    << "' differ in ImageOrientationPatient: the folder holds more than one "
                       "series or a series of differently oriented slices");
      return false;
    }
    for (int n = 0; n < 2; ++n) {
      if (std::abs(slice.PixelSpacing[n] - first.PixelSpacing[n]) > 1e-4 * first.PixelSpacing[n]) {
        vtkErrorMacro(<< "'" << slice.FileName << "' and '" << first.FileName
                      << "' differ in PixelSpacing: the slices of one series must have one");
        return false;
      }
    }
    if (!slice.HasPosition && slices.size() > 1) {
      vtkErrorMacro(<< "'" << slice.FileName
                    << "' has no ImagePositionPatient: its slice cannot be placed in the series");
      return false;
    }
  }
  if (!first.HasOrientation) {
    vtkWarningMacro(<< "'" << name
                    << "': no ImageOrientationPatient; assuming rows along +x and columns "
                       "along +y (patient LPS)");
  }
  if (!first.HasPosition) {
    vtkWarningMacro(<< "'" << name << "': no ImagePositionPatient; the origin is set to 0");
  }
  if (!first.HasPixelSpacing) {
    vtkWarningMacro(<< "'" << name << "': no PixelSpacing; assuming 1 mm pixels");
  }

  // ImageOrientationPatient: the first triple is the direction of increasing
  // column index (along a row), the second that of increasing row index.
  double row[3] = { first.Orientation[0], first.Orientation[1], first.Orientation[2] };
  double column[3] = { first.Orientation[3], first.Orientation[4], first.Orientation[5] };
  if (std::abs(vtkMath::Norm(row) - 1.0) > 1e-3 || std::abs(vtkMath::Norm(column) - 1.0) > 1e-3 ||
      std::abs(vtkMath::Dot(row, column)) > 1e-3) {
    vtkErrorMacro(<< "'" << first.FileName << "': ImageOrientationPatient (" << first.Orientation[0]
                  << ", " << first.Orientation[1] << ", " << first.Orientation[2] << ", "
                  << first.Orientation[3] << ", " << first.Orientation[4] << ", "
                  << first.Orientation[5] << ") is not two orthogonal unit vectors");
    return false;
  }
  // Remove the rounding of the header text so that the matrix is orthonormal.
  vtkMath::Normalize(row);
  const double along = vtkMath::Dot(row, column);
  for (int n = 0; n < 3; ++n) {
    column[n] -= along * row[n];
  }
  vtkMath::Normalize(column);
  double normal[3];
  vtkMath::Cross(row, column, normal);

  for (DICOMSlice& slice : slices) {
    slice.Along = vtkMath::Dot(slice.Position, normal);
  }
  std::stable_sort(slices.begin(), slices.end(), [](const DICOMSlice& a, const DICOMSlice& b) {
    return a.Along < b.Along;
  });

  double sliceSpacing = first.SliceThickness > 0 ? first.SliceThickness : 1.0;
  if (slices.size() > 1) {
    std::vector<double> gaps;
    for (std::size_t k = 0; k + 1 < slices.size(); ++k) {
      const double gap = slices[k + 1].Along - slices[k].Along;
      if (gap < 1e-3) {
        vtkErrorMacro(<< "'" << slices[k].FileName << "' and '" << slices[k + 1].FileName
                      << "' lie at the same position (" << slices[k].Along
                      << " mm along the slice normal): the folder holds more than one series "
                         "or repeated slices");
        return false;
      }
      gaps.push_back(gap);
    }
    sliceSpacing = Median(gaps);
    const auto extremes = std::minmax_element(gaps.begin(), gaps.end());
    const double tolerance = std::max(1e-3, 1e-2 * sliceSpacing);
    if (*extremes.second - sliceSpacing > tolerance || sliceSpacing - *extremes.first > tolerance) {
      vtkWarningMacro(<< "'" << name << "': the slices are not evenly spaced (gaps from "
                      << *extremes.first << " to " << *extremes.second
                      << " mm); the volume uses the median spacing " << sliceSpacing
                      << " mm, so some slices are drawn off their true position");
    }
    // A stack whose origins drift within the slice plane (gantry tilt) is not
    // a box; the volume keeps the slice normal as its third axis.
    double drift = 0;
    for (const DICOMSlice& slice : slices) {
      double offset[3];
      for (int n = 0; n < 3; ++n) {
        offset[n] = slice.Position[n] - slices.front().Position[n] -
                    (slice.Along - slices.front().Along) * normal[n];
      }
      drift = std::max(drift, vtkMath::Norm(offset));
    }
    if (drift > std::max(1e-3, 1e-2 * std::min(first.PixelSpacing[0], first.PixelSpacing[1]))) {
      vtkWarningMacro(<< "'" << name << "': the slice origins drift by up to " << drift
                      << " mm within the slice plane (tilted acquisition?); the volume stacks "
                         "the slices along their normal and ignores the drift");
    }
  }

  // vtkDICOMImageReader may promote a slice to float when its rescale is not
  // integral; a series with mixed pixel types is stored as float.
  this->SeriesScalarType = first.ScalarType;
  for (const DICOMSlice& slice : slices) {
    if (slice.ScalarType != first.ScalarType) {
      this->SeriesScalarType = VTK_FLOAT;
    }
  }
  this->SeriesComponents = first.Components;
  this->SliceDimensions[0] = first.Columns;
  this->SliceDimensions[1] = first.Rows;
  // Index i runs along a row (column index, spacing PixelSpacing[1]), j down
  // the rows (PixelSpacing[0]), k along the normal.
  this->SeriesSpacing[0] = first.PixelSpacing[1];
  this->SeriesSpacing[1] = first.PixelSpacing[0];
  this->SeriesSpacing[2] = sliceSpacing;
  std::copy(slices.front().Position, slices.front().Position + 3, this->FileOrigin);
  for (int n = 0; n < 3; ++n) {
    this->FileDirection[3 * n + 0] = row[n];
    this->FileDirection[3 * n + 1] = column[n];
    this->FileDirection[3 * n + 2] = normal[n];
  }
  for (const DICOMSlice& slice : slices) {
    this->SliceFileNames.push_back(slice.FileName);
  }

  const int extent[6] = { 0, first.Columns - 1,
                          0, first.Rows - 1,
                          0, static_cast<int>(slices.size()) - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->SeriesSpacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->FileOrigin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->FileDirection, 9);
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, this->SeriesScalarType, this->SeriesComponents);
  return true;
}

int vtkMRNavImageReader::ReadDICOMSeriesData(vtkImageData* output)
{
  const int columns = this->SliceDimensions[0];
  const int rows = this->SliceDimensions[1];
  const int components = this->SeriesComponents;
  const int count = this->GetNumberOfSliceFiles();
  output->SetExtent(0, columns - 1, 0, rows - 1, 0, count - 1);
  output->AllocateScalars(this->SeriesScalarType, components);
  vtkDataArray* voxels = output->GetPointData()->GetScalars();
  voxels->SetName("DICOMImage");
  const vtkIdType rowValues = static_cast<vtkIdType>(columns) * components;

  for (int k = 0; k < count; ++k) {
    const std::string& file = this->SliceFileNames[k];
    vtkNew<vtkDICOMImageReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* slice = reader->GetOutput();
    vtkDataArray* pixels = slice->GetPointData()->GetScalars();
    int dims[3];
    slice->GetDimensions(dims);
    if (reader->GetErrorCode() != 0 || !pixels || dims[0] != columns || dims[1] != rows ||
        dims[2] != 1 || pixels->GetNumberOfComponents() != components) {
      vtkErrorMacro(<< "'" << file << "': reading the pixels failed or gave an image of another "
                    << "size than its header");
      output->Initialize();
      return 0;
    }
    // vtkDICOMImageReader stores DICOM row r as VTK row rows-1-r (VTK images
    // run bottom-up); copying the rows back makes j the DICOM row index, so
    // that the index frame is (row, column, normal) as in the header, the
    // way ITK reads DICOM, and right-handed.
    const bool sameType = pixels->GetDataType() == voxels->GetDataType();
    for (int r = 0; r < rows; ++r) {
      const vtkIdType from = static_cast<vtkIdType>(rows - 1 - r) * rowValues;
      const vtkIdType to = (static_cast<vtkIdType>(k) * rows + r) * rowValues;
      if (sameType) {
        std::memcpy(voxels->GetVoidPointer(to),
                    pixels->GetVoidPointer(from),
                    static_cast<std::size_t>(rowValues) * voxels->GetDataTypeSize());
      } else {
        for (vtkIdType v = 0; v < rowValues; ++v) {
          voxels->SetComponent((to + v) / components,
                               static_cast<int>((to + v) % components),
                               pixels->GetComponent((from + v) / components,
                                                    static_cast<int>((from + v) % components)));
        }
      }
    }
    this->UpdateProgress(static_cast<double>(k + 1) / count);
  }
  output->SetSpacing(this->SeriesSpacing);
  output->SetOrigin(this->FileOrigin);
  output->SetDirectionMatrix(this->FileDirection);
  return 1;
}

void vtkMRNavImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "DICOM slices: " << this->SliceFileNames.size() << "\n";
}
