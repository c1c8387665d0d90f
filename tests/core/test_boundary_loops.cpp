// Boundary loops of open vessel surfaces: found, measured (centre, radius,
// outward normal) and used to place seeds at the openings.
#include "BoundaryLoops.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Mesh
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::int64_t>> polygons;
};

// An open tube along `axis` from `start`, `rings` rings of `around` points
// (angles from `angle`, which may be uneven), triangles between rings.
Mesh OpenTube(double radius,
              double length,
              int rings,
              const std::vector<double>& angle,
              const Eigen::Vector3d& start = Eigen::Vector3d::Zero(),
              const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ())
{
  Mesh mesh;
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  const int around = static_cast<int>(angle.size());
  for (int r = 0; r < rings; ++r) {
    for (double a : angle) {
      mesh.points.push_back(start + axis * (length * r / (rings - 1)) +
                            radius * (std::cos(a) * u + std::sin(a) * v));
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int n = 0; n < around; ++n) {
      const std::int64_t a = r * around + n, b = r * around + (n + 1) % around;
      const std::int64_t c = a + around, d = b + around;
      mesh.polygons.push_back({ a, b, d });
      mesh.polygons.push_back({ a, d, c });
    }
  }
  return mesh;
}

std::vector<double> EvenAngles(int count)
{
  std::vector<double> angle;
  for (int n = 0; n < count; ++n) {
    angle.push_back(2.0 * kPi * n / count);
  }
  return angle;
}

TEST(BoundaryLoops, AnOpenTubeHasTwoRoundLoopsWithOutwardNormals)
{
  const Mesh tube = OpenTube(1.5, 20.0, 21, EvenAngles(48));
  const std::vector<mrnav::BoundaryLoop> loops =
    mrnav::FindBoundaryLoops(tube.points, tube.polygons);
  ASSERT_EQ(loops.size(), 2u);
  for (const mrnav::BoundaryLoop& loop : loops) {
    EXPECT_EQ(loop.points.size(), 48u);
    const bool atStart = loop.centroid.z() < 10.0;
    EXPECT_NEAR(loop.centroid.x(), 0.0, 1e-9);
    EXPECT_NEAR(loop.centroid.y(), 0.0, 1e-9);
    EXPECT_NEAR(loop.centroid.z(), atStart ? 0.0 : 20.0, 1e-9);
    // Out of the tube: -z at its start, +z at its end.
    EXPECT_NEAR(loop.normal.z(), atStart ? -1.0 : 1.0, 1e-9);
    // The rim's edges are chords, a little inside the circle.
    EXPECT_NEAR(loop.meanRadius, 1.5, 1.5 * 2e-3);
    EXPECT_NEAR(loop.minimumRadius, 1.5, 1e-9);
    EXPECT_NEAR(loop.maximumRadius, 1.5, 1e-9);
    EXPECT_NEAR(loop.planeDeviation, 0.0, 1e-9);
    // The walk's direction against the triangles': each rim edge (p, q) of
    // a triangle runs the same way as the loop when q follows p in it.
    std::size_t agreeing = 0;
    for (std::size_t n = 0; n < loop.points.size(); ++n) {
      const std::int64_t p = loop.points[n], q = loop.points[(n + 1) % loop.points.size()];
      for (const auto& triangle : tube.polygons) {
        for (int k = 0; k < 3; ++k) {
          agreeing += triangle[k] == p && triangle[(k + 1) % 3] == q;
        }
      }
    }
    EXPECT_EQ(loop.followsSurface, agreeing == loop.points.size());
    EXPECT_TRUE(agreeing == 0 || agreeing == loop.points.size());
  }
}

TEST(BoundaryLoops, UnevenSamplingAlongTheRimDoesNotMoveTheCentre)
{
  // Forty points on one quarter of the rim, eight on the rest: a plain mean
  // of the points would lie well inside that quarter.
  std::vector<double> angle;
  for (int n = 0; n < 40; ++n) {
    angle.push_back(0.5 * kPi * n / 40);
  }
  for (int n = 0; n < 8; ++n) {
    angle.push_back(0.5 * kPi + 1.5 * kPi * n / 8);
  }
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 2.0).normalized();
  const Eigen::Vector3d start(5.0, -3.0, 7.0);
  const Mesh tube = OpenTube(2.0, 12.0, 7, angle, start, axis);
  const std::vector<mrnav::BoundaryLoop> loops =
    mrnav::FindBoundaryLoops(tube.points, tube.polygons);
  ASSERT_EQ(loops.size(), 2u);
  for (const mrnav::BoundaryLoop& loop : loops) {
    const bool atStart = (loop.centroid - start).norm() < 6.0;
    const Eigen::Vector3d expected = atStart ? start : Eigen::Vector3d(start + 12.0 * axis);
    // The coarse part of the rim is a polygon inside the circle, so the
    // centre moves by a fraction of the radius's sagitta there, no more.
    EXPECT_LT((loop.centroid - expected).norm(), 0.05 * 2.0);
    EXPECT_GT(loop.normal.dot(atStart ? -axis : axis), 0.999);
    EXPECT_NEAR(loop.meanRadius, 2.0, 0.05 * 2.0);
  }
}

