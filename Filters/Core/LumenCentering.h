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
                               const std::vector<float>& image,
                               double threshold,
                               const std::vector<Eigen::Vector3d>& path,
                               const std::vector<double>& radiusGuess,
                               const LumenCenteringParameters& parameters = {});

/// Gaussian smoothing of the points and radii along the path, with a kernel of
/// `sigma` in arc length (grid units). Near the ends the window shrinks
/// symmetrically, so the end points stay and the path does not shorten.
/// Curvature is a second derivative: voxel-scale jitter of the centred
/// points would otherwise dominate it.
void SmoothAlongPath(CenteredPath& path, double sigma);

} // namespace mrnav
