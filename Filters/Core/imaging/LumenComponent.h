// The connected lumen region holding a seed. VTK's vtkImageConnectivityFilter
// would do this, but Debian's ParaView 5.11 does not ship its module
// (ImagingMorphological), so the core does the flood fill.
#pragma once

#include "VoxelGrid.h"

#include <cstdint>
#include <vector>

namespace mrnav {

/// 1 for every mask voxel connected to `seed` through face neighbours (6-
/// connectivity: vessels that only touch at an edge or corner stay apart),
/// 0 elsewhere. Empty seed (mask 0) gives an all-zero result.
std::vector<unsigned char> ConnectedComponent(const VoxelGrid& grid,
                                              const std::vector<unsigned char>& mask,
                                              std::int64_t seed);

} // namespace mrnav
