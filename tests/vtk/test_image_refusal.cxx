// Corrupt image files are refused by the MRNav image reader with one error
// that names the file and the problem, LastErrorMessage says the same, and
// no voxels come out; nothing crashes. Each file is written here: missing,
// empty, header only, half the data, for MetaImage (raw, separate raw,
// compressed), NIfTI (.nii, .nii.gz, bad vox_offset, not gzip) and VTK
// images (.vti, legacy .vtk). Good files of each kind still read.
#include "vtkMRNavImageReader.h"
#include "vtkMRNavImageWriter.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name)
{
  const fs::path folder = fs::path(MRNAV_TEST_TMP_DIR) / "refusal";
  fs::create_directories(folder);
  return (folder / name).string();
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// The first `count` bytes of `from` as `to` (a file cut short).
std::string Truncated(const std::string& from, std::size_t count, const std::string& to)
{
  WriteBytes(to, ReadBytes(from).substr(0, count));
  return to;
}

vtkSmartPointer<vtkImageData> MakePhantom()
{
  vtkNew<vtkMRNavVesselPhantom> phantom;
  phantom->SetDimensions(40, 36, 24);
  phantom->SetSpacing(0.8, 0.7, 2.0);
  phantom->SetHelixRadius(5.0);
  phantom->SetRadius(2.5);
  phantom->SetEndRadius(1.5);
  phantom->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(phantom->GetOutput());
  return image;
}

std::string WritePhantom(const std::string& name)
{
  const std::string path = TempPath(name);
  vtkNew<vtkMRNavImageWriter> writer;
  writer->SetInputData(MakePhantom());
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 1) << path;
  return path;
}

// What one read of a file gave.
struct Outcome
{
  int Errors = 0;
  std::string LastError;        // the last ErrorEvent's text
  std::string LastErrorMessage; // the reader's property
  vtkIdType Voxels = 0;
  vtkSmartPointer<vtkImageData> Image;
};

Outcome Read(const std::string& path)
{
  Outcome outcome;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetClientData(&outcome);
  collect->SetCallback([](vtkObject*, unsigned long, void* client, void* message) {
    auto* seen = static_cast<Outcome*>(client);
    ++seen->Errors;
    seen->LastError = message ? static_cast<const char*>(message) : "";
  });
  vtkNew<vtkMRNavImageReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->SetFileName(path.c_str());
  reader->Update();
  outcome.LastErrorMessage = reader->GetLastErrorMessage();
  outcome.Image = vtkSmartPointer<vtkImageData>::New();
  outcome.Image->ShallowCopy(reader->GetOutput());
  int dims[3];
  outcome.Image->GetDimensions(dims);
  outcome.Voxels = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  return outcome;
}

// `path` is refused once, with a message holding each fragment and the
// file's name, and yields no voxels.
void ExpectRefused(const std::string& path, std::initializer_list<std::string> fragments)
{
  const Outcome outcome = Read(path);
  EXPECT_EQ(outcome.Errors, 1) << path << ": " << outcome.LastError;
  EXPECT_EQ(outcome.Voxels, 0) << path;
  EXPECT_NE(outcome.LastErrorMessage.find(fs::path(path).filename().string()), std::string::npos)
    << outcome.LastErrorMessage;
  EXPECT_NE(outcome.LastError.find(outcome.LastErrorMessage), std::string::npos)
    << "the error event and LastErrorMessage differ: " << outcome.LastError;
  EXPECT_EQ(outcome.LastErrorMessage.find('\n'), std::string::npos)
    << "not one line: " << outcome.LastErrorMessage;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(outcome.LastErrorMessage.find(fragment), std::string::npos)
      << "'" << outcome.LastErrorMessage << "' lacks '" << fragment << "'";
  }
}

void ExpectReads(const std::string& path, vtkIdType voxels)
{
  const Outcome outcome = Read(path);
  EXPECT_EQ(outcome.Errors, 0) << path << ": " << outcome.LastError;
  EXPECT_EQ(outcome.LastErrorMessage, "") << path;
  EXPECT_EQ(outcome.Voxels, voxels) << path;
}

const vtkIdType PhantomVoxels = 40 * 36 * 24;

// A raw MetaImage of 40x36x24 float32 with its data LOCAL or in `dataFile`.
std::string MetaHeader(const std::string& dataFile = "LOCAL", const std::string& extra = "")
{
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "CompressedData = False\n" +
         extra +
         "ElementSpacing = 0.8 0.7 2.0\nDimSize = 40 36 24\nElementType = MET_FLOAT\n"
         "ElementDataFile = " +
         dataFile + "\n";
}

const std::size_t PhantomBytes = PhantomVoxels * 4;

