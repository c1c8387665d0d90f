// Minimal paths on a voxel grid (Dijkstra on the 26-neighbourhood), used to
// find the centerline between seeds: the cost per unit length is low deep
// inside the lumen, so the cheapest path runs along the middle of the vessel.
#pragma once

#include "VoxelGrid.h"

#include <cstdint>
#include <vector>

namespace mrnav {

struct MinimalPathResult
{
  /// One voxel path per target, source first; empty when that target cannot
  /// be reached from the source through voxels of finite cost.
  std::vector<std::vector<std::int64_t>> paths;
  /// Accumulated cost to each target (infinity when unreachable).
  std::vector<double> costs;
};

/// `costPerLength` holds the cost of travelling a unit length through each
/// voxel; non-finite or negative values block the voxel. A step between two
/// voxels costs its length times the mean of their costs. The search stops
/// as soon as every target is settled.
MinimalPathResult FindMinimalPaths(const VoxelGrid& grid,
                                   const std::vector<float>& costPerLength,
                                   std::int64_t source,
                                   const std::vector<std::int64_t>& targets);

} // namespace mrnav
