// The image header checks: the byte counts of good MetaImage and NIfTI
// headers, and a refusal that names the problem for each kind of corruption.
#include "ImageFileChecks.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// The message of the std::invalid_argument that `call` throws, or "" when it
// does not throw.
template<typename Call>
std::string Refusal(Call call)
{
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

#define EXPECT_REFUSED(call, fragment)                                                             \
  do {                                                                                             \
    const std::string message = Refusal([&] { call; });                                            \
    EXPECT_NE(message.find(fragment), std::string::npos)                                           \
      << "message: '" << message << "', expected it to hold '" << fragment << "'";                 \
  } while (0)

// The header of the VMTK aorta, as ITK writes it.
const std::string AortaHeader = "ObjectType = Image\n"
                                "NDims = 3\n"
                                "BinaryData = True\n"
                                "BinaryDataByteOrderMSB = False\n"
                                "CompressedData = True\n"
                                "CompressedDataSize = 3398841\n"
                                "TransformMatrix = -1 0 0 0 -1 0 0 0 1\n"
                                "Offset = -156.445 -24.6094 0\n"
                                "ElementSpacing = 0.878906 0.878906 1.50009\n"
                                "DimSize = 157 393 34\n"
                                "ElementType = MET_FLOAT\n"
                                "ElementDataFile = LOCAL\n";

std::string RawHeader(const std::string& dims,
                      const std::string& type,
                      const std::string& dataFile = "LOCAL",
                      const std::string& extra = "")
{
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\n" + extra + "DimSize = " + dims +
         "\nElementType = " + type + "\nElementDataFile = " + dataFile + "\n";
}

TEST(MetaImageHeader, TheAortaNeedsItsVoxelsAndCompressedBytes)
{
  const mrnav::ImageFileLayout layout = mrnav::parseMetaImageHeader(AortaHeader);
  EXPECT_EQ(layout.Format, "MetaImage");
  ASSERT_EQ(layout.Dimensions.size(), 3u);
  EXPECT_EQ(layout.Dimensions[0], 157u);
  EXPECT_EQ(layout.Dimensions[2], 34u);
  EXPECT_EQ(layout.VoxelCount, 157u * 393u * 34u);
  EXPECT_EQ(layout.DataBytes, 157u * 393u * 34u * 4u);
  EXPECT_TRUE(layout.Compressed);
  EXPECT_TRUE(layout.Binary);
  EXPECT_EQ(layout.CompressedBytes, 3398841u);
  EXPECT_TRUE(layout.DataFiles.empty());
  EXPECT_EQ(layout.DataOffset, AortaHeader.size());
  EXPECT_EQ(layout.Describe(), "157x393x34 float32");
}

TEST(MetaImageHeader, ParsingStopsAtTheDataAndIgnoresWhatFollows)
{
  // The voxels of a LOCAL file may hold anything, including '=' and
  // newlines that look like keys.
  const std::string file = AortaHeader + "NDims = 2\n\x01\x02=\xff\n";
  const mrnav::ImageFileLayout layout = mrnav::parseMetaImageHeader(file);
  EXPECT_EQ(layout.Dimensions.size(), 3u);
  EXPECT_EQ(layout.DataOffset, AortaHeader.size());
}

TEST(MetaImageHeader, EveryElementTypeHasItsSize)
{
  const struct
  {
    const char* Type;
    std::uint64_t Bytes;
  } types[] = { { "MET_UCHAR", 1 },     { "MET_CHAR", 1 },       { "MET_SHORT", 2 },
                { "MET_USHORT", 2 },    { "MET_INT", 4 },        { "MET_UINT", 4 },
                { "MET_LONG", 4 },      { "MET_FLOAT", 4 },      { "MET_DOUBLE", 8 },
                { "MET_LONG_LONG", 8 }, { "MET_FLOAT_ARRAY", 4 } };
  for (const auto& type : types) {
    const auto layout = mrnav::parseMetaImageHeader(RawHeader("10 20 3", type.Type));
    EXPECT_EQ(layout.DataBytes, 600u * type.Bytes) << type.Type;
    EXPECT_FALSE(layout.Compressed);
  }
}

TEST(MetaImageHeader, ChannelsMultiplyTheBytes)
{
  const auto layout = mrnav::parseMetaImageHeader(
    RawHeader("4 5 6", "MET_UCHAR", "LOCAL", "ElementNumberOfChannels = 3\n"));
  EXPECT_EQ(layout.Components, 3u);
  EXPECT_EQ(layout.DataBytes, 360u);
  EXPECT_EQ(layout.Describe(), "4x5x6 uint8, 3 channels");
}

TEST(MetaImageHeader, SeparateDataFilesAndHeaderSize)
{
  auto layout = mrnav::parseMetaImageHeader(
    RawHeader("8 8 8", "MET_SHORT", "volume.raw", "HeaderSize = 512\n"));
  ASSERT_EQ(layout.DataFiles.size(), 1u);
  EXPECT_EQ(layout.DataFiles[0], "volume.raw");
  EXPECT_EQ(layout.DataOffset, 512u);
  EXPECT_EQ(layout.DataBytes, 1024u);

  layout =
    mrnav::parseMetaImageHeader(RawHeader("8 8 8", "MET_SHORT", "volume.raw", "HeaderSize = -1\n"));
  EXPECT_TRUE(layout.DataAtEndOfFile);
  EXPECT_EQ(layout.DataOffset, 0u);

  layout = mrnav::parseMetaImageHeader(RawHeader("8 8 4", "MET_UCHAR", "slice%03d.raw 1 4 1"));
  ASSERT_EQ(layout.DataFiles.size(), 4u);
  EXPECT_EQ(layout.DataFiles[0], "slice001.raw");
  EXPECT_EQ(layout.DataFiles[3], "slice004.raw");

  layout = mrnav::parseMetaImageHeader(RawHeader("8 8 4", "MET_UCHAR", "s%3d.raw -1 -7 -2"));
  ASSERT_EQ(layout.DataFiles.size(), 4u);
  EXPECT_EQ(layout.DataFiles[0], "s -1.raw");
  EXPECT_EQ(layout.DataFiles[3], "s -7.raw");
  layout = mrnav::parseMetaImageHeader(RawHeader("8 8 2", "MET_UCHAR", "s%04d.raw -3 -2"));
  EXPECT_EQ(layout.DataFiles[0], "s-003.raw");

  layout = mrnav::parseMetaImageHeader(RawHeader("8 8 2", "MET_UCHAR", "LIST") + "a.raw\nb.raw\n");
  ASSERT_EQ(layout.DataFiles.size(), 2u);
  EXPECT_EQ(layout.DataFiles[1], "b.raw");
}

TEST(MetaImageHeader, TextVoxelsAreNotCountedInBytes)
{
  const std::string header = "NDims = 2\nDimSize = 3 3\nElementType = MET_UCHAR\n"
                             "ElementDataFile = LOCAL\n";
  const auto layout = mrnav::parseMetaImageHeader(header);
  EXPECT_FALSE(layout.Binary);
  EXPECT_NO_THROW(mrnav::requireDataPresent(layout, 0, "text.mha"));
}

TEST(MetaImageHeader, RefusesMissingAndMalformedKeys)
{
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(""), "no ElementDataFile");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader("DimSize = 2 2 2\nElementDataFile = LOCAL\n"),
                 "no NDims");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader("NDims = 3\nElementType = MET_FLOAT\n"
                                             "ElementDataFile = LOCAL\n"),
                 "no DimSize");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader("NDims = 3\nDimSize = 2 2 2\n"
                                             "ElementDataFile = LOCAL\n"),
                 "no ElementType");
  // A header cut before its last line.
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(AortaHeader.substr(0, 200)), "no ElementDataFile");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("2 2 2", "MET_FLOAT", "")),
                 "ElementDataFile is empty");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("2 2 2", "MET_FLOAT", "\v")),
                 "ElementDataFile is empty");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader("NDims = three\n"), "NDims must be one integer");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader("NDims = 0\n"), "NDims must be 1 to 10");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader("ObjectType = Mesh\n"), "not Image");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(
                   RawHeader("2 2 2", "MET_FLOAT", "LOCAL", "CompressedData = maybe\n")),
                 "CompressedData must be True or False");
}