TEST(ImageRefusal, MissingAndEmptyFiles)
{
  ExpectRefused(TempPath("does-not-exist.mha"), { "cannot open", "no such file" });
  for (const char* name : { "empty.mha", "empty.nii", "empty.nii.gz", "empty.vti", "empty.vtk" }) {
    WriteBytes(TempPath(name), "");
    ExpectRefused(TempPath(name), { "is empty (0 bytes)" });
  }
}

TEST(ImageRefusal, RawMetaImageCutShort)
{
  const std::string good = TempPath("raw-good.mha");
  WriteBytes(good, MetaHeader() + std::string(PhantomBytes, '\0'));
  ExpectReads(good, PhantomVoxels);

  const std::string header = TempPath("raw-header-only.mha");
  WriteBytes(header, MetaHeader());
  ExpectRefused(
    header,
    { "holds 0 bytes of voxel data, its header needs 138240 (40x36x24 float32)", "cut short" });

  const std::string half = TempPath("raw-half.mha");
  WriteBytes(half, MetaHeader() + std::string(PhantomBytes / 2, '\0'));
  ExpectRefused(half, { "holds 69120 bytes of voxel data, its header needs 138240" });

  // The MRNav writer's own file, cut inside its header and inside its data.
  const std::string written = WritePhantom("raw-written.mha");
  ExpectReads(written, PhantomVoxels);
  const std::size_t size = ReadBytes(written).size();
  ExpectRefused(Truncated(written, 100, TempPath("raw-cut-in-header.mha")),
                { "no ElementDataFile line", "cut short" });
  ExpectRefused(Truncated(written, size - 1, TempPath("raw-cut-by-one.mha")),
                { "holds 138239 bytes of voxel data, its header needs 138240" });
}

TEST(ImageRefusal, SeparateRawDataFile)
{
  const std::string header = TempPath("separate.mhd");
  WriteBytes(header, MetaHeader("separate.raw"));
  fs::remove(TempPath("separate.raw"));
  ExpectRefused(header, { "ElementDataFile", "separate.raw", "does not exist" });

  WriteBytes(TempPath("separate.raw"), std::string(PhantomBytes / 2, '\0'));
  ExpectRefused(TempPath("separate.raw"), {}); // a .raw alone is no image format
  const Outcome outcome = Read(header);
  EXPECT_EQ(outcome.Errors, 1);
  EXPECT_NE(outcome.LastErrorMessage.find(
              "separate.raw' holds 69120 bytes of voxel data, its header needs 138240"),
            std::string::npos)
    << outcome.LastErrorMessage;

  WriteBytes(TempPath("separate.raw"), std::string(PhantomBytes, '\0'));
  ExpectReads(header, PhantomVoxels);
  // HeaderSize skips bytes of the data file that are not voxels.
  WriteBytes(header, MetaHeader("separate.raw", "HeaderSize = 100\n"));
  ExpectRefused(header, { "holds 138140 bytes of voxel data, its header needs 138240" });
}

TEST(ImageRefusal, MalformedMetaImageHeaders)
{
  const std::string path = TempPath("malformed.mha");
  WriteBytes(path,
             "NDims = 3\nDimSize = 20 0 12\nElementType = MET_FLOAT\n"
             "BinaryData = True\nElementDataFile = LOCAL\n");
  ExpectRefused(path, { "non-positive size 0" });
  WriteBytes(path,
             "NDims = 3\nDimSize = 20 18 12\nElementType = MET_FLOAT128\n"
             "BinaryData = True\nElementDataFile = LOCAL\n");
  ExpectRefused(path, { "unknown ElementType 'MET_FLOAT128'" });
  WriteBytes(path,
             "NDims = 3\nDimSize = 2000000000 2000000000 2000000000\n"
             "ElementType = MET_DOUBLE\nBinaryData = True\nElementDataFile = LOCAL\n");
  ExpectRefused(path, { "overflows" });
  WriteBytes(path, "NDims = 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n");
  ExpectRefused(path, { "no DimSize" });
  WriteBytes(path, std::string("\x89PNG\r\n\x1a\n garbage", 17));
  ExpectRefused(path, { "no ElementDataFile line" });
}

// A compressed MetaImage as VTK's (and ITK's) writers make it.
std::string WriteCompressedMetaImage()
{
  const std::string path = TempPath("compressed-good.mha");
  vtkNew<vtkMetaImageWriter> writer;
  writer->SetInputData(MakePhantom());
  writer->SetFileName(path.c_str());
  writer->SetCompression(true);
  writer->Write();
  return path;
}

