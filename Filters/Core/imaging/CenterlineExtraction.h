// The vessel centerline between seeds in an angiogram (or a voxelised lumen
// surface), as a pipeline of named stages:
//
//   1. MultiScaleVesselness  Frangi's tube response, on bright voxels only;
//   2. LumenThreshold        Otsu, weighted by the spread vesselness;
//   3. PlaceSeeds            the seeds on the lumen, the source's component;
//   4. WallDistanceCost      cost per length, low deep inside the lumen;
//   5. FindMinimalPaths      Dijkstra from the source to each target;
//   6. CentreVoxelPath       sub-voxel centring, radii, smoothing.
//
// Everything runs in the grid's own frame (VoxelGrid.h, mm). The smoothing,
// the distance transform and the parallel loop are passed in, so that the
// VTK filter uses VTK's filters and vtkSMPTools while the core stays VTK-free
// and its tests can pass plain implementations.
#pragma once

#include "LumenCentering.h"
#include "LumenExtremities.h"
#include "Vesselness.h"
#include "VoxelGrid.h"

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrnav {

/// The volume operations the pipeline needs from its caller, on the grid
/// they are given (the whole image, or the region the pipeline works in).
struct VolumeOperations
{
  /// Gaussian smoothing with standard deviation `sigma` (grid units, the
  /// same along every axis), the kernel cut at 3 sigma.
  std::function<std::vector<float>(const VoxelGrid& grid, VoxelValues values, double sigma)>
    gaussianSmooth;
  /// Euclidean distance (grid units) from each voxel with mask != 0 to the
  /// nearest voxel centre outside the mask; 0 outside.
  std::function<std::vector<double>(const VoxelGrid& grid, const std::vector<unsigned char>& mask)>
    distanceToOutside;
  /// Calls body(begin, end) on ranges that cover [0, count) once, possibly
  /// concurrently. Empty: one call on the whole range.
  std::function<void(std::int64_t count,
                     const std::function<void(std::int64_t begin, std::int64_t end)>& body)>
    parallelFor;

  void ForRanges(std::int64_t count,
                 const std::function<void(std::int64_t, std::int64_t)>& body) const
  {
    if (parallelFor) {
      parallelFor(count, body);
    } else if (count > 0) {
      body(0, count);
    }
  }
};

/// An index box of a grid, first and last voxel inclusive.
struct VoxelBox
{
  std::array<int, 3> first{ 0, 0, 0 };
  std::array<int, 3> last{ -1, -1, -1 };

  static VoxelBox Whole(const VoxelGrid& grid)
  {
    return { { 0, 0, 0 },
             { grid.dimensions[0] - 1, grid.dimensions[1] - 1, grid.dimensions[2] - 1 } };
  }
  bool operator==(const VoxelBox& other) const
  {
    return first == other.first && last == other.last;
  }
  std::int64_t VoxelCount() const
  {
    return static_cast<std::int64_t>(last[0] - first[0] + 1) * (last[1] - first[1] + 1) *
           (last[2] - first[2] + 1);
  }
  /// The box's own grid (same spacing, voxel `first` at its origin).
  VoxelGrid Grid(const VoxelGrid& of) const;
  /// The box's voxels of a field on the whole grid.
  template<typename Field>
  std::vector<typename Field::value_type> Crop(const VoxelGrid& of, const Field& field) const
  {
    std::vector<typename Field::value_type> out;
    out.reserve(static_cast<std::size_t>(VoxelCount()));
    for (int k = first[2]; k <= last[2]; ++k) {
      for (int j = first[1]; j <= last[1]; ++j) {
        const auto row = field.begin() + of.Index(first[0], j, k);
        out.insert(out.end(), row, row + (last[0] - first[0] + 1));
      }
    }
    return out;
  }
  /// The point of the box's grid frame in the whole grid's frame.
  Eigen::Vector3d ToWhole(const VoxelGrid& of, const Eigen::Vector3d& point) const
  {
    return point + Eigen::Vector3d(first[0], first[1], first[2]).cwiseProduct(of.spacing);
  }
};

/// The smallest box holding every voxel with mask != 0 (none: last < first).
VoxelBox BoundingBox(const VoxelGrid& grid, const std::vector<unsigned char>& mask);

/// The box grown by `margin` (grid units, per axis) on every side, kept in
/// the grid.
VoxelBox Grown(const VoxelBox& box, const VoxelGrid& grid, const Eigen::Vector3d& margin);

struct CenterlineOptions
{
  /// The values are a signed distance to a lumen surface, positive inside
  /// (a voxelised surface): no vesselness, the lumen is values >= 0.
  bool surfaceDistanceInput = false;
  bool useVesselness = true;
  /// Vesselness scales (grid units), geometric from minimum to maximum.
  double minimumScale = 1.0;
  double maximumScale = 3.0;
  int numberOfScales = 3;
  FrangiParameters frangi;
  /// Frangi's c is half the largest Hessian norm of a scale; it is taken over
  /// every n-th candidate voxel (the largest response is a whole vessel's, so
  /// a sparse sample finds it at a seventh of the cost).
  int contrastSampleStride = 7;
  bool manualThreshold = false;
  double threshold = 0.0;
  /// The cost per length is 1 / (costFloor + depth^2), depth = the distance
  /// to the wall over the deepest distance: a path costs up to 1/costFloor
  /// times more per length at the wall than on the deepest line.
  double costFloor = 1e-2;
  /// How far to look for the nearest lumen when saying why a seed is off it.
  double reportSearchRadius = 50.0;
  /// How a grid-frame point is named in an error (the caller's patient
  /// coordinates); empty: grid-frame mm.
  std::function<std::string(const Eigen::Vector3d&)> describePoint;
  /// SmoothAlongPath's sigma (grid units) and radius fraction.
  double smoothingLength = 0.75;
  double smoothingRadiusFraction = 0.75;
  LumenCenteringParameters centering;
  /// Run the expensive stages only in the box around the seeds' vessel
  /// (RegionAroundSeeds) rather than over the whole image.
  bool restrictToVessel = true;
  /// Also trace a path to every end of the source's lumen
  /// (FindLumenExtremities), after any targets': the whole vascular bed
  /// reachable from it, for the vessel network; the seeds may then be the
  /// source alone. The region is then the box of the source's whole lumen
  /// at the first look's level, or the whole image where the lumen at the
  /// final level runs on beyond that box.
  bool findEnds = false;
  LumenExtremityOptions ends;
};

/// A seed in the grid frame, how far from it a lumen voxel may be, and how
/// to name it in an error ("the source (1, 2, 3) mm").
struct CenterlineSeed
{
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double tolerance = 3.0;
  std::string description;
  /// Points the user may have meant (the same numbers in the other frame, or
  /// in another unit), grid frame: when the seed is off the lumen and one of
  /// these is on it, the error says so with its `meaning`, e.g. "the same
  /// coordinates read as RAS (x and y negated)".
  struct Alternative
  {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    std::string meaning;
  };
  std::vector<Alternative> alternatives;
};

/// A seed that cannot be placed or joined to the source; the message says
/// why in the user's terms.
class CenterlineError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Stage 0: the box the other stages work in. The lumen at the plain Otsu
/// level (a cheap first look), the component of the source, the shortest
/// path through it to each target; the box holds these paths, the whole
/// chord of the lumen through each of their voxels along each axis (the
/// vessel around a path that hugs a wall at a bend), and the reach of the
/// largest smoothing scale. Falls back to the whole grid when a seed is not
/// on that first lumen, so that the full stages say what is wrong. With
/// findEnds (every end of the source's lumen wanted), the box holds that
/// first lumen's whole component of the source instead, with the same
/// reach.
VoxelBox RegionAroundSeeds(const VoxelGrid& grid,
                           VoxelValues values,
                           const std::vector<CenterlineSeed>& seeds,
                           const CenterlineOptions& options);

/// Stage 1: the largest Frangi vesselness over the scales, for voxels at or
/// above the plain Otsu level (the only ones that can be a bright tube's
/// centre); 0 elsewhere. `progress` gets the fraction of scales done.
std::vector<float> MultiScaleVesselness(const VoxelGrid& grid,
                                        VoxelValues values,
                                        const CenterlineOptions& options,
                                        const VolumeOperations& operations,
                                        const std::function<void(double)>& progress = {});

/// Stage 2: the lumen level. A surface's signed distance: 0. Manual: the option's. Else
/// Otsu weighted by the vesselness spread over the largest scale (the lumen
/// and the tissue right around it), or unweighted without vesselness.
double LumenThreshold(const VoxelGrid& grid,
                      VoxelValues values,
                      const std::vector<float>& vesselness,
                      const CenterlineOptions& options,
                      const VolumeOperations& operations);

/// 1 where values >= threshold.
std::vector<unsigned char> LumenMask(VoxelValues values, double threshold);

struct PlacedSeeds
{
  std::int64_t source = -1;
  std::vector<std::int64_t> targets;
  /// The lumen voxels face-connected to the source.
  std::vector<unsigned char> component;
};

/// Stage 3: seeds[0] is the source, the rest targets. Throws CenterlineError
/// naming the seed when it is not on the lumen (with the distance to the
/// nearest lumen, where it is, and which of the seed's alternatives lie in
/// the lumen) or not connected to the source.
PlacedSeeds PlaceSeeds(const VoxelGrid& grid,
                       const std::vector<unsigned char>& lumen,
                       const std::vector<CenterlineSeed>& seeds,
                       double threshold,
                       const CenterlineOptions& options);

struct WallCost
{
  /// Distance to the wall (grid units) in the component, 0 outside.
  std::vector<double> wallDistance;
  /// Cost per length: 1 / (costFloor + depth^2) in the component, infinite
  /// (blocked) outside.
  std::vector<float> costPerLength;
};

/// Stage 4.
WallCost WallDistanceCost(const VoxelGrid& grid,
                          const std::vector<unsigned char>& component,
                          const CenterlineOptions& options,
                          const VolumeOperations& operations);

/// Stage 6: a minimal path's voxels centred in the lumen (LumenCentering.h),
/// each radius the circle fitted there; where no circle fits (end caps, a
/// seed at the wall) the nearest fitted radius along the path, which is a
/// better estimate than the voxel's distance to the wall; then smoothed
/// along the path.
CenteredPath CentreVoxelPath(const VoxelGrid& grid,
                             VoxelValues values,
                             double threshold,
                             const std::vector<std::int64_t>& voxels,
                             const std::vector<double>& wallDistance,
                             const CenterlineOptions& options);

/// The nearest fitted radius along the path for each point with none.
void FillUnfittedRadii(CenteredPath& path);

struct CenterlineTimings
{
  double region_ms = 0.0;
  double vesselness_ms = 0.0;
  double threshold_ms = 0.0;
  double distance_ms = 0.0;
  double minimalPath_ms = 0.0;
  double centering_ms = 0.0;
};

struct CenterlineExtraction
{
  double threshold = 0.0;
  /// The box the stages after RegionAroundSeeds worked in.
  VoxelBox region;
  /// The lumen component of the source at the final level (the vascular
  /// bed), over the whole grid whatever the region.
  std::vector<unsigned char> component;
  /// One centred path per target, from the source, in the whole grid's
  /// frame: the seeds' targets first, then the lumen's ends (findEnds).
  std::vector<CenteredPath> paths;
  /// findEnds: how many ends were found, and whether the search stopped at
  /// its maximum.
  int foundEnds = 0;
  bool endsTruncated = false;
  int endsBehind = 0; ///< dropped behind the source (LumenExtremityOptions::aheadOnly)
  /// Of the ends found, those that close a loop: their paths go on to the
  /// way they meet (LumenExtremities::closures).
  int loopsClosed = 0;
  CenterlineTimings timings;
};

/// The whole pipeline. `progress(stage, fraction)` names each stage as it
/// starts and gives the fraction of the pipeline done. Throws
/// CenterlineError for seeds that cannot be joined, std::invalid_argument
/// for inconsistent inputs (sizes, options).
CenterlineExtraction ExtractCenterlines(
  const VoxelGrid& grid,
  VoxelValues values,
  const std::vector<CenterlineSeed>& seeds,
  const CenterlineOptions& options,
  const VolumeOperations& operations,
  const std::function<void(const char* stage, double fraction)>& progress = {});

} // namespace mrnav