TEST(MetaImageHeader, RefusesBadDimensions)
{
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("157 393", "MET_FLOAT")),
                 "must give 3 sizes");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("157 0 34", "MET_FLOAT")),
                 "non-positive size 0");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("157 -393 34", "MET_FLOAT")),
                 "non-positive size -393");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("157 39.3 34", "MET_FLOAT")),
                 "must be integers");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("157 393 99999999999", "MET_FLOAT")),
                 "absurd size 99999999999");
  // Each axis fits an int, the byte count does not fit 64 bits.
  EXPECT_REFUSED(
    mrnav::parseMetaImageHeader(RawHeader("2000000000 2000000000 2000000000", "MET_DOUBLE")),
    "overflows");
  // It fits, but no scanner writes 32 TB.
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("20000 20000 20000", "MET_FLOAT")),
                 "more than the");
}

TEST(MetaImageHeader, RefusesUnknownTypesAndBadSizes)
{
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("2 2 2", "MET_FLOAT32")),
                 "unknown ElementType 'MET_FLOAT32'");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("2 2 2", "MET_STRING")),
                 "unknown ElementType");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(
                   RawHeader("2 2 2", "MET_FLOAT", "LOCAL", "CompressedDataSize = 0\n")),
                 "CompressedDataSize must be 1 to");
  EXPECT_REFUSED(
    mrnav::parseMetaImageHeader(RawHeader("2 2 2", "MET_FLOAT", "LOCAL", "HeaderSize = -5\n")),
    "HeaderSize must be -1");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(
                   RawHeader("2 2 2", "MET_FLOAT", "LOCAL", "ElementNumberOfChannels = 0\n")),
                 "ElementNumberOfChannels must be 1 to 1024");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("8 8 4", "MET_UCHAR", "s%s.raw 1 4 1")),
                 "one integer conversion");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("8 8 4", "MET_UCHAR", "s%d.raw 1 3 1")),
                 "do not divide the 4 slices");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("8 8 4", "MET_UCHAR", "s%d.raw 1 9999 1")),
                 "which is not 1 to 4 files");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(RawHeader("8 8 4", "MET_UCHAR", "LIST")),
                 "LIST names no files");
  EXPECT_REFUSED(mrnav::parseMetaImageHeader(
                   RawHeader("8 8 4", "MET_UCHAR", "s%d.raw -9223372036854775807 1 1")),
                 "of at most 2147483647");
  // A header may not make the reader list a billion files.
  EXPECT_REFUSED(
    mrnav::parseMetaImageHeader(RawHeader("1 1 1000000000", "MET_UCHAR", "s%d.raw 1 1000000000 1")),
    "which is not 1 to 65536 files");
}

