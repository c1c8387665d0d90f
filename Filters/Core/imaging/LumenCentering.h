// Sub-voxel centering of a path in a bright lumen: in the plane normal to the
// path, rays find the wall (where the intensity falls below the threshold,
// located by linear interpolation between samples) and a least-squares circle
// through the wall points gives the centre and the radius. A minimal path
// through voxels is only centred to within a voxel; this refines it.
#pragma once

#include "VoxelGrid.h"

#include <vector>

namespace mrnav {

struct LumenCenteringParameters
{
  int rays = 24;
  int iterations = 3;
  /// Rays stop at this multiple of the current radius estimate.
  double maxRadiusFactor = 3.0;
  /// Wall points farther than this fraction of the radius from the circle
  /// are dropped and the circle refitted (side branches, neighbours).
  double outlierFraction = 0.35;
  /// Weight of each neighbour in the smoothing along the path after each
  /// pass, in [0, 0.5).
  double smoothing = 0.25;
};

struct CenteredPath
{
  std::vector<Eigen::Vector3d> points;
  /// Radius of the circle fitted to the wall points (an equivalent lumen
  /// radius; for a circular lumen the inscribed-sphere radius).
  std::vector<double> radius;
  /// Whether enough rays found the wall at each point; elsewhere the input
  /// point and radius guess are kept.
  std::vector<bool> fitted;
};

/// `image` lives on `grid` (grid frame coordinates); `radiusGuess` gives one
/// starting radius per point (e.g. from the distance map).
CenteredPath CenterPathInLumen(const VoxelGrid& grid,
                               VoxelValues image,
                               double threshold,
                               const std::vector<Eigen::Vector3d>& path,
                               const std::vector<double>& radiusGuess,
                               const LumenCenteringParameters& parameters = {});

/// Gaussian smoothing of the points and radii along the path, in arc length
/// (grid units). The points' kernel is max(sigma, radiusFraction · radius):
/// a centre line is only defined to a fraction of the lumen radius (the wall
/// is irregular, slices are thick), and curvature, a second derivative, would
/// otherwise be dominated by that jitter — in a 16 mm aorta by a factor of
/// ten. The radii keep the kernel `sigma`, so a narrowing is not averaged
/// away, and each radius is then reduced by how far its point moved: a
/// sphere inscribed at the old centre with radius r holds one of radius
/// r − |shift| at the new one, so the smoothing never widens the corridor.
/// The points are reflected through the end points, so these stay put and
/// their neighbours are smoothed with the whole window; the radii's window
/// shrinks symmetrically there instead.
void SmoothAlongPath(CenteredPath& path, double sigma, double radiusFraction = 0.0);

} // namespace mrnav
