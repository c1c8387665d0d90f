#include "MRNavDICOMSeries.h"

#include "vtkDICOMImageReader.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "DICOMCallback.h"
#include "DICOMFile.h"
#include "DICOMParser.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

// A failure: the message, built with <<, is what the scan returns.
#define FAIL(x)                                                                                    \
  do {                                                                                             \
    std::ostringstream failure_;                                                                   \
    failure_ x;                                                                                    \
    return failure_.str();                                                                         \
  } while (0)
#define WARN(x)                                                                                    \
  do {                                                                                             \
    std::ostringstream warning_;                                                                   \
    warning_ x;                                                                                    \
    warnings.push_back(warning_.str());                                                            \
  } while (0)

namespace mrnav {

namespace {

std::string Trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r");
  const auto last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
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

// Where the parser stood once it had read the pixel data element: -1 when
// the file ended inside it (the stream failed), the byte after it else.
class PixelDataEnd : public DICOMCallback
{
public:
  void Execute(DICOMParser* parser,
               doublebyte,
               doublebyte,
               DICOMParser::VRTypes,
               unsigned char*,
               quadbyte) override
  {
    this->Seen = true;
    this->End = parser->GetDICOMFile() ? parser->GetDICOMFile()->Tell() : -1;
  }

  bool Seen = false;
  long End = -1;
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
  PixelDataEnd pixelData;
  parser.AddDICOMTagCallback(0x7fe0, 0x0010, DICOMParser::VR_OW, &pixelData);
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
  // VTK's parser reads the pixels of a file cut short past its end; the file
  // must at least hold them (the header comes on top).
  const std::uint64_t pixelBytes = static_cast<std::uint64_t>(slice.Columns) * slice.Rows *
                                   std::max(1, slice.Components) *
                                   std::max(1, (reader->GetBitsAllocated() + 7) / 8);
  std::error_code sizeError;
  const std::uint64_t fileBytes = std::filesystem::file_size(fileName, sizeError);
  if (sizeError || fileBytes < pixelBytes) {
    std::ostringstream text;
    text << "'" << fileName << "' holds " << (sizeError ? 0 : fileBytes)
         << " bytes, fewer than its " << slice.Columns << " x " << slice.Rows << " pixels of "
         << reader->GetBitsAllocated() << " bits need (" << pixelBytes
         << " bytes): the file is cut short";
    problem = text.str();
    return false;
  }
  // Cut inside the pixel data, the header whole: VTK would read past the end.
  if (!pixelData.Seen || pixelData.End < 0) {
    std::ostringstream text;
    text << "'" << fileName << "' holds " << fileBytes << " bytes and ends "
         << (pixelData.Seen ? "inside" : "before") << " its pixel data (" << slice.Columns << " x "
         << slice.Rows << " pixels of " << reader->GetBitsAllocated() << " bits, " << pixelBytes
         << " bytes): the file is cut short";
    problem = text.str();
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

std::string ScanDICOMSeries(const std::string& name,
                            bool isFolder,
                            DICOMSeries& series,
                            std::vector<std::string>& warnings)
{
  series = DICOMSeries();
  std::vector<std::string> candidates;
  if (isFolder) {
    std::string problem;
    candidates = DICOMFilesIn(name, problem);
    if (!problem.empty()) {
      FAIL(<< "cannot list the folder '" << name << "': " << problem);
    }
    if (candidates.empty()) {
      FAIL(<< "'" << name
           << "': no DICOM files in this folder (a folder is read as one DICOM series)");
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
      FAIL(<< problem);
    }
    // Else a DICOM file without an image (a DICOMDIR, a report): skipped.
  }
  if (slices.empty()) {
    FAIL(<< "'" << name
         << "': no DICOM image (only DICOM files without pixel data, such as DICOMDIR)");
  }

  // All slices must share one frame: size, orientation, pixel spacing.
  const DICOMSlice& first = slices.front();
  for (const DICOMSlice& slice : slices) {
    if (slice.Columns != first.Columns || slice.Rows != first.Rows) {
      FAIL(<< "'" << slice.FileName << "' is " << slice.Columns << " x " << slice.Rows
           << " pixels but '" << first.FileName << "' is " << first.Columns << " x " << first.Rows
           << ": the slices of one series must have one size");
    }
    if (slice.Components != first.Components) {
      FAIL(<< "'" << slice.FileName << "' has " << slice.Components << " samples per pixel but '"
           << first.FileName << "' has " << first.Components);
    }
    double difference = slice.HasOrientation == first.HasOrientation ? 0.0 : 1.0;
    for (int n = 0; n < 6; ++n) {
      difference = std::max(difference, std::abs(slice.Orientation[n] - first.Orientation[n]));
    }
    if (difference > 1e-4) {
      FAIL(<< "'" << slice.FileName << "' and '" << first.FileName
           << "' differ in ImageOrientationPatient: the folder holds more than one "
              "series or a series of differently oriented slices");
    }
    for (int n = 0; n < 2; ++n) {
      if (std::abs(slice.PixelSpacing[n] - first.PixelSpacing[n]) > 1e-4 * first.PixelSpacing[n]) {
        FAIL(<< "'" << slice.FileName << "' and '" << first.FileName
             << "' differ in PixelSpacing: the slices of one series must have one");
      }
    }
    if (!slice.HasPosition && slices.size() > 1) {
      FAIL(<< "'" << slice.FileName
           << "' has no ImagePositionPatient: its slice cannot be placed in the series");
    }
  }
  if (!first.HasOrientation) {
    WARN(<< "'" << name
         << "': no ImageOrientationPatient; assuming rows along +x and columns "
            "along +y (patient LPS)");
  }
  if (!first.HasPosition) {
    WARN(<< "'" << name << "': no ImagePositionPatient; the origin is set to 0");
  }
  if (!first.HasPixelSpacing) {
    WARN(<< "'" << name << "': no PixelSpacing; assuming 1 mm pixels");
  }

  // ImageOrientationPatient: the first triple is the direction of increasing
  // column index (along a row), the second that of increasing row index.
  double row[3] = { first.Orientation[0], first.Orientation[1], first.Orientation[2] };
  double column[3] = { first.Orientation[3], first.Orientation[4], first.Orientation[5] };
  if (std::abs(vtkMath::Norm(row) - 1.0) > 1e-3 || std::abs(vtkMath::Norm(column) - 1.0) > 1e-3 ||
      std::abs(vtkMath::Dot(row, column)) > 1e-3) {
    FAIL(<< "'" << first.FileName << "': ImageOrientationPatient (" << first.Orientation[0] << ", "
         << first.Orientation[1] << ", " << first.Orientation[2] << ", " << first.Orientation[3]
         << ", " << first.Orientation[4] << ", " << first.Orientation[5]
         << ") is not two orthogonal unit vectors");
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
        FAIL(<< "'" << slices[k].FileName << "' and '" << slices[k + 1].FileName
             << "' lie at the same position (" << slices[k].Along
             << " mm along the slice normal): the folder holds more than one series "
                "or repeated slices");
      }
      gaps.push_back(gap);
    }
    sliceSpacing = Median(gaps);
    // A gap of two spacings or more is a slice that did not arrive (a copy
    // or transfer that lost files); anything between a missing slice and
    // rounding is a stack of mixed spacing. Stacked at the median spacing,
    // both would put the anatomy beyond the gap millimetres off.
    for (std::size_t k = 0; k + 1 < slices.size(); ++k) {
      const double gap = gaps[k];
      if (gap > 1.5 * sliceSpacing) {
        const long missing = std::max(1L, std::lround(gap / sliceSpacing) - 1);
        FAIL(<< "'" << name << "': " << missing << (missing == 1 ? " slice is" : " slices are")
             << " missing between '" << slices[k].FileName << "' and '" << slices[k + 1].FileName
             << "': they lie " << gap
             << " mm apart along the slice normal, the median spacing of the " << slices.size()
             << " slices is " << sliceSpacing << " mm");
      }
      if (std::abs(gap - sliceSpacing) > 0.1 * sliceSpacing) {
        FAIL(<< "'" << name << "': inconsistent slice spacing: '" << slices[k].FileName << "' and '"
             << slices[k + 1].FileName << "' lie " << gap
             << " mm apart along the slice normal, the median spacing of the " << slices.size()
             << " slices is " << sliceSpacing << " mm");
      }
    }
    const auto extremes = std::minmax_element(gaps.begin(), gaps.end());
    const double tolerance = std::max(1e-3, 1e-2 * sliceSpacing);
    if (*extremes.second - sliceSpacing > tolerance || sliceSpacing - *extremes.first > tolerance) {
      WARN(<< "'" << name << "': the slices are not quite evenly spaced (gaps from "
           << *extremes.first << " to " << *extremes.second
           << " mm); the volume uses the median spacing " << sliceSpacing
           << " mm, so some slices are drawn up to "
           << std::max(*extremes.second - sliceSpacing, sliceSpacing - *extremes.first)
           << " mm off their true position");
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
      WARN(<< "'" << name << "': the slice origins drift by up to " << drift
           << " mm within the slice plane (tilted acquisition?); the volume stacks "
              "the slices along their normal and ignores the drift");
    }
  }

