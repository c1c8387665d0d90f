// A folder of DICOM slices reads as one oriented volume: every voxel lands
// where its slice's header puts it in patient space, slices are stacked by
// position whatever their file names, PixelSpacing goes to the right axes,
// and broken folders are errors rather than crashes: a folder without DICOM
// files, a series with a slice missing, unevenly spaced slices, a slice cut
// short, each with a message that names the files and the distances (also
// in LastErrorMessage) and no image.
//
// Each check runs on a series the test writes itself (DICOMTestSeries.h: an
// oblique, shuffled series whose voxels carry their own indices), so that
// it runs in a fresh clone, and again on the real aorta series of
// ../shared/data (skipped, and reported as skipped, when it is absent),
// which lands voxel for voxel on the MetaImage it was made from.
#include "DICOMTestSeries.h"
#include "vtkMRNavImageReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDICOMImageReader.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string SeriesFolder = std::string(MRNAV_SHARED_DATA_DIR) + "/dicom/aorta-mra";
const std::string MetaImage = std::string(MRNAV_SHARED_DATA_DIR) + "/vmtk/aorta.mha";

// A fresh, empty folder for one test.
std::string TempFolder(const std::string& name)
{
  const fs::path folder = fs::path(MRNAV_TEST_TMP_DIR) / ("dicom-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder.string();
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// Copies a slice, replacing one byte sequence of its header by another of the
// same length (a PixelSpacing or orientation string, a binary Rows value).
void CopyPatched(const std::string& from,
                 const std::string& to,
                 const std::string& find,
                 const std::string& replace)
{
  std::string bytes = ReadBytes(from);
  ASSERT_EQ(find.size(), replace.size());
  const auto at = bytes.find(find);
  ASSERT_NE(at, std::string::npos) << "'" << find << "' not in " << from;
  ASSERT_EQ(bytes.find(find, at + 1), std::string::npos) << "'" << find << "' twice in " << from;
  bytes.replace(at, find.size(), replace);
  std::ofstream(to, std::ios::binary) << bytes;
}

void Copy(const std::string& from, const std::string& to)
{
  std::ofstream(to, std::ios::binary) << ReadBytes(from);
}

// What the reader reported: the number of ErrorEvents and the last message.
struct Errors
{
  int Count = 0;
  std::string Last;
};

// Reads `path`, collecting the ErrorEvents of the reader.
vtkSmartPointer<vtkImageData> Read(const std::string& path,
                                   Errors* errors = nullptr,
                                   vtkMRNavImageReader* reader = nullptr)
{
  vtkNew<vtkMRNavImageReader> own;
  if (!reader) {
    reader = own;
  }
  Errors seen;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetClientData(&seen);
  collect->SetCallback([](vtkObject*, unsigned long, void* client, void* message) {
    auto* errors = static_cast<Errors*>(client);
    ++errors->Count;
    errors->Last = message ? static_cast<const char*>(message) : "";
  });
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->SetFileName(path.c_str());
  reader->Update();
  reader->RemoveObservers(vtkCommand::ErrorEvent);
  if (errors) {
    *errors = seen;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}

vtkIdType VoxelCount(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  return static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
}

// Reads `path` as one slice of columns x rows pixels, without an error.
vtkSmartPointer<vtkImageData> ReadSlice(const std::string& path, int columns, int rows)
{
  Errors errors;
  vtkSmartPointer<vtkImageData> image = Read(path, &errors);
  EXPECT_EQ(errors.Count, 0) << path << ": " << errors.Last;
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_TRUE(dims[0] == columns && dims[1] == rows && dims[2] == 1)
    << path << ": " << dims[0] << " x " << dims[1] << " x " << dims[2];
  return image;
}

#define SKIP_WITHOUT_REAL_DATA()                                                                   \
  if (!fs::is_directory(SeriesFolder) || !fs::exists(MetaImage)) {                                 \
    GTEST_SKIP() << "real data not available: " << SeriesFolder << " and " << MetaImage;           \
  }

TEST(DICOMSeries, LandsVoxelForVoxelOnTheMetaImageInPatientSpace)
{
  SKIP_WITHOUT_REAL_DATA();
  Errors errors;
  vtkSmartPointer<vtkImageData> dicom = Read(SeriesFolder, &errors);
  EXPECT_EQ(errors.Count, 0) << errors.Last;
  vtkSmartPointer<vtkImageData> meta = Read(MetaImage);
  int dd[3], dm[3];
  dicom->GetDimensions(dd);
  meta->GetDimensions(dm);
  ASSERT_EQ(dd[0], 157);
  ASSERT_EQ(dd[1], 393);
  ASSERT_EQ(dd[2], 34);
  for (int axis = 0; axis < 3; ++axis) {
    ASSERT_EQ(dd[axis], dm[axis]);
    EXPECT_NEAR(dicom->GetSpacing()[axis], meta->GetSpacing()[axis], 1e-3);
  }
  // A proper rotation: orthonormal columns (the DICOM frame row, column,
  // normal is right-handed).
  const double* m = dicom->GetDirectionMatrix()->GetData();
  EXPECT_NEAR(dicom->GetDirectionMatrix()->Determinant(), 1.0, 1e-9);
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      const double dot = m[a] * m[b] + m[3 + a] * m[3 + b] + m[6 + a] * m[6 + b];
      EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-9);
    }
  }

  // The series was written from the float MetaImage rounded to uint16
  // (RescaleSlope 1, intercept 0): every voxel differs by at most 1/2.
  std::vector<std::array<int, 3>> voxels;
  for (int corner = 0; corner < 8; ++corner) {
    voxels.push_back({ (corner & 1) * (dd[0] - 1),
                       ((corner >> 1) & 1) * (dd[1] - 1),
                       ((corner >> 2) & 1) * (dd[2] - 1) });
  }
  voxels.push_back({ dd[0] / 2, dd[1] / 2, dd[2] / 2 });
  std::mt19937 random(20240613);
  for (int n = 0; n < 5000; ++n) {
    voxels.push_back({ static_cast<int>(random() % dd[0]),
                       static_cast<int>(random() % dd[1]),
                       static_cast<int>(random() % dd[2]) });
  }
  double brightest = 0;
  for (const auto& ijk : voxels) {
    double point[3], index[3];
    dicom->TransformContinuousIndexToPhysicalPoint(ijk[0], ijk[1], ijk[2], point);
    meta->TransformPhysicalPointToContinuousIndex(point, index);
    int other[3];
    for (int axis = 0; axis < 3; ++axis) {
      other[axis] = static_cast<int>(std::lround(index[axis]));
      ASSERT_NEAR(index[axis], other[axis], 1e-3)
        << "voxel " << ijk[0] << " " << ijk[1] << " " << ijk[2] << " axis " << axis;
      ASSERT_GE(other[axis], 0);
      ASSERT_LT(other[axis], dm[axis]);
    }
    const double a = dicom->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], 0);
    const double b = meta->GetScalarComponentAsDouble(other[0], other[1], other[2], 0);
    ASSERT_NEAR(a, b, 0.5 + 1e-3) << "voxel " << ijk[0] << " " << ijk[1] << " " << ijk[2];
    brightest = std::max(brightest, a);
  }
  // The sample reaches the contrast-filled lumen, not only the background.
  EXPECT_GT(brightest, 1500.0);
}

