// Voxelisation of a closed lumen surface for the centerline filter.
#ifndef MRNavSurfaceVoxels_h
#define MRNavSurfaceVoxels_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;
class vtkPolyData;

namespace mrnav {

/// An image on a grid of `voxelSize` around the surface whose scalars are
/// the signed distance to the surface (positive inside) near the wall and
/// +/- two voxels elsewhere, so its zero level is the wall to sub-voxel
/// accuracy. Inside/outside comes from ray parity along the third axis
/// (vtkOBBTree), the distance from vtkImplicitPolyDataDistance, computed
/// only for voxels next to the wall. Returns null and sets `error` when the
/// grid would be too large.
vtkSmartPointer<vtkImageData> VoxeliseClosedSurface(vtkPolyData* surface,
                                                    double voxelSize,
                                                    std::string& error);

} // namespace mrnav

#endif