TEST(BoundaryLoops, AClosedSurfaceHasNone)
{
  Mesh tube = OpenTube(1.0, 5.0, 6, EvenAngles(16));
  // Cap both ends with a centroid fan.
  for (int end = 0; end < 2; ++end) {
    const std::int64_t centre = static_cast<std::int64_t>(tube.points.size());
    tube.points.push_back(Eigen::Vector3d(0.0, 0.0, end * 5.0));
    for (int n = 0; n < 16; ++n) {
      const std::int64_t a = end * 5 * 16 + n, b = end * 5 * 16 + (n + 1) % 16;
      tube.polygons.push_back({ centre, b, a });
    }
  }
  EXPECT_TRUE(mrnav::FindBoundaryLoops(tube.points, tube.polygons).empty());
}

TEST(BoundaryLoops, ThreeOpeningsOfOneSurfaceAreThreeLoops)
{
  // Three separate open tubes in one mesh (ids offset), as a Y's three ends.
  Mesh all;
  const Eigen::Vector3d axes[3] = { Eigen::Vector3d::UnitZ(),
                                    Eigen::Vector3d(1.0, 0.0, 1.0).normalized(),
                                    Eigen::Vector3d(-1.0, 0.0, 1.0).normalized() };
  const double radii[3] = { 2.0, 1.4, 1.2 };
  for (int t = 0; t < 3; ++t) {
    const Mesh tube =
      OpenTube(radii[t], 10.0, 5, EvenAngles(32), Eigen::Vector3d(0.0, 30.0 * t, 0.0), axes[t]);
    const std::int64_t offset = static_cast<std::int64_t>(all.points.size());
    all.points.insert(all.points.end(), tube.points.begin(), tube.points.end());
    for (auto polygon : tube.polygons) {
      for (auto& id : polygon) {
        id += offset;
      }
      all.polygons.push_back(polygon);
    }
  }
  const std::vector<mrnav::BoundaryLoop> loops = mrnav::FindBoundaryLoops(all.points, all.polygons);
  ASSERT_EQ(loops.size(), 6u);
  for (const mrnav::BoundaryLoop& loop : loops) {
    const int t = static_cast<int>(std::lround(loop.centroid.y() / 30.0));
    EXPECT_NEAR(loop.meanRadius, radii[t], 0.01 * radii[t]);
    EXPECT_NEAR(std::abs(loop.normal.dot(axes[t])), 1.0, 1e-9);
  }
}

TEST(BoundaryLoops, ASeedNearAnOpeningBelongsToIt)
{
  const Mesh tube = OpenTube(1.5, 20.0, 21, EvenAngles(48));
  const std::vector<mrnav::BoundaryLoop> loops =
    mrnav::FindBoundaryLoops(tube.points, tube.polygons);
  ASSERT_EQ(loops.size(), 2u);
  const int start = loops[0].centroid.z() < 10.0 ? 0 : 1;
  const int end = 1 - start;
  // On the cap, 1 mm outside it, just inside the vessel and off-centre: the start.
  EXPECT_NEAR(mrnav::DistanceToCap(loops[start], Eigen::Vector3d(0.5, 0.0, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(mrnav::DistanceToCap(loops[start], Eigen::Vector3d(0.0, 0.0, -1.0)), 1.0, 1e-12);
  EXPECT_NEAR(mrnav::DistanceToCap(loops[start], Eigen::Vector3d(3.5, 0.0, 0.0)), 2.0, 1e-12);
  EXPECT_EQ(mrnav::NearestOpening(loops, Eigen::Vector3d(0.0, 0.0, -1.0), 0.0), start);
  EXPECT_EQ(mrnav::NearestOpening(loops, Eigen::Vector3d(0.7, -0.4, 1.2), 0.0), start);
  EXPECT_EQ(mrnav::NearestOpening(loops, Eigen::Vector3d(0.0, 0.0, 21.0), 0.0), end);
  // Deep in the vessel, or farther than the reach: none.
  EXPECT_EQ(mrnav::NearestOpening(loops, Eigen::Vector3d(0.0, 0.0, 10.0), 3.0), -1);
  EXPECT_EQ(mrnav::NearestOpening(loops, Eigen::Vector3d(0.0, 0.0, -4.0), 3.0), -1);
  EXPECT_EQ(mrnav::NearestOpening(loops, Eigen::Vector3d(0.0, 0.0, -2.5), 3.0), start);
}

} // namespace