TEST(DICOMSeries, StacksSlicesByPositionAlongTheNormalNotByFileName)
{
  SKIP_WITHOUT_REAL_DATA();
  vtkNew<vtkMRNavImageReader> reader;
  vtkSmartPointer<vtkImageData> image = Read(SeriesFolder, nullptr, reader);
  ASSERT_EQ(reader->GetNumberOfSliceFiles(), 34);
  std::vector<std::string> names;
  double previous = -HUGE_VAL;
  for (int k = 0; k < reader->GetNumberOfSliceFiles(); ++k) {
    names.push_back(reader->GetSliceFileName(k));
    // Each file's own header, read by VTK's stock reader.
    vtkNew<vtkDICOMImageReader> header;
    header->SetFileName(reader->GetSliceFileName(k));
    header->UpdateInformation();
    const float* ipp = header->GetImagePositionPatient();
    const float* iop = header->GetImageOrientationPatient();
    const double normal[3] = { iop[1] * iop[5] - iop[2] * iop[4],
                               iop[2] * iop[3] - iop[0] * iop[5],
                               iop[0] * iop[4] - iop[1] * iop[3] };
    const double along = ipp[0] * normal[0] + ipp[1] * normal[1] + ipp[2] * normal[2];
    EXPECT_GT(along, previous + 1.0) << names.back();
    previous = along;
    // Voxel (0, 0, k) is the first pixel of that file, at its position.
    double point[3];
    image->TransformIndexToPhysicalPoint(0, 0, k, point);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(point[axis], ipp[axis], 1e-3) << names.back() << " axis " << axis;
    }
  }
  // The test data are shuffled: name order is not the stacking order.
  EXPECT_FALSE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(vtkMRNavImageReader::CanReadFile(SeriesFolder.c_str()), 1);
}

