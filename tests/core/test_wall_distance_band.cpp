// Distances from the voxels next to a surface to its triangles: the point–
// triangle distance in each of its regions (face, edge, vertex, slivers);
// on a sphere's wall voxels, the band's distance equals the smallest over
// every triangle (so a reach of one voxel misses none) and lies within the
// mesh's chord error of | |p - c| - r |; voxels outside the band untouched;
// the same with the slices shared out; and the errors.
#include "SurfaceParity.h"
#include "TriangleMeshes.h"
#include "WallDistanceBand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

namespace {

using Eigen::Vector3d;

constexpr unsigned char kBand = 2;

TEST(PointTriangleDistance, FaceEdgeVertexAndSlivers)
{
  const Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_DOUBLE_EQ(mrnav::PointTriangleDistance(Vector3d(0.5, 0.5, 3), a, b, c), 3.0);
  EXPECT_DOUBLE_EQ(mrnav::PointTriangleDistance(Vector3d(0.5, 0.5, -0.25), a, b, c), 0.25);
  // Beyond the hypotenuse: to its nearest point (1, 1, 0).
  EXPECT_NEAR(mrnav::PointTriangleDistance(Vector3d(2, 2, 1), a, b, c), std::sqrt(3.0), 1e-15);
  // Beyond a vertex.
  EXPECT_NEAR(mrnav::PointTriangleDistance(Vector3d(-1, -2, 2), a, b, c), 3.0, 1e-15);
  // Beyond edge a-b, within its length.
  EXPECT_NEAR(mrnav::PointTriangleDistance(Vector3d(1, -3, 4), a, b, c), 5.0, 1e-15);
  // A sliver with its points on one line, and one collapsed to a point.
  EXPECT_NEAR(mrnav::PointTriangleDistance(Vector3d(1, 1, 0), a, b, Vector3d(1, 0, 0)), 1.0, 1e-15);
  EXPECT_NEAR(mrnav::PointTriangleDistance(Vector3d(0, 3, 4), a, a, a), 5.0, 1e-15);
}

struct SphereBand
{
  mrnav_test::Mesh mesh = mrnav_test::Sphere(Vector3d(5.03, 4.97, 5.01), 3.2, 24, 48);
  mrnav::ParityGrid grid;
  std::vector<unsigned char> flags;
  std::size_t bandVoxels = 0;

  SphereBand()
  {
    grid.voxelSize = 0.25;
    grid.dimensions = { 41, 41, 41 };
    flags = mrnav::InsideByParity(mesh.points, mesh.triangles, grid);
    const auto& d = grid.dimensions;
    const auto index = [&](int i, int j, int k) {
      return i + d[0] * (j + static_cast<std::int64_t>(d[1]) * k);
    };
    for (int k = 0; k < d[2]; ++k) {
      for (int j = 0; j < d[1]; ++j) {
        for (int i = 0; i < d[0]; ++i) {
          const int n[6][3] = { { i - 1, j, k }, { i + 1, j, k }, { i, j - 1, k },
                                { i, j + 1, k }, { i, j, k - 1 }, { i, j, k + 1 } };
          for (const auto& m : n) {
            if (m[0] >= 0 && m[1] >= 0 && m[2] >= 0 && m[0] < d[0] && m[1] < d[1] && m[2] < d[2] &&
                (flags[index(m[0], m[1], m[2])] & 1) != (flags[index(i, j, k)] & 1)) {
              flags[index(i, j, k)] |= kBand;
            }
          }
          bandVoxels += (flags[index(i, j, k)] & kBand) ? 1 : 0;
        }
      }
    }
  }

  Vector3d Centre(std::int64_t v) const
  {
    const auto& d = grid.dimensions;
    return grid.origin + grid.voxelSize * Vector3d(static_cast<double>(v % d[0]),
                                                   static_cast<double>((v / d[0]) % d[1]),
                                                   static_cast<double>(v / (d[0] * d[1])));
  }