TEST(ImageRefusal, CompressedMetaImageCutShortOrCorrupt)
{
  const std::string good = WriteCompressedMetaImage();
  const std::string bytes = ReadBytes(good);
  ASSERT_NE(bytes.find("CompressedData = True"), std::string::npos);
  ASSERT_NE(bytes.find("CompressedDataSize"), std::string::npos);
  ExpectReads(good, PhantomVoxels);
  const std::size_t dataStart = bytes.find("ElementDataFile = LOCAL\n") + 24;

  // Cut after the header (the SIGSEGV) and in the middle.
  ExpectRefused(Truncated(good, dataStart, TempPath("compressed-header-only.mha")),
                { "holds 0 bytes of compressed voxel data, its header says CompressedDataSize" });
  ExpectRefused(Truncated(good, (dataStart + bytes.size()) / 2, TempPath("compressed-half.mha")),
                { "of compressed voxel data, its header says CompressedDataSize", "cut short" });

  // Without CompressedDataSize the stream itself must hold the voxels.
  std::string unsized = bytes.substr(0, (dataStart + bytes.size()) / 2);
  const auto line = unsized.find("CompressedDataSize");
  unsized.erase(line, unsized.find('\n', line) + 1 - line);
  WriteBytes(TempPath("compressed-unsized-half.mha"), unsized);
  ExpectRefused(TempPath("compressed-unsized-half.mha"), { "compressed data", "138240" });

  // The right number of bytes, but not a zlib stream.
  std::string garbage = bytes;
  for (std::size_t n = dataStart; n < garbage.size(); ++n) {
    garbage[n] = static_cast<char>(n * 7 + 3);
  }
  WriteBytes(TempPath("compressed-garbage.mha"), garbage);
  ExpectRefused(TempPath("compressed-garbage.mha"), { "corrupt or cut short (zlib:" });
}

TEST(ImageRefusal, CompressedSeparateDataFileCutShort)
{
  const std::string header = TempPath("zraw-good.mhd");
  vtkNew<vtkMetaImageWriter> writer;
  writer->SetInputData(MakePhantom());
  writer->SetFileName(header.c_str());
  writer->SetRAWFileName(TempPath("zraw-good.zraw").c_str());
  writer->SetCompression(true);
  writer->Write();
  ExpectReads(header, PhantomVoxels);
  const std::string data = ReadBytes(TempPath("zraw-good.zraw"));
  ASSERT_GT(data.size(), 100u);
  WriteBytes(TempPath("zraw-good.zraw"), data.substr(0, data.size() / 2));
  const Outcome outcome = Read(header);
  EXPECT_EQ(outcome.Errors, 1);
  EXPECT_EQ(outcome.Voxels, 0);
  EXPECT_NE(outcome.LastErrorMessage.find("zraw-good.mhd"), std::string::npos)
    << outcome.LastErrorMessage;
  EXPECT_NE(outcome.LastErrorMessage.find("zraw-good.zraw' holds"), std::string::npos)
    << outcome.LastErrorMessage;
}

// Patches the little-endian float vox_offset of a NIfTI-1 header.
std::string WithVoxOffset(std::string bytes, float voxOffset)
{
  std::memcpy(&bytes[108], &voxOffset, 4);
  return bytes;
}

TEST(ImageRefusal, NiftiCutShortOrWithABadOffset)
{
  const std::string good = WritePhantom("nifti-good.nii");
  ExpectReads(good, PhantomVoxels);
  const std::string bytes = ReadBytes(good);
  ASSERT_GE(bytes.size(), 352 + PhantomBytes);

  ExpectRefused(Truncated(good, 200, TempPath("nifti-200-bytes.nii")),
                { "holds 200 bytes, fewer than the 348 of a NIfTI header" });
  ExpectRefused(Truncated(good, 352, TempPath("nifti-header-only.nii")),
                { "holds 0 bytes of voxel data, its header needs 138240 (40x36x24 float32)" });
  ExpectRefused(Truncated(good, bytes.size() - PhantomBytes / 2, TempPath("nifti-half.nii")),
                { "holds 69120 bytes of voxel data, its header needs 138240" });

  WriteBytes(TempPath("nifti-offset-0.nii"), WithVoxOffset(bytes, 0.0f));
  ExpectRefused(TempPath("nifti-offset-0.nii"), { "vox_offset is 0, inside the header" });
  WriteBytes(TempPath("nifti-offset-nan.nii"),
             WithVoxOffset(bytes, std::numeric_limits<float>::quiet_NaN()));
  ExpectRefused(TempPath("nifti-offset-nan.nii"), { "vox_offset is not a finite number" });
  WriteBytes(TempPath("nifti-offset-far.nii"), WithVoxOffset(bytes, 1e6f));
  ExpectRefused(TempPath("nifti-offset-far.nii"),
                { "its vox_offset puts the voxels at byte 1000000" });

  std::string badSize = bytes;
  badSize[0] = 'x';
  WriteBytes(TempPath("nifti-bad-sizeof-hdr.nii"), badSize);
  ExpectRefused(TempPath("nifti-bad-sizeof-hdr.nii"), { "sizeof_hdr is" });
}

