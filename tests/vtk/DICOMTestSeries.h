// A small DICOM series written by the tests themselves, so that the DICOM
// reader is tested in a fresh clone (without ../shared/data): uncompressed
// 16-bit MR slices in DICOM Part 10 files (preamble, "DICM", a file meta
// group in explicit VR little endian, the data set in implicit VR little
// endian, transfer syntax 1.2.840.10008.1.2), as scanners' exports and
// pydicom write them.
//
// Each voxel holds its own code, 1 + column + columns (row + rows slice), so
// that a voxel read back names the column, row and slice it came from: an
// image read with a transposed, flipped or misordered axis cannot match.
#ifndef MRNAV_TESTS_DICOM_TEST_SERIES_H
#define MRNAV_TESTS_DICOM_TEST_SERIES_H

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace dicomtest {

using Vector = std::array<double, 3>;

inline Vector Cross(const Vector& a, const Vector& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

// The geometry of a series: slice k (in position order) lies at
// origin + k * spacing * (row x column).
struct Geometry
{
  int Columns = 24;
  int Rows = 20;
  int Slices = 8;
  // ImageOrientationPatient: the direction along a row (of increasing column
  // index), then down a column (of increasing row index), in patient LPS.
  // An oblique frame (a rotation about (1, 2, 3) by 30 degrees), written with
  // 8 decimals as DS values.
  Vector Row{ 0.87559502, 0.42003109, -0.23855240 };
  Vector Column{ -0.38175263, 0.90430386, 0.19104831 };
  // PixelSpacing: between rows, then between columns (mm).
  double RowSpacing = 0.8;
  double ColumnSpacing = 0.6;
  double SliceSpacing = 1.25;
  // Deliberately not the spacing: the spacing comes from the positions.
  double SliceThickness = 2.0;
  Vector Origin{ -41.5, 17.25, 102.0 };

  Vector Normal() const { return Cross(Row, Column); }

  Vector Position(double slice) const
  {
    const Vector n = Normal();
    return { Origin[0] + slice * SliceSpacing * n[0],
             Origin[1] + slice * SliceSpacing * n[1],
             Origin[2] + slice * SliceSpacing * n[2] };
  }

  // Where voxel (column, row, slice) lies in patient LPS (mm).
  Vector Point(int column, int row, int slice) const
  {
    const Vector p = Position(slice);
    return { p[0] + column * ColumnSpacing * Row[0] + row * RowSpacing * Column[0],
             p[1] + column * ColumnSpacing * Row[1] + row * RowSpacing * Column[1],
             p[2] + column * ColumnSpacing * Row[2] + row * RowSpacing * Column[2] };
  }

  std::uint16_t Code(int column, int row, int slice) const
  {
    return static_cast<std::uint16_t>(1 + column + Columns * (row + Rows * slice));
  }
};

// One slice's header values and pixels.
struct Slice
{
  int Columns = 0;
  int Rows = 0;
  Vector Position{};
  std::array<double, 6> Orientation{};
  double RowSpacing = 1.0;
  double ColumnSpacing = 1.0;
  double SliceThickness = 1.0;
  int InstanceNumber = 1;
  std::vector<std::uint16_t> Pixels; // row by row, DICOM order (top row first)
};

// The slice of `geometry` at position index `slice` (its pixels coded).
inline Slice SliceOf(const Geometry& geometry, int slice)
{
  Slice s;
  s.Columns = geometry.Columns;
  s.Rows = geometry.Rows;
  s.Position = geometry.Position(slice);
  s.Orientation = { geometry.Row[0],    geometry.Row[1],    geometry.Row[2],
                    geometry.Column[0], geometry.Column[1], geometry.Column[2] };
  s.RowSpacing = geometry.RowSpacing;
  s.ColumnSpacing = geometry.ColumnSpacing;
  s.SliceThickness = geometry.SliceThickness;
  s.InstanceNumber = slice + 1;
  for (int r = 0; r < geometry.Rows; ++r) {
    for (int c = 0; c < geometry.Columns; ++c) {
      s.Pixels.push_back(geometry.Code(c, r, slice));
    }
  }
  return s;
}

namespace detail {

inline void Put16(std::string& out, unsigned value)
{
  out.push_back(static_cast<char>(value & 0xff));
  out.push_back(static_cast<char>((value >> 8) & 0xff));
}

inline void Put32(std::string& out, std::uint32_t value)
{
  Put16(out, value & 0xffff);
  Put16(out, value >> 16);
}

// A value padded to even length: text with a space, UIDs with a zero byte.
inline std::string Even(std::string value, char pad)
{
  if (value.size() % 2) {
    value.push_back(pad);
  }
  return value;
}

// Implicit VR little endian: tag, 32-bit length, value.
inline void Implicit(std::string& out, unsigned group, unsigned element, const std::string& value)
{
  Put16(out, group);
  Put16(out, element);
  Put32(out, static_cast<std::uint32_t>(value.size()));
  out += value;
}

inline void ImplicitText(std::string& out,
                         unsigned group,
                         unsigned element,
                         const std::string& text)
{
  Implicit(out, group, element, Even(text, ' '));
}

inline void ImplicitUID(std::string& out, unsigned group, unsigned element, const std::string& uid)
{
  Implicit(out, group, element, Even(uid, '\0'));
}

inline void ImplicitUS(std::string& out, unsigned group, unsigned element, unsigned value)
{
  std::string bytes;
  Put16(bytes, value);
  Implicit(out, group, element, bytes);
}

// Explicit VR little endian (the file meta group).
inline void Explicit(std::string& out,
                     unsigned group,
                     unsigned element,
                     const char* vr,
                     const std::string& value)
{
  Put16(out, group);
  Put16(out, element);
  out += vr;
  const std::string wide = vr;
  if (wide == "OB" || wide == "OW" || wide == "UN" || wide == "SQ" || wide == "UT") {
    Put16(out, 0);
    Put32(out, static_cast<std::uint32_t>(value.size()));
  } else {
    Put16(out, static_cast<unsigned>(value.size()));
  }
  out += value;
}

// Decimal strings (DS, at most 16 characters each), backslash-separated.
inline std::string Decimals(const double* values, int count)
{
  std::string text;
  for (int n = 0; n < count; ++n) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.8g", values[n]);
    text += (n ? "\\" : "") + std::string(buffer);
  }
  return text;
}

} // namespace detail

// The bytes of one DICOM Part 10 file holding `slice`.
inline std::string SliceFile(const Slice& slice)
{
  using namespace detail;
  const std::string mrImageStorage = "1.2.840.10008.5.1.4.1.1.4";
  const std::string instance =
    "1.2.826.0.1.3680043.9.7431.1." + std::to_string(slice.InstanceNumber);
  std::string meta;
  Explicit(meta, 0x0002, 0x0001, "OB", std::string("\x00\x01", 2));
  Explicit(meta, 0x0002, 0x0002, "UI", Even(mrImageStorage, '\0'));
  Explicit(meta, 0x0002, 0x0003, "UI", Even(instance, '\0'));
  Explicit(meta, 0x0002, 0x0010, "UI", Even("1.2.840.10008.1.2", '\0'));
  Explicit(meta, 0x0002, 0x0012, "UI", Even("1.2.826.0.1.3680043.9.7431.2", '\0'));
  std::string groupLength;
  Put32(groupLength, static_cast<std::uint32_t>(meta.size()));

  std::string out(128, '\0');
  out += "DICM";
  Explicit(out, 0x0002, 0x0000, "UL", groupLength);
  out += meta;
  // The data set, in tag order.
  ImplicitUID(out, 0x0008, 0x0016, mrImageStorage);
  ImplicitUID(out, 0x0008, 0x0018, instance);
  ImplicitText(out, 0x0008, 0x0060, "MR");
  ImplicitText(out, 0x0010, 0x0010, "Test^Series");
  ImplicitText(out, 0x0018, 0x0050, Decimals(&slice.SliceThickness, 1));
  ImplicitUID(out, 0x0020, 0x000d, "1.2.826.0.1.3680043.9.7431.3");
  ImplicitUID(out, 0x0020, 0x000e, "1.2.826.0.1.3680043.9.7431.4");
  ImplicitText(out, 0x0020, 0x0013, std::to_string(slice.InstanceNumber));
  ImplicitText(out, 0x0020, 0x0032, Decimals(slice.Position.data(), 3));
  ImplicitText(out, 0x0020, 0x0037, Decimals(slice.Orientation.data(), 6));
  ImplicitUS(out, 0x0028, 0x0002, 1);
  ImplicitText(out, 0x0028, 0x0004, "MONOCHROME2");
  ImplicitUS(out, 0x0028, 0x0010, static_cast<unsigned>(slice.Rows));
  ImplicitUS(out, 0x0028, 0x0011, static_cast<unsigned>(slice.Columns));
  const double spacing[2] = { slice.RowSpacing, slice.ColumnSpacing };
  ImplicitText(out, 0x0028, 0x0030, Decimals(spacing, 2));
  ImplicitUS(out, 0x0028, 0x0100, 16);
  ImplicitUS(out, 0x0028, 0x0101, 16);
  ImplicitUS(out, 0x0028, 0x0102, 15);
  ImplicitUS(out, 0x0028, 0x0103, 0);
  ImplicitText(out, 0x0028, 0x1052, "0");
  ImplicitText(out, 0x0028, 0x1053, "1");
  std::string pixels;
  for (const std::uint16_t value : slice.Pixels) {
    Put16(pixels, value);
  }
  Implicit(out, 0x7fe0, 0x0010, pixels);
  return out;
}

inline void WriteSlice(const std::string& path, const Slice& slice)
{
  std::ofstream(path, std::ios::binary | std::ios::trunc) << SliceFile(slice);
}

// The file name of slice `slice`: not in position order (a scanner's
// export numbers files by acquisition, and copies shuffle them), so that a
// reader stacking by name gets the order wrong.
inline std::string FileName(const Geometry& geometry, int slice)
{
  const int shuffled = (slice * 5 + 3) % geometry.Slices; // 5 is prime to 8
  char name[32];
  std::snprintf(name, sizeof name, "IM%04d.dcm", shuffled);
  return name;
}

// Writes the series of `geometry` into `folder` (which must exist), but
// for the slices listed in `skip`.
inline void WriteSeries(const std::string& folder,
                        const Geometry& geometry,
                        const std::vector<int>& skip = {})
{
  for (int k = 0; k < geometry.Slices; ++k) {
    bool skipped = false;
    for (const int s : skip) {
      skipped = skipped || s == k;
    }
    if (!skipped) {
      WriteSlice(folder + "/" + FileName(geometry, k), SliceOf(geometry, k));
    }
  }
}

} // namespace dicomtest

#endif