TEST(DICOMSeries, ReadsOneSliceWithRectangularPixelsAndSkipsOtherFiles)
{
  SKIP_WITHOUT_REAL_DATA();
  // One slice whose rows are 0.5 mm apart and whose columns are 0.7 mm apart
  // (PixelSpacing is "between rows \ between columns"), next to a text file.
  const std::string folder = TempFolder("one-slice");
  const std::string slice = folder + "/slice.dcm";
  CopyPatched(SeriesFolder + "/IM0000.dcm", slice, "0.878906\\0.878906", "0.500000\\0.700000");
  std::ofstream(folder + "/notes.txt") << "not a DICOM file\n";
  vtkSmartPointer<vtkImageData> meta = Read(MetaImage);

  for (const std::string& path : { folder, slice }) {
    vtkSmartPointer<vtkImageData> image = ReadSlice(path, 157, 393);
    if (VoxelCount(image) != 157 * 393) {
      continue;
    }
    EXPECT_NEAR(image->GetSpacing()[0], 0.7, 1e-9);
    EXPECT_NEAR(image->GetSpacing()[1], 0.5, 1e-9);
    EXPECT_NEAR(image->GetSpacing()[2], 1.50009, 1e-9); // SliceThickness
    // ImagePositionPatient -156.445\-24.6094\0, rows along -x, columns
    // along -y: pixel (column c, row r) lies at IPP + 0.7 c (-x) + 0.5 r (-y).
    for (const int c : { 0, 156 }) {
      for (const int r : { 0, 100, 392 }) {
        double point[3];
        image->TransformIndexToPhysicalPoint(c, r, 0, point);
        EXPECT_NEAR(point[0], -156.445 - 0.7 * c, 1e-6);
        EXPECT_NEAR(point[1], -24.6094 - 0.5 * r, 1e-6);
        EXPECT_NEAR(point[2], 0.0, 1e-9);
        // The pixels are the MetaImage's first slice, row for row.
        EXPECT_NEAR(image->GetScalarComponentAsDouble(c, r, 0, 0),
                    meta->GetScalarComponentAsDouble(c, r, 0, 0),
                    0.5 + 1e-3);
      }
    }
  }
}

TEST(DICOMSeries, EmptyFolderIsAnErrorAndNoImage)
{
  const std::string folder = TempFolder("empty");
  Errors errors;
  vtkSmartPointer<vtkImageData> image = Read(folder, &errors);
  EXPECT_EQ(errors.Count, 1);
  EXPECT_NE(errors.Last.find("no DICOM files"), std::string::npos) << errors.Last;
  EXPECT_EQ(VoxelCount(image), 0);
  EXPECT_EQ(vtkMRNavImageReader::CanReadFile(folder.c_str()), 0);

  // Only files that are not DICOM: the same error.
  std::ofstream(folder + "/readme.txt") << "no slices here\n";
  image = Read(folder, &errors);
  EXPECT_EQ(errors.Count, 1);
  EXPECT_NE(errors.Last.find("no DICOM files"), std::string::npos) << errors.Last;
  EXPECT_EQ(VoxelCount(image), 0);
}

// Reading `folder` gives one error that holds `reason`, and no image.
void ExpectOneError(const std::string& name, const std::string& folder, const std::string& reason)
{
  Errors errors;
  vtkSmartPointer<vtkImageData> image = Read(folder, &errors);
  EXPECT_EQ(errors.Count, 1) << name;
  EXPECT_NE(errors.Last.find(reason), std::string::npos) << name << ": " << errors.Last;
  EXPECT_EQ(VoxelCount(image), 0) << name;
}

// Two slices that cannot belong to one volume: one error that says why.
void ExpectRejected(const std::string& name,
                    const std::string& find,
                    const std::string& replace,
                    const std::string& reason)
{
  const std::string folder = TempFolder(name);
  Copy(SeriesFolder + "/IM0000.dcm", folder + "/a.dcm");
  if (find.empty()) {
    Copy(SeriesFolder + "/IM0000.dcm", folder + "/b.dcm");
  } else {
    CopyPatched(SeriesFolder + "/IM0007.dcm", folder + "/b.dcm", find, replace);
  }
  ExpectOneError(name, folder, reason);
}

