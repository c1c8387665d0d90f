// A vessel network from polylines laid out as other tools write them
// (geometry/VesselNetworkBuilder.h): junctions shared, branches between
// junctions and ends, loops kept.
#include "VesselNetworkBuilder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace mrnav;
using Eigen::Vector3d;

namespace {

struct Lines
{
  std::vector<Vector3d> points;
  std::vector<std::vector<std::size_t>> cells;
  std::vector<double> radii;

  /// A straight polyline of `n` segments from a to b, radius r.
  void add(const Vector3d& a, const Vector3d& b, int n, double r = 1.0)
  {
    std::vector<std::size_t> cell;
    for (int i = 0; i <= n; ++i) {
      cell.push_back(points.size());
      points.push_back(a + (b - a) * (static_cast<double>(i) / n));
      radii.push_back(r);
    }
    cells.push_back(cell);
  }
  VesselNetwork build(double tolerance = 1.0) const
  {
    return buildVesselNetwork(points, cells, radii, tolerance);
  }
};

int degree(const VesselNetwork& network, int node)
{
  return static_cast<int>(network.graph.incidence()[static_cast<std::size_t>(node)].size());
}

double totalLength(const VesselNetwork& network)
{
  double total = 0.0;
  for (const VesselBranch& branch : network.graph.branches)
    total += branch.length_m;
  return total;
}

} // namespace

TEST(VesselNetworkBuilder, UnsharedJunctionPointsBecomeOneNode)
{
  // VMTK's network extraction: each branch its own copy of the junction,
  // here up to 0.3 apart (vmtk#324), sampled finer (0.2) than the
  // tolerance: a branch's own points near its end split nothing.
  Lines lines;
  lines.add({ 0, 0, 0 }, { 0, 0, 10 }, 50);
  lines.add({ 0.3, 0, 10.2 }, { -5, 0, 20 }, 55);
  lines.add({ -0.2, 0.1, 10.1 }, { 5, 0, 20 }, 55);
  const VesselNetwork network = lines.build();
  ASSERT_EQ(network.graph.nodes, 4);
  ASSERT_EQ(network.graph.branches.size(), 3u);
  int junctions = 0;
  for (int n = 0; n < network.graph.nodes; ++n) {
    if (degree(network, n) == 3) {
      ++junctions;
      // The mean of the three copies, and every branch's end exactly on it.
      EXPECT_NEAR(
        (network.nodePositions[static_cast<std::size_t>(n)] - Vector3d(0.1 / 3, 0.1 / 3, 30.3 / 3))
          .norm(),
        0.0,
        1e-12);
    }
  }
  EXPECT_EQ(junctions, 1);
  for (std::size_t b = 0; b < network.graph.branches.size(); ++b) {
    const VesselBranch& branch = network.graph.branches[b];
    EXPECT_EQ(network.branchPoints[b].front(),
              network.nodePositions[static_cast<std::size_t>(branch.from)]);
    EXPECT_EQ(network.branchPoints[b].back(),
              network.nodePositions[static_cast<std::size_t>(branch.to)]);
  }
  EXPECT_EQ(network.graph.loopsFrom(0), 0);
}

TEST(VesselNetworkBuilder, ATreeOfSegmentsIsJoinedIntoItsBranches)
{
  // SimVascular: two-point segments whose ends coincide. A Y of 10 + 8 + 8
  // segments is three branches; its length is kept.
  Lines lines;
  auto segments = [&](const Vector3d& a, const Vector3d& b, int n) {
    for (int i = 0; i < n; ++i)
      lines.add(a + (b - a) * (double(i) / n), a + (b - a) * (double(i + 1) / n), 1, 1.0 + i);
  };
  segments({ 0, 0, 0 }, { 0, 0, 10 }, 10);
  segments({ 0, 0, 10 }, { -6, 0, 18 }, 8);
  segments({ 0, 0, 10 }, { 6, 0, 18 }, 8);
  const VesselNetwork network = lines.build(1e-6);
  ASSERT_EQ(network.graph.nodes, 4);
  ASSERT_EQ(network.graph.branches.size(), 3u);
  EXPECT_NEAR(totalLength(network), 10.0 + 2 * 10.0, 1e-9);
  for (const VesselBranch& branch : network.graph.branches)
    EXPECT_NEAR(branch.length_m, 10.0, 1e-9);
}

