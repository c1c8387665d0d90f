// The core pieces of the centerline filter on their own: Frangi vesselness
// tells a tube from a plate, Otsu splits two populations, the flood fill
// keeps touching vessels apart, and the minimal path is the geodesic.
#include "LumenComponent.h"
#include "MinimalPath.h"
#include "OtsuThreshold.h"
#include "Vesselness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace {

using mrnav::VoxelGrid;

VoxelGrid Grid(int n)
{
  VoxelGrid grid;
  grid.dimensions = { n, n, n };
  grid.spacing = Eigen::Vector3d(1.0, 1.0, 1.0);
  return grid;
}

// A bright structure with a Gaussian profile of width s: across x and y
// (a tube along z) or across x only (a plate).
std::vector<float> Structure(const VoxelGrid& grid, bool tube, double s)
{
  std::vector<float> values(grid.VoxelCount());
  const double c = 0.5 * (grid.dimensions[0] - 1);
  for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
    const auto ijk = grid.Ijk(v);
    const double dx = ijk[0] - c, dy = tube ? ijk[1] - c : 0.0;
    values[v] = static_cast<float>(100.0 * std::exp(-(dx * dx + dy * dy) / (2.0 * s * s)));
  }
  return values;
}

double FrangiAtCentre(bool tube)
{
  const VoxelGrid grid = Grid(21);
  const std::vector<float> image = Structure(grid, tube, 2.0);
  std::vector<std::int64_t> all(grid.VoxelCount());
  std::iota(all.begin(), all.end(), 0);
  const double c = 0.5 * mrnav::LargestHessianNorm(grid, image, 2.0, 0, grid.VoxelCount());
  std::vector<float> out(grid.VoxelCount(), 0.0f);
  mrnav::AccumulateFrangiVesselness(grid, image, 2.0, {}, c, all, 0, grid.VoxelCount(), out);
  return out[grid.Index(10, 10, 10)];
}

TEST(Vesselness, RespondsToATubeNotToAPlate)
{
  const double tube = FrangiAtCentre(true);
  const double plate = FrangiAtCentre(false);
  EXPECT_GT(tube, 0.3);
  EXPECT_LT(plate, 0.05 * tube);
}

TEST(OtsuThreshold, SplitsTwoPopulationsBetweenThem)
{
  std::vector<float> values;
  for (int n = 0; n < 900; ++n) {
    values.push_back(200.0f + static_cast<float>(n % 50));
  }
  for (int n = 0; n < 100; ++n) {
    values.push_back(1000.0f + static_cast<float>(n % 50));
  }
  const double threshold = mrnav::OtsuThreshold(values, {});
  // Above every background value, not above any lumen value.
  EXPECT_GT(threshold, 249.0);
  EXPECT_LE(threshold, 1000.0);
  // Unit weights are the plain histogram.
  std::vector<float> weights(values.size(), 1.0f);
  EXPECT_THROW(mrnav::OtsuThreshold(std::vector<float>(10, 3.0f), {}), std::invalid_argument);
  EXPECT_THROW(mrnav::OtsuThreshold(values, std::vector<float>(values.size(), 0.0f)),
               std::invalid_argument);
  EXPECT_NEAR(mrnav::OtsuThreshold(values, weights), threshold, 1e-9);
}

TEST(ConnectedComponent, FaceNeighboursOnlySoDiagonalContactsStayApart)
{
  VoxelGrid grid = Grid(5);
  std::vector<unsigned char> mask(grid.VoxelCount(), 0);
  for (int k = 0; k < 5; ++k) {
    mask[grid.Index(1, 1, k)] = 1; // a line along z
  }
  mask[grid.Index(2, 2, 2)] = 1; // touches it only along an edge
  const auto component = mrnav::ConnectedComponent(grid, mask, grid.Index(1, 1, 0));
  EXPECT_EQ(std::accumulate(component.begin(), component.end(), 0), 5);
  EXPECT_EQ(component[grid.Index(2, 2, 2)], 0);
  const auto none = mrnav::ConnectedComponent(grid, mask, grid.Index(0, 0, 0));
  EXPECT_EQ(std::accumulate(none.begin(), none.end(), 0), 0) << "a seed off the mask";
}

TEST(MinimalPath, IsTheGeodesicAroundAnObstacle)
{
  VoxelGrid grid;
  grid.dimensions = { 11, 11, 1 };
  std::vector<float> cost(grid.VoxelCount(), 1.0f);
  // A wall across x = 5 with a gap at y = 10.
  for (int j = 0; j < 10; ++j) {
    cost[grid.Index(5, j, 0)] = std::numeric_limits<float>::infinity();
  }
  const auto result =
    mrnav::FindMinimalPaths(grid, cost, grid.Index(0, 0, 0), { grid.Index(10, 0, 0) });
  ASSERT_EQ(result.paths.size(), 1u);
  const auto& path = result.paths.front();
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), grid.Index(0, 0, 0));
  EXPECT_EQ(path.back(), grid.Index(10, 0, 0));
  bool throughGap = false;
  for (std::int64_t v : path) {
    EXPECT_TRUE(std::isfinite(cost[v]));
    throughGap = throughGap || v == grid.Index(5, 10, 0);
  }
  EXPECT_TRUE(throughGap);
  // Up 10 diagonal-ish steps and down again: 5 diagonals + 5 straights each way.
  EXPECT_NEAR(result.costs.front(), 2.0 * (5.0 * std::sqrt(2.0) + 5.0), 1e-9);

  // Closing the gap disconnects the target: empty path, infinite cost.
  cost[grid.Index(5, 10, 0)] = std::numeric_limits<float>::infinity();
  const auto blocked =
    mrnav::FindMinimalPaths(grid, cost, grid.Index(0, 0, 0), { grid.Index(10, 0, 0) });
  EXPECT_TRUE(blocked.paths.front().empty());
  EXPECT_TRUE(std::isinf(blocked.costs.front()));
}

} // namespace
