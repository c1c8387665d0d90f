// Geometry of a regular voxel grid in its own index-aligned frame: point
// (i, j, k) sits at (i*sx, j*sy, k*sz). Image orientation and origin are
// applied by the caller once, at the end (the core computes in this frame).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrnav {

struct VoxelGrid
{
  std::array<int, 3> dimensions{ 0, 0, 0 };
  /// Voxel size along each index axis (any length unit, used consistently).
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();

  std::int64_t VoxelCount() const
  {
    return static_cast<std::int64_t>(dimensions[0]) * dimensions[1] * dimensions[2];
  }
  std::int64_t Index(int i, int j, int k) const
  {
    return i + dimensions[0] * (j + static_cast<std::int64_t>(dimensions[1]) * k);
  }
  std::array<int, 3> Ijk(std::int64_t index) const
  {
    const std::int64_t slice = static_cast<std::int64_t>(dimensions[0]) * dimensions[1];
    return { static_cast<int>(index % dimensions[0]),
             static_cast<int>((index % slice) / dimensions[0]),
             static_cast<int>(index / slice) };
  }
  bool Contains(int i, int j, int k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < dimensions[0] && j < dimensions[1] &&
           k < dimensions[2];
  }
  Eigen::Vector3d Position(std::int64_t index) const
  {
    const auto ijk = Ijk(index);
    return Eigen::Vector3d(ijk[0], ijk[1], ijk[2]).cwiseProduct(spacing);
  }
  /// Nearest voxel of a point of the grid frame (clamped into the grid).
  std::int64_t NearestVoxel(const Eigen::Vector3d& point) const;
};

/// A volume's voxel values read where they are (a VTK array's buffer, a
/// vector's), first index fastest: a large image is not copied to be read.
/// A view: the buffer must outlive it (pass it down, do not keep it).
class VoxelValues
{
public:
  using value_type = float;
  VoxelValues() = default;
  VoxelValues(const std::vector<float>& values) // NOLINT: a vector is viewed as is
    : data_(values.data()), size_(values.size())
  {
  }
  VoxelValues(const float* data, std::size_t size) : data_(data), size_(size) {}
  const float& operator[](std::size_t index) const { return data_[index]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const float* data() const { return data_; }
  const float* begin() const { return data_; }
  const float* end() const { return data_ + size_; }

private:
  const float* data_ = nullptr;
  std::size_t size_ = 0;
};

/// Trilinear interpolation of a scalar field stored on the grid (first
/// index fastest); points outside are clamped to the border.
double SampleTrilinear(const VoxelGrid& grid, VoxelValues values, const Eigen::Vector3d& point);

} // namespace mrnav