TEST(MetaImageHeader, MessagesQuoteOnlyPrintableText)
{
  const std::string message = Refusal(
    [] { mrnav::parseMetaImageHeader(RawHeader("2 2 2", std::string("MET_\x01\xfe", 6))); });
  ASSERT_FALSE(message.empty());
  for (const char c : message) {
    EXPECT_TRUE(c >= 32 && c < 127) << static_cast<int>(c);
  }
}

TEST(DataPresence, NamesTheFileAndTheNumbers)
{
  const auto raw = mrnav::parseMetaImageHeader(RawHeader("157 393 34", "MET_FLOAT"));
  EXPECT_NO_THROW(mrnav::requireDataPresent(raw, raw.DataBytes, "t.mha"));
  EXPECT_NO_THROW(mrnav::requireDataPresent(raw, raw.DataBytes + 10, "t.mha"));
  const std::string message = Refusal([&] { mrnav::requireDataPresent(raw, 1234, "t.mha"); });
  EXPECT_EQ(message,
            "'t.mha' holds 1234 bytes of voxel data, its header needs 8391336 "
            "(157x393x34 float32): the file is cut short");

  const auto compressed = mrnav::parseMetaImageHeader(AortaHeader);
  EXPECT_NO_THROW(mrnav::requireDataPresent(compressed, 3398841, "aorta.mha"));
  EXPECT_REFUSED(mrnav::requireDataPresent(compressed, 300000, "t.mha"),
                 "'t.mha' holds 300000 bytes of compressed voxel data, its header says "
                 "CompressedDataSize = 3398841");
}

TEST(DataPresence, AFileCutInsideItsHeader)
{
  const auto layout = mrnav::parseMetaImageHeader(AortaHeader);
  EXPECT_EQ(mrnav::bytesAfterDataOffset(layout, layout.DataOffset + 7, "a.mha"), 7u);
  EXPECT_REFUSED(mrnav::bytesAfterDataOffset(layout, 100, "a.mha"), "'a.mha' holds 100 bytes");
}

TEST(DataPresence, InflatedSizes)
{
  EXPECT_NO_THROW(mrnav::requireInflatedSize(100, 100, "", "10x10 uint8", "a.mha"));
  EXPECT_NO_THROW(mrnav::requireInflatedSize(100, 100, "unexpected end of file", "x", "a.mha"));
  EXPECT_REFUSED(mrnav::requireInflatedSize(40, 100, "", "10x10 uint8", "a.mha"),
                 "inflate to 40 bytes, 10x10 uint8 needs 100");
  EXPECT_REFUSED(mrnav::requireInflatedSize(40, 100, "incorrect header check", "x", "a.mha"),
                 "corrupt or cut short (zlib: incorrect header check) after 40 bytes");
}

