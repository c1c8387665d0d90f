// Orientation survives the MRNav image writer and reader in both formats,
// VTK's stock readers see the same voxels and spacing, and failures leave
// no file behind.
#include "vtkMRNavImageReader.h"
#include "vtkMRNavImageWriter.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace {

std::string TempPath(const std::string& name)
{
  return std::string(MRNAV_TEST_TMP_DIR) + "/" + name;
}

bool Exists(const std::string& path)
{
  return static_cast<bool>(std::ifstream(path));
}

// A rotation about a skew axis, optionally made left-handed by flipping the
// third index axis (as a DICOM series stacked against its normal would be).
void MakeDirection(bool leftHanded, double direction[9])
{
  const double angle = 0.7;
  double axis[3] = { 1.0, -2.0, 0.5 };
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& a : axis) {
    a /= norm;
  }
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  const double r[9] = { t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
                        t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
                        t * x * z - s * y, t * y * z + s * x, t * z * z + c };
  for (int n = 0; n < 9; ++n) {
    direction[n] = r[n];
  }
  if (leftHanded) {
    for (int row = 0; row < 3; ++row) {
      direction[3 * row + 2] = -direction[3 * row + 2];
    }
  }
}

vtkSmartPointer<vtkImageData> MakePhantom(bool leftHanded)
{
  vtkNew<vtkMRNavVesselPhantom> phantom;
  double direction[9];
  MakeDirection(leftHanded, direction);
  phantom->SetDirection(direction);
  phantom->SetOrigin(-12.5, 40.25, 101.0);
  phantom->SetDimensions(40, 36, 24);
  phantom->SetSpacing(0.8, 0.7, 2.0);
  phantom->SetHelixRadius(5.0);
  phantom->SetRadius(2.5);
  phantom->SetEndRadius(1.5);
  phantom->Update();
  vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(phantom->GetOutput());
  return image;
}

// The patient position of every voxel of `b` must equal that of the voxel
// with the same value in `a`: compared at the eight corners and the centre.
void ExpectSameVoxelsInSpace(vtkImageData* a, vtkImageData* b)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  ASSERT_EQ(da[0], db[0]);
  ASSERT_EQ(da[1], db[1]);
  ASSERT_EQ(da[2], db[2]);
  for (int corner = 0; corner < 9; ++corner) {
    const int ijk[3] = { corner == 8 ? da[0] / 2 : (corner & 1) * (da[0] - 1),
                         corner == 8 ? da[1] / 2 : ((corner >> 1) & 1) * (da[1] - 1),
                         corner == 8 ? da[2] / 2 : ((corner >> 2) & 1) * (da[2] - 1) };
    double point[3];
    a->TransformContinuousIndexToPhysicalPoint(ijk[0], ijk[1], ijk[2], point);
    double index[3];
    b->TransformPhysicalPointToContinuousIndex(point, index);
    int rounded[3];
    // NIfTI keeps the geometry in float32: a voxel index is exact to ~1e-6.
    for (int axis = 0; axis < 3; ++axis) {
      rounded[axis] = static_cast<int>(std::lround(index[axis]));
      EXPECT_NEAR(index[axis], rounded[axis], 1e-4) << "corner " << corner;
    }
    EXPECT_FLOAT_EQ(a->GetScalarComponentAsFloat(ijk[0], ijk[1], ijk[2], 0),
                    b->GetScalarComponentAsFloat(rounded[0], rounded[1], rounded[2], 0))
      << "corner " << corner;
  }
}

vtkSmartPointer<vtkImageData> WriteAndRead(vtkImageData* image, const std::string& path)
{
  std::remove(path.c_str());
  vtkNew<vtkMRNavImageWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 1);
  EXPECT_TRUE(Exists(path));
  vtkNew<vtkMRNavImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> read = vtkSmartPointer<vtkImageData>::New();
  read->ShallowCopy(reader->GetOutput());
  return read;
}

class ImageRoundTrip : public ::testing::TestWithParam<std::tuple<std::string, bool>>
{};

