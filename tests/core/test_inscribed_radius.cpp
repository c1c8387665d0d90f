// ComputeInscribedRadii against closed-form walls: a capped cylinder (the
// radius beside the wall, the caps ahead of the ends not counted), points off
// the axis, a narrowing in the middle (never held), points outside the lumen.
#include "InscribedRadius.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using mrnav::ComputeInscribedRadii;
using mrnav::NearestWall;

constexpr double kRadius = 2.0;
constexpr double kLength = 40.0;

// A cylinder of radius kRadius along z from 0 to kLength, closed by flat caps.
NearestWall CappedCylinderAt(const Eigen::Vector3d& p)
{
  const Eigen::Vector2d radial(p.x(), p.y());
  const double rho = radial.norm();
  NearestWall wall;
  wall.distance = kRadius - rho;
  wall.direction =
    rho > 0.0 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0.0) : Eigen::Vector3d::UnitX();
  if (p.z() < wall.distance) {
    wall.distance = p.z();
    wall.direction = -Eigen::Vector3d::UnitZ();
  }
  if (kLength - p.z() < wall.distance) {
    wall.distance = kLength - p.z();
    wall.direction = Eigen::Vector3d::UnitZ();
  }
  return wall;
}

// As a WallQuery (the bound is not needed for a closed form).
NearestWall CappedCylinderWall(const Eigen::Vector3d& p, double = 0.0)
{
  return CappedCylinderAt(p);
}

bool InCylinder(const Eigen::Vector3d& p)
{
  return std::hypot(p.x(), p.y()) < kRadius && p.z() > 0.0 && p.z() < kLength;
}

std::vector<Eigen::Vector3d> AxisPoints(double from, double to, int count, double offsetX = 0.0)
{
  std::vector<Eigen::Vector3d> points;
  for (int n = 0; n < count; ++n) {
    points.emplace_back(offsetX, 0.0, from + (to - from) * n / (count - 1));
  }
  return points;
}

TEST(InscribedRadius, AlongTheAxisOfATubeIsItsRadiusUpToTheCaps)
{
  // The path runs from 0.1 to 39.9: its end points are 0.1 from the caps.
  const auto points = AxisPoints(0.1, kLength - 0.1, 200);
  const std::vector<double> equivalent(points.size(), kRadius);
  const auto radii = ComputeInscribedRadii(points, equivalent, CappedCylinderWall, InCylinder);
  ASSERT_EQ(radii.radius.size(), points.size());
  for (double r : radii.radius) {
    EXPECT_NEAR(r, kRadius, 1e-12);
  }
  EXPECT_EQ(radii.pointsOutside, 0);
  // The points within a radius of the caps had the cap nearest.
  int nearCap = 0;
  for (const auto& p : points) {
    nearCap += (p.z() < kRadius || kLength - p.z() < kRadius) ? 1 : 0;
  }
  EXPECT_EQ(radii.pointsHeldAtEnds, nearCap);
  EXPECT_GT(nearCap, 10);
}

TEST(InscribedRadius, WithoutTheEndRuleTheCapsCount)
{
  const auto points = AxisPoints(0.1, kLength - 0.1, 101);
  const std::vector<double> equivalent(points.size(), kRadius);
  mrnav::InscribedRadiusOptions options;
  options.endReach = 0.0;
  const auto radii =
    ComputeInscribedRadii(points, equivalent, CappedCylinderWall, InCylinder, options);
  for (std::size_t n = 0; n < points.size(); ++n) {
    EXPECT_NEAR(radii.radius[n], CappedCylinderWall(points[n]).distance, 1e-12);
  }
  EXPECT_NEAR(radii.radius.front(), 0.1, 1e-12);
  EXPECT_EQ(radii.pointsHeldAtEnds, 0);
}

TEST(InscribedRadius, OffTheAxisTheNearSideWallDecides)
{
  const auto points = AxisPoints(5.0, 35.0, 61, 0.7);
  const std::vector<double> equivalent(points.size(), kRadius);
  const auto radii = ComputeInscribedRadii(points, equivalent, CappedCylinderWall, InCylinder);
  for (double r : radii.radius) {
    EXPECT_NEAR(r, kRadius - 0.7, 1e-12);
  }
}

TEST(InscribedRadius, ANarrowingAheadInTheMiddleIsNeverHeld)
{
  // A stenosis ring at z = 20 seen from the axis: the nearest wall of the
  // points just before it lies ahead along the path, but they are far from
  // the path's ends, so it counts.
  const auto stenosis = [](const Eigen::Vector3d& p, double = 0.0) {
    NearestWall wall = CappedCylinderAt(p);
    const double ringRadius = 0.5;
    const Eigen::Vector3d ring(ringRadius, 0.0, 20.0);
    const double toRing = (ring - p).norm();
    if (toRing < wall.distance) {
      wall.distance = toRing;
      wall.direction = (ring - p) / toRing;
    }
    return wall;
  };
  const auto points = AxisPoints(1.0, 39.0, 77);
  const std::vector<double> equivalent(points.size(), kRadius);
  const auto radii = ComputeInscribedRadii(points, equivalent, stenosis, InCylinder);
  for (std::size_t n = 0; n < points.size(); ++n) {
    if (points[n].z() > kRadius * 2 + 1.0 && points[n].z() < kLength - kRadius * 2 - 1.0) {
      EXPECT_NEAR(radii.radius[n], stenosis(points[n]).distance, 1e-12) << "z " << points[n].z();
    }
  }
  const double smallest = *std::min_element(radii.radius.begin(), radii.radius.end());
  EXPECT_NEAR(smallest, 0.5, 1e-12);
}

