#include "LumenSeeds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrnav {

SeedOnLumen NearestLumenVoxel(const VoxelGrid& grid,
                              const std::vector<unsigned char>& mask,
                              const Eigen::Vector3d& point,
                              double searchRadius)
{
  int first[3], last[3];
  for (int axis = 0; axis < 3; ++axis) {
    first[axis] =
      std::max(0, static_cast<int>(std::floor((point[axis] - searchRadius) / grid.spacing[axis])));
    last[axis] =
      std::min(grid.dimensions[axis] - 1,
               static_cast<int>(std::ceil((point[axis] + searchRadius) / grid.spacing[axis])));
  }
  SeedOnLumen best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int k = first[2]; k <= last[2]; ++k) {
    for (int j = first[1]; j <= last[1]; ++j) {
      for (int i = first[0]; i <= last[0]; ++i) {
        const std::int64_t v = grid.Index(i, j, k);
        if (!mask[v]) {
          continue;
        }
        const double d = (grid.Position(v) - point).norm();
        if (d < bestDistance && d <= searchRadius) {
          bestDistance = d;
          best = { v, d };
        }
      }
    }
  }
  return best;
}

} // namespace mrnav
