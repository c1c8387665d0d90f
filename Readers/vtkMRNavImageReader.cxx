#include "vtkMRNavImageReader.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredPointsReader.h"
#include "vtkVariant.h"
#include "vtkXMLImageDataReader.h"
#include "vtk_zlib.h"

#include "ImageFileChecks.h"
#include "MRNavDICOMSeries.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

vtkStandardNewMacro(vtkMRNavImageReader);

class vtkMRNavImageReader::vtkInternals
{
public:
  mrnav::DICOMSeries Series;
};

namespace {

namespace fs = std::filesystem;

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

bool IsVTKImage(const std::string& name)
{
  return EndsWith(name, ".vti") || EndsWith(name, ".vtk");
}

std::string Trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

bool IsFolder(const std::string& name)
{
  std::error_code error;
  return fs::is_directory(name, error);
}

[[noreturn]] void Refuse(const std::string& message)
{
  throw std::invalid_argument(message);
}

std::uint64_t FileSize(const std::string& name)
{
  std::error_code error;
  const std::uint64_t size = fs::file_size(name, error);
  if (error) {
    Refuse("cannot read '" + name + "': " + error.message());
  }
  return size;
}

// The first `limit` bytes of a file (the header and maybe some voxels).
std::string ReadPrefix(const std::string& name, std::size_t limit)
{
  std::ifstream file(name, std::ios::binary);
  if (!file) {
    Refuse("cannot open '" + name + "'");
  }
  std::string bytes(limit, '\0');
  file.read(&bytes[0], static_cast<std::streamsize>(limit));
  bytes.resize(static_cast<std::size_t>(file.gcount()));
  return bytes;
}

// Inflates the zlib (or gzip) stream of `compressedBytes` that starts
// `offset` bytes into a file, stopping once `needed` bytes came out, without
// keeping them: the test that MetaIO will find the voxels it expects.
// Returns the bytes inflated; `error` says why the stream broke off early.
std::uint64_t InflateFromFile(const std::string& name,
                              std::uint64_t offset,
                              std::uint64_t compressedBytes,
                              std::uint64_t needed,
                              std::string& error)
{
  std::ifstream file(name, std::ios::binary);
  file.seekg(static_cast<std::streamoff>(offset));
  if (!file) {
    error = "cannot seek to the data";
    return 0;
  }
  z_stream stream{};
  // 15 + 32: a zlib or a gzip header, as MetaIO accepts.
  if (inflateInit2(&stream, 15 + 32) != Z_OK) {
    error = "cannot start inflating";
    return 0;
  }
  std::vector<unsigned char> in(1 << 16), out(1 << 18);
  std::uint64_t inflated = 0, consumed = 0;
  int status = Z_OK;
  while (inflated < needed && status != Z_STREAM_END) {
    if (stream.avail_in == 0) {
      const std::uint64_t want = std::min<std::uint64_t>(in.size(), compressedBytes - consumed);
      file.read(reinterpret_cast<char*>(in.data()), static_cast<std::streamsize>(want));
      const std::uint64_t got = static_cast<std::uint64_t>(file.gcount());
      if (got == 0) {
        error = "the stream ends early";
        break;
      }
      consumed += got;
      stream.next_in = in.data();
      stream.avail_in = static_cast<uInt>(got);
    }
    stream.next_out = out.data();
    stream.avail_out = static_cast<uInt>(std::min<std::uint64_t>(out.size(), needed - inflated));
    status = inflate(&stream, Z_NO_FLUSH);
    inflated += static_cast<std::uint64_t>(stream.next_out - out.data());
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
      error = stream.msg ? stream.msg : "inflate error " + std::to_string(status);
      break;
    }
    if (status == Z_BUF_ERROR && stream.avail_in == 0 && consumed >= compressedBytes) {
      error = "the stream ends early";
      break;
    }
  }
  inflateEnd(&stream);
  return inflated;
}