  std::vector<float> Lowered(const mrnav::BandParallelFor& parallelFor = {}) const
  {
    std::vector<float> distance(flags.size(), std::numeric_limits<float>::infinity());
    mrnav::LowerToNearbyTriangles(mesh.points,
                                  mesh.triangles,
                                  grid,
                                  flags,
                                  kBand,
                                  1.01 * grid.voxelSize,
                                  distance.data(),
                                  parallelFor);
    return distance;
  }
};

TEST(WallDistanceBand, EveryWallVoxelGetsItsNearestTriangle)
{
  const SphereBand sphere;
  ASSERT_GT(sphere.bandVoxels, 1000u);
  const std::vector<float> distance = sphere.Lowered();
  // The mesh's chord error: a 48 x 24 sphere of radius 3.2 lies within
  // r (1 - cos(pi / 24)) of the true sphere.
  const double chord = 3.2 * (1.0 - std::cos(M_PI / 24.0)) + 1e-9;
  for (std::size_t v = 0; v < distance.size(); ++v) {
    if (!(sphere.flags[v] & kBand)) {
      EXPECT_TRUE(std::isinf(distance[v])) << "voxel " << v << " is not in the band";
      continue;
    }
    const Vector3d p = sphere.Centre(static_cast<std::int64_t>(v));
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : sphere.mesh.triangles) {
      nearest = std::min(
        nearest,
        mrnav::PointTriangleDistance(
          p, sphere.mesh.points[t[0]], sphere.mesh.points[t[1]], sphere.mesh.points[t[2]]));
    }
    ASSERT_EQ(distance[v], static_cast<float>(nearest)) << "voxel " << v;
    EXPECT_LE(nearest, sphere.grid.voxelSize) << "a wall voxel is within one voxel of the wall";
    EXPECT_NEAR(nearest, std::abs((p - Vector3d(5.03, 4.97, 5.01)).norm() - 3.2), chord);
  }
}

TEST(WallDistanceBand, SlicesSharedOutGiveTheSerialAnswer)
{
  const SphereBand sphere;
  const std::vector<float> serial = sphere.Lowered();
  const std::vector<float> threaded =
    sphere.Lowered([](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
      std::vector<std::thread> threads;
      const std::int64_t chunk = (n + 3) / 4;
      for (std::int64_t begin = 0; begin < n; begin += chunk) {
        threads.emplace_back(body, begin, std::min(n, begin + chunk));
      }
      for (std::thread& thread : threads) {
        thread.join();
      }
    });
  EXPECT_EQ(serial, threaded);
}

TEST(WallDistanceBand, ATriangleOutsideTheGridOrBeyondReachChangesNothing)
{
  SphereBand sphere;
  const std::vector<float> before = sphere.Lowered();
  const int last = static_cast<int>(sphere.mesh.points.size());
  sphere.mesh.points.emplace_back(100, 100, 100);
  sphere.mesh.points.emplace_back(101, 100, 100);
  sphere.mesh.points.emplace_back(100, 101, 100);
  sphere.mesh.triangles.push_back({ last, last + 1, last + 2 });
  EXPECT_EQ(sphere.Lowered(), before);
}

TEST(WallDistanceBand, BadInputsAreRefused)
{
  SphereBand sphere;
  std::vector<float> distance(sphere.flags.size(), 0.0f);
  const auto lower = [&](const mrnav::ParityGrid& grid, double reach) {
    mrnav::LowerToNearbyTriangles(
      sphere.mesh.points, sphere.mesh.triangles, grid, sphere.flags, kBand, reach, distance.data());
  };
  mrnav::ParityGrid grid = sphere.grid;
  EXPECT_THROW(lower(grid, -1.0), std::invalid_argument);
  grid.voxelSize = 0.0;
  EXPECT_THROW(lower(grid, 0.3), std::invalid_argument);
  grid = sphere.grid;
  grid.dimensions[2] = 40; // flags no longer one per voxel
  EXPECT_THROW(lower(grid, 0.3), std::invalid_argument);
  sphere.mesh.triangles.push_back({ 0, 1, 1 << 20 });
  EXPECT_THROW(lower(sphere.grid, 0.3), std::invalid_argument);
}

} // namespace
