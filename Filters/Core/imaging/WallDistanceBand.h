// Distance from voxel centres next to a surface to that surface, triangle by
// triangle: each triangle visits the voxels within reach of its bounding box
// and lowers their distance, so the cost grows with the triangles times the
// few voxels around each, with no locator. A voxel whose 6-neighbour lies on
// the other side of a closed surface is within one voxel of it (the segment
// between their centres crosses it), so a reach of one voxel finds the
// nearest triangle of every such voxel. For the SimVascular aorta this
// replaces 5 s of vtkImplicitPolyDataDistance queries (a cell locator's
// closest point per voxel) by a fraction of a second.
#pragma once

#include "SurfaceParity.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace mrnav {

/// Distance from `point` to the triangle (a, b, c), degenerate ones included.
double PointTriangleDistance(const Eigen::Vector3d& point,
                             const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c);

/// Runs body(begin, end) over [0, count) in chunks, possibly in parallel.
using BandParallelFor =
  std::function<void(std::int64_t count, const std::function<void(std::int64_t, std::int64_t)>&)>;

/// For each voxel of `grid` whose `flags` has `bandBit` set, lowers
/// distance[v] to the distance of its centre from any triangle within
/// `reach` of it (leaves it where none is). distance and flags hold a value
/// per voxel, first index fastest. The slices are shared out by
/// `parallelFor` (serial when empty); each slice is written by one chunk.
/// Throws std::invalid_argument for a bad grid, a negative reach or an index
/// out of range.
void LowerToNearbyTriangles(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<std::array<int, 3>>& triangles,
                            const ParityGrid& grid,
                            const std::vector<unsigned char>& flags,
                            unsigned char bandBit,
                            double reach,
                            float* distance,
                            const BandParallelFor& parallelFor = {});

} // namespace mrnav