// A legacy VTK file holding an image; the reader's complaints about other
// files are not errors here.
bool IsLegacyImage(const std::string& name)
{
  vtkNew<vtkStructuredPointsReader> legacy;
  vtkNew<vtkCallbackCommand> ignore;
  legacy->AddObserver(vtkCommand::ErrorEvent, ignore);
  legacy->SetFileName(name.c_str());
  return legacy->IsFileStructuredPoints() != 0;
}

// gzerror's text without the file name zlib puts in front.
std::string GzipError(gzFile gz, const std::string& fileName, int& code)
{
  code = Z_OK;
  const char* text = gzerror(gz, &code);
  std::string message = text ? text : "";
  if (message.compare(0, fileName.size() + 2, fileName + ": ") == 0) {
    message = message.substr(fileName.size() + 2);
  }
  return message.empty() ? "error " + std::to_string(code) : message;
}

// A header refusal from the core, with the file it is about.
[[noreturn]] void RefuseHeader(const std::string& fileName, const std::invalid_argument& error)
{
  const std::string message = error.what();
  Refuse(message.compare(0, fileName.size() + 2, "'" + fileName + "'") == 0
           ? message
           : "'" + fileName + "': " + message);
}

void RequireNotEmpty(const std::string& fileName)
{
  if (FileSize(fileName) == 0) {
    Refuse("'" + fileName + "' is empty (0 bytes)");
  }
}

// A MetaImage must hold the voxel bytes its header announces, in its own
// file (LOCAL) or the data files it names, and compressed data must inflate
// to them: MetaIO reads past the end of a short file and crashes.
void CheckMetaImage(const std::string& fileName)
{
  RequireNotEmpty(fileName);
  const std::uint64_t fileBytes = FileSize(fileName);
  // Headers are a few hundred bytes; a LIST of slice files may run longer.
  const std::string text = ReadPrefix(fileName, 4 << 20);
  mrnav::ImageFileLayout layout;
  try {
    layout = mrnav::parseMetaImageHeader(text);
  } catch (const std::invalid_argument& error) {
    RefuseHeader(fileName, error);
  }
  // The files that hold the data and the bytes each must yield.
  std::vector<std::string> parts;
  if (layout.DataFiles.empty()) {
    parts.push_back(fileName);
  } else {
    const fs::path folder = fs::path(fileName).parent_path();
    for (const std::string& name : layout.DataFiles) {
      const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
      std::error_code error;
      if (!fs::is_regular_file(path, error)) {
        Refuse("'" + fileName + "': its ElementDataFile '" + path.string() +
               "' does not exist or is not a file");
      }
      parts.push_back(path.string());
    }
  }
  if (!layout.Binary) {
    return; // text voxels: checked by counting what was read
  }
  mrnav::ImageFileLayout share = layout;
  share.DataBytes = layout.DataBytes / parts.size();
  for (const std::string& part : parts) {
    const std::uint64_t partBytes = part == fileName ? fileBytes : FileSize(part);
    std::uint64_t available = 0;
    try {
      available = mrnav::bytesAfterDataOffset(share, partBytes, part);
      mrnav::requireDataPresent(share, available, part);
      if (!layout.Compressed) {
        continue;
      }
      std::uint64_t start = share.DataOffset;
      std::uint64_t compressed = available;
      if (parts.size() == 1 && layout.CompressedBytes > 0) {
        compressed = layout.CompressedBytes;
        if (layout.DataAtEndOfFile) {
          start = partBytes - layout.CompressedBytes;
        }
      }
      std::string streamError;
      const std::uint64_t inflated =
        InflateFromFile(part, start, compressed, share.DataBytes, streamError);
      mrnav::requireInflatedSize(
        inflated, share.DataBytes, streamError, "its header (" + layout.Describe() + ")", part);
    } catch (const std::invalid_argument& error) {
      // The data file, and the header that names it when they differ.
      const std::string message = error.what();
      const std::string about =
        message.rfind("'" + part + "'", 0) == 0 ? message : "'" + part + "': " + message;
      Refuse(part == fileName ? about : "'" + fileName + "': " + about);
    }
  }
}

