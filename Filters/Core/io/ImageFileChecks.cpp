#include "ImageFileChecks.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mrnav {

namespace {

// More slice files than this is a corrupt header, not a series.
constexpr std::uint64_t MaximumDataFiles = 65536;

// VTK extents are ints: a longer axis cannot be represented.
constexpr std::uint64_t MaximumAxisLength =
  static_cast<std::uint64_t>(std::numeric_limits<int>::max());

[[noreturn]] void refuse(const std::string& message)
{
  throw std::invalid_argument(message);
}

std::string trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

std::string lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return text;
}

// Header values quoted in messages: printable and short, whatever the file
// holds (a fuzzed header may hold anything).
std::string quoted(const std::string& value)
{
  std::string text;
  for (const char c : value.substr(0, 40)) {
    text += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  return "'" + text + (value.size() > 40 ? "...'" : "'");
}

std::vector<std::string> words(const std::string& text)
{
  std::istringstream stream(text);
  std::vector<std::string> result;
  std::string word;
  while (stream >> word) {
    result.push_back(word);
  }
  return result;
}

// A decimal integer, the whole word; false when it is not one or does not
// fit in 64 bits.
bool parseInteger(const std::string& word, std::int64_t& value)
{
  std::size_t n = 0;
  bool negative = false;
  if (n < word.size() && (word[n] == '+' || word[n] == '-')) {
    negative = word[n] == '-';
    ++n;
  }
  if (n == word.size()) {
    return false;
  }
  std::uint64_t magnitude = 0;
  for (; n < word.size(); ++n) {
    if (!std::isdigit(static_cast<unsigned char>(word[n]))) {
      return false;
    }
    const std::uint64_t digit = static_cast<std::uint64_t>(word[n] - '0');
    if (magnitude >
        (static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) - digit) / 10) {
      return false;
    }
    magnitude = 10 * magnitude + digit;
  }
  value = negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
  return true;
}

std::int64_t parseOneInteger(const std::string& key, const std::string& value)
{
  const std::vector<std::string> items = words(value);
  std::int64_t number = 0;
  if (items.size() != 1 || !parseInteger(items[0], number)) {
    refuse(key + " must be one integer, got " + quoted(value));
  }
  return number;
}

bool parseBoolean(const std::string& key, const std::string& value)
{
  const std::string word = lower(trim(value));
  if (word == "true" || word == "1") {
    return true;
  }
  if (word == "false" || word == "0") {
    return false;
  }
  refuse(key + " must be True or False, got " + quoted(value));
}

// a * b, refusing the header when the product does not fit in 64 bits.
std::uint64_t multiply(std::uint64_t a, std::uint64_t b, const std::string& what)
{
  std::uint64_t product = 0;
  if (__builtin_mul_overflow(a, b, &product)) {
    refuse(what + " overflows a 64-bit byte count");
  }
  return product;
}

std::string bytesText(std::uint64_t bytes)
{
  return std::to_string(bytes) + " bytes";
}

// Voxels, bytes and the plain checks shared by both formats.
void finishLayout(ImageFileLayout& layout, std::uint64_t maximumBytes)
{
  std::uint64_t voxels = 1;
  for (const std::uint64_t n : layout.Dimensions) {
    voxels = multiply(voxels, n, "the voxel count of " + layout.Describe());
  }
  layout.VoxelCount = voxels;
  const std::uint64_t perVoxel =
    multiply(layout.Components, layout.BytesPerComponent, "the voxel size of " + layout.Describe());
  layout.DataBytes = multiply(voxels, perVoxel, "the byte count of " + layout.Describe());
  if (layout.DataBytes > maximumBytes) {
    refuse("the header asks for " + bytesText(layout.DataBytes) + " of voxel data (" +
           layout.Describe() + "), more than the " + bytesText(maximumBytes) +
           " MRNav reads: the header is corrupt");
  }
}

struct MetaType
{
  const char* Name;
  const char* Plain;
  std::uint64_t Bytes;
};

