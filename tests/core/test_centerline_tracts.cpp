// Whole centerlines from the tracts of VMTK's branch extraction
// (geometry/CenterlineTracts.h): tracts in any order, each repeating its
// joint point, laid end to end by CenterlineIds and TractIds.
#include "CenterlineNetwork.h"
#include "CenterlineTracts.h"
#include "VesselNetworkBuilder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace mrnav;
using Eigen::Vector3d;

namespace {

/// Tract polylines, each with its own copy of its points, and their ids.
struct Tracts
{
  std::vector<Vector3d> points;
  std::vector<std::vector<std::size_t>> cells;
  std::vector<double> centerlineIds, tractIds;

  /// A tract of `n` segments from a to b; `repeatStart` false leaves out
  /// its first point (a file that does not repeat the joint).
  void add(int centerline,
           int tract,
           const Vector3d& a,
           const Vector3d& b,
           int n,
           bool repeatStart = true)
  {
    std::vector<std::size_t> cell;
    for (int i = repeatStart ? 0 : 1; i <= n; ++i) {
      cell.push_back(points.size());
      points.push_back(a + (b - a) * (static_cast<double>(i) / n));
    }
    cells.push_back(cell);
    centerlineIds.push_back(centerline);
    tractIds.push_back(tract);
  }
  /// The cells (and their ids) in the order `order` names them.
  void reorder(const std::vector<std::size_t>& order)
  {
    Tracts shuffled;
    shuffled.points = points;
    for (const std::size_t k : order) {
      shuffled.cells.push_back(cells[k]);
      shuffled.centerlineIds.push_back(centerlineIds[k]);
      shuffled.tractIds.push_back(tractIds[k]);
    }
    *this = shuffled;
  }
  std::vector<std::vector<std::size_t>> assemble(double samePoint = 1e-9) const
  {
    return centerlinesFromTracts(points, cells, centerlineIds, tractIds, samePoint);
  }
};

const Vector3d kSource(0, 0, 0), kSplitStart(0, 0, 10), kSplitEnd(0, 0, 12);
const Vector3d kLeft(-8, 0, 20), kRight(8, 0, 20);

/// A Y: two centerlines from one source, each cut as the branch extractor
/// cuts it: the trunk (tract 0), the bifurcation (tract 1, blanked in the
/// file) and its own daughter (tract 2); 10 + 2 + 8 segments.
Tracts Bifurcation()
{
  Tracts tracts;
  for (int c = 0; c < 2; ++c) {
    const Vector3d& end = c == 0 ? kLeft : kRight;
    const Vector3d joint = kSplitEnd + Vector3d(c == 0 ? -0.5 : 0.5, 0, 0);
    tracts.add(c, 0, kSource, kSplitStart, 10);
    tracts.add(c, 1, kSplitStart, joint, 2);
    tracts.add(c, 2, joint, end, 8);
  }
  return tracts;
}

/// The points of `path` are `expected`, one by one.
void ExpectPoints(const Tracts& tracts,
                  const std::vector<std::size_t>& path,
                  const std::vector<Vector3d>& expected)
{
  ASSERT_EQ(path.size(), expected.size());
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_LT((tracts.points[path[k]] - expected[k]).norm(), 1e-12) << "point " << k;
  }
}

/// The whole centerline of Bifurcation()'s centerline `c`, its points once.
std::vector<Vector3d> WholeCenterline(int c)
{
  const Vector3d& end = c == 0 ? kLeft : kRight;
  const Vector3d joint = kSplitEnd + Vector3d(c == 0 ? -0.5 : 0.5, 0, 0);
  std::vector<Vector3d> whole;
  for (int i = 0; i <= 10; ++i)
    whole.push_back(kSource + (kSplitStart - kSource) * (i / 10.0));
  for (int i = 1; i <= 2; ++i)
    whole.push_back(kSplitStart + (joint - kSplitStart) * (i / 2.0));
  for (int i = 1; i <= 8; ++i)
    whole.push_back(joint + (end - joint) * (i / 8.0));
  return whole;
}

