// Paths of centerline files laid out as VMTK, SimVascular and MRNav write
// them (CenterlineNetwork.h), on a Y of known lengths: a 20 mm trunk along
// z, then two 10·√5 mm branches to (±10, 0, 40).
#include "CenterlineNetwork.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using mrnav::findCenterlinePaths;
using Points = std::vector<Eigen::Vector3d>;
using Cells = std::vector<std::vector<std::size_t>>;

const double kBranch = std::sqrt(10.0 * 10.0 + 20.0 * 20.0);

/// Points every `step` from a to b, a included, b excluded.
void AddSegment(Points& points, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int steps)
{
  for (int k = 0; k < steps; ++k) {
    points.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
}

Points Branch(double side)
{
  Points p;
  AddSegment(p, { 0, 0, 0 }, { 0, 0, 20 }, 20);
  AddSegment(p, { 0, 0, 20 }, { side * 10, 0, 40 }, 15);
  p.push_back({ side * 10, 0, 40 });
  return p;
}

TEST(CenterlineNetwork, OnePolylineIsThePathAsGiven)
{
  const Points points = Branch(1);
  Cells cells(1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    cells[0].push_back(i);
  }
  const auto found = findCenterlinePaths(points, cells, {}, {}, 1e-6);
  EXPECT_EQ(found.layout, "one polyline");
  ASSERT_EQ(found.paths.size(), 1u);
  EXPECT_NEAR(mrnav::pathLength(points, found.paths[0]), 20.0 + kBranch, 1e-9);
}

// vmtkcenterlines: one cell per target, each from the source, the trunk's
// points repeated (their own ids, the same coordinates).
TEST(CenterlineNetwork, VmtkCellsSharingTheirStartAreEachAPath)
{
  Points points;
  Cells cells;
  for (double side : { 1.0, -1.0 }) {
    std::vector<std::size_t> cell;
    for (const Eigen::Vector3d& p : Branch(side)) {
      cell.push_back(points.size());
      points.push_back(p);
    }
    cells.push_back(cell);
  }
  const auto found = findCenterlinePaths(points, cells, {}, {}, 1e-6);
  EXPECT_EQ(found.layout, "paths sharing their start");
  ASSERT_EQ(found.paths.size(), 2u);
  for (int p = 0; p < 2; ++p) {
    EXPECT_NEAR(mrnav::pathLength(points, found.paths[p]), 20.0 + kBranch, 1e-9);
    EXPECT_TRUE(points[found.paths[p].front()].isZero());
  }
  EXPECT_EQ(mrnav::pathEndingNearest(points, found, { -9, 0, 39 }), 1u);
  EXPECT_EQ(mrnav::pathEndingNearest(points, found, { 9, 0, 39 }), 0u);

  // Written target first: turned round.
  Cells reversed = cells;
  for (auto& cell : reversed) {
    std::reverse(cell.begin(), cell.end());
  }
  const auto turned = findCenterlinePaths(points, reversed, {}, {}, 1e-6);
  ASSERT_EQ(turned.paths.size(), 2u);
  EXPECT_TRUE(points[turned.paths[0].front()].isZero());
}

// SimVascular: two-point segments in no particular order, some reversed,
// ends coinciding to within rounding; the Path array (arc length from the
// inlet) says where the inlet is.
TEST(CenterlineNetwork, SimVascularSegmentTreeIsAssembledFromTheInlet)
{
  Points points;
  std::vector<double> path;
  Cells cells;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-1e-7, 1e-7);
  for (double side : { 1.0, -1.0 }) {
    const Points branch = Branch(side);
    double s = 0.0;
    for (std::size_t k = 0; k + 1 < branch.size(); ++k) {
      const std::size_t a = points.size();
      points.push_back(branch[k] + Eigen::Vector3d(jitter(random), jitter(random), 0));
      path.push_back(s);
      s += (branch[k + 1] - branch[k]).norm();
      points.push_back(branch[k + 1]);
      path.push_back(s);
      cells.push_back(k % 3 == 0 ? std::vector<std::size_t>{ a + 1, a }
                                 : std::vector<std::size_t>{ a, a + 1 });
    }
  }
  std::shuffle(cells.begin(), cells.end(), random);
  const auto found = findCenterlinePaths(points, cells, path, {}, 1e-4);
  EXPECT_EQ(found.layout, "tree of segments");
  ASSERT_EQ(found.paths.size(), 2u);
  for (const auto& p : found.paths) {
    EXPECT_NEAR(mrnav::pathLength(points, p), 20.0 + kBranch, 1e-5);
    EXPECT_LT(points[p.front()].norm(), 1e-6);
    EXPECT_NEAR(std::abs(points[p.back()].x()), 10.0, 1e-9);
  }
  EXPECT_NE(points[found.paths[0].back()].x(), points[found.paths[1].back()].x());

  // Without an arc length the widest end is the inlet.
  std::vector<double> radii(points.size(), 1.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    radii[i] = 4.0 - 0.05 * points[i].z();
  }
  const auto widest = findCenterlinePaths(points, cells, {}, radii, 1e-4);
  ASSERT_EQ(widest.paths.size(), 2u);
  EXPECT_LT(points[widest.paths[0].front()].norm(), 1e-6);
  // Not merged (tolerance 0), the jittered joints break the tree into
  // pieces of a few segments: no path reaches from the inlet to an outlet.
  const auto apart = findCenterlinePaths(points, cells, path, {}, 0.0);
  for (const auto& p : apart.paths) {
    EXPECT_LT(mrnav::pathLength(points, p), 5.0);
  }
}

TEST(CenterlineNetwork, RefusesWhatIsNoPath)
{
  const Points points = Branch(1);
  EXPECT_THROW(findCenterlinePaths(points, {}, {}, {}, 1e-6), std::invalid_argument);
  EXPECT_THROW(findCenterlinePaths(points, { { 0 } }, {}, {}, 1e-6), std::invalid_argument);
  EXPECT_THROW(findCenterlinePaths(points, { { 0, 0, 0 } }, {}, {}, 1e-6), std::invalid_argument);
  EXPECT_THROW(findCenterlinePaths(points, { { 0, 999 } }, {}, {}, 1e-6), std::invalid_argument);
  Points bad = points;
  bad[3].y() = std::nan("");
  EXPECT_THROW(findCenterlinePaths(bad, { { 0, 1, 2, 3 } }, {}, {}, 1e-6), std::invalid_argument);
  // A closed triangle of segments has no ends.
  const Points loop = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  EXPECT_THROW(findCenterlinePaths(loop, { { 0, 1 }, { 1, 2 }, { 2, 0 } }, {}, {}, 1e-6),
               std::invalid_argument);
}

} // namespace