TEST(VesselNetworkBuilder, ABranchStartingOnAPolylinesInteriorSplitsIt)
{
  Lines lines;
  lines.add({ 0, 0, 0 }, { 0, 0, 20 }, 20);
  lines.add({ 0, 0, 10 }, { 5, 0, 15 }, 5);
  const VesselNetwork network = lines.build(0.5);
  ASSERT_EQ(network.graph.nodes, 4);
  ASSERT_EQ(network.graph.branches.size(), 3u);
  std::vector<double> lengths;
  for (const VesselBranch& branch : network.graph.branches)
    lengths.push_back(branch.length_m);
  std::sort(lengths.begin(), lengths.end());
  EXPECT_NEAR(lengths[0], 5.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(lengths[1], 10.0, 1e-9);
  EXPECT_NEAR(lengths[2], 10.0, 1e-9);
}

TEST(VesselNetworkBuilder, ALoopBetweenTwoJunctionsIsKept)
{
  // A collateral: inlet, two arcs between the same junctions, outlet.
  Lines lines;
  lines.add({ 0, 0, -5 }, { 0, 0, 0 }, 5);
  lines.add({ 0, 0, 0 }, { 2, 0, 5 }, 5);
  lines.add({ 2, 0, 5 }, { 0, 0, 10 }, 5);
  lines.add({ 0, 0, 0 }, { -2, 0, 5 }, 5, 0.5);
  lines.add({ -2, 0, 5 }, { 0, 0, 10 }, 5, 0.5);
  lines.add({ 0, 0, 10 }, { 0, 0, 15 }, 5);
  const VesselNetwork network = lines.build(0.1);
  ASSERT_EQ(network.graph.nodes, 4);
  ASSERT_EQ(network.graph.branches.size(), 4u);
  EXPECT_EQ(network.graph.loopsFrom(0), 1);
  EXPECT_EQ(network.graph.ends().size(), 2u);
  int thin = 0;
  for (const VesselBranch& branch : network.graph.branches)
    thin += std::abs(branch.radius_m - 0.5) < 1e-12 ? 1 : 0;
  EXPECT_EQ(thin, 1);
}

TEST(VesselNetworkBuilder, ARingWithoutJunctionsIsCutIntoTwoBranches)
{
  Lines lines;
  std::vector<std::size_t> ring;
  for (int i = 0; i < 12; ++i) {
    ring.push_back(lines.points.size());
    lines.points.emplace_back(std::cos(i * M_PI / 6), std::sin(i * M_PI / 6), 0.0);
    lines.radii.push_back(0.1);
  }
  ring.push_back(0);
  lines.cells.push_back(ring);
  const VesselNetwork network = lines.build(0.01);
  EXPECT_EQ(network.graph.nodes, 2);
  EXPECT_EQ(network.graph.branches.size(), 2u);
  EXPECT_EQ(network.graph.loopsFrom(0), 1);
  EXPECT_NEAR(totalLength(network), 12 * 2 * std::sin(M_PI / 12), 1e-9);
}

TEST(VesselNetworkBuilder, TheMeanRadiusIsWeightedByLength)
{
  // Radius 1 over the first 9 of 10 units, 3 over the last: (9 + 2) / 10.
  Lines lines;
  lines.points = { { 0, 0, 0 }, { 9, 0, 0 }, { 9.5, 0, 0 }, { 10, 0, 0 } };
  lines.radii = { 1, 1, 3, 3 };
  lines.cells = { { 0, 1, 2, 3 } };
  const VesselNetwork network = lines.build();
  ASSERT_EQ(network.graph.branches.size(), 1u);
  EXPECT_NEAR(network.graph.branches[0].radius_m, (9.0 * 1 + 0.5 * 2 + 0.5 * 3) / 10.0, 1e-12);
}

TEST(VesselNetworkBuilder, BadInputIsRefusedNamingIt)
{
  Lines lines;
  lines.add({ 0, 0, 0 }, { 0, 0, 1 }, 1);
  auto thrown = [](const Lines& l, double tolerance) -> std::string {
    try {
      l.build(tolerance);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_NE(thrown(lines, 0.0).find("tolerance must be positive"), std::string::npos);
  Lines bad = lines;
  bad.cells.push_back({ 0, 7 });
  EXPECT_NE(thrown(bad, 1.0).find("cell 1 names point 7 of 2"), std::string::npos);
  bad = lines;
  bad.radii[1] = -1.0;
  EXPECT_NE(thrown(bad, 1.0).find("the radius at point 1 is not positive"), std::string::npos);
  Lines none;
  none.points = { { 0, 0, 0 } };
  none.radii = { 1 };
  none.cells = { { 0, 0 } };
  EXPECT_NE(thrown(none, 1.0).find("no polyline of two distinct points"), std::string::npos);
}

TEST(VesselNetworkBuilder, PathsSharingTheirTrunkBecomeATree)
{
  // vmtkcenterlines: one cell per source-target path, the trunk repeated
  // (0.1 apart, as two separate computations leave it), parting at z 10.
  Lines lines;
  auto path = [&](double side, double wobble) {
    std::vector<std::size_t> cell;
    for (int i = 0; i <= 20; ++i) {
      cell.push_back(lines.points.size());
      const double z = i;
      const double x = z <= 10 ? wobble : side * (z - 10);
      lines.points.emplace_back(x, 0.0, z);
      lines.radii.push_back(1.0);
    }
    lines.cells.push_back(cell);
  };
  path(-1.0, 0.0);
  path(+1.0, 0.1);
  const std::vector<std::vector<std::size_t>> branches =
    sharedPathsAsBranches(lines.points, lines.cells, lines.radii, 0.2);
  ASSERT_EQ(branches.size(), 2u);
  // The second starts on the first path's point at the parting.
  EXPECT_EQ(lines.points[branches[1].front()], Vector3d(0.0, 0.0, 10.0));
  const VesselNetwork network = buildVesselNetwork(lines.points, branches, lines.radii, 0.2);
  EXPECT_EQ(network.graph.nodes, 4);
  ASSERT_EQ(network.graph.branches.size(), 3u);
  EXPECT_NEAR(totalLength(network), 10.0 + 2 * 10.0 * std::sqrt(2.0), 1e-9);
}

TEST(VesselNetworkBuilder, APathRoundALoopJoinsTheWayItLeft)
{
  // Two paths from one source to one target, round either side of a ring:
  // the second parts at z 5 and joins again at z 15, a loop.
  Lines lines;
  auto path = [&](double side) {
    std::vector<std::size_t> cell;
    for (int i = 0; i <= 20; ++i) {
      cell.push_back(lines.points.size());
      const double z = i;
      const double x = z <= 5 || z >= 15 ? 0.0 : side * (5.0 - std::abs(z - 10.0));
      lines.points.emplace_back(x, 0.0, z);
      lines.radii.push_back(0.6);
    }
    lines.cells.push_back(cell);
  };
  path(-1.0);
  path(+1.0);
  const auto branches = sharedPathsAsBranches(lines.points, lines.cells, lines.radii, 0.2);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(lines.points[branches[1].front()], Vector3d(0.0, 0.0, 5.0));
  EXPECT_EQ(lines.points[branches[1].back()], Vector3d(0.0, 0.0, 15.0));
  const VesselNetwork network = buildVesselNetwork(lines.points, branches, lines.radii, 0.2);
  EXPECT_EQ(network.graph.loopsFrom(0), 1);
  EXPECT_EQ(network.graph.branches.size(), 4u); // in, two arms, out
}