// A NIfTI-1 header as VTK's writer or nibabel would write it.
std::vector<unsigned char> NiftiHeader(const std::vector<std::int16_t>& dims,
                                       std::int16_t datatype,
                                       std::int16_t bitpix,
                                       float voxOffset = 352.0f,
                                       const char* magic = "n+1")
{
  std::vector<unsigned char> bytes(352, 0);
  const std::int32_t size = 348;
  std::memcpy(bytes.data(), &size, 4);
  std::int16_t dim[8] = { static_cast<std::int16_t>(dims.size()), 1, 1, 1, 1, 1, 1, 1 };
  for (std::size_t n = 0; n < dims.size(); ++n) {
    dim[n + 1] = dims[n];
  }
  std::memcpy(bytes.data() + 40, dim, sizeof(dim));
  std::memcpy(bytes.data() + 70, &datatype, 2);
  std::memcpy(bytes.data() + 72, &bitpix, 2);
  std::memcpy(bytes.data() + 108, &voxOffset, 4);
  std::memcpy(bytes.data() + 344, magic, 4);
  return bytes;
}

// The same header written on a machine of the other byte order.
std::vector<unsigned char> Swapped(std::vector<unsigned char> bytes)
{
  auto swap = [&](std::size_t offset, std::size_t width) {
    for (std::size_t n = 0; n < width / 2; ++n) {
      std::swap(bytes[offset + n], bytes[offset + width - 1 - n]);
    }
  };
  swap(0, 4);
  for (int n = 0; n < 8; ++n) {
    swap(40 + 2 * n, 2);
  }
  swap(70, 2);
  swap(72, 2);
  swap(108, 4);
  return bytes;
}

TEST(NiftiHeader, TheSizesOfGoodHeaders)
{
  auto bytes = NiftiHeader({ 200, 256, 120 }, 2, 8);
  auto layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
  EXPECT_EQ(layout.Format, "NIfTI-1");
  EXPECT_EQ(layout.DataBytes, 200u * 256u * 120u);
  EXPECT_EQ(layout.DataOffset, 352u);
  EXPECT_FALSE(layout.ByteSwapped);
  EXPECT_EQ(layout.Describe(), "200x256x120 uint8");

  bytes = NiftiHeader({ 40, 36, 24 }, 16, 32, 480.0f);
  layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
  EXPECT_EQ(layout.DataBytes, 40u * 36u * 24u * 4u);
  EXPECT_EQ(layout.DataOffset, 480u);

  bytes = NiftiHeader({ 4, 4, 4, 3 }, 512, 16);
  layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
  EXPECT_EQ(layout.DataBytes, 4u * 4u * 4u * 3u * 2u);

  bytes = NiftiHeader({ 5, 5, 5 }, 128, 24);
  EXPECT_EQ(mrnav::parseNifti1Header(bytes.data(), bytes.size()).DataBytes, 375u);

  // Exactly the 348 bytes of the header are enough to parse it.
  EXPECT_NO_THROW(mrnav::parseNifti1Header(bytes.data(), 348));
}

TEST(NiftiHeader, ReadsTheOtherByteOrder)
{
  const auto bytes = Swapped(NiftiHeader({ 64, 48, 20 }, 4, 16));
  const auto layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
  EXPECT_TRUE(layout.ByteSwapped);
  EXPECT_EQ(layout.DataBytes, 64u * 48u * 20u * 2u);
  EXPECT_EQ(layout.DataOffset, 352u);
}

TEST(NiftiHeader, ReadsNifti2)
{
  std::vector<unsigned char> bytes(544, 0);
  const std::int32_t size = 540;
  std::memcpy(bytes.data(), &size, 4);
  std::memcpy(bytes.data() + 4, "n+2\0\r\n\032\n", 8);
  const std::int16_t datatype = 64, bitpix = 64;
  std::memcpy(bytes.data() + 12, &datatype, 2);
  std::memcpy(bytes.data() + 14, &bitpix, 2);
  const std::int64_t dim[8] = { 3, 10, 11, 12, 1, 1, 1, 1 };
  std::memcpy(bytes.data() + 16, dim, sizeof(dim));
  const std::int64_t voxOffset = 544;
  std::memcpy(bytes.data() + 168, &voxOffset, 8);
  const auto layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
  EXPECT_EQ(layout.Format, "NIfTI-2");
  EXPECT_EQ(layout.DataBytes, 10u * 11u * 12u * 8u);
  EXPECT_EQ(layout.DataOffset, 544u);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), 400), "fewer than the 540");
}

