// The ends of a lumen found from a source (imaging/LumenExtremities.h), on
// masks of cylinders drawn here: a Y's two tips, a short stub pruned as a
// bump of the wall and a longer side branch kept, on isotropic and on
// anisotropic voxels.
#include "LumenExtremities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace mrnav;

namespace {

struct Tube
{
  Eigen::Vector3d a, b;
  double radius;
};

double distanceToSegment(const Eigen::Vector3d& p, const Tube& t)
{
  const Eigen::Vector3d ab = t.b - t.a;
  const double s = std::clamp((p - t.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (t.a + s * ab)).norm();
}

// The mask of the union of capsules, and each voxel's distance to the wall
// (its deepest capsule's radius less the distance to its axis).
struct Phantom
{
  VoxelGrid grid;
  std::vector<unsigned char> mask;
  std::vector<double> wall;

  Phantom(std::array<int, 3> dimensions, Eigen::Vector3d spacing, const std::vector<Tube>& tubes)
  {
    grid.dimensions = dimensions;
    grid.spacing = spacing;
    mask.assign(static_cast<std::size_t>(grid.VoxelCount()), 0);
    wall.assign(mask.size(), 0.0);
    for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
      const Eigen::Vector3d p = grid.Position(v);
      for (const Tube& t : tubes) {
        const double depth = t.radius - distanceToSegment(p, t);
        if (depth >= 0.0) {
          mask[static_cast<std::size_t>(v)] = 1;
          wall[static_cast<std::size_t>(v)] = std::max(wall[static_cast<std::size_t>(v)], depth);
        }
      }
    }
  }
};

} // namespace

TEST(LumenExtremities, AYsTwoTipsAreItsEnds)
{
  for (const Eigen::Vector3d spacing :
       { Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0.8, 0.8, 1.5) }) {
    const Eigen::Vector3d fork(30, 30, 40), left(10, 30, 75), right(52, 30, 70);
    const Phantom phantom(
      { static_cast<int>(64 / spacing.x()),
        static_cast<int>(64 / spacing.y()),
        static_cast<int>(90 / spacing.z()) },
      spacing,
      { { Eigen::Vector3d(30, 30, 3), fork, 5.0 }, { fork, left, 3.5 }, { fork, right, 3.0 } });
    const std::int64_t source = phantom.grid.NearestVoxel(Eigen::Vector3d(30, 30, 4));
    const LumenExtremities found =
      FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source);
    ASSERT_EQ(found.ends.size(), 2u) << spacing.transpose();
    // Each tip within its lumen radius (the tip of a capsule is its cap).
    bool nearLeft = false, nearRight = false;
    for (std::int64_t end : found.ends) {
      const Eigen::Vector3d p = phantom.grid.Position(end);
      nearLeft = nearLeft || (p - left).norm() < 3.5 + 1.5;
      nearRight = nearRight || (p - right).norm() < 3.0 + 1.5;
    }
    EXPECT_TRUE(nearLeft && nearRight) << spacing.transpose();
    EXPECT_FALSE(found.truncated);
    EXPECT_GE(found.lengths[0], found.lengths[1]);
  }
}

TEST(LumenExtremities, AStubShorterThanThreeRadiiIsABumpAndALongerOneABranch)
{
  // A straight trunk of radius 4 with two side branches of radius 2: one
  // leaving the trunk's wall by 6 mm (1.5 trunk radii: a bump), one by 30.
  const Phantom phantom({ 70, 40, 100 },
                        Eigen::Vector3d(1, 1, 1),
                        { { Eigen::Vector3d(20, 20, 3), Eigen::Vector3d(20, 20, 96), 4.0 },
                          { Eigen::Vector3d(20, 20, 30), Eigen::Vector3d(30, 20, 30), 2.0 },
                          { Eigen::Vector3d(20, 20, 60), Eigen::Vector3d(54, 20, 60), 2.0 } });
  const std::int64_t source = phantom.grid.NearestVoxel(Eigen::Vector3d(20, 20, 4));
  const LumenExtremities found =
    FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source);
  ASSERT_EQ(found.ends.size(), 2u);
  const Eigen::Vector3d first = phantom.grid.Position(found.ends[0]);
  const Eigen::Vector3d second = phantom.grid.Position(found.ends[1]);
  EXPECT_LT((first - Eigen::Vector3d(20, 20, 99)).norm(), 5.0) << first.transpose();
  EXPECT_LT((second - Eigen::Vector3d(56, 20, 60)).norm(), 3.0) << second.transpose();
  // With a spur factor of 1 the 6 mm stub (beyond a tube of two radii,
  // 8 mm, it leaves by about 0) stays pruned by the minimum length; with no
  // minimum and no spur factor it is an end too.
  LumenExtremityOptions loose;
  loose.spurFactor = 0.0;
  loose.minimumLength = 0.0;
  loose.tubeFactor = 1.0;
  const LumenExtremities all =
    FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source, loose);
  EXPECT_GE(all.ends.size(), 3u);
  LumenExtremityOptions one = loose;
  one.maximumEnds = 1;
  const LumenExtremities first_only =
    FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source, one);
  EXPECT_EQ(first_only.ends.size(), 1u);
  EXPECT_TRUE(first_only.truncated);
}