TEST(ImageRefusal, GzippedNiftiCutShortOrGarbage)
{
  const std::string good = WritePhantom("nifti-good.nii.gz");
  ExpectReads(good, PhantomVoxels);
  const std::string bytes = ReadBytes(good);
  ASSERT_EQ(bytes.substr(0, 2), "\x1f\x8b");

  ExpectRefused(Truncated(good, bytes.size() / 2, TempPath("nifti-half.nii.gz")),
                { "compressed data",
                  "of the 138592 that its header (40x36x24 float32 after a "
                  "vox_offset of 352) needs" });
  ExpectRefused(Truncated(good, 12, TempPath("nifti-12-bytes.nii.gz")),
                { "nifti-12-bytes.nii.gz" });

  std::string garbage = "\x1f\x8b";
  for (int n = 0; n < 4000; ++n) {
    garbage += static_cast<char>(n * 13 + 5);
  }
  WriteBytes(TempPath("nifti-garbage.nii.gz"), garbage);
  ExpectRefused(TempPath("nifti-garbage.nii.gz"), { "gzip" });

  WriteBytes(TempPath("nifti-not-gzip.nii.gz"), std::string(4000, 'x'));
  ExpectRefused(TempPath("nifti-not-gzip.nii.gz"), { "is not gzip-compressed", "sizeof_hdr" });

  // A plain .nii named .nii.gz reads, as VTK's reader reads it.
  WriteBytes(TempPath("nifti-plain.nii.gz"), ReadBytes(WritePhantom("nifti-plain.nii")));
  ExpectReads(TempPath("nifti-plain.nii.gz"), PhantomVoxels);
}

// A legacy VTK image of 4x4x4 voxels with `values` of its 64 numbers.
std::string LegacyImage(int values, const std::string& dataset = "STRUCTURED_POINTS")
{
  std::string text = "# vtk DataFile Version 3.0\nphantom\nASCII\nDATASET " + dataset +
                     "\nDIMENSIONS 4 4 4\nORIGIN 1 2 3\nSPACING 0.5 0.5 2\nPOINT_DATA 64\n"
                     "SCALARS intensity float 1\nLOOKUP_TABLE default\n";
  for (int n = 0; n < values; ++n) {
    text += std::to_string(n) + (n % 16 == 15 ? "\n" : " ");
  }
  return text;
}

TEST(ImageRefusal, VTKImagesCutShort)
{
  const std::string vti = TempPath("vti-good.vti");
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(MakePhantom());
  writer->SetFileName(vti.c_str());
  writer->SetDataModeToBinary(); // inline base64, which any expat parses
  ASSERT_EQ(writer->Write(), 1);
  const Outcome read = Read(vti);
  EXPECT_EQ(read.Errors, 0) << read.LastError;
  ASSERT_EQ(read.Voxels, PhantomVoxels);
  EXPECT_NEAR(read.Image->GetSpacing()[2], 2.0, 1e-9);
  const std::size_t size = ReadBytes(vti).size();
  ExpectRefused(Truncated(vti, size / 2, TempPath("vti-half.vti")), { "vti-half.vti" });
  ExpectRefused(Truncated(vti, 60, TempPath("vti-header.vti")), { "vti-header.vti" });
  WriteBytes(TempPath("vti-garbage.vti"), "this is not XML\n");
  ExpectRefused(TempPath("vti-garbage.vti"), { "not a VTK XML image file" });

  const std::string vtk = TempPath("legacy-good.vtk");
  WriteBytes(vtk, LegacyImage(64));
  const Outcome legacy = Read(vtk);
  EXPECT_EQ(legacy.Errors, 0) << legacy.LastError;
  ASSERT_EQ(legacy.Voxels, 64);
  EXPECT_DOUBLE_EQ(legacy.Image->GetScalarComponentAsDouble(3, 3, 3, 0), 63.0);
  EXPECT_DOUBLE_EQ(legacy.Image->GetOrigin()[2], 3.0);
  WriteBytes(TempPath("legacy-half.vtk"), LegacyImage(30));
  ExpectRefused(TempPath("legacy-half.vtk"), { "legacy-half.vtk" });
  WriteBytes(TempPath("legacy-surface.vtk"),
             "# vtk DataFile Version 3.0\nsurface\nASCII\nDATASET POLYDATA\nPOINTS 0 float\n");
  ExpectRefused(TempPath("legacy-surface.vtk"), { "not a legacy VTK image" });
}

} // namespace