TEST(DICOMSeries, SlicesOfDifferentSizeOrOrientationOrAtOnePlaceAreErrors)
{
  SKIP_WITHOUT_REAL_DATA();
  // Rows (0028,0010) = 393 in implicit little-endian: tag, length 2, value.
  ExpectRejected("size",
                 std::string("\x28\x00\x10\x00\x02\x00\x00\x00\x89\x01", 10),
                 std::string("\x28\x00\x10\x00\x02\x00\x00\x00\x88\x01", 10),
                 "one size");
  ExpectRejected("orientation",
                 "-1.0\\0.0\\0.0\\0.0\\-1.0\\0.0",
                 "-1.0\\0.0\\0.0\\0.0\\0.0\\-1.0",
                 "ImageOrientationPatient");
  ExpectRejected("same-position", "", "", "same position");
}

// The real series copied into a fresh folder, but for the files `skip`;
// `patch` may change the bytes of one file on the way.
std::string CopySeries(const std::string& name,
                       const std::vector<std::string>& skip,
                       const std::string& patched = "",
                       const std::string& find = "",
                       const std::string& replace = "")
{
  const std::string folder = TempFolder(name);
  for (const auto& entry : fs::directory_iterator(SeriesFolder)) {
    const std::string file = entry.path().filename().string();
    if (std::find(skip.begin(), skip.end(), file) != skip.end()) {
      continue;
    }
    if (file == patched) {
      CopyPatched(entry.path().string(), folder + "/" + file, find, replace);
    } else {
      Copy(entry.path().string(), folder + "/" + file);
    }
  }
  return folder;
}

// Reading `folder` fails once, with a message holding each fragment, the
// same in LastErrorMessage, and no image.
void ExpectRefused(const std::string& folder, const std::vector<std::string>& fragments)
{
  vtkNew<vtkMRNavImageReader> reader;
  Errors errors;
  vtkSmartPointer<vtkImageData> image = Read(folder, &errors, reader);
  EXPECT_EQ(errors.Count, 1) << errors.Last;
  EXPECT_EQ(VoxelCount(image), 0);
  const std::string message = reader->GetLastErrorMessage();
  EXPECT_NE(errors.Last.find(message), std::string::npos) << errors.Last;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(message.find(fragment), std::string::npos)
      << "'" << message << "' lacks '" << fragment << "'";
  }
}

TEST(DICOMSeries, AFolderWithoutDICOMNamesTheFolder)
{
  const std::string folder = TempFolder("no-dicom");
  std::ofstream(folder + "/image.png") << "\x89PNG not a DICOM file\n";
  ExpectRefused(folder, { folder, "no DICOM files in this folder" });
}

TEST(DICOMSeries, AMissingSliceIsAnError)
{
  SKIP_WITHOUT_REAL_DATA();
  // IM0001.dcm is the sixth slice (z = 7.50045 mm); its neighbours lie
  // 3.00018 mm apart, twice the 1.50009 mm of the others.
  const std::string folder = CopySeries("missing-slice", { "IM0001.dcm" });
  ExpectRefused(folder,
                { "1 slice is missing between",
                  "3.00018 mm apart",
                  "the median spacing of the 33 slices is 1.50009 mm" });
  // Without the first slice the stack is whole again, one slice shorter.
  const std::string shorter = CopySeries("first-slice-gone", { "IM0000.dcm" });
  Errors errors;
  vtkSmartPointer<vtkImageData> image = Read(shorter, &errors);
  EXPECT_EQ(errors.Count, 0) << errors.Last;
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[2], 33);
}

TEST(DICOMSeries, UnevenlySpacedSlicesAreAnError)
{
  SKIP_WITHOUT_REAL_DATA();
  // The sixth slice moved 0.5 mm towards the fifth: gaps of 1.00009 and
  // 2.00009 mm around it.
  const std::string folder =
    CopySeries("uneven", {}, "IM0001.dcm", "-24.6094\\7.50045", "-24.6094\\7.00045");
  ExpectRefused(folder, { "inconsistent slice spacing", "1.00009 mm apart", "1.50009 mm" });
}