// MetaIO's element types and sizes (metaTypes.h: MET_LONG is 4 bytes).
const MetaType MetaTypes[] = {
  { "MET_ASCII_CHAR", "char", 1 },
  { "MET_CHAR", "int8", 1 },
  { "MET_UCHAR", "uint8", 1 },
  { "MET_SHORT", "int16", 2 },
  { "MET_USHORT", "uint16", 2 },
  { "MET_INT", "int32", 4 },
  { "MET_UINT", "uint32", 4 },
  { "MET_LONG", "int32", 4 },
  { "MET_ULONG", "uint32", 4 },
  { "MET_LONG_LONG", "int64", 8 },
  { "MET_ULONG_LONG", "uint64", 8 },
  { "MET_FLOAT", "float32", 4 },
  { "MET_DOUBLE", "float64", 8 },
  { "MET_CHAR_ARRAY", "int8", 1 },
  { "MET_UCHAR_ARRAY", "uint8", 1 },
  { "MET_SHORT_ARRAY", "int16", 2 },
  { "MET_USHORT_ARRAY", "uint16", 2 },
  { "MET_INT_ARRAY", "int32", 4 },
  { "MET_UINT_ARRAY", "uint32", 4 },
  { "MET_LONG_ARRAY", "int32", 4 },
  { "MET_ULONG_ARRAY", "uint32", 4 },
  { "MET_LONG_LONG_ARRAY", "int64", 8 },
  { "MET_ULONG_LONG_ARRAY", "uint64", 8 },
  { "MET_FLOAT_ARRAY", "float32", 4 },
  { "MET_DOUBLE_ARRAY", "float64", 8 },
  { "MET_FLOAT_MATRIX", "float32", 4 },
};

// "slice%03d.raw": the text before and after the one integer conversion and
// its zero-padded width. Anything else (%s, two conversions) is refused, so
// that the pattern is never handed to printf.
void splitPattern(const std::string& pattern,
                  std::string& before,
                  std::string& after,
                  int& width,
                  bool& zeroPad)
{
  int conversions = 0;
  std::string* part = &before;
  for (std::size_t n = 0; n < pattern.size(); ++n) {
    if (pattern[n] != '%') {
      *part += pattern[n];
      continue;
    }
    if (n + 1 < pattern.size() && pattern[n + 1] == '%') {
      *part += '%';
      ++n;
      continue;
    }
    std::size_t m = n + 1;
    zeroPad = m < pattern.size() && pattern[m] == '0';
    width = 0;
    while (m < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[m])) &&
           width < 100) {
      width = 10 * width + (pattern[m] - '0');
      ++m;
    }
    if (m >= pattern.size() || (pattern[m] != 'd' && pattern[m] != 'i') || width >= 100) {
      refuse("ElementDataFile pattern " + quoted(pattern) +
             " must hold one integer conversion such as %03d");
    }
    ++conversions;
    part = &after;
    n = m;
  }
  if (conversions != 1) {
    refuse("ElementDataFile pattern " + quoted(pattern) +
           " must hold exactly one integer conversion such as %03d");
  }
}

// The file names of "slice%03d.raw first last [step]", one per slice
// group; refused unless it numbers 1 to maximumFiles files.
std::vector<std::string> expandPattern(const std::vector<std::string>& items,
                                       std::uint64_t maximumFiles)
{
  std::string before, after;
  int width = 0;
  bool zeroPad = false;
  splitPattern(items[0], before, after, width, zeroPad);
  std::int64_t first = 0, last = 0, step = 1;
  // Bounded so that no arithmetic below can overflow.
  const std::int64_t limit = std::numeric_limits<std::int32_t>::max();
  auto bounded = [&](const std::string& word, std::int64_t& value) {
    return parseInteger(word, value) && value >= -limit && value <= limit;
  };
  if (!bounded(items[1], first) || !bounded(items[2], last) ||
      (items.size() > 3 && !bounded(items[3], step))) {
    refuse("ElementDataFile pattern " + quoted(items[0]) +
           " must be followed by integers (first, last and step) of at most " +
           std::to_string(limit));
  }
  const std::int64_t span = step == 0 ? -1 : (last - first) / step;
  if (span < 0 || static_cast<std::uint64_t>(span) >= maximumFiles) {
    refuse("ElementDataFile pattern " + quoted(items[0]) + " numbers from " +
           std::to_string(first) + " to " + std::to_string(last) + " in steps of " +
           std::to_string(step) + ", which is not 1 to " + std::to_string(maximumFiles) + " files");
  }
  std::vector<std::string> names;
  for (std::int64_t n = 0; n <= span; ++n) {
    const std::int64_t k = first + n * step;
    // As printf's %0Nd and %Nd: the sign before zeros, after blanks.
    const std::string digits = std::to_string(k < 0 ? -k : k);
    const std::size_t length = digits.size() + (k < 0 ? 1 : 0);
    const std::size_t pad = static_cast<std::size_t>(width) > length ? width - length : 0;
    const std::string sign = k < 0 ? "-" : "";
    const std::string number =
      zeroPad ? sign + std::string(pad, '0') + digits : std::string(pad, ' ') + sign + digits;
    names.push_back(before + number + after);
  }
  return names;
}

