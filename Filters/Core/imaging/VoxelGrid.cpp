#include "VoxelGrid.h"

#include <algorithm>
#include <cmath>

namespace mrnav {

std::int64_t VoxelGrid::NearestVoxel(const Eigen::Vector3d& point) const
{
  int ijk[3];
  for (int axis = 0; axis < 3; ++axis) {
    ijk[axis] = std::clamp(
      static_cast<int>(std::lround(point[axis] / spacing[axis])), 0, dimensions[axis] - 1);
  }
  return Index(ijk[0], ijk[1], ijk[2]);
}

double SampleTrilinear(const VoxelGrid& grid, VoxelValues values, const Eigen::Vector3d& point)
{
  int base[3];
  double weight[3];
  for (int axis = 0; axis < 3; ++axis) {
    const double last = grid.dimensions[axis] - 1;
    const double x = std::clamp(point[axis] / grid.spacing[axis], 0.0, last);
    base[axis] = std::min(static_cast<int>(x), std::max(0, grid.dimensions[axis] - 2));
    weight[axis] = grid.dimensions[axis] > 1 ? x - base[axis] : 0.0;
  }
  double value = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1.0;
    int ijk[3];
    for (int axis = 0; axis < 3; ++axis) {
      const int bit = (corner >> axis) & 1;
      ijk[axis] = std::min(base[axis] + bit, grid.dimensions[axis] - 1);
      w *= bit ? weight[axis] : 1.0 - weight[axis];
    }
    if (w != 0.0) {
      value += w * values[grid.Index(ijk[0], ijk[1], ijk[2])];
    }
  }
  return value;
}

} // namespace mrnav