TEST(DICOMSeries, ASliceCutShortIsAnError)
{
  SKIP_WITHOUT_REAL_DATA();
  const std::string folder = CopySeries("cut-short", {});
  const std::string slice = folder + "/IM0012.dcm";
  const std::string bytes = ReadBytes(slice);
  std::ofstream(slice, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  ExpectRefused(folder, { "IM0012.dcm' holds", "157 x 393 pixels of 16 bits", "cut short" });
}

// The series of `geometry` written into a fresh folder `name` (but for the
// slices in `skip`).
std::string WrittenSeries(const std::string& name,
                          const dicomtest::Geometry& geometry,
                          const std::vector<int>& skip = {})
{
  const std::string folder = TempFolder("written-" + name);
  dicomtest::WriteSeries(folder, geometry, skip);
  return folder;
}

std::string WrittenFile(const std::string& folder, const dicomtest::Geometry& geometry, int slice)
{
  return folder + "/" + dicomtest::FileName(geometry, slice);
}

TEST(DICOMSeries, WrittenSeriesLandsEveryVoxelWhereItsHeaderSays)
{
  const dicomtest::Geometry geometry;
  const std::string folder = WrittenSeries("whole", geometry);
  Errors errors;
  vtkNew<vtkMRNavImageReader> reader;
  vtkSmartPointer<vtkImageData> image = Read(folder, &errors, reader);
  EXPECT_EQ(errors.Count, 0) << errors.Last;
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], geometry.Columns);
  ASSERT_EQ(dims[1], geometry.Rows);
  ASSERT_EQ(dims[2], geometry.Slices);
  // i runs along a row (the column spacing), j down the rows, k along the
  // normal at the spacing of the positions (not the SliceThickness of 2 mm).
  EXPECT_NEAR(image->GetSpacing()[0], geometry.ColumnSpacing, 1e-9);
  EXPECT_NEAR(image->GetSpacing()[1], geometry.RowSpacing, 1e-9);
  EXPECT_NEAR(image->GetSpacing()[2], geometry.SliceSpacing, 1e-4);
  // The direction matrix's columns: row, column, normal (a proper rotation).
  const dicomtest::Vector axes[3] = { geometry.Row, geometry.Column, geometry.Normal() };
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  for (int a = 0; a < 3; ++a) {
    for (int n = 0; n < 3; ++n) {
      EXPECT_NEAR(direction->GetElement(n, a), axes[a][n], 1e-6) << "axis " << a << " row " << n;
    }
  }
  EXPECT_NEAR(direction->Determinant(), 1.0, 1e-9);
  // The origin is the first slice along the normal, whichever file holds it.
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(image->GetOrigin()[n], geometry.Origin[n], 1e-4);
  }
  ASSERT_EQ(image->GetScalarType(), VTK_UNSIGNED_SHORT);
  // Every voxel: its own code (column, row and slice it was written as)
  // and the point the header gives it.
  int wrong = 0;
  double worst = 0.0;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        if (image->GetScalarComponentAsDouble(i, j, k, 0) != geometry.Code(i, j, k) &&
            ++wrong <= 5) {
          ADD_FAILURE() << "voxel " << i << " " << j << " " << k << " holds "
                        << image->GetScalarComponentAsDouble(i, j, k, 0) << ", written as "
                        << geometry.Code(i, j, k);
        }
        double point[3];
        image->TransformIndexToPhysicalPoint(i, j, k, point);
        const dicomtest::Vector expected = geometry.Point(i, j, k);
        for (int n = 0; n < 3; ++n) {
          worst = std::max(worst, std::abs(point[n] - expected[n]));
        }
      }
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_LT(worst, 1e-3) << "mm between a voxel and where its header puts it";
  EXPECT_EQ(vtkMRNavImageReader::CanReadFile(folder.c_str()), 1);
  // Reading one file of the folder reads that slice alone.
  image = Read(WrittenFile(folder, geometry, 5), &errors);
  EXPECT_EQ(errors.Count, 0) << errors.Last;
  image->GetDimensions(dims);
  ASSERT_EQ(dims[2], 1);
  EXPECT_EQ(image->GetScalarComponentAsDouble(3, 2, 0, 0), geometry.Code(3, 2, 5));
}

