// The image header checks (ImageFileChecks.h) on arbitrary bytes: the
// first byte picks MetaImage text or a NIfTI binary header, the rest is the
// header. Each parse either returns a layout whose sizes are consistent and
// within the limit, or throws std::invalid_argument; then the data checks
// the readers run next must do the same for any number of bytes present.
#include "FuzzInput.h"
#include "ImageFileChecks.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

using mrnav_fuzz::fail;

namespace {

// A 1 MiB limit, so that the "beyond the limit" branches are reached with
// small dimensions too; and the default.
constexpr std::uint64_t kSmallLimit = std::uint64_t(1) << 20;

void checkLayout(const mrnav::ImageFileLayout& layout, std::uint64_t limit, std::uint64_t avail)
{
  if (layout.DataBytes > limit) {
    fail("header accepted with more bytes than the limit");
  }
  if (layout.Dimensions.empty()) {
    fail("header accepted without dimensions");
  }
  std::uint64_t voxels = 1;
  for (std::uint64_t d : layout.Dimensions) {
    if (d == 0) {
      fail("header accepted with a zero dimension");
    }
    voxels *= d; // bounded by the limit, so no overflow if the parser is right
  }
  if (voxels != layout.VoxelCount) {
    fail("VoxelCount is not the product of the dimensions");
  }
  layout.Describe();
  try {
    mrnav::requireDataPresent(layout, avail, "fuzz.img");
  } catch (const std::invalid_argument&) {
  }
  try {
    mrnav::requireInflatedSize(
      avail, layout.DataBytes, avail & 1 ? "" : "stream error", "voxels", "fuzz.img");
  } catch (const std::invalid_argument&) {
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1) {
    return 0;
  }
  const std::uint8_t mode = data[0];
  const std::uint64_t limit = (mode & 2) ? kSmallLimit : mrnav::MaximumImageBytes;
  // How many voxel bytes the file holds after its header: a few choices.
  const std::uint64_t available[] = { 0, 1, 4096, std::uint64_t(1) << 40, ~std::uint64_t(0) };
  const std::uint64_t avail = available[(mode >> 2) % 5];
  const unsigned char* header = data + 1;
  const std::size_t headerSize = size - 1;
  try {
    if (mode & 1) {
      const auto layout = mrnav::parseNifti1Header(header, headerSize, limit);
      checkLayout(layout, limit, avail);
    } else {
      const std::string text(reinterpret_cast<const char*>(header), headerSize);
      const auto layout = mrnav::parseMetaImageHeader(text, limit);
      checkLayout(layout, limit, avail);
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
