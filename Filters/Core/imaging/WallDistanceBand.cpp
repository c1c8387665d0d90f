#include "WallDistanceBand.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrnav {

namespace {

double SegmentDistance(const Eigen::Vector3d& point,
                       const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - point).norm();
}

struct VoxelRange
{
  std::array<int, 3> low{ 0, 0, 0 }, high{ -1, -1, -1 };
};

} // namespace

double PointTriangleDistance(const Eigen::Vector3d& point,
                             const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = point - a;
  const Eigen::Vector3d normal = ab.cross(ac);
  const double normal2 = normal.squaredNorm();
  // Barycentric weights of the point's projection onto the plane; outside
  // the triangle (or for a sliver without a plane) the nearest point is on
  // an edge.
  if (normal2 > 1e-24 * ab.squaredNorm() * ac.squaredNorm() && normal2 > 0.0) {
    const double wb = ap.cross(ac).dot(normal) / normal2;
    const double wc = ab.cross(ap).dot(normal) / normal2;
    if (wb >= 0.0 && wc >= 0.0 && wb + wc <= 1.0) {
      return std::abs(ap.dot(normal)) / std::sqrt(normal2);
    }
  }
  return std::min(
    { SegmentDistance(point, a, b), SegmentDistance(point, b, c), SegmentDistance(point, c, a) });
}

void LowerToNearbyTriangles(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<std::array<int, 3>>& triangles,
                            const ParityGrid& grid,
                            const std::vector<unsigned char>& flags,
                            unsigned char bandBit,
                            double reach,
                            float* distance,
                            const BandParallelFor& parallelFor)
{
  const std::array<int, 3>& dims = grid.dimensions;
  if (!(grid.voxelSize > 0.0) || dims[0] < 1 || dims[1] < 1 || dims[2] < 1) {
    throw std::invalid_argument("wall distance: the grid needs a positive voxel size and at least "
                                "one voxel along each axis");
  }
  if (!(reach >= 0.0)) {
    throw std::invalid_argument("wall distance: the reach must not be negative");
  }
  const std::int64_t slice = static_cast<std::int64_t>(dims[0]) * dims[1];
  if (flags.size() != static_cast<std::size_t>(slice * dims[2]) || distance == nullptr) {
    throw std::invalid_argument("wall distance: flags and distances must hold one value a voxel");
  }
  const double h = grid.voxelSize;
  // Each triangle's voxels within reach, and per slice the triangles that
  // reach into it, so that a slice is written by one chunk only.
  std::vector<VoxelRange> ranges(triangles.size());
  std::vector<std::vector<int>> bySlice(static_cast<std::size_t>(dims[2]));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int index : triangles[t]) {
      if (index < 0 || static_cast<std::size_t>(index) >= points.size()) {
        throw std::invalid_argument("wall distance: a triangle's point index is out of range");
      }
    }
    const Eigen::Vector3d& a = points[triangles[t][0]];
    const Eigen::Vector3d& b = points[triangles[t][1]];
    const Eigen::Vector3d& c = points[triangles[t][2]];
    const Eigen::Vector3d low = a.cwiseMin(b).cwiseMin(c).array() - reach;
    const Eigen::Vector3d high = a.cwiseMax(b).cwiseMax(c).array() + reach;
    VoxelRange& range = ranges[t];
    bool empty = false;
    for (int axis = 0; axis < 3; ++axis) {
      const double first = std::ceil((low[axis] - grid.origin[axis]) / h);
      const double last = std::floor((high[axis] - grid.origin[axis]) / h);
      if (!(first <= last) || last < 0.0 || first > dims[axis] - 1) {
        empty = true;
        break;
      }
      range.low[axis] = static_cast<int>(std::max(first, 0.0));
      range.high[axis] = static_cast<int>(std::min(last, static_cast<double>(dims[axis] - 1)));
    }
    if (empty) {
      range = VoxelRange{};
      continue;
    }
    for (int k = range.low[2]; k <= range.high[2]; ++k) {
      bySlice[k].push_back(static_cast<int>(t));
    }
  }

  const auto lowerSlices = [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t k = begin; k < end; ++k) {
      for (int t : bySlice[k]) {
        const VoxelRange& range = ranges[t];
        const Eigen::Vector3d& a = points[triangles[t][0]];
        const Eigen::Vector3d& b = points[triangles[t][1]];
        const Eigen::Vector3d& c = points[triangles[t][2]];
        for (int j = range.low[1]; j <= range.high[1]; ++j) {
          for (int i = range.low[0]; i <= range.high[0]; ++i) {
            const std::int64_t v = i + dims[0] * static_cast<std::int64_t>(j) + slice * k;
            if (!(flags[v] & bandBit)) {
              continue;
            }
            const Eigen::Vector3d centre =
              grid.origin + h * Eigen::Vector3d(i, j, static_cast<double>(k));
            const double d = PointTriangleDistance(centre, a, b, c);
            if (d <= reach && d < distance[v]) {
              distance[v] = static_cast<float>(d);
            }
          }
        }
      }
    }
  };
  if (parallelFor) {
    parallelFor(dims[2], lowerSlices);
  } else {
    lowerSlices(0, dims[2]);
  }
}

} // namespace mrnav