TEST(DICOMSeries, WrittenSeriesIsStackedByPositionNotByFileName)
{
  const dicomtest::Geometry geometry;
  const std::string folder = WrittenSeries("order", geometry);
  vtkNew<vtkMRNavImageReader> reader;
  vtkSmartPointer<vtkImageData> image = Read(folder, nullptr, reader);
  ASSERT_EQ(reader->GetNumberOfSliceFiles(), geometry.Slices);
  std::vector<std::string> names;
  for (int k = 0; k < geometry.Slices; ++k) {
    names.push_back(fs::path(reader->GetSliceFileName(k)).filename().string());
    EXPECT_EQ(names.back(), dicomtest::FileName(geometry, k)) << "slice " << k;
    // Voxel (0, 0, k) is the first pixel of that file, at its position.
    double point[3];
    image->TransformIndexToPhysicalPoint(0, 0, k, point);
    const dicomtest::Vector position = geometry.Position(k);
    for (int n = 0; n < 3; ++n) {
      EXPECT_NEAR(point[n], position[n], 1e-4) << names.back() << " axis " << n;
    }
  }
  EXPECT_FALSE(std::is_sorted(names.begin(), names.end()));

  // The same slices numbered the other way round along the normal: the
  // stack is the same volume.
  const std::string other = TempFolder("written-reversed");
  for (int k = 0; k < geometry.Slices; ++k) {
    dicomtest::WriteSlice(other + "/" + std::to_string(k) + ".dcm",
                          dicomtest::SliceOf(geometry, geometry.Slices - 1 - k));
  }
  vtkSmartPointer<vtkImageData> again = Read(other);
  int dims[3];
  again->GetDimensions(dims);
  ASSERT_EQ(dims[2], geometry.Slices);
  for (int k = 0; k < geometry.Slices; ++k) {
    EXPECT_EQ(again->GetScalarComponentAsDouble(1, 1, k, 0), geometry.Code(1, 1, k));
  }
}

TEST(DICOMSeries, WrittenSliceWithRectangularPixelsNextToAnotherFile)
{
  // One slice whose rows are 0.5 mm apart and whose columns are 0.7 mm
  // apart (PixelSpacing is "between rows \ between columns"), axial (rows
  // along -x, columns along -y: L, P), next to a text file.
  dicomtest::Geometry geometry;
  geometry.Row = { -1.0, 0.0, 0.0 };
  geometry.Column = { 0.0, -1.0, 0.0 };
  geometry.RowSpacing = 0.5;
  geometry.ColumnSpacing = 0.7;
  geometry.SliceThickness = 1.5;
  const std::string folder = TempFolder("written-one-slice");
  const std::string slice = folder + "/slice.dcm";
  dicomtest::WriteSlice(slice, dicomtest::SliceOf(geometry, 0));
  std::ofstream(folder + "/notes.txt") << "not a DICOM file\n";
  for (const std::string& path : { folder, slice }) {
    vtkSmartPointer<vtkImageData> image = ReadSlice(path, geometry.Columns, geometry.Rows);
    if (VoxelCount(image) != geometry.Columns * geometry.Rows) {
      continue;
    }
    EXPECT_NEAR(image->GetSpacing()[0], 0.7, 1e-9);
    EXPECT_NEAR(image->GetSpacing()[1], 0.5, 1e-9);
    EXPECT_NEAR(image->GetSpacing()[2], 1.5, 1e-9); // one slice: its SliceThickness
    // Pixel (column c, row r) lies at IPP + 0.7 c (-x) + 0.5 r (-y).
    for (const int c : { 0, 7, geometry.Columns - 1 }) {
      for (const int r : { 0, 5, geometry.Rows - 1 }) {
        double point[3];
        image->TransformIndexToPhysicalPoint(c, r, 0, point);
        EXPECT_NEAR(point[0], geometry.Origin[0] - 0.7 * c, 1e-6);
        EXPECT_NEAR(point[1], geometry.Origin[1] - 0.5 * r, 1e-6);
        EXPECT_NEAR(point[2], geometry.Origin[2], 1e-6);
        EXPECT_EQ(image->GetScalarComponentAsDouble(c, r, 0, 0), geometry.Code(c, r, 0));
      }
    }
  }
}

// Two written slices that cannot belong to one volume: one error that says
// why, and no image.
void ExpectWrittenPairRejected(const std::string& name,
                               const dicomtest::Slice& second,
                               const std::string& reason)
{
  const dicomtest::Geometry geometry;
  const std::string folder = TempFolder("written-" + name);
  dicomtest::WriteSlice(folder + "/a.dcm", dicomtest::SliceOf(geometry, 0));
  dicomtest::WriteSlice(folder + "/b.dcm", second);
  ExpectOneError(name, folder, reason);
}

