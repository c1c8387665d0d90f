// Gaussian smoothing whose cost does not grow with the scale: Deriche's
// fourth-order recursive filter (INRIA research report 1893, 1993), a causal
// and an anticausal recursion along each axis. A sampled kernel (VTK's
// vtkImageGaussianSmooth) costs 6 sigma + 1 taps per voxel and axis, so a
// finer image at the same physical scale costs more per voxel; this costs
// 16 multiply-adds whatever sigma is, and follows the Gaussian to 0.05 % of
// its peak (a kernel cut at 3 sigma leaves out 0.27 % of its mass). Young
// and van Vliet's third-order filter was tried first: its q(sigma) makes it
// 8-13 % too wide, and matching the variance leaves 11 % of the peak off.
// VTK has no recursive Gaussian (vtkImageGaussianSmooth samples the kernel).
#pragma once

#include "VoxelGrid.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace mrnav {

/// Smallest standard deviation (voxels) the recursive filter is used for.
constexpr double kRecursiveGaussianMinimumSigmaVoxels = 2.5;

/// Smooths `values` in place along the axes whose `sigmaVoxels` (standard
/// deviation in voxels along that index axis) is not 0. Outside the grid
/// the border value continues. Throws std::invalid_argument for a sigma that
/// is negative, not finite or below half a voxel, or values that do not fill
/// the grid.
/// `parallelFor(count, body)`, when given, calls body(begin, end) on ranges
/// covering [0, count), possibly concurrently (lines are independent).
void RecursiveGaussian(
  const VoxelGrid& grid,
  std::vector<float>& values,
  const std::array<double, 3>& sigmaVoxels,
  const std::function<void(std::int64_t, const std::function<void(std::int64_t, std::int64_t)>&)>&
    parallelFor = {});

} // namespace mrnav
