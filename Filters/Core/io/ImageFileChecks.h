// Checks of image files before their voxels are decoded. VTK's MetaImage and
// NIfTI readers trust the header: a file cut after its header crashes them or
// yields a volume that is partly garbage. These functions turn the header's
// bytes into the size the voxel data must have, so that the reader can
// compare it with what the file holds and refuse the file with a message
// that names the numbers. They are pure functions of bytes (no file I/O), so
// that they can be fuzzed; every refusal is a std::invalid_argument.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mrnav {

// What a header says about its voxel data.
struct ImageFileLayout
{
  // "MetaImage", "NIfTI-1" or "NIfTI-2".
  std::string Format;
  // Voxels along each axis (NDims entries; NIfTI: dim[1..dim[0]]).
  std::vector<std::uint64_t> Dimensions;
  // Samples per voxel (MetaImage ElementNumberOfChannels; 1 for NIfTI,
  // whose vector and complex types are counted in BytesPerComponent).
  std::uint64_t Components = 1;
  // The element type as the format names it (MET_FLOAT, NIfTI datatype 16),
  // and in plain words ("float32").
  std::string ElementTypeName;
  std::string ElementType;
  std::uint64_t BytesPerComponent = 0;
  // Voxels and bytes of the uncompressed voxel data.
  std::uint64_t VoxelCount = 0;
  std::uint64_t DataBytes = 0;

  // Where the data live. Empty DataFiles: in the header's own file, starting
  // DataOffset bytes in (MetaImage LOCAL: right after the ElementDataFile
  // line; NIfTI .nii: vox_offset). Otherwise the files named by the header,
  // relative to its folder, that together hold the data in this order
  // (ElementDataFile = name, LIST, or a printf pattern), each DataBytes /
  // DataFiles.size() bytes long after its own DataOffset.
  std::vector<std::string> DataFiles;
  std::uint64_t DataOffset = 0;
  // MetaImage HeaderSize = -1: the data are the last DataBytes of the file.
  bool DataAtEndOfFile = false;

  // BinaryData = False: the voxels are ASCII text, whose length the header
  // cannot predict.
  bool Binary = true;
  // CompressedData = True: zlib streams; CompressedBytes is
  // CompressedDataSize, 0 when the header does not give it.
  bool Compressed = false;
  std::uint64_t CompressedBytes = 0;
  // NIfTI written on a machine of the other byte order.
  bool ByteSwapped = false;
  // NIfTI "ni1"/"ni2": header and data in a .hdr/.img pair.
  bool SeparateImageFile = false;

  // "157x393x34 float32", with "x3 channels" when there are several.
  std::string Describe() const;
};

// The largest volume MRNav accepts: headers that ask for more are refused
// as corrupt before anything is allocated.
constexpr std::uint64_t MaximumImageBytes = std::uint64_t(1) << 40; // 1 TiB

// Parses a MetaImage header (.mha/.mhd "Key = value" lines). headerText may
// run past the header into the binary data: parsing stops after the
// ElementDataFile line, which MetaImage requires to be the last one, and
// DataOffset is then the number of header bytes (for LOCAL data). Throws
// std::invalid_argument on a missing or malformed NDims, DimSize,
// ElementType or ElementDataFile, non-positive or absurd dimensions, an
// unknown element type, a byte count beyond maximumBytes, a bad HeaderSize
// or CompressedDataSize.
ImageFileLayout parseMetaImageHeader(const std::string& headerText,
                                     std::uint64_t maximumBytes = MaximumImageBytes);

// Parses a NIfTI-1 header (348 bytes), a NIfTI-2 header (540 bytes), in
// either byte order. Throws std::invalid_argument on a short buffer, a
// sizeof_hdr that is neither, bad dim[] (dim[0] outside 1..7, a dimension
// below 1), an unsupported datatype, a bitpix that does not match it, a
// vox_offset that is not finite or lies inside the header (< 352 / 544 for a
// single .nii file), or a byte count beyond maximumBytes.
ImageFileLayout parseNifti1Header(const unsigned char* bytes,
                                  std::size_t size,
                                  std::uint64_t maximumBytes = MaximumImageBytes);

// The bytes of a file of fileBytes that follow the data offset; throws
// std::invalid_argument when the file ends before the offset (a MetaImage
// cut inside its header, a .nii shorter than its vox_offset).
std::uint64_t bytesAfterDataOffset(const ImageFileLayout& layout,
                                   std::uint64_t fileBytes,
                                   const std::string& fileName);

// Throws std::invalid_argument unless availableBytes of voxel data (after
// the data offset, summed over the data files) cover what the layout needs:
// DataBytes for raw data, CompressedBytes for compressed data whose size the
// header gives. The message names the file and the numbers, e.g.
// "'t.mha' holds 1234 bytes of voxel data, its header needs 8388608
// (157x393x34 float32)". ASCII data and compressed data without a size are
// not checked here (see requireInflatedSize).
void requireDataPresent(const ImageFileLayout& layout,
                        std::uint64_t availableBytes,
                        const std::string& fileName);

// Throws std::invalid_argument unless compressed data inflated to at least
// neededBytes, the bytes that `what` ("157x393x34 float32") needs; the
// caller stops inflating there. streamError: what zlib reported when the
// stream broke off before, empty when it ended cleanly.
void requireInflatedSize(std::uint64_t inflatedBytes,
                         std::uint64_t neededBytes,
                         const std::string& streamError,
                         const std::string& what,
                         const std::string& fileName);

} // namespace mrnav