// A NIfTI file must be a sound header followed by the voxel bytes; a .gz
// must inflate to them (VTK's reader reads past the end of short files).
void CheckNIFTI(const std::string& fileName)
{
  RequireNotEmpty(fileName);
  const bool gzipped = EndsWith(fileName, ".gz");
  std::vector<unsigned char> header(544);
  std::size_t got = 0;
  std::uint64_t fileBytes = 0;
  gzFile gz = nullptr;
  if (gzipped) {
    const std::string magic = ReadPrefix(fileName, 2);
    gz = gzopen(fileName.c_str(), "rb");
    if (!gz) {
      Refuse("cannot open '" + fileName + "'");
    }
    while (got < header.size()) {
      const int n = gzread(gz, header.data() + got, static_cast<unsigned>(header.size() - got));
      if (n <= 0) {
        int code = Z_OK;
        const std::string problem = GzipError(gz, fileName, code);
        if (code != Z_OK && got < 348) {
          gzclose(gz);
          Refuse("'" + fileName + "': the gzip data are corrupt or cut short (zlib: " + problem +
                 ") after " + std::to_string(got) + " bytes, inside the NIfTI header");
        }
        break;
      }
      got += static_cast<std::size_t>(n);
    }
    if (magic != "\x1f\x8b") {
      // gzread passes a file that is not gzip through unchanged, as VTK's
      // reader does; say so if its bytes are no NIfTI header either.
      try {
        mrnav::parseNifti1Header(header.data(), got);
      } catch (const std::invalid_argument& error) {
        gzclose(gz);
        Refuse("'" + fileName + "' is not gzip-compressed, and " + error.what());
      }
    }
  } else {
    const std::string bytes = ReadPrefix(fileName, header.size());
    std::memcpy(header.data(), bytes.data(), bytes.size());
    got = bytes.size();
    fileBytes = FileSize(fileName);
  }
  try {
    const mrnav::ImageFileLayout layout = mrnav::parseNifti1Header(header.data(), got);
    if (layout.SeparateImageFile) {
      Refuse("'" + fileName + "' is the header of a .hdr/.img pair (magic ni1), not a " +
             "single-file NIfTI");
    }
    if (!gzipped) {
      mrnav::requireDataPresent(
        layout, mrnav::bytesAfterDataOffset(layout, fileBytes, fileName), fileName);
      return;
    }
    // Inflate the rest without keeping it, to the end of the voxels.
    const std::uint64_t needed = layout.DataOffset + layout.DataBytes;
    std::uint64_t inflated = got;
    std::vector<unsigned char> buffer(1 << 20);
    std::string streamError;
    while (inflated < needed) {
      const unsigned want =
        static_cast<unsigned>(std::min<std::uint64_t>(buffer.size(), needed - inflated));
      const int n = gzread(gz, buffer.data(), want);
      if (n <= 0) {
        int code = Z_OK;
        const std::string problem = GzipError(gz, fileName, code);
        if (code != Z_OK) {
          streamError = problem;
        }
        break;
      }
      inflated += static_cast<std::uint64_t>(n);
    }
    gzclose(gz);
    gz = nullptr;
    std::ostringstream what;
    what << "its header (" << layout.Describe() << " after a vox_offset of " << layout.DataOffset
         << ")";
    mrnav::requireInflatedSize(inflated, needed, streamError, what.str(), fileName);
  } catch (const std::invalid_argument& error) {
    if (gz) {
      gzclose(gz);
    }
    RefuseHeader(fileName, error);
  }
}

// The message of a VTK error or warning without its "ERROR: In file, line"
// preamble and the object's class and address.
std::string PlainVTKMessage(const char* text)
{
  std::string message = text ? text : "";
  const auto line = message.find('\n');
  if (message.compare(0, 4, "ERRO") == 0 || message.compare(0, 4, "Warn") == 0 ||
      message.compare(0, 8, "Generic ") == 0) {
    message = line == std::string::npos ? message : message.substr(line + 1);
  }
  const auto address = message.find(" (0x");
  const auto start = message.find("): ");
  if (address != std::string::npos && start != std::string::npos && address < start &&
      message.find(' ') == address) {
    message = message.substr(start + 3);
  }
  message = Trim(message);
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message;
}

