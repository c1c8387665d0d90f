// The ends of a connected lumen as seen from a source voxel: where its
// branches stop (the network's outlets), found without seeds, so that the
// whole vascular bed reachable from an injection site can be traced
// (route planning).
//
// TEASAR's way (Sato et al. 2000): the farthest voxel from the source along
// the lumen is an end; the tube of a few lumen radii around its way back to
// the source is claimed; the farthest unclaimed voxel is the next end, its
// way back stopping where it meets a claimed tube; and so on until every
// voxel is claimed. A way that leaves the claimed tubes by less than
// `spurFactor` times the lumen radius where it leaves them, or less than
// `minimumLength`, is a bump of the wall, not a branch, and one nowhere a
// voxel deep is noise: either is claimed and no end. Lengths are the grid's
// unit (mm).
//
// A loop of the lumen (the circle of Willis, a collateral) is traced as two
// ways that meet: the farthest voxel of the loop is one way's end, and the
// farthest unclaimed voxel on the loop's other side lies against that way's
// tube, where the lumen is still as deep as the vessel it meets (a vessel
// that ends narrows to nothing first). Such an end closes the loop: it is
// joined to the nearest voxel of the way it meets (that way's own end where
// it is within the tube), so that the traced paths form the loop instead
// of two dead ends.
#pragma once

#include "VoxelGrid.h"

#include <cstdint>
#include <vector>

namespace mrnav {

struct LumenExtremityOptions
{
  double tubeFactor = 2.0;    ///< a claimed tube's radius over the lumen's there
  double spurFactor = 3.0;    ///< a branch must leave the tubes by this many radii
  double minimumLength = 5.0; ///< and by at least this (grid units)
  /// and be this deep somewhere beyond the tubes, in voxels of the smallest
  /// spacing: a thread of voxels at the threshold is noise, not a vessel.
  double minimumDepthVoxels = 1.0;
  int maximumEnds = 200; ///< the search stops there (said by the caller)
  /// Keep only the ends whose way leaves the source on the side of the
  /// farthest end's: a seed inside a vessel has the vessel's stub behind it
  /// (upstream of an injection site), whose ends are not the bed it feeds.
  bool aheadOnly = true;
  /// Join the ends that close a loop to the way they meet (loops), instead
  /// of leaving them as dead ends.
  bool closeLoops = true;
};

struct LumenExtremities
{
  /// The ends, farthest from the source first.
  std::vector<std::int64_t> ends;
  /// Each end's distance from the source along the lumen (grid units).
  std::vector<double> lengths;
  /// Per end: -1 for an end of the lumen; else the end closes a loop, and
  /// this is the voxel of the way it meets that it joins (26-connected to
  /// it through the lumen by a straight run of voxels, closureRuns).
  std::vector<std::int64_t> closures;
  /// Per end: the voxels from the end to its closure, both excluded (empty
  /// for an end of the lumen).
  std::vector<std::vector<std::int64_t>> closureRuns;
  bool truncated = false; ///< maximumEnds was reached
  int behind = 0;         ///< ends dropped behind the source (aheadOnly)
};

/// The voxels of the straight run from voxel `from` to voxel `to`, both
/// excluded, consecutive ones 26-neighbours: false (and `run` empty) when
/// one is not in `component`.
bool StraightLumenRun(const VoxelGrid& grid,
                      const std::vector<unsigned char>& component,
                      std::int64_t from,
                      std::int64_t to,
                      std::vector<std::int64_t>& run);

/// The ends of `component` (1: lumen, 26-connected to `source`) from
/// `source`; `wallDistance` is each voxel's distance to the wall (grid
/// units, the WallCost of CenterlineExtraction.h). Throws
/// std::invalid_argument for arrays not the grid's size or a source off
/// the component.
LumenExtremities FindLumenExtremities(const VoxelGrid& grid,
                                      const std::vector<unsigned char>& component,
                                      const std::vector<double>& wallDistance,
                                      std::int64_t source,
                                      const LumenExtremityOptions& options = {});

} // namespace mrnav
