// Voxelisation of a lumen surface for the centerline filter, and the capping
// of its open ends before it.
#ifndef MRNavSurfaceVoxels_h
#define MRNavSurfaceVoxels_h

#include "BoundaryLoops.h"

#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;

namespace mrnav {

/// A lumen surface with its open ends closed.
struct CappedSurface
{
  /// The closed surface: the input itself when it had no open end.
  vtkSmartPointer<vtkPolyData> surface;
  /// The openings of the input (its boundary loops), in its coordinates.
  std::vector<BoundaryLoop> openings;
  /// How far each opening was extended before its cap, along its normal.
  std::vector<double> extension;
};

/// Closes a clipped vessel surface, as vmtkcenterlines does with
/// vtkvmtkCapPolyData, but a cap at the opening itself would be wall there:
/// the distance to the wall, and with it the radius, would fall to zero at
/// each end. So each opening is first extended along its outward normal by
/// its largest radius plus `margin` (a prism over the rim, as VMTK's flow
/// extensions do), and the extension is closed by a fan from its centre.
/// Within a radius of the opening the lumen then looks as it does just
/// inside: the vessel continues.
CappedSurface CapOpenEnds(vtkPolyData* surface, double margin);

/// Whether `point` lies in the extension in front of `opening` (beyond its
/// plane, within its rim and `extension` of it): lumen that the voxelisation
/// added and the outputs leave out.
bool InExtension(const BoundaryLoop& opening, double extension, const double point[3]);

/// An image on a grid of `voxelSize` around the surface whose scalars are
/// the signed distance to the surface (positive inside) near the wall and
/// +/- two voxels elsewhere, so its zero level is the wall to sub-voxel
/// accuracy. Inside/outside comes from the parity of the wall's crossings
/// along lines through the voxel centres (mrnav::InsideByParity), the
/// distance from the triangles within a voxel (mrnav::LowerToNearbyTriangles),
/// computed only for voxels next to the wall. Returns null and sets `error` when the
/// grid would be too large. `progress`, when given, hears the fraction done
/// (0..1) a few times along the way.
vtkSmartPointer<vtkImageData> VoxeliseClosedSurface(
  vtkPolyData* surface,
  double voxelSize,
  std::string& error,
  const std::function<void(double)>& progress = {});

} // namespace mrnav

#endif