// Every point data array of an image must hold one tuple per voxel: VTK's
// readers can stop early and still deliver the image.
void CheckVoxels(vtkImageData* image, const std::string& fileName)
{
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType voxels = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  std::ostringstream size;
  size << dims[0] << "x" << dims[1] << "x" << dims[2];
  if (voxels <= 0) {
    Refuse("'" + fileName + "' holds no voxels (dimensions " + size.str() + ")");
  }
  vtkPointData* pointData = image->GetPointData();
  if (pointData->GetNumberOfArrays() == 0) {
    Refuse("'" + fileName + "' holds a " + size.str() +
           " image without point data (no voxel values)");
  }
  for (int n = 0; n < pointData->GetNumberOfArrays(); ++n) {
    vtkDataArray* array = pointData->GetArray(n);
    const vtkIdType tuples = array ? array->GetNumberOfTuples() : 0;
    if (tuples != voxels) {
      std::ostringstream text;
      text << "'" << fileName << "': the voxel array '"
           << (array && array->GetName() ? array->GetName() : "?") << "' holds " << tuples
           << " values, the " << size.str() << " image needs " << voxels
           << ": the file is cut short or corrupt";
      Refuse(text.str());
    }
  }
  if (!pointData->GetScalars()) {
    pointData->SetActiveScalars(pointData->GetArray(0)->GetName());
  }
}

} // namespace

vtkMRNavImageReader::vtkMRNavImageReader() : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

vtkMRNavImageReader::~vtkMRNavImageReader() = default;

int vtkMRNavImageReader::CanReadFile(const char* fileName)
{
  if (!fileName) {
    return 0;
  }
  if (IsMetaImage(fileName) || IsNIFTI(fileName) || EndsWith(fileName, ".vti")) {
    return 1;
  }
  if (EndsWith(fileName, ".vtk")) {
    return IsLegacyImage(fileName) ? 1 : 0;
  }
  if (IsFolder(fileName)) {
    std::string problem;
    return mrnav::DICOMFilesIn(fileName, problem).empty() ? 0 : 1;
  }
  return mrnav::HasDICOMMagic(fileName) ? 1 : 0;
}

const char* vtkMRNavImageReader::GetSliceFileName(int k) const
{
  return k >= 0 && k < this->GetNumberOfSliceFiles() ? this->SliceFileNames[k].c_str() : nullptr;
}

int vtkMRNavImageReader::Fail(const std::string& message, vtkInformationVector* outputVector)
{
  this->LastErrorMessage = message;
  this->Prepared = false;
  vtkErrorMacro(<< message);
  // Never a partly read volume, nor the one of an earlier file.
  if (vtkDataObject* output = vtkDataObject::GetData(outputVector, 0)) {
    output->Initialize();
  }
  this->SliceFileNames.clear();
  this->VTKImage = nullptr;
  return 0;
}

