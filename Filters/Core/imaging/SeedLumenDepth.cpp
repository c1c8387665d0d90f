#include "SeedLumenDepth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrnav {

std::int64_t MedialVoxelNearSeed(const VoxelGrid& grid,
                                 const std::vector<double>& depth,
                                 const Eigen::Vector3d& seed,
                                 double searchRadius)
{
  if (static_cast<std::int64_t>(depth.size()) != grid.VoxelCount() || depth.empty() ||
      !(searchRadius >= 0.0)) {
    throw std::invalid_argument("lumen depth: one depth a voxel and a search radius >= 0 needed");
  }
  // The nearest inside voxel within the search radius.
  std::array<int, 3> low, high;
  for (int axis = 0; axis < 3; ++axis) {
    const double s = grid.spacing[axis];
    low[axis] = std::max(0, static_cast<int>(std::floor((seed[axis] - searchRadius) / s)));
    high[axis] = std::min(grid.dimensions[axis] - 1,
                          static_cast<int>(std::ceil((seed[axis] + searchRadius) / s)));
  }
  std::int64_t best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = low[2]; k <= high[2]; ++k) {
    for (int j = low[1]; j <= high[1]; ++j) {
      for (int i = low[0]; i <= high[0]; ++i) {
        const std::int64_t v = grid.Index(i, j, k);
        const double d = (grid.Position(v) - seed).norm();
        if (depth[v] > 0.0 && d <= searchRadius && d < nearest) {
          nearest = d;
          best = v;
        }
      }
    }
  }
  if (best < 0) {
    return -1;
  }
  // Uphill, each step to the deepest neighbour allowed; depths only grow,
  // so the climb ends.
  for (;;) {
    const auto ijk = grid.Ijk(best);
    std::int64_t next = best;
    for (int dk = -1; dk <= 1; ++dk) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int i = ijk[0] + di, j = ijk[1] + dj, k = ijk[2] + dk;
          if (!grid.Contains(i, j, k)) {
            continue;
          }
          const std::int64_t n = grid.Index(i, j, k);
          const double reach = 1.5 * depth[n] + grid.spacing.maxCoeff();
          if (depth[n] > depth[next] && (grid.Position(n) - seed).norm() <= reach) {
            next = n;
          }
        }
      }
    }
    if (next == best) {
      return best;
    }
    best = next;
  }
}

double SurfaceVoxelSizeForRadii(const std::vector<double>& radii, double fallback)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (double radius : radii) {
    if (radius > 0.0) {
      smallest = std::min(smallest, radius);
    }
  }
  return std::isfinite(smallest) ? smallest / kSurfaceVoxelsPerRadius : fallback;
}

} // namespace mrnav