TEST_P(ImageRoundTrip, KeepsTheGeometryInPatientCoordinates)
{
  const std::string extension = std::get<0>(GetParam());
  const bool leftHanded = std::get<1>(GetParam());
  vtkSmartPointer<vtkImageData> image = MakePhantom(leftHanded);
  const std::string path =
    TempPath(std::string("roundtrip") + (leftHanded ? "-left" : "-right") + extension);
  vtkSmartPointer<vtkImageData> read = WriteAndRead(image, path);
  ExpectSameVoxelsInSpace(image, read);
  if (!leftHanded) {
    // Right-handed volumes come back voxel for voxel with the same matrix.
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(read->GetOrigin()[axis], image->GetOrigin()[axis], 1e-4);
      EXPECT_NEAR(read->GetSpacing()[axis], image->GetSpacing()[axis], 1e-6);
    }
    for (int n = 0; n < 9; ++n) {
      EXPECT_NEAR(
        read->GetDirectionMatrix()->GetData()[n], image->GetDirectionMatrix()->GetData()[n], 1e-6);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats,
                         ImageRoundTrip,
                         ::testing::Combine(::testing::Values(".mha", ".nii", ".nii.gz"),
                                            ::testing::Bool()));

TEST(ImageIO, StockReadersSeeTheSameVoxelsAndSpacing)
{
  vtkSmartPointer<vtkImageData> image = MakePhantom(false);
  const std::string mha = TempPath("stock.mha");
  const std::string nii = TempPath("stock.nii.gz");
  WriteAndRead(image, mha);
  WriteAndRead(image, nii);

  vtkNew<vtkMetaImageReader> meta;
  meta->SetFileName(mha.c_str());
  meta->Update();
  vtkNew<vtkNIFTIImageReader> nifti;
  nifti->SetFileName(nii.c_str());
  nifti->Update();
  for (vtkImageData* read : { meta->GetOutput(), nifti->GetOutput() }) {
    int d[3], e[3];
    read->GetDimensions(d);
    image->GetDimensions(e);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(d[axis], e[axis]);
      EXPECT_NEAR(read->GetSpacing()[axis], image->GetSpacing()[axis], 1e-6);
    }
    vtkDataArray* a = image->GetPointData()->GetScalars();
    vtkDataArray* b = read->GetPointData()->GetScalars();
    ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
    for (vtkIdType n = 0; n < a->GetNumberOfTuples(); n += 97) {
      EXPECT_FLOAT_EQ(a->GetTuple1(n), b->GetTuple1(n));
    }
  }
  // MetaImage's Offset is the origin; NIfTI's qform maps VTK data
  // coordinates to RAS, which is LPS with x and y negated.
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(meta->GetOutput()->GetOrigin()[axis], image->GetOrigin()[axis], 1e-4);
  }
  vtkMatrix4x4* q = nifti->GetQFormMatrix();
  ASSERT_NE(q, nullptr);
  EXPECT_NEAR(-q->GetElement(0, 3), image->GetOrigin()[0], 1e-3);
  EXPECT_NEAR(-q->GetElement(1, 3), image->GetOrigin()[1], 1e-3);
  EXPECT_NEAR(q->GetElement(2, 3), image->GetOrigin()[2], 1e-3);
}

TEST(ImageIO, NIfTIScaleSlopeAndInterceptAreApplied)
{
  // An 8-bit volume whose header says value = 2.21 * stored - 5 (a CT
  // angiogram's scl_slope), as scanners' converters write them.
  vtkNew<vtkImageData> stored;
  stored->SetDimensions(7, 6, 5);
  stored->SetSpacing(0.5, 0.5, 1.0);
  stored->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* bytes = static_cast<unsigned char*>(stored->GetScalarPointer());
  for (vtkIdType v = 0; v < 7 * 6 * 5; ++v) {
    bytes[v] = static_cast<unsigned char>((v * 37) % 256);
  }
  for (const auto& [slope, intercept] :
       { std::pair<double, double>{ 2.21, -5.0 }, { 0.0, 0.0 }, { 1.0, 0.0 } }) {
    const std::string nii = TempPath("scaled.nii");
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(stored);
    writer->SetFileName(nii.c_str());
    writer->SetRescaleSlope(slope);
    writer->SetRescaleIntercept(intercept);
    writer->Write();
    vtkNew<vtkMRNavImageReader> reader;
    reader->SetFileName(nii.c_str());
    reader->Update();
    vtkImageData* read = reader->GetOutput();
    vtkDataArray* values = read->GetPointData()->GetScalars();
    ASSERT_NE(values, nullptr) << reader->GetLastErrorMessage();
    ASSERT_EQ(values->GetNumberOfTuples(), 7 * 6 * 5);
    const bool scaled = slope != 0.0 && !(slope == 1.0 && intercept == 0.0);
    EXPECT_EQ(values->GetDataType(), scaled ? VTK_FLOAT : VTK_UNSIGNED_CHAR) << slope;
    for (vtkIdType v = 0; v < values->GetNumberOfTuples(); ++v) {
      const double expected = scaled ? slope * bytes[v] + intercept : bytes[v];
      ASSERT_NEAR(values->GetTuple1(v), expected, 1e-4 * std::abs(expected) + 1e-6) << v;
    }
    vtkDataArray* recorded = read->GetFieldData()->GetArray("RescaleSlope");
    if (scaled) {
      ASSERT_NE(recorded, nullptr);
      EXPECT_NEAR(recorded->GetTuple1(0), slope, 1e-6);
      EXPECT_NEAR(
        read->GetFieldData()->GetArray("RescaleIntercept")->GetTuple1(0), intercept, 1e-6);
      // The pipeline is told the type before the voxels are read.
      vtkInformation* info =
        vtkDataObject::GetActiveFieldInformation(reader->GetOutputInformation(0),
                                                 vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                                 vtkDataSetAttributes::SCALARS);
      ASSERT_NE(info, nullptr);
      EXPECT_EQ(info->Get(vtkDataObject::FIELD_ARRAY_TYPE()), VTK_FLOAT);
    } else {
      EXPECT_EQ(recorded, nullptr);
    }
  }
}

