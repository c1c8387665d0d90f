// How deep the lumen is where a seed was put: the voxel size for voxelising
// a lumen surface comes from it (a fixed size over the whole box either
// wastes voxels on a wide vessel or resolves a narrow one badly).
#pragma once

#include "VoxelGrid.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace mrnav {

/// Voxels per lumen radius of a surface's voxelisation: 6 keeps the
/// SimVascular aorta's centerlines within 0.09 mm (mean) of those at
/// 12 voxels per radius, away from its bifurcation.
constexpr double kSurfaceVoxelsPerRadius = 6.0;

/// The medial voxel of the lumen at a seed, on a map of each voxel's depth
/// (distance to the nearest voxel outside, 0 outside) on `grid`: from the
/// inside voxel nearest the seed (grid frame) within `searchRadius`, the
/// climb to ever deeper 26-neighbours that stay within 1.5 depths plus a
/// voxel of the seed. So a seed on an end cap or off the axis reaches the
/// middle of its vessel, and the climb does not follow the ridge up the
/// vessel tree into a wider vessel. -1 when no voxel within the search
/// radius is inside.
std::int64_t MedialVoxelNearSeed(const VoxelGrid& grid,
                                 const std::vector<double>& depth,
                                 const Eigen::Vector3d& seed,
                                 double searchRadius);

/// The voxel size for lumen radii measured at the seeds: the smallest over
/// kSurfaceVoxelsPerRadius, or `fallback` when there is none (non-positive
/// radii are ignored).
double SurfaceVoxelSizeForRadii(const std::vector<double>& radii, double fallback);

} // namespace mrnav
