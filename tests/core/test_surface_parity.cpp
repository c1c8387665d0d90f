// Inside a closed surface by the parity of its crossings: a box whose
// vertices and diagonals lie exactly on the voxel-centre lines (each shared
// edge counted once), a sphere against |p - c| < r, either orientation of
// the triangles, any line axis, and the errors.
#include "SurfaceParity.h"
#include "TriangleMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using mrnav_test::Box;
using mrnav_test::Mesh;
using mrnav_test::Sphere;

std::int64_t Index(const mrnav::ParityGrid& grid, int i, int j, int k)
{
  return i + grid.dimensions[0] * (j + static_cast<std::int64_t>(grid.dimensions[1]) * k);
}

TEST(SurfaceParity, EdgesAndVerticesOnTheLinesCountOnce)
{
  // Vertices at 1 and 3 on integer lines, face diagonals through (2, 2):
  // the lines pass a hair above the integers, so indices 1 and 2 across the
  // lines are inside; along them the voxel centres sit at half integers
  // (1.5 and 2.5 inside).
  mrnav::ParityGrid grid;
  grid.dimensions = { 5, 5, 5 };
  for (int axis = 0; axis < 3; ++axis) {
    grid.lineAxis = axis;
    grid.origin = Eigen::Vector3d::Zero();
    grid.origin[axis] = 0.5;
    for (bool flipped : { false, true }) {
      Mesh box = Box(1.0, 3.0);
      if (flipped) {
        for (auto& t : box.triangles) {
          std::swap(t[1], t[2]);
        }
      }
      const auto inside = mrnav::InsideByParity(box.points, box.triangles, grid);
      int count = 0;
      for (int k = 0; k < 5; ++k) {
        for (int j = 0; j < 5; ++j) {
          for (int i = 0; i < 5; ++i) {
            const int ijk[3] = { i, j, k };
            bool expected = true;
            for (int a = 0; a < 3; ++a) {
              expected = expected && (ijk[a] == 1 || ijk[a] == 2);
            }
            EXPECT_EQ(inside[Index(grid, i, j, k)], expected ? 1 : 0)
              << "voxel " << i << " " << j << " " << k << ", lines along " << axis;
            count += inside[Index(grid, i, j, k)];
          }
        }
      }
      EXPECT_EQ(count, 8);
    }
  }
}

TEST(SurfaceParity, SphereIsInsideWithinAVoxelOfItsWall)
{
  const Eigen::Vector3d centre(10.3, 9.7, 10.1);
  const double radius = 7.0;
  const Mesh sphere = Sphere(centre, radius, 40, 80);
  mrnav::ParityGrid grid;
  grid.dimensions = { 21, 21, 21 };
  grid.origin = Eigen::Vector3d(0.1, -0.2, 0.05);
  grid.voxelSize = 1.0;
  const auto inside = mrnav::InsideByParity(sphere.points, sphere.triangles, grid);
  int wrong = 0, total = 0;
  for (int k = 0; k < 21; ++k) {
    for (int j = 0; j < 21; ++j) {
      for (int i = 0; i < 21; ++i) {
        const Eigen::Vector3d p = grid.origin + Eigen::Vector3d(i, j, k);
        const double r = (p - centre).norm();
        const bool expected = r < radius;
        total += expected;
        if (inside[Index(grid, i, j, k)] != expected) {
          ++wrong;
          // The mesh's chords lie at most 1 - cos(pi/40) of r inside.
          EXPECT_GT(r, radius * std::cos(M_PI / 40.0) - 1e-9) << i << " " << j << " " << k;
          EXPECT_LT(r, radius + 1e-9);
        }
      }
    }
  }
  EXPECT_NEAR(total, 4.0 / 3.0 * M_PI * radius * radius * radius, 60.0);
  EXPECT_LT(wrong, 20);
}

TEST(SurfaceParity, BadGridsAndIndicesAreRefused)
{
  const Mesh box = Box(1.0, 3.0);
  mrnav::ParityGrid grid;
  grid.dimensions = { 4, 4, 4 };
  grid.lineAxis = 3;
  EXPECT_THROW(mrnav::InsideByParity(box.points, box.triangles, grid), std::invalid_argument);
  grid.lineAxis = 2;
  grid.voxelSize = 0.0;
  EXPECT_THROW(mrnav::InsideByParity(box.points, box.triangles, grid), std::invalid_argument);
  grid.voxelSize = 1.0;
  Mesh broken = box;
  broken.triangles[0][1] = 99;
  EXPECT_THROW(mrnav::InsideByParity(broken.points, broken.triangles, grid), std::invalid_argument);
}

} // namespace
