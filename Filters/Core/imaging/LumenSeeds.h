// Placing the user's seeds (injection site, targets) on the lumen mask.
#pragma once

#include "VoxelGrid.h"

#include <cstdint>
#include <vector>

namespace mrnav {

struct SeedOnLumen
{
  /// Nearest lumen voxel, or -1 when there is none within the search radius.
  std::int64_t voxel = -1;
  /// Distance from the seed to that voxel's centre (grid units).
  double distance = 0.0;
};

/// Nearest voxel with mask != 0 within `searchRadius` of `point` (grid frame).
SeedOnLumen NearestLumenVoxel(const VoxelGrid& grid,
                              const std::vector<unsigned char>& mask,
                              const Eigen::Vector3d& point,
                              double searchRadius);

} // namespace mrnav