TEST(DICOMSeries, WrittenSlicesOfDifferentSizeOrOrientationOrAtOnePlaceAreErrors)
{
  const dicomtest::Geometry geometry;
  dicomtest::Slice smaller = dicomtest::SliceOf(geometry, 1);
  smaller.Rows -= 1;
  smaller.Pixels.resize(static_cast<std::size_t>(smaller.Rows) * smaller.Columns);
  ExpectWrittenPairRejected("size", smaller, "one size");
  dicomtest::Slice turned = dicomtest::SliceOf(geometry, 1);
  turned.Orientation = { 1, 0, 0, 0, 0, -1 };
  ExpectWrittenPairRejected("orientation", turned, "ImageOrientationPatient");
  ExpectWrittenPairRejected("same-position", dicomtest::SliceOf(geometry, 0), "same position");
}

TEST(DICOMSeries, WrittenSeriesWithASliceMissingIsAnError)
{
  // Slice 3 of 8 gone: its neighbours lie 2.5 mm apart, twice the 1.25 mm
  // of the others.
  const dicomtest::Geometry geometry;
  const std::string folder = WrittenSeries("missing-slice", geometry, { 3 });
  ExpectRefused(folder,
                { "1 slice is missing between '" + WrittenFile(folder, geometry, 2) + "' and '" +
                    WrittenFile(folder, geometry, 4) + "'",
                  "2.5 mm apart",
                  "the median spacing of the 7 slices is 1.25 mm" });
  // Two slices gone next to each other: the message counts them.
  const std::string two = WrittenSeries("two-missing", geometry, { 3, 4 });
  ExpectRefused(two, { "2 slices are missing between", "3.75 mm apart" });
  // Without the first slice the stack is whole again, one slice shorter,
  // and starts at the second slice's position.
  const std::string shorter = WrittenSeries("first-slice-gone", geometry, { 0 });
  Errors errors;
  vtkSmartPointer<vtkImageData> image = Read(shorter, &errors);
  EXPECT_EQ(errors.Count, 0) << errors.Last;
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[2], geometry.Slices - 1);
  const dicomtest::Vector second = geometry.Position(1);
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(image->GetOrigin()[n], second[n], 1e-4);
  }
  EXPECT_EQ(image->GetScalarComponentAsDouble(0, 0, 0, 0), geometry.Code(0, 0, 1));
}

TEST(DICOMSeries, WrittenSeriesUnevenlySpacedIsAnError)
{
  // Slice 3 moved 0.4 mm towards slice 2: gaps of 0.85 and 1.65 mm around it.
  const dicomtest::Geometry geometry;
  const std::string folder = WrittenSeries("uneven", geometry);
  dicomtest::Slice moved = dicomtest::SliceOf(geometry, 3);
  moved.Position = geometry.Position(3.0 - 0.4 / geometry.SliceSpacing);
  dicomtest::WriteSlice(WrittenFile(folder, geometry, 3), moved);
  ExpectRefused(folder,
                { "inconsistent slice spacing",
                  "'" + WrittenFile(folder, geometry, 2) + "' and '" +
                    WrittenFile(folder, geometry, 3) + "' lie 0.85", // (0.850001: DS text)
                  "the median spacing of the 8 slices is 1.25 mm" });
}

TEST(DICOMSeries, WrittenSliceCutShortIsAnError)
{
  const dicomtest::Geometry geometry;
  const std::string folder = WrittenSeries("cut-short", geometry);
  const std::string slice = WrittenFile(folder, geometry, 4);
  const std::string bytes = ReadBytes(slice);
  std::ofstream(slice, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  ExpectRefused(folder,
                { "'" + slice + "' holds " + std::to_string(bytes.size() / 2) + " bytes",
                  "24 x 20 pixels of 16 bits need (960 bytes)",
                  "cut short" });
  // Cut inside the pixels, the header whole: the last row is missing.
  const std::string tail = WrittenSeries("cut-tail", geometry);
  const std::string last = WrittenFile(tail, geometry, 6);
  const std::string whole = ReadBytes(last);
  std::ofstream(last, std::ios::binary | std::ios::trunc)
    << whole.substr(0, whole.size() - 2 * geometry.Columns);
  ExpectRefused(tail, { "'" + last + "'", "cut short" });
}

} // namespace