bool vtkMRNavImageReader::ReadMetaImageGeometry(const std::string& fileName)
{
  // The header is "Key = values" lines up to ElementDataFile; ITK writes the
  // direction cosines of index axis i as the i-th triple of TransformMatrix.
  std::ifstream header(fileName, std::ios::binary);
  if (!header) {
    this->LastErrorMessage = "cannot open '" + fileName + "'";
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
          this->LastErrorMessage = "'" + fileName + "': " + key + " needs 9 numbers";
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

void vtkMRNavImageReader::ReadNIFTIGeometry()
{
  // VTK's NIfTI matrices map VTK data coordinates (origin + spacing * index)
  // to RAS; patient LPS negates the first two axes.
  auto* nifti = vtkNIFTIImageReader::SafeDownCast(this->Delegate);
  // NIfTI: scl_slope 0 means the stored values are the values; so does 1, 0.
  const double slope = nifti->GetRescaleSlope(), intercept = nifti->GetRescaleIntercept();
  if (slope != 0.0 && std::isfinite(slope) && std::isfinite(intercept) &&
      (slope != 1.0 || intercept != 0.0)) {
    this->RescaleSlope = slope;
    this->RescaleIntercept = intercept;
  }
  vtkMatrix4x4* toRAS = nifti->GetSFormMatrix() ? nifti->GetSFormMatrix() : nifti->GetQFormMatrix();
  if (!toRAS) {
    return;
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
}

std::string vtkMRNavImageReader::RunDelegate(bool informationOnly, bool watchOutputWindow)
{
  std::string first;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetClientData(&first);
  collect->SetCallback([](vtkObject*, unsigned long, void* client, void* text) {
    auto* message = static_cast<std::string*>(client);
    if (message->empty()) {
      *message = PlainVTKMessage(static_cast<const char*>(text));
    }
  });
  const unsigned long tag = this->Delegate->AddObserver(vtkCommand::ErrorEvent, collect);
  // VTK's legacy reader only warns, through the output window, when the
  // values stop short of the declared count, and still delivers the array.
  vtkOutputWindow* window = watchOutputWindow ? vtkOutputWindow::GetInstance() : nullptr;
  unsigned long windowTags[2] = { 0, 0 };
  if (window) {
    windowTags[0] = window->AddObserver(vtkCommand::ErrorEvent, collect);
    windowTags[1] = window->AddObserver(vtkCommand::WarningEvent, collect);
  }
  if (informationOnly) {
    this->Delegate->UpdateInformation();
  } else {
    this->Delegate->Update();
  }
  this->Delegate->RemoveObserver(tag);
  if (window) {
    window->RemoveObserver(windowTags[0]);
    window->RemoveObserver(windowTags[1]);
  }
  if (first.empty() && this->Delegate->GetErrorCode() != 0) {
    first = "VTK error code " + std::to_string(this->Delegate->GetErrorCode());
  }
  return first;
}

int vtkMRNavImageReader::RequestInformation(vtkInformation*,
                                            vtkInformationVector**,
                                            vtkInformationVector* outputVector)
{
  this->LastErrorMessage.clear();
  this->Prepared = false;
  this->RescaleSlope = this->RescaleIntercept = 0.0;
  std::fill(this->FileOrigin, this->FileOrigin + 3, 0.0);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::copy(identity, identity + 9, this->FileDirection);
  this->SliceFileNames.clear();
  this->VTKImage = nullptr;
  if (this->FileName.empty()) {
    return this->Fail("no file name set", outputVector);
  }
  const std::string& name = this->FileName;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool isFolder = IsFolder(name);
  if (!isFolder && !std::ifstream(name)) {
    return this->Fail("cannot open '" + name + "': no such file or not readable", outputVector);
  }
  if (isFolder ||
      (!IsMetaImage(name) && !IsNIFTI(name) && !IsVTKImage(name) && mrnav::HasDICOMMagic(name))) {
    this->Delegate = nullptr;
    mrnav::DICOMSeries& series = this->Internals->Series;
    std::vector<std::string> warnings;
    const std::string problem = mrnav::ScanDICOMSeries(name, isFolder, series, warnings);
    for (const std::string& warning : warnings) {
      vtkWarningMacro(<< warning);
    }
    if (!problem.empty()) {
      return this->Fail(problem, outputVector);
    }
    this->SliceFileNames = series.SliceFileNames;
    std::copy(series.Origin, series.Origin + 3, this->FileOrigin);
    std::copy(series.Direction, series.Direction + 9, this->FileDirection);
    const int extent[6] = { 0, series.SliceDimensions[0] - 1,
                            0, series.SliceDimensions[1] - 1,
                            0, static_cast<int>(series.SliceFileNames.size()) - 1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    outInfo->Set(vtkDataObject::SPACING(), series.Spacing, 3);
    outInfo->Set(vtkDataObject::ORIGIN(), this->FileOrigin, 3);
    outInfo->Set(vtkDataObject::DIRECTION(), this->FileDirection, 9);
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, series.ScalarType, series.Components);
    this->Prepared = true;
    return 1;
  }

  if (IsVTKImage(name)) {
    return this->ReadVTKImageInformation(outInfo, outputVector);
  }
  if (!IsMetaImage(name) && !IsNIFTI(name)) {
    return this->Fail("'" + name +
                        "': unknown image format (expected .mha, .mhd, .nii, .nii.gz, .vti, "
                        ".vtk, a DICOM file or a folder holding a DICOM series)",
                      outputVector);
  }
  // VTK's MetaImage and NIfTI readers trust the header; check the file first.
  try {
    if (IsMetaImage(name)) {
      CheckMetaImage(name);
    } else {
      CheckNIFTI(name);
    }
  } catch (const std::invalid_argument& error) {
    return this->Fail(error.what(), outputVector);
  }
  if (IsMetaImage(name)) {
    if (!vtkMetaImageReader::SafeDownCast(this->Delegate)) {
      this->Delegate = vtkSmartPointer<vtkMetaImageReader>::New();
    }
  } else if (!vtkNIFTIImageReader::SafeDownCast(this->Delegate)) {
    this->Delegate = vtkSmartPointer<vtkNIFTIImageReader>::New();
  }
  vtkImageReader2::SafeDownCast(this->Delegate)->SetFileName(name.c_str());
  const std::string problem = this->RunDelegate(true);
  if (!problem.empty()) {
    return this->Fail("'" + name + "' could not be read as an image: " + problem, outputVector);
  }
  if (IsMetaImage(name)) {
    if (!this->ReadMetaImageGeometry(name)) {
      return this->Fail(this->LastErrorMessage, outputVector);
    }
  } else {
    this->ReadNIFTIGeometry();
  }

  vtkInformation* delegateInfo = this->Delegate->GetOutputInformation(0);
  outInfo->CopyEntry(delegateInfo, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  outInfo->CopyEntry(delegateInfo, vtkDataObject::SPACING());
  outInfo->CopyEntry(delegateInfo, vtkDataObject::POINT_DATA_VECTOR(), 1);
  if (this->RescaleSlope != 0.0) {
    vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
      delegateInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
    const int components = scalars && scalars->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
                             ? scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
                             : 1;
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, components);
  }
  outInfo->Set(vtkDataObject::ORIGIN(), this->FileOrigin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->FileDirection, 9);
  this->Prepared = true;
  return 1;
}

int vtkMRNavImageReader::ReadVTKImageInformation(vtkInformation* outInfo,
                                                 vtkInformationVector* outputVector)
{
  // Read whole here: a VTK file says whether its arrays are complete only
  // once they are read, and a refused file must fail before RequestData.
  const std::string& name = this->FileName;
  try {
    RequireNotEmpty(name);
  } catch (const std::invalid_argument& error) {
    return this->Fail(error.what(), outputVector);
  }
  if (EndsWith(name, ".vti")) {
    vtkNew<vtkXMLImageDataReader> xml;
    if (!xml->CanReadFile(name.c_str())) {
      return this->Fail("'" + name + "' is not a VTK XML image file (<VTKFile type=\"ImageData\">)",
                        outputVector);
    }
    xml->SetFileName(name.c_str());
    this->Delegate = xml;
  } else {
    if (!IsLegacyImage(name)) {
      return this->Fail("'" + name +
                          "' is not a legacy VTK image (a file with DATASET STRUCTURED_POINTS)",
                        outputVector);
    }
    vtkNew<vtkStructuredPointsReader> legacy;
    legacy->SetFileName(name.c_str());
    this->Delegate = legacy;
  }
  const std::string problem = this->RunDelegate(false, true);
  vtkImageData* image = vtkImageData::SafeDownCast(this->Delegate->GetOutputDataObject(0));
  if (!problem.empty() || !image) {
    this->Delegate = nullptr;
    return this->Fail("'" + name + "' could not be read as an image: " +
                        (problem.empty() ? std::string("no image in the file") : problem),
                      outputVector);
  }
  this->VTKImage = vtkSmartPointer<vtkImageData>::New();
  this->VTKImage->ShallowCopy(image);
  this->Delegate = nullptr;
  try {
    CheckVoxels(this->VTKImage, name);
  } catch (const std::invalid_argument& error) {
    return this->Fail(error.what(), outputVector);
  }
  std::copy(this->VTKImage->GetOrigin(), this->VTKImage->GetOrigin() + 3, this->FileOrigin);
  std::copy(this->VTKImage->GetDirectionMatrix()->GetData(),
            this->VTKImage->GetDirectionMatrix()->GetData() + 9,
            this->FileDirection);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->VTKImage->GetExtent(), 6);
  outInfo->Set(vtkDataObject::SPACING(), this->VTKImage->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->FileOrigin, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->FileDirection, 9);
  vtkDataArray* scalars = this->VTKImage->GetPointData()->GetScalars();
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, scalars->GetDataType(), scalars->GetNumberOfComponents());
  this->Prepared = true;
  return 1;
}

int vtkMRNavImageReader::RequestData(vtkInformation*,
                                     vtkInformationVector**,
                                     vtkInformationVector* outputVector)
{
  // ParaView may ask for the data after a failed RequestInformation: the
  // file stays refused, for the same reason.
  if (!this->Prepared) {
    return this->Fail(this->LastErrorMessage.empty() ? "'" + this->FileName + "': no image to read"
                                                     : this->LastErrorMessage,
                      outputVector);
  }
  this->LastErrorMessage.clear();
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!this->SliceFileNames.empty()) {
    const std::string problem = mrnav::ReadDICOMSeriesVoxels(
      this->Internals->Series, output, [this](double done) { this->UpdateProgress(done); });
    return problem.empty() ? 1 : this->Fail(problem, outputVector);
  }
  if (this->VTKImage) {
    output->ShallowCopy(this->VTKImage);
    return 1;
  }
  if (!this->Delegate) {
    return this->Fail("'" + this->FileName + "': no image to read", outputVector);
  }
  const std::string problem = this->RunDelegate(false);
  if (!problem.empty()) {
    return this->Fail("'" + this->FileName + "': reading the voxels failed: " + problem,
                      outputVector);
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->Delegate->GetOutputDataObject(0));
  try {
    if (!image) {
      Refuse("'" + this->FileName + "': the reader delivered no image");
    }
    CheckVoxels(image, this->FileName);
  } catch (const std::invalid_argument& error) {
    return this->Fail(error.what(), outputVector);
  }
  output->ShallowCopy(image);
  output->SetOrigin(this->FileOrigin);
  output->SetDirectionMatrix(this->FileDirection);
  if (this->RescaleSlope != 0.0) {
    this->ApplyRescale(output);
  }
  return 1;
}