TEST(NiftiHeader, RefusesBadHeaders)
{
  const auto good = NiftiHeader({ 20, 20, 20 }, 16, 32);
  EXPECT_REFUSED(mrnav::parseNifti1Header(good.data(), 100), "holds 100 bytes, fewer than the 348");
  EXPECT_REFUSED(mrnav::parseNifti1Header(nullptr, 0), "fewer than the 348");

  auto bytes = good;
  const std::int32_t wrongSize = 1234;
  std::memcpy(bytes.data(), &wrongSize, 4);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "sizeof_hdr is 1234");

  bytes = NiftiHeader({ 20, 20, 20 }, 16, 32, 352.0f, "xyz");
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "the NIfTI magic is");

  bytes = NiftiHeader({ 20, 0, 20 }, 16, 32);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "dim[2] is 0");
  bytes = NiftiHeader({ 20, -5, 20 }, 16, 32);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "dim[2] is -5");
  bytes = good;
  const std::int16_t eight = 8;
  std::memcpy(bytes.data() + 40, &eight, 2);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "dim[0]");

  bytes = NiftiHeader({ 20, 20, 20 }, 1536, 128);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()),
                 "unsupported NIfTI datatype 1536");
  bytes = NiftiHeader({ 20, 20, 20 }, 16, 16);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()),
                 "bitpix is 16 but datatype 16 (float32) has 32 bits");

  bytes = NiftiHeader({ 20, 20, 20 }, 16, 32, 0.0f);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()),
                 "vox_offset is 0, inside the header");
  bytes = NiftiHeader({ 20, 20, 20 }, 16, 32, 348.0f);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "vox_offset is 348");
  bytes = NiftiHeader({ 20, 20, 20 }, 16, 32, std::numeric_limits<float>::quiet_NaN());
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "not a finite number");
  bytes = NiftiHeader({ 20, 20, 20 }, 16, 32, std::numeric_limits<float>::infinity());
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "not a finite number");
  bytes = NiftiHeader({ 20, 20, 20 }, 16, 32, 1e30f);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "is outside 0 to");

  bytes = NiftiHeader({ 32767, 32767, 32767, 32767 }, 64, 64);
  EXPECT_REFUSED(mrnav::parseNifti1Header(bytes.data(), bytes.size()), "more than the");
}

TEST(NiftiHeader, AHeaderPairNeedsNoOffsetInTheHeader)
{
  const auto bytes = NiftiHeader({ 8, 8, 8 }, 2, 8, 0.0f, "ni1");
  const auto layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
  EXPECT_TRUE(layout.SeparateImageFile);
  EXPECT_EQ(layout.DataOffset, 0u);
}

TEST(NiftiHeader, AShortFileNamesItsOffsetAndSize)
{
  const auto bytes = NiftiHeader({ 20, 20, 20 }, 16, 32);
  const auto layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
  EXPECT_REFUSED(mrnav::bytesAfterDataOffset(layout, 348, "v.nii"),
                 "'v.nii' holds 348 bytes, its vox_offset puts the voxels at byte 352");
  EXPECT_REFUSED(mrnav::requireDataPresent(layout, 16000, "v.nii"),
                 "'v.nii' holds 16000 bytes of voxel data, its header needs 32000 (20x20x20 "
                 "float32)");
}

// Random bytes never crash the parsers: they are refused or give a layout
// whose byte count is consistent.
TEST(HeaderParsers, SurviveRandomBytes)
{
  std::uint32_t state = 12345;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<unsigned char>(state >> 24);
  };
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<unsigned char> bytes = NiftiHeader({ 20, 20, 20 }, 16, 32);
    for (int flips = 0; flips < 1 + trial % 8; ++flips) {
      bytes[(next() << 8 | next()) % bytes.size()] = next();
    }
    try {
      const auto layout = mrnav::parseNifti1Header(bytes.data(), bytes.size());
      EXPECT_LE(layout.DataBytes, mrnav::MaximumImageBytes);
    } catch (const std::invalid_argument&) {
    }
    std::string text = AortaHeader;
    for (int flips = 0; flips < 1 + trial % 8; ++flips) {
      text[(next() << 8 | next()) % text.size()] = static_cast<char>(next());
    }
    try {
      const auto layout = mrnav::parseMetaImageHeader(text);
      EXPECT_LE(layout.DataBytes, mrnav::MaximumImageBytes);
      EXPECT_LE(layout.DataOffset, text.size());
    } catch (const std::invalid_argument&) {
    }
  }
}

} // namespace