std::string MessageOf(const Tracts& tracts)
{
  try {
    tracts.assemble();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

} // namespace

TEST(CenterlineTracts, ShuffledTractsAreLaidInTractOrderTheirJointsOnce)
{
  Tracts tracts = Bifurcation();
  tracts.reorder({ 5, 1, 3, 0, 4, 2 });
  const auto centerlines = tracts.assemble();
  ASSERT_EQ(centerlines.size(), 2u);
  // 21 points each: the two joints' copies laid once.
  ExpectPoints(tracts, centerlines[0], WholeCenterline(0));
  ExpectPoints(tracts, centerlines[1], WholeCenterline(1));
}

TEST(CenterlineTracts, CenterlinesComeInIdOrderWhateverTheirNumbers)
{
  Tracts tracts = Bifurcation();
  for (double& id : tracts.centerlineIds)
    id = id == 0 ? 7 : 3; // the right one (3) first
  for (double& id : tracts.tractIds)
    id = id * 5 + 2; // 2, 7, 12: gaps in the numbers keep the order
  tracts.reorder({ 2, 4, 0, 5, 3, 1 });
  const auto centerlines = tracts.assemble();
  ASSERT_EQ(centerlines.size(), 2u);
  ExpectPoints(tracts, centerlines[0], WholeCenterline(1));
  ExpectPoints(tracts, centerlines[1], WholeCenterline(0));
}

TEST(CenterlineTracts, ATractThatDoesNotRepeatItsJointKeepsItsFirstPoint)
{
  Tracts tracts;
  tracts.add(0, 0, kSource, kSplitStart, 10);
  tracts.add(0, 1, kSplitStart, kLeft, 8, /*repeatStart=*/false);
  tracts.reorder({ 1, 0 });
  const auto centerlines = tracts.assemble();
  ASSERT_EQ(centerlines.size(), 1u);
  std::vector<Vector3d> whole;
  for (int i = 0; i <= 10; ++i)
    whole.push_back(kSource + (kSplitStart - kSource) * (i / 10.0));
  for (int i = 1; i <= 8; ++i)
    whole.push_back(kSplitStart + (kLeft - kSplitStart) * (i / 8.0));
  ExpectPoints(tracts, centerlines[0], whole);
}

TEST(CenterlineTracts, AJointCopyFartherThanTheToleranceIsKept)
{
  Tracts tracts;
  tracts.add(0, 0, kSource, kSplitStart, 10);
  tracts.add(0, 1, kSplitStart + Vector3d(0, 0, 1e-3), kLeft, 8);
  EXPECT_EQ(tracts.assemble(1e-4).front().size(), 20u);
  EXPECT_EQ(tracts.assemble(1e-2).front().size(), 19u);
}

TEST(CenterlineTracts, TheReassembledCenterlinesAreOneNetwork)
{
  // The tracts as whole paths sharing their start, as
  // findCenterlinePaths, sharedPathsAsBranches and buildVesselNetwork take
  // vmtkcenterlines' paths: a trunk and two daughters at one junction.
  Tracts tracts = Bifurcation();
  tracts.reorder({ 3, 2, 5, 1, 0, 4 });
  const auto centerlines = tracts.assemble();
  const std::vector<double> radii(tracts.points.size(), 0.5);
  const CenterlinePaths found = findCenterlinePaths(tracts.points, centerlines, {}, radii, 1e-9);
  ASSERT_EQ(found.layout, "paths sharing their start");
  ASSERT_EQ(found.paths.size(), 2u);
  const auto branches = sharedPathsAsBranches(tracts.points, found.paths, radii, 0.1);
  const VesselNetwork network = buildVesselNetwork(tracts.points, branches, radii, 0.1);
  ASSERT_EQ(network.graph.branches.size(), 3u);
  std::vector<double> lengths;
  for (const VesselBranch& branch : network.graph.branches)
    lengths.push_back(branch.length_m);
  std::sort(lengths.begin(), lengths.end());
  // The trunk to the bifurcation's start (10); each daughter on through the
  // bifurcation to its end.
  const double daughter = (Vector3d(0.5, 0, 2)).norm() + (kRight - Vector3d(0.5, 0, 12)).norm();
  EXPECT_NEAR(lengths[0], 10.0, 1e-9);
  EXPECT_NEAR(lengths[1], daughter, 1e-9);
  EXPECT_NEAR(lengths[2], daughter, 1e-9);
}

TEST(CenterlineTracts, TwoTractsWithOneIdOnOneCenterlineAreRefused)
{
  Tracts tracts = Bifurcation();
  tracts.tractIds[4] = 0; // centerline 1's bifurcation tract numbered as its trunk
  const std::string message = MessageOf(tracts);
  EXPECT_NE(message.find("'TractIds'"), std::string::npos) << message;
  EXPECT_NE(message.find("centerline 1 has two tracts numbered 0"), std::string::npos) << message;
  // The same tract id on different centerlines is their order, not a clash.
  EXPECT_NO_THROW(Bifurcation().assemble());
}

TEST(CenterlineTracts, IdsThatAreNotWholeNumbersAreRefusedNamingTheirArray)
{
  for (const double bad : { 0.5,
                            std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity(),
                            1e300 }) {
    Tracts centerline = Bifurcation();
    centerline.centerlineIds[2] = bad;
    const std::string message = MessageOf(centerline);
    EXPECT_NE(message.find("'CenterlineIds'"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("whole numbers"), std::string::npos) << message;
    Tracts tract = Bifurcation();
    tract.tractIds[3] = bad;
    const std::string other = MessageOf(tract);
    EXPECT_NE(other.find("'TractIds'"), std::string::npos) << bad << ": " << other;
  }
  Tracts stored = Bifurcation();
  stored.tractIds[1] = 1.0; // a whole number held as a double is an id
  EXPECT_NO_THROW(stored.assemble());
}

TEST(CenterlineTracts, ArraysOfTheWrongLengthAndBadPointIdsAreRefused)
{
  Tracts shortIds = Bifurcation();
  shortIds.tractIds.pop_back();
  EXPECT_NE(MessageOf(shortIds).find("'TractIds' cell array has 5 values for 6"), std::string::npos)
    << MessageOf(shortIds);
  Tracts shortCenterlines = Bifurcation();
  shortCenterlines.centerlineIds.push_back(0);
  EXPECT_NE(MessageOf(shortCenterlines).find("'CenterlineIds'"), std::string::npos);
  Tracts outOfRange = Bifurcation();
  outOfRange.cells[2].push_back(outOfRange.points.size());
  EXPECT_NE(MessageOf(outOfRange).find("refers to point"), std::string::npos);
  EXPECT_THROW(Bifurcation().assemble(-1.0), std::invalid_argument);
  EXPECT_THROW(Bifurcation().assemble(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

TEST(CenterlineTracts, EmptyTractsAddNothing)
{
  Tracts tracts = Bifurcation();
  tracts.cells.push_back({});
  tracts.centerlineIds.push_back(0);
  tracts.tractIds.push_back(9);
  tracts.cells.push_back({});
  tracts.centerlineIds.push_back(4); // a centerline of no points
  tracts.tractIds.push_back(0);
  const auto centerlines = tracts.assemble();
  ASSERT_EQ(centerlines.size(), 2u);
  ExpectPoints(tracts, centerlines[0], WholeCenterline(0));
}