  // vtkDICOMImageReader may promote a slice to float when its rescale is not
  // integral; a series with mixed pixel types is stored as float.
  series.ScalarType = first.ScalarType;
  for (const DICOMSlice& slice : slices) {
    if (slice.ScalarType != first.ScalarType) {
      series.ScalarType = VTK_FLOAT;
    }
  }
  series.Components = first.Components;
  series.SliceDimensions[0] = first.Columns;
  series.SliceDimensions[1] = first.Rows;
  // Index i runs along a row (column index, spacing PixelSpacing[1]), j down
  // the rows (PixelSpacing[0]), k along the normal.
  series.Spacing[0] = first.PixelSpacing[1];
  series.Spacing[1] = first.PixelSpacing[0];
  series.Spacing[2] = sliceSpacing;
  std::copy(slices.front().Position, slices.front().Position + 3, series.Origin);
  for (int n = 0; n < 3; ++n) {
    series.Direction[3 * n + 0] = row[n];
    series.Direction[3 * n + 1] = column[n];
    series.Direction[3 * n + 2] = normal[n];
  }
  for (const DICOMSlice& slice : slices) {
    series.SliceFileNames.push_back(slice.FileName);
  }

  return std::string();
}

std::string ReadDICOMSeriesVoxels(const DICOMSeries& series,
                                  vtkImageData* output,
                                  const std::function<void(double)>& progress)
{
  const int columns = series.SliceDimensions[0];
  const int rows = series.SliceDimensions[1];
  const int components = series.Components;
  const int count = static_cast<int>(series.SliceFileNames.size());
  output->SetExtent(0, columns - 1, 0, rows - 1, 0, count - 1);
  output->AllocateScalars(series.ScalarType, components);
  vtkDataArray* voxels = output->GetPointData()->GetScalars();
  voxels->SetName("DICOMImage");
  const vtkIdType rowValues = static_cast<vtkIdType>(columns) * components;

  for (int k = 0; k < count; ++k) {
    const std::string& file = series.SliceFileNames[k];
    vtkNew<vtkDICOMImageReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* slice = reader->GetOutput();
    vtkDataArray* pixels = slice->GetPointData()->GetScalars();
    int dims[3];
    slice->GetDimensions(dims);
    if (reader->GetErrorCode() != 0 || !pixels || dims[0] != columns || dims[1] != rows ||
        dims[2] != 1 || pixels->GetNumberOfComponents() != components) {
      output->Initialize();
      FAIL(<< "'" << file << "': reading the pixels failed or gave an image of another "
           << "size than its header");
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
    progress(static_cast<double>(k + 1) / count);
  }
  output->SetSpacing(series.Spacing);
  output->SetOrigin(series.Origin);
  output->SetDirectionMatrix(series.Direction);
  return std::string();
}

} // namespace mrnav