std::uint16_t swap16(std::uint16_t v)
{
  return static_cast<std::uint16_t>((v >> 8) | (v << 8));
}

std::uint32_t swap32(std::uint32_t v)
{
  return ((v >> 24) & 0xffu) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

std::uint64_t swap64(std::uint64_t v)
{
  return (static_cast<std::uint64_t>(swap32(static_cast<std::uint32_t>(v))) << 32) |
         swap32(static_cast<std::uint32_t>(v >> 32));
}

// Fields of a header in the file's byte order; memcpy keeps unaligned reads
// defined.
struct HeaderBytes
{
  const unsigned char* Bytes;
  bool Swapped;

  std::int16_t int16(std::size_t offset) const
  {
    std::uint16_t v;
    std::memcpy(&v, this->Bytes + offset, sizeof(v));
    return static_cast<std::int16_t>(this->Swapped ? swap16(v) : v);
  }
  std::int32_t int32(std::size_t offset) const
  {
    std::uint32_t v;
    std::memcpy(&v, this->Bytes + offset, sizeof(v));
    return static_cast<std::int32_t>(this->Swapped ? swap32(v) : v);
  }
  std::int64_t int64(std::size_t offset) const
  {
    std::uint64_t v;
    std::memcpy(&v, this->Bytes + offset, sizeof(v));
    return static_cast<std::int64_t>(this->Swapped ? swap64(v) : v);
  }
  float float32(std::size_t offset) const
  {
    const std::uint32_t bits = static_cast<std::uint32_t>(this->int32(offset));
    float v;
    std::memcpy(&v, &bits, sizeof(v));
    return v;
  }
};

struct NiftiType
{
  int Code;
  const char* Plain;
  int Bits;
};

// The NIfTI datatypes VTK's reader decodes (DT_BINARY, float128 and
// complex256 it does not).
const NiftiType NiftiTypes[] = {
  { 2, "uint8", 8 },           { 4, "int16", 16 },      { 8, "int32", 32 },
  { 16, "float32", 32 },       { 32, "complex64", 64 }, { 64, "float64", 64 },
  { 128, "rgb24", 24 },        { 256, "int8", 8 },      { 512, "uint16", 16 },
  { 768, "uint32", 32 },       { 1024, "int64", 64 },   { 1280, "uint64", 64 },
  { 1792, "complex128", 128 }, { 2304, "rgba32", 32 },
};

} // namespace

std::string ImageFileLayout::Describe() const
{
  std::string text;
  for (std::size_t n = 0; n < this->Dimensions.size(); ++n) {
    text += (n ? "x" : "") + std::to_string(this->Dimensions[n]);
  }
  text += " " + (this->ElementType.empty() ? std::string("voxels") : this->ElementType);
  if (this->Components != 1) {
    text += ", " + std::to_string(this->Components) + " channels";
  }
  return text;
}