TEST(ImageIO, WriterRefusesUnknownFormatsAndLeavesNoFile)
{
  vtkSmartPointer<vtkImageData> image = MakePhantom(false);
  const std::string path = TempPath("refused.png");
  std::remove(path.c_str());
  vtkNew<vtkMRNavImageWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
  EXPECT_NE(writer->GetErrorCode(), 0u);
  EXPECT_FALSE(Exists(path));
}

TEST(ImageIO, ReaderReportsMissingFilesAndUnknownFormats)
{
  int errors = 0;
  vtkNew<vtkCallbackCommand> countErrors;
  countErrors->SetClientData(&errors);
  countErrors->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  vtkNew<vtkMRNavImageReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, countErrors);
  reader->SetFileName(TempPath("does-not-exist.mha").c_str());
  reader->Update();
  EXPECT_EQ(errors, 1);
  EXPECT_NE(std::string(reader->GetLastErrorMessage()).find("cannot open"), std::string::npos)
    << reader->GetLastErrorMessage();
  EXPECT_EQ(vtkMRNavImageReader::CanReadFile("volume.nii.gz"), 1);
  EXPECT_EQ(vtkMRNavImageReader::CanReadFile("volume.png"), 0);
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0] * dims[1] * dims[2], 0);
}

TEST(ImageIO, ReadsTheRealAortaWithItsHeaderOrientation)
{
  const std::string path = std::string(MRNAV_SHARED_DATA_DIR) + "/vmtk/aorta.mha";
  if (!Exists(path)) {
    GTEST_SKIP() << "real data not available: " << path;
  }
  vtkNew<vtkMRNavImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 157);
  EXPECT_EQ(dims[1], 393);
  EXPECT_EQ(dims[2], 34);
  // TransformMatrix = -1 0 0 0 -1 0 0 0 1: index axes run along -x and -y.
  const double* m = image->GetDirectionMatrix()->GetData();
  EXPECT_DOUBLE_EQ(m[0], -1.0);
  EXPECT_DOUBLE_EQ(m[4], -1.0);
  EXPECT_DOUBLE_EQ(m[8], 1.0);
  EXPECT_NEAR(image->GetSpacing()[2], 1.5, 1e-3);
  EXPECT_STREQ(reader->GetLastErrorMessage(), "");

  // The checks before decoding change no voxel: the same values as VTK's
  // own MetaImage reader.
  vtkNew<vtkMetaImageReader> stock;
  stock->SetFileName(path.c_str());
  stock->Update();
  vtkDataArray* a = image->GetPointData()->GetScalars();
  vtkDataArray* b = stock->GetOutput()->GetPointData()->GetScalars();
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  for (vtkIdType n = 0; n < a->GetNumberOfTuples(); n += 101) {
    ASSERT_EQ(a->GetTuple1(n), b->GetTuple1(n)) << n;
  }
}

// The files: the aorta cut after its header crashed VTK's reader,
// cut at 300 kB it gave a partly read volume. Both are refused now, with
// the numbers, and give no image.
TEST(ImageIO, RefusesTheRealAortaCutShort)
{
  const std::string path = std::string(MRNAV_SHARED_DATA_DIR) + "/vmtk/aorta.mha";
  if (!Exists(path)) {
    GTEST_SKIP() << "real data not available: " << path;
  }
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  for (const std::size_t size : { std::size_t(3000), std::size_t(300000) }) {
    const std::string cut = TempPath("aorta-" + std::to_string(size) + ".mha");
    std::ofstream(cut, std::ios::binary | std::ios::trunc) << bytes.substr(0, size);
    int errors = 0;
    vtkNew<vtkCallbackCommand> countErrors;
    countErrors->SetClientData(&errors);
    countErrors->SetCallback(
      [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
    vtkNew<vtkMRNavImageReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, countErrors);
    reader->SetFileName(cut.c_str());
    reader->Update();
    EXPECT_EQ(errors, 1);
    const std::string message = reader->GetLastErrorMessage();
    EXPECT_NE(message.find("'" + cut + "' holds " + std::to_string(size - 361) +
                           " bytes of compressed voxel data, its header says "
                           "CompressedDataSize = 3398841 (157x393x34 float32)"),
              std::string::npos)
      << message;
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    EXPECT_EQ(dims[0] * dims[1] * dims[2], 0);
  }
}

} // namespace
