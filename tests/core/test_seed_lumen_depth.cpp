// The lumen's depth at a seed: on the depth map of a tube that tapers and
// then widens, a seed on the narrow end's cap or off its axis climbs to the
// narrow part's axis (not up the ridge into the wide part); a seed far from
// the lumen finds none; the voxel size is the smallest radius over 6.
#include "SeedLumenDepth.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Eigen::Vector3d;

/// Depth (distance to the wall or the end caps, 0 outside) of a tube along
/// x from 0 to 60, radius 3 + x/20 up to x = 30 (a ridge that keeps rising)
/// and 6 beyond, axis y = z = 10.
struct WideningTube
{
  mrnav::VoxelGrid grid;
  std::vector<double> depth;

  WideningTube()
  {
    grid.dimensions = { 121, 41, 41 };
    grid.spacing = Vector3d::Constant(0.5);
    depth.assign(static_cast<std::size_t>(grid.VoxelCount()), 0.0);
    for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
      const Vector3d p = grid.Position(v);
      const double radius = p.x() < 30.0 ? 3.0 + 0.05 * p.x() : 6.0;
      const double rho = std::hypot(p.y() - 10.0, p.z() - 10.0);
      const double d = std::min({ radius - rho, p.x(), 60.0 - p.x() });
      depth[v] = std::max(d, 0.0);
    }
  }
};

TEST(SeedLumenDepth, ACapSeedReachesItsOwnVesselsAxis)
{
  const WideningTube tube;
  for (const Vector3d& seed : { Vector3d(0.0, 10.0, 10.0), Vector3d(1.0, 11.5, 9.0) }) {
    const std::int64_t medial = mrnav::MedialVoxelNearSeed(tube.grid, tube.depth, seed, 2.0);
    ASSERT_GE(medial, 0);
    const Vector3d at = tube.grid.Position(medial);
    EXPECT_NEAR(tube.depth[medial], 3.25, 0.4) << "seed " << seed.transpose();
    EXPECT_LT(at.x(), 10.0) << "the climb followed the ridge into the wide part";
    EXPECT_LT(std::hypot(at.y() - 10.0, at.z() - 10.0), 0.75);
  }
  // In the wide part, its own radius.
  const std::int64_t wide =
    mrnav::MedialVoxelNearSeed(tube.grid, tube.depth, Vector3d(60.0, 10.0, 10.0), 2.0);
  ASSERT_GE(wide, 0);
  EXPECT_NEAR(tube.depth[wide], 6.0, 0.5);
}

TEST(SeedLumenDepth, ASeedFarFromTheLumenFindsNone)
{
  const WideningTube tube;
  EXPECT_EQ(mrnav::MedialVoxelNearSeed(tube.grid, tube.depth, Vector3d(15.0, 19.0, 19.0), 2.0), -1);
  EXPECT_THROW(mrnav::MedialVoxelNearSeed(tube.grid, {}, Vector3d::Zero(), 1.0),
               std::invalid_argument);
}

TEST(SeedLumenDepth, VoxelSizeIsTheSmallestRadiusOverSix)
{
  EXPECT_DOUBLE_EQ(mrnav::SurfaceVoxelSizeForRadii({ 6.0, 4.8, 9.0 }, 0.5), 0.8);
  EXPECT_DOUBLE_EQ(mrnav::SurfaceVoxelSizeForRadii({ 0.0, -1.0, 3.0 }, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(mrnav::SurfaceVoxelSizeForRadii({}, 0.5), 0.5);
}

} // namespace