ImageFileLayout parseMetaImageHeader(const std::string& headerText, std::uint64_t maximumBytes)
{
  ImageFileLayout layout;
  layout.Format = "MetaImage";
  bool haveNDims = false, haveDimSize = false, haveType = false, haveDataFile = false;
  bool binaryGiven = false;
  std::int64_t ndims = 0;
  std::string dimSize;
  std::int64_t headerSize = 0;
  std::string dataFile;
  std::size_t position = 0;

  while (position < headerText.size() && !haveDataFile) {
    std::size_t end = headerText.find('\n', position);
    const std::size_t next = end == std::string::npos ? headerText.size() : end + 1;
    if (end == std::string::npos) {
      end = headerText.size();
    }
    const std::string line = headerText.substr(position, end - position);
    position = next;
    const auto equals = line.find('=');
    if (equals == std::string::npos) {
      continue;
    }
    const std::string key = trim(line.substr(0, equals));
    const std::string value = trim(line.substr(equals + 1));
    if (key == "ObjectType") {
      if (lower(value) != "image") {
        refuse("ObjectType is " + quoted(value) + ", not Image");
      }
    } else if (key == "NDims") {
      ndims = parseOneInteger(key, value);
      if (ndims < 1 || ndims > 10) {
        refuse("NDims must be 1 to 10, got " + std::to_string(ndims));
      }
      haveNDims = true;
    } else if (key == "DimSize") {
      dimSize = value;
      haveDimSize = true;
    } else if (key == "ElementType") {
      const auto* found = std::find_if(std::begin(MetaTypes),
                                       std::end(MetaTypes),
                                       [&](const MetaType& t) { return value == t.Name; });
      if (found == std::end(MetaTypes)) {
        refuse("unknown ElementType " + quoted(value) +
               " (expected MET_UCHAR, MET_CHAR, MET_SHORT, MET_USHORT, MET_INT, MET_UINT, "
               "MET_FLOAT, MET_DOUBLE, ...)");
      }
      layout.ElementTypeName = found->Name;
      layout.ElementType = found->Plain;
      layout.BytesPerComponent = found->Bytes;
      haveType = true;
    } else if (key == "ElementNumberOfChannels") {
      const std::int64_t channels = parseOneInteger(key, value);
      if (channels < 1 || channels > 1024) {
        refuse("ElementNumberOfChannels must be 1 to 1024, got " + std::to_string(channels));
      }
      layout.Components = static_cast<std::uint64_t>(channels);
    } else if (key == "BinaryData") {
      layout.Binary = parseBoolean(key, value);
      binaryGiven = true;
    } else if (key == "CompressedData") {
      layout.Compressed = parseBoolean(key, value);
    } else if (key == "CompressedDataSize") {
      const std::int64_t bytes = parseOneInteger(key, value);
      if (bytes < 1 || static_cast<std::uint64_t>(bytes) > maximumBytes) {
        refuse("CompressedDataSize must be 1 to " + std::to_string(maximumBytes) + ", got " +
               std::to_string(bytes));
      }
      layout.CompressedBytes = static_cast<std::uint64_t>(bytes);
    } else if (key == "HeaderSize") {
      headerSize = parseOneInteger(key, value);
      if (headerSize < -1 ||
          (headerSize > 0 && static_cast<std::uint64_t>(headerSize) > maximumBytes)) {
        refuse("HeaderSize must be -1 (data at the end of the file) or 0 to " +
               std::to_string(maximumBytes) + ", got " + std::to_string(headerSize));
      }
    } else if (key == "ElementDataFile") {
      dataFile = value;
      haveDataFile = true;
    }
  }

  if (!haveDataFile) {
    refuse("the MetaImage header has no ElementDataFile line (the header is cut short or not a "
           "MetaImage)");
  }
  if (!haveNDims) {
    refuse("the MetaImage header has no NDims");
  }
  if (!haveDimSize) {
    refuse("the MetaImage header has no DimSize");
  }
  if (!haveType) {
    refuse("the MetaImage header has no ElementType");
  }
  const std::vector<std::string> sizes = words(dimSize);
  if (sizes.size() != static_cast<std::size_t>(ndims)) {
    refuse("DimSize " + quoted(dimSize) + " must give " + std::to_string(ndims) +
           " sizes (NDims = " + std::to_string(ndims) + ")");
  }
  for (const std::string& word : sizes) {
    std::int64_t n = 0;
    if (!parseInteger(word, n)) {
      refuse("DimSize " + quoted(dimSize) + " must be integers");
    }
    if (n < 1) {
      refuse("DimSize " + quoted(dimSize) + " holds a non-positive size " + std::to_string(n));
    }
    if (static_cast<std::uint64_t>(n) > MaximumAxisLength) {
      refuse("DimSize " + quoted(dimSize) + " holds the absurd size " + std::to_string(n));
    }
    layout.Dimensions.push_back(static_cast<std::uint64_t>(n));
  }
  // MetaIO reads voxels as text unless told otherwise; zlib streams are
  // binary whatever BinaryData says.
  if (layout.Compressed) {
    layout.Binary = true;
  } else if (!binaryGiven) {
    layout.Binary = false;
  }
  finishLayout(layout, maximumBytes);

  // Blank too when it is only white space the line's trimming keeps (a
  // vertical tab: found by fuzz_image_header).
  const std::vector<std::string> items = words(dataFile);
  if (items.empty()) {
    refuse("ElementDataFile is empty (expected LOCAL or a file name)");
  }
  const std::string where = lower(dataFile);
  if (where == "local") {
    layout.DataOffset = position;
  } else if (lower(items[0]) == "list") {
    // One file name a line after the ElementDataFile line.
    std::istringstream rest(headerText.substr(position));
    std::string line;
    while (std::getline(rest, line)) {
      line = trim(line);
      if (!line.empty()) {
        layout.DataFiles.push_back(line);
      }
    }
    if (layout.DataFiles.empty()) {
      refuse("ElementDataFile = LIST names no files");
    }
  } else if (items.size() >= 3 && items.size() <= 4 && items[0].find('%') != std::string::npos) {
    layout.DataFiles =
      expandPattern(items, std::min<std::uint64_t>(layout.Dimensions.back(), MaximumDataFiles));
  } else {
    layout.DataFiles.push_back(dataFile);
  }
  if (layout.DataFiles.size() > 1 &&
      (layout.Dimensions.back() % layout.DataFiles.size() != 0 || layout.Dimensions.size() < 2)) {
    refuse("ElementDataFile names " + std::to_string(layout.DataFiles.size()) +
           " files, which do not divide the " + std::to_string(layout.Dimensions.back()) +
           " slices of " + layout.Describe() + " evenly");
  }
  if (headerSize == -1) {
    layout.DataAtEndOfFile = true;
  } else if (!layout.DataFiles.empty()) {
    layout.DataOffset = static_cast<std::uint64_t>(headerSize);
  }
  return layout;
}

