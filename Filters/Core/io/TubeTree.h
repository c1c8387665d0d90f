// The text of a TubeTK / ITK spatial-object vessel tree (.tre) turned into
// its tubes: points and radii in world (patient LPS) coordinates, with each
// tube's id and parent. The parsing half of vtkMRNavTubeTreeReader, free of
// VTK and of file I/O so that it can be unit-tested on its own.
//
// A .tre is "Key = value" header lines; an `ObjectType = Tube` object then
// lists `NPoints` rows after `Points =`, their columns named by `PointDim`
// ("x y z r ..." at least; without it TubeTK's own order, x y z r first).
// Object space is scaled by ElementSpacing, turned by TransformMatrix and
// moved by Offset (world = M · (spacing ∘ p) + offset), radii scaled by the
// spacing's mean; transforms of parent objects are not composed (TubeTK
// writes world transforms on each tube). Other object types (Scene,
// Group, ...) and their rows are skipped.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mrnav {

struct TubeTreeTube
{
  int id = -1;
  int parentId = -1;
  std::vector<Eigen::Vector3d> points; ///< world
  std::vector<double> radii;           ///< world units
};

/// Throws std::invalid_argument naming the line at fault: a point row with
/// too few or non-numeric values, fewer rows than NPoints, a PointDim
/// without x, y, z and r, a radius that is not positive, or no tube.
std::vector<TubeTreeTube> parseTubeTree(const std::string& text);

} // namespace mrnav
