// Inside a closed triangle surface, voxel by voxel, by the parity of the
// surface's crossings along lines through the voxel centres. Each triangle
// is rasterised onto the lines its projection covers, so the cost grows with
// the lines each triangle covers, not with rays times the triangles near
// them (casting 190 000 rays through the SimVascular aorta with vtkOBBTree
// took 25 s; this takes a fraction of a second). VTK's own rasteriser,
// vtkPolyDataToImageStencil, is in a module Debian's ParaView 5.11 does not
// ship (ImagingStencil).
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mrnav {

struct ParityGrid
{
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< centre of voxel (0, 0, 0)
  double voxelSize = 1.0;
  std::array<int, 3> dimensions{ 0, 0, 0 };
  /// The index axis the lines run along.
  int lineAxis = 2;
};

/// 1 for voxels inside the surface, first index fastest. A line that meets
/// an edge shared by two triangles counts one crossing (the edge belongs to
/// one side by a fixed rule), one that grazes a fold counts none or two.
/// Triangles index `points`; their orientation does not matter. Throws
/// std::invalid_argument for a bad grid or an index out of range.
std::vector<unsigned char> InsideByParity(const std::vector<Eigen::Vector3d>& points,
                                          const std::vector<std::array<int, 3>>& triangles,
                                          const ParityGrid& grid);

} // namespace mrnav