ImageFileLayout parseNifti1Header(const unsigned char* bytes,
                                  std::size_t size,
                                  std::uint64_t maximumBytes)
{
  if (!bytes || size < 348) {
    refuse("the file holds " + bytesText(bytes ? size : 0) +
           ", fewer than the 348 of a NIfTI header: it is cut short or not NIfTI");
  }
  std::int32_t sizeofHdr;
  std::memcpy(&sizeofHdr, bytes, sizeof(sizeofHdr));
  const std::int32_t swappedSize =
    static_cast<std::int32_t>(swap32(static_cast<std::uint32_t>(sizeofHdr)));
  ImageFileLayout layout;
  HeaderBytes header{ bytes, false };
  bool nifti2 = false;
  if (sizeofHdr == 348 || swappedSize == 348) {
    header.Swapped = sizeofHdr != 348;
  } else if (sizeofHdr == 540 || swappedSize == 540) {
    header.Swapped = sizeofHdr != 540;
    nifti2 = true;
  } else {
    refuse("sizeof_hdr is " + std::to_string(sizeofHdr) +
           ", neither 348 (NIfTI-1) nor 540 (NIfTI-2): the file is not NIfTI or is corrupt");
  }
  layout.ByteSwapped = header.Swapped;
  layout.Format = nifti2 ? "NIfTI-2" : "NIfTI-1";
  if (nifti2 && size < 540) {
    refuse("the file holds " + bytesText(size) +
           ", fewer than the 540 of a NIfTI-2 header: it is cut short");
  }

  // The magic tells a single .nii file from a .hdr/.img pair; a header
  // without one is Analyze 7.5, which holds no orientation.
  const char* magic = reinterpret_cast<const char*>(bytes + (nifti2 ? 4 : 344));
  const char* single = nifti2 ? "n+2" : "n+1";
  const char* pair = nifti2 ? "ni2" : "ni1";
  if (std::memcmp(magic, single, 4) == 0) {
    layout.SeparateImageFile = false;
  } else if (std::memcmp(magic, pair, 4) == 0) {
    layout.SeparateImageFile = true;
  } else {
    refuse(std::string("the NIfTI magic is ") + quoted(std::string(magic, 3)) + ", not '" + single +
           "' or '" + pair + "': the file is not NIfTI (Analyze 7.5?) or is corrupt");
  }

  std::int64_t dim[8];
  for (int n = 0; n < 8; ++n) {
    dim[n] = nifti2 ? header.int64(16 + 8 * n) : header.int16(40 + 2 * n);
  }
  const int datatype = header.int16(nifti2 ? 12 : 70);
  const int bitpix = header.int16(nifti2 ? 14 : 72);
  if (dim[0] < 1 || dim[0] > 7) {
    refuse("dim[0] (the number of dimensions) is " + std::to_string(dim[0]) + ", not 1 to 7");
  }
  for (int n = 1; n <= dim[0]; ++n) {
    if (dim[n] < 1) {
      refuse("dim[" + std::to_string(n) + "] is " + std::to_string(dim[n]) +
             ": every dimension must be at least 1");
    }
    if (static_cast<std::uint64_t>(dim[n]) > MaximumAxisLength) {
      refuse("dim[" + std::to_string(n) + "] is the absurd size " + std::to_string(dim[n]));
    }
    layout.Dimensions.push_back(static_cast<std::uint64_t>(dim[n]));
  }
  const auto* type = std::find_if(std::begin(NiftiTypes),
                                  std::end(NiftiTypes),
                                  [&](const NiftiType& t) { return t.Code == datatype; });
  if (type == std::end(NiftiTypes)) {
    refuse("unsupported NIfTI datatype " + std::to_string(datatype) +
           " (expected 2 uint8, 4 int16, 8 int32, 16 float32, 64 float64, 256 int8, 512 uint16, "
           "...)");
  }
  if (bitpix != type->Bits) {
    refuse("bitpix is " + std::to_string(bitpix) + " but datatype " + std::to_string(datatype) +
           " (" + type->Plain + ") has " + std::to_string(type->Bits) + " bits");
  }
  layout.ElementTypeName = std::to_string(datatype);
  layout.ElementType = type->Plain;
  layout.BytesPerComponent = static_cast<std::uint64_t>(type->Bits / 8);
  finishLayout(layout, maximumBytes);

  double voxOffset = nifti2 ? static_cast<double>(header.int64(168)) : header.float32(108);
  if (!std::isfinite(voxOffset)) {
    refuse("vox_offset is not a finite number");
  }
  const double headerEnd = nifti2 ? 544 : 352;
  if (!layout.SeparateImageFile && voxOffset < headerEnd) {
    std::ostringstream text;
    text << "vox_offset is " << voxOffset << ", inside the header: a single-file " << layout.Format
         << " has its voxels at " << headerEnd << " or later";
    refuse(text.str());
  }
  if (voxOffset < 0 || voxOffset > static_cast<double>(maximumBytes)) {
    std::ostringstream text;
    text << "vox_offset " << voxOffset << " is outside 0 to " << maximumBytes;
    refuse(text.str());
  }
  // As VTK's reader does: the offset is an integral byte count.
  layout.DataOffset = static_cast<std::uint64_t>(voxOffset);
  return layout;
}