void vtkMRNavImageReader::ApplyRescale(vtkImageData* output) const
{
  // As DICOM's RescaleSlope/Intercept: the values a viewer shows, in the
  // file's units (VTK's NIfTI reader leaves them to the caller).
  vtkDataArray* stored = output->GetPointData()->GetScalars();
  vtkNew<vtkFloatArray> scaled;
  scaled->SetName(stored->GetName());
  scaled->SetNumberOfComponents(stored->GetNumberOfComponents());
  scaled->SetNumberOfTuples(stored->GetNumberOfTuples());
  const vtkIdType count = stored->GetNumberOfValues();
  float* out = scaled->GetPointer(0);
  for (vtkIdType v = 0; v < count; ++v) {
    out[v] = static_cast<float>(this->RescaleSlope * stored->GetVariantValue(v).ToDouble() +
                                this->RescaleIntercept);
  }
  output->GetPointData()->SetScalars(scaled);
  for (const auto& [name, value] :
       { std::pair<const char*, double>{ "RescaleSlope", this->RescaleSlope },
         { "RescaleIntercept", this->RescaleIntercept } }) {
    vtkNew<vtkDoubleArray> record;
    record->SetName(name);
    record->InsertNextValue(value);
    output->GetFieldData()->AddArray(record);
  }
}

void vtkMRNavImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "DICOM slices: " << this->SliceFileNames.size() << "\n";
  os << indent << "LastErrorMessage: " << this->LastErrorMessage << "\n";
}