TEST(InscribedRadius, PointsOutsideTheLumenHaveNoClearance)
{
  auto points = AxisPoints(5.0, 35.0, 31);
  points[10].x() = 2.5; // through the wall
  const std::vector<double> equivalent(points.size(), kRadius);
  const auto radii = ComputeInscribedRadii(points, equivalent, CappedCylinderWall, InCylinder);
  EXPECT_EQ(radii.pointsOutside, 1);
  EXPECT_EQ(radii.radius[10], 0.0);
  EXPECT_NEAR(radii.radius[11], kRadius, 1e-12);
}

TEST(InscribedRadius, RefusesInconsistentInput)
{
  const auto points = AxisPoints(5.0, 35.0, 5);
  EXPECT_THROW(ComputeInscribedRadii(points, { 1.0, 1.0 }, CappedCylinderWall, InCylinder),
               std::invalid_argument);
  EXPECT_THROW(
    ComputeInscribedRadii({ Eigen::Vector3d::Zero() }, { 1.0 }, CappedCylinderWall, InCylinder),
    std::invalid_argument);
  EXPECT_THROW(ComputeInscribedRadii(points, std::vector<double>(5, 1.0), {}, InCylinder),
               std::invalid_argument);
}

TEST(ClearanceCentring, PointsOffTheAxisOfATubeReturnToIt)
{
  // A smoothed centre 0.6 mm off the axis of a 2 mm tube (as on the inside
  // of a bend): away from the ends it climbs back to the axis; the seeds at
  // the ends stay; no point loses clearance or moves farther than allowed.
  const auto points = AxisPoints(5.0, 35.0, 61, 0.6);
  const std::vector<double> equivalent(points.size(), kRadius);
  double moved = 0.0;
  const auto centred =
    mrnav::CentreForClearance(points, equivalent, CappedCylinderWall, InCylinder, {}, &moved);
  ASSERT_EQ(centred.size(), points.size());
  EXPECT_EQ(centred.front(), points.front());
  EXPECT_EQ(centred.back(), points.back());
  EXPECT_NEAR(moved, 0.6, 0.05);
  for (std::size_t n = 0; n < points.size(); ++n) {
    EXPECT_GE(CappedCylinderAt(centred[n]).distance, CappedCylinderAt(points[n]).distance - 1e-12);
    EXPECT_LE((centred[n] - points[n]).norm(), 0.5 * kRadius + 1e-12);
    EXPECT_NEAR(centred[n].z(), points[n].z(), 1e-9) << "a move across the path only";
    if (points[n].z() > 5.0 + kRadius && points[n].z() < 35.0 - kRadius) {
      EXPECT_LT(std::hypot(centred[n].x(), centred[n].y()), 0.05) << "z " << points[n].z();
    }
  }
}

TEST(ClearanceCentring, AMoveIsBoundedByTheEquivalentRadius)
{
  // 1.5 mm off the axis with a reach of a quarter of 2 mm: at most 0.5 mm back.
  const auto points = AxisPoints(5.0, 35.0, 31, 1.5);
  const std::vector<double> equivalent(points.size(), kRadius);
  mrnav::ClearanceCentringOptions options;
  options.maxShiftFraction = 0.25;
  options.shiftSmoothingPasses = 0;
  const auto centred =
    mrnav::CentreForClearance(points, equivalent, CappedCylinderWall, InCylinder, options);
  for (std::size_t n = 0; n < points.size(); ++n) {
    EXPECT_LE((centred[n] - points[n]).norm(), 0.5 + 1e-9);
  }
  EXPECT_NEAR(centred[15].x(), 1.0, 0.02);
  EXPECT_THROW(mrnav::CentreForClearance(points, { 1.0 }, CappedCylinderWall, InCylinder),
               std::invalid_argument);
}

TEST(InscribedRadius, PointsSplitOverThreadsGiveTheSameRadiiAndCentres)
{
  // The queries of both stages on real threads, in ranges of 7 points
  // (std::thread each, run in reverse order): every result is the serial
  // one, bit for bit.
  const auto points = AxisPoints(0.1, kLength - 0.1, 203, 0.7);
  const std::vector<double> equivalent(points.size(), kRadius);
  const auto counted = [&](const Eigen::Vector3d& p, double) { return CappedCylinderAt(p); };
  const mrnav::PointRanges threads = [&](std::size_t count, const auto& body) {
    std::vector<std::thread> running;
    for (std::size_t end = count; end > 0;) {
      const std::size_t begin = end > 7 ? end - 7 : 0;
      running.emplace_back(body, begin, end);
      end = begin;
    }
    for (std::thread& thread : running)
      thread.join();
  };
  const auto inside = [&](const Eigen::Vector3d& p) { return InCylinder(p); };
  mrnav::InscribedRadiusOptions split;
  split.ranges = threads;
  const auto serial = ComputeInscribedRadii(points, equivalent, counted, inside);
  const auto parallel = ComputeInscribedRadii(points, equivalent, counted, inside, split);
  EXPECT_EQ(parallel.radius, serial.radius);
  EXPECT_EQ(parallel.pointsOutside, serial.pointsOutside);
  EXPECT_EQ(parallel.pointsHeldAtEnds, serial.pointsHeldAtEnds);
  EXPECT_GT(serial.pointsHeldAtEnds, 0);

  mrnav::ClearanceCentringOptions centring;
  centring.ranges = threads;
  double movedSerial = 0.0, movedParallel = 0.0;
  const auto one = mrnav::CentreForClearance(points, equivalent, counted, inside, {}, &movedSerial);
  const auto many =
    mrnav::CentreForClearance(points, equivalent, counted, inside, centring, &movedParallel);
  EXPECT_EQ(many, one);
  EXPECT_EQ(movedParallel, movedSerial);
  EXPECT_GT(movedSerial, 0.5);
}

} // namespace