std::uint64_t bytesAfterDataOffset(const ImageFileLayout& layout,
                                   std::uint64_t fileBytes,
                                   const std::string& fileName)
{
  if (fileBytes < layout.DataOffset) {
    const bool nifti = layout.Format != "MetaImage";
    refuse("'" + fileName + "' holds " + bytesText(fileBytes) + ", its " +
           (nifti ? "vox_offset puts the voxels at byte " : "header needs ") +
           std::to_string(layout.DataOffset) + (nifti ? "" : " bytes before the voxels") + " (" +
           layout.Describe() + "): the file is cut short");
  }
  return fileBytes - layout.DataOffset;
}

void requireDataPresent(const ImageFileLayout& layout,
                        std::uint64_t availableBytes,
                        const std::string& fileName)
{
  if (!layout.Binary) {
    return;
  }
  if (layout.Compressed) {
    if (layout.CompressedBytes > 0 && layout.DataFiles.size() <= 1 &&
        availableBytes < layout.CompressedBytes) {
      refuse("'" + fileName + "' holds " + bytesText(availableBytes) +
             " of compressed voxel data, its header says CompressedDataSize = " +
             std::to_string(layout.CompressedBytes) + " (" + layout.Describe() +
             "): the file is cut short");
    }
    return;
  }
  if (availableBytes < layout.DataBytes) {
    refuse("'" + fileName + "' holds " + bytesText(availableBytes) +
           " of voxel data, its header needs " + std::to_string(layout.DataBytes) + " (" +
           layout.Describe() + "): the file is cut short");
  }
}

void requireInflatedSize(std::uint64_t inflatedBytes,
                         std::uint64_t neededBytes,
                         const std::string& streamError,
                         const std::string& what,
                         const std::string& fileName)
{
  if (!streamError.empty() && inflatedBytes < neededBytes) {
    refuse("'" + fileName + "': the compressed data are corrupt or cut short (zlib: " +
           streamError + ") after " + bytesText(inflatedBytes) + " of the " +
           std::to_string(neededBytes) + " that " + what + " needs");
  }
  if (inflatedBytes < neededBytes) {
    refuse("'" + fileName + "': the compressed data inflate to " + bytesText(inflatedBytes) + ", " +
           what + " needs " + std::to_string(neededBytes) + ": the file is cut short");
  }
}

} // namespace mrnav