TEST(LumenExtremities, BadInputIsRefused)
{
  const Phantom phantom({ 10, 10, 10 },
                        Eigen::Vector3d(1, 1, 1),
                        { { Eigen::Vector3d(5, 5, 1), Eigen::Vector3d(5, 5, 8), 2.0 } });
  EXPECT_THROW(FindLumenExtremities(phantom.grid, phantom.mask, {}, 0), std::invalid_argument);
  EXPECT_THROW(FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, 0),
               std::invalid_argument); // a corner, off the lumen
}

namespace {

// A ring of capsules (radius `r`, centre `centre`, in the x-z plane) from
// its bottom to its top, with a trunk into its bottom and one out of its
// top: the lumen of a loop between an inlet and an outlet.
std::vector<Tube> RingWithTrunks(const Eigen::Vector3d& centre, double ring, double r)
{
  std::vector<Tube> tubes;
  const int sides = 32;
  const auto on = [&](int n) {
    const double a = 2.0 * 3.14159265358979 * n / sides;
    return Eigen::Vector3d(centre + ring * Eigen::Vector3d(std::sin(a), 0.0, -std::cos(a)));
  };
  for (int n = 0; n < sides; ++n)
    tubes.push_back({ on(n), on(n + 1), r });
  tubes.push_back({ centre - Eigen::Vector3d(0, 0, ring + 20), on(0), r });
  tubes.push_back({ on(sides / 2), centre + Eigen::Vector3d(0, 0, ring + 20), r });
  return tubes;
}

} // namespace

TEST(LumenExtremities, ALoopsTwoWaysMeetAndAreJoined)
{
  // The farthest voxel is the outlet's tip; the loop's other side is the
  // second way, whose end lies against the first way's tube by the outlet
  // and closes the loop there: joined to the first way, not an end.
  const Eigen::Vector3d centre(25, 8, 45);
  const Phantom phantom(
    { 100, 32, 180 }, Eigen::Vector3d(0.5, 0.5, 0.5), RingWithTrunks(centre, 15.0, 2.5));
  const std::int64_t source = phantom.grid.NearestVoxel(centre - Eigen::Vector3d(0, 0, 34));
  const LumenExtremities found =
    FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source);
  ASSERT_EQ(found.ends.size(), 2u);
  ASSERT_EQ(found.closures.size(), 2u);
  const Eigen::Vector3d outlet = centre + Eigen::Vector3d(0, 0, 35);
  EXPECT_LT((phantom.grid.Position(found.ends[0]) - outlet).norm(), 3.5);
  EXPECT_EQ(found.closures[0], -1); // the outlet's tip is an end of the lumen
  ASSERT_GE(found.closures[1], 0);
  // The loop's second way ends by the top of the ring, and joins the first
  // way there, through the lumen.
  const Eigen::Vector3d top = centre + Eigen::Vector3d(0, 0, 15);
  EXPECT_LT((phantom.grid.Position(found.ends[1]) - top).norm(), 8.0);
  EXPECT_LT((phantom.grid.Position(found.closures[1]) - top).norm(), 8.0);
  for (const std::int64_t w : found.closureRuns[1])
    EXPECT_TRUE(phantom.mask[static_cast<std::size_t>(w)]);

  // Without closing, the loop's second way is a dead end.
  LumenExtremityOptions open;
  open.closeLoops = false;
  const LumenExtremities dead =
    FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source, open);
  ASSERT_EQ(dead.ends.size(), 2u);
  EXPECT_EQ(dead.closures[1], -1);
}

TEST(LumenExtremities, TheTipsOfATreeCloseNoLoop)
{
  // A Y's tips narrow to nothing against no other tube: no closure.
  const Eigen::Vector3d fork(30, 30, 40), left(10, 30, 75), right(52, 30, 70);
  const Phantom phantom(
    { 64, 64, 90 },
    Eigen::Vector3d(1, 1, 1),
    { { Eigen::Vector3d(30, 30, 3), fork, 5.0 }, { fork, left, 3.5 }, { fork, right, 3.0 } });
  const LumenExtremities found =
    FindLumenExtremities(phantom.grid,
                         phantom.mask,
                         phantom.wall,
                         phantom.grid.NearestVoxel(Eigen::Vector3d(30, 30, 4)));
  ASSERT_EQ(found.ends.size(), 2u);
  EXPECT_EQ(found.closures, (std::vector<std::int64_t>{ -1, -1 }));
}

TEST(LumenExtremities, TheStubBehindASeedInsideAVesselIsLeftOut)
{
  // A seed 37 mm up a 100 mm trunk: the vessel's far end is ahead; the
  // 34 mm of vessel behind the seed (upstream of an injection site) is
  // dropped and counted, unless asked for.
  const Phantom phantom({ 40, 40, 100 },
                        Eigen::Vector3d(1, 1, 1),
                        { { Eigen::Vector3d(20, 20, 3), Eigen::Vector3d(20, 20, 96), 4.0 } });
  const std::int64_t source = phantom.grid.NearestVoxel(Eigen::Vector3d(20, 20, 37));
  const LumenExtremities ahead =
    FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source);
  ASSERT_EQ(ahead.ends.size(), 1u);
  EXPECT_EQ(ahead.behind, 1);
  EXPECT_GT(phantom.grid.Position(ahead.ends[0]).z(), 90.0);
  LumenExtremityOptions both;
  both.aheadOnly = false;
  const LumenExtremities all =
    FindLumenExtremities(phantom.grid, phantom.mask, phantom.wall, source, both);
  ASSERT_EQ(all.ends.size(), 2u);
  EXPECT_EQ(all.behind, 0);
  EXPECT_LT(phantom.grid.Position(all.ends[1]).z(), 10.0);
}
