// Frangi's multi-scale vesselness for bright tubes: from the Hessian of the
// image smoothed at scale sigma, a tube has one small and two large negative
// eigenvalues. The caller smooths (VTK's Gaussian filter) and splits the
// voxels into ranges to run in parallel.
#pragma once

#include "VoxelGrid.h"

#include <cstdint>
#include <vector>

namespace mrnav {

struct FrangiParameters
{
  double alpha = 0.5; ///< sensitivity to plate-like structures (Ra)
  double beta = 0.5;  ///< sensitivity to blob-like structures (Rb)
  /// Sensitivity to second-order structure S; <= 0 picks half the largest
  /// Hessian norm of the scale, as Frangi suggests.
  double c = 0.0;
};

/// Hessian norm sqrt(sum lambda^2) of every voxel, scale-normalised by
/// sigma^2, for choosing c.
double LargestHessianNorm(const VoxelGrid& grid,
                          const std::vector<float>& smoothed,
                          double sigma,
                          std::int64_t begin,
                          std::int64_t end);

/// Writes max(out, vesselness) at one scale for the listed voxels
/// candidates[begin..end) (bright voxels: the only ones where a bright tube
/// can respond). The Hessian comes from central differences in physical
/// units (anisotropic voxels), normalised by sigma^2 so that scales compare.
void AccumulateFrangiVesselness(const VoxelGrid& grid,
                                const std::vector<float>& smoothed,
                                double sigma,
                                const FrangiParameters& parameters,
                                double c,
                                const std::vector<std::int64_t>& candidates,
                                std::int64_t begin,
                                std::int64_t end,
                                std::vector<float>& out);

} // namespace mrnav
