// The centerline pipeline of the core (CenterlineExtraction.h) with plain
// volume operations instead of VTK's: on noisy phantoms of known geometry it
// finds the true centerline and radius; each stage's contract (the seeds'
// errors, the cost, the radius back-fill, the sampling stride of Frangi's c)
// holds on its own; and a threaded loop gives the serial answer exactly.
#include "CenterlineExtraction.h"
#include "VesselPhantom.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <thread>

namespace {

using mrnav::VoxelGrid;

/// Separable Gaussian, the kernel cut at 3 sigma and renormalised at the
/// borders.
std::vector<float> PlainGaussian(const VoxelGrid& grid, mrnav::VoxelValues in, double sigma)
{
  std::vector<float> out(in.begin(), in.end());
  for (int axis = 0; axis < 3; ++axis) {
    const double s = sigma / grid.spacing[axis];
    const int radius = static_cast<int>(std::ceil(3.0 * s));
    std::vector<double> kernel(2 * radius + 1);
    for (int k = -radius; k <= radius; ++k) {
      kernel[k + radius] = std::exp(-0.5 * k * k / (s * s));
    }
    const std::vector<float> source = out;
    for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
      const auto ijk = grid.Ijk(v);
      double sum = 0.0, weight = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        auto n = ijk;
        n[axis] += k;
        if (grid.Contains(n[0], n[1], n[2])) {
          sum += kernel[k + radius] * source[grid.Index(n[0], n[1], n[2])];
          weight += kernel[k + radius];
        }
      }
      out[v] = static_cast<float>(sum / weight);
    }
  }
  return out;
}

/// Exact distance to the nearest outside voxel, searched in a box of
/// `reach` (grid units) around each mask voxel: enough for these phantoms.
std::vector<double> PlainDistance(const VoxelGrid& grid,
                                  const std::vector<unsigned char>& mask,
                                  double reach)
{
  std::vector<double> out(mask.size(), 0.0);
  int half[3];
  for (int axis = 0; axis < 3; ++axis) {
    half[axis] = static_cast<int>(std::ceil(reach / grid.spacing[axis]));
  }
  for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
    if (!mask[v]) {
      continue;
    }
    const auto ijk = grid.Ijk(v);
    double best = std::numeric_limits<double>::infinity();
    for (int k = -half[2]; k <= half[2]; ++k) {
      for (int j = -half[1]; j <= half[1]; ++j) {
        for (int i = -half[0]; i <= half[0]; ++i) {
          const int n[3] = { ijk[0] + i, ijk[1] + j, ijk[2] + k };
          if (grid.Contains(n[0], n[1], n[2]) && !mask[grid.Index(n[0], n[1], n[2])]) {
            best = std::min(best, Eigen::Vector3d(i, j, k).cwiseProduct(grid.spacing).norm());
          }
        }
      }
    }
    out[v] = std::isfinite(best) ? best : reach;
  }
  return out;
}

mrnav::VolumeOperations PlainOperations(double reach)
{
  mrnav::VolumeOperations operations;
  operations.gaussianSmooth = PlainGaussian;
  operations.distanceToOutside = [reach](const VoxelGrid& grid,
                                         const std::vector<unsigned char>& mask) {
    return PlainDistance(grid, mask, reach);
  };
  return operations;
}

struct Phantom
{
  mrnav::VesselPhantomResult image;
  VoxelGrid grid;
  /// The true centerline in the grid frame (mm), and its radius (mm).
  std::vector<std::vector<Eigen::Vector3d>> truth;
  std::vector<std::vector<double>> truthRadius;
};

Phantom MakePhantom(mrnav::PhantomShape shape)
{
  mrnav::VesselPhantomParameters parameters;
  parameters.shape = shape;
  Phantom phantom;
  phantom.image = mrnav::MakeVesselPhantom(parameters);
  phantom.grid.dimensions = phantom.image.dimensions;
  phantom.grid.spacing = phantom.image.spacing_m * 1e3;
  for (const auto& path : phantom.image.centerline) {
    std::vector<Eigen::Vector3d> points;
    std::vector<double> radius;
    for (std::size_t n = 0; n < path.points_m.size(); ++n) {
      points.push_back(
        phantom.image.PatientToIndex(path.points_m[n]).cwiseProduct(phantom.grid.spacing));
      radius.push_back(path.radius_m[n] * 1e3);
    }
    phantom.truth.push_back(points);
    phantom.truthRadius.push_back(radius);
  }
  return phantom;
}

mrnav::CenterlineSeed Seed(const Eigen::Vector3d& point, const std::string& name)
{
  mrnav::CenterlineSeed seed;
  seed.point = point;
  seed.description = name;
  return seed;
}

/// Distance from `p` to the polyline, and the index of its nearest vertex.
std::pair<double, std::size_t> ToPolyline(const std::vector<Eigen::Vector3d>& line,
                                          const Eigen::Vector3d& p)
{
  double best = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t n = 0; n + 1 < line.size(); ++n) {
    const Eigen::Vector3d d = line[n + 1] - line[n];
    const double t = std::clamp((p - line[n]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double distance = (line[n] + t * d - p).norm();
    if (distance < best) {
      best = distance;
      at = t < 0.5 ? n : n + 1;
    }
  }
  return { best, at };
}

class CenterlineOnPhantoms : public ::testing::TestWithParam<mrnav::PhantomShape>
{};

TEST_P(CenterlineOnPhantoms, FollowsTheTrueCenterlineWithItsRadius)
{
  const Phantom phantom = MakePhantom(GetParam());
  std::vector<mrnav::CenterlineSeed> seeds = { Seed(phantom.truth[0].front(), "the source") };
  for (std::size_t t = 0; t < phantom.truth.size(); ++t) {
    seeds.push_back(Seed(phantom.truth[t].back(), "target " + std::to_string(t + 1)));
  }
  const mrnav::CenterlineOptions options;
  const mrnav::CenterlineExtraction found = mrnav::ExtractCenterlines(
    phantom.grid, phantom.image.intensities, seeds, options, PlainOperations(6.0));
  ASSERT_EQ(found.paths.size(), phantom.truth.size());
  // Between the lumen (1000) and the tissue (200), whatever the noise.
  EXPECT_GT(found.threshold, 350.0);
  EXPECT_LT(found.threshold, 850.0);
  // Where two paths part, the centerline cuts the carina: the largest
  // distance leaves out 2.5 trunk radii around the branch point.
  Eigen::Vector3d branchPoint = Eigen::Vector3d::Constant(1e9);
  double branchReach = 0.0;
  if (phantom.truth.size() > 1) {
    std::size_t shared = 0;
    while (shared + 1 < phantom.truth[0].size() &&
           (phantom.truth[0][shared + 1] - phantom.truth[1][shared + 1]).norm() < 1e-9) {
      ++shared;
    }
    branchPoint = phantom.truth[0][shared];
    branchReach = 2.5 * phantom.truthRadius[0][shared];
  }
  for (std::size_t t = 0; t < found.paths.size(); ++t) {
    const mrnav::CenteredPath& path = found.paths[t];
    ASSERT_GT(path.points.size(), 20u);
    EXPECT_LT((path.points.front() - phantom.truth[t].front()).norm(), 1.5);
    EXPECT_LT((path.points.back() - phantom.truth[t].back()).norm(), 1.5);
    double sumDistance = 0.0, worstDistance = 0.0, sumRadiusError = 0.0;
    int radiusCount = 0;
    for (std::size_t n = 0; n < path.points.size(); ++n) {
      const auto [distance, nearest] = ToPolyline(phantom.truth[t], path.points[n]);
      sumDistance += distance;
      if ((path.points[n] - branchPoint).norm() > branchReach) {
        worstDistance = std::max(worstDistance, distance);
      }
      // The radius away from the ends (the caps) and the branch point.
      if (n > path.points.size() / 10 && n < path.points.size() * 9 / 10) {
        sumRadiusError += std::abs(path.radius[n] - phantom.truthRadius[t][nearest]) /
                          phantom.truthRadius[t][nearest];
        ++radiusCount;
      }
    }
    const double meanDistance = sumDistance / path.points.size();
    std::cout << mrnav::PhantomShapeName(GetParam()) << " path " << t << ": mean distance "
              << meanDistance << " mm, largest " << worstDistance << " mm, radius error "
              << 100.0 * sumRadiusError / radiusCount << " %\n";
    EXPECT_LT(meanDistance, 0.25) << "mean distance to the true centerline (mm), path " << t;
    EXPECT_LT(worstDistance, 0.6) << "largest distance (mm), path " << t;
    EXPECT_LT(sumRadiusError / radiusCount, 0.08) << "mean relative radius error, path " << t;
  }
  // The bed followed is the tube: the lumen component has the tube's volume
  // to within a fifth (the truth's length times pi r^2).
  double truthVolume = 0.0;
  for (std::size_t n = 0; n + 1 < phantom.truth[0].size(); ++n) {
    const double r = phantom.truthRadius[0][n];
    truthVolume += (phantom.truth[0][n + 1] - phantom.truth[0][n]).norm() * M_PI * r * r;
  }
  if (GetParam() != mrnav::PhantomShape::Bifurcation) {
    const double voxelVolume = phantom.grid.spacing.prod();
    const double componentVolume =
      voxelVolume * std::count(found.component.begin(), found.component.end(), 1);
    EXPECT_NEAR(componentVolume / truthVolume, 1.0, 0.2);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         CenterlineOnPhantoms,
                         ::testing::Values(mrnav::PhantomShape::Straight,
                                           mrnav::PhantomShape::SCurve,
                                           mrnav::PhantomShape::Bifurcation));

TEST(CenterlineStages, RegionHoldsTheVesselAndChangesNothingOnIt)
{
  // A wide field of view (80 x 80 mm) around a 3 mm tube, and a second
  // bright tube far from it that the seeds do not join.
  mrnav::VesselPhantomParameters parameters;
  parameters.shape = mrnav::PhantomShape::SCurve;
  parameters.dimensions = { 160, 160, 40 };
  mrnav::VesselPhantomResult image = mrnav::MakeVesselPhantom(parameters);
  VoxelGrid grid;
  grid.dimensions = image.dimensions;
  grid.spacing = image.spacing_m * 1e3;
  for (int k = 0; k < grid.dimensions[2]; ++k) {
    for (int j = 0; j < 8; ++j) {
      for (int i = 0; i < 8; ++i) {
        image.intensities[grid.Index(150 + i - 4, 150 + j - 4, k)] = 1000.0f;
      }
    }
  }
  std::vector<Eigen::Vector3d> truth;
  for (const Eigen::Vector3d& p : image.centerline[0].points_m) {
    truth.push_back(image.PatientToIndex(p).cwiseProduct(grid.spacing));
  }
  const std::vector<mrnav::CenterlineSeed> seeds = { Seed(truth.front(), "the source"),
                                                     Seed(truth.back(), "target 1") };
  mrnav::CenterlineOptions restricted, whole;
  whole.restrictToVessel = false;
  const mrnav::VoxelBox region =
    mrnav::RegionAroundSeeds(grid, image.intensities, seeds, restricted);
  const double fraction = static_cast<double>(region.VoxelCount()) / grid.VoxelCount();
  EXPECT_LT(fraction, 0.45);
  EXPECT_LT(region.last[0], 140) << "the far tube is left out";
  // The region holds the vessel with the largest scale's reach (9 mm) around.
  const double radius = 1e3 * parameters.radius_m;
  for (const Eigen::Vector3d& p : truth) {
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_LE(region.first[axis] * grid.spacing[axis], p[axis] - radius - 9.0);
      EXPECT_GE(region.last[axis] * grid.spacing[axis], p[axis] + radius + 9.0);
    }
  }
  const auto operations = PlainOperations(6.0);
  const auto inRegion =
    mrnav::ExtractCenterlines(grid, image.intensities, seeds, restricted, operations);
  const auto inWhole = mrnav::ExtractCenterlines(grid, image.intensities, seeds, whole, operations);
  EXPECT_TRUE(inRegion.region == region);
  EXPECT_TRUE(inWhole.region == mrnav::VoxelBox::Whole(grid));
  EXPECT_NEAR(inRegion.threshold, inWhole.threshold, 0.03 * inWhole.threshold);
  ASSERT_EQ(inRegion.paths.size(), 1u);
  double worst = 0.0;
  for (const Eigen::Vector3d& p : inRegion.paths[0].points) {
    worst = std::max(worst, ToPolyline(inWhole.paths[0].points, p).first);
  }
  EXPECT_LT(worst, 0.05) << "mm between the paths found in the region and in the whole image";
  // The vascular bed is the whole image's either way: the same voxels to
  // within the thresholds' difference, and none of the far tube.
  const auto bedVoxels = [](const std::vector<unsigned char>& bed) {
    return static_cast<double>(std::count(bed.begin(), bed.end(), 1));
  };
  EXPECT_NEAR(bedVoxels(inRegion.component),
              bedVoxels(inWhole.component),
              0.03 * bedVoxels(inWhole.component));
  EXPECT_EQ(inRegion.component[grid.Index(150, 150, 20)], 0);
}

TEST(CenterlineStages, RegionStaysSmallWhenTheVesselIsATinyPartOfTheImage)
{
  // A 1 mm vessel in a 120 x 120 mm field of view: 0.02 % of the voxels, so
  // that Otsu on the whole histogram splits the background's noise.
  mrnav::VesselPhantomParameters parameters;
  parameters.shape = mrnav::PhantomShape::Straight;
  parameters.dimensions = { 240, 240, 40 };
  parameters.radius_m = 1.0e-3;
  const mrnav::VesselPhantomResult image = mrnav::MakeVesselPhantom(parameters);
  VoxelGrid grid;
  grid.dimensions = image.dimensions;
  grid.spacing = image.spacing_m * 1e3;
  const auto& truth = image.centerline[0].points_m;
  const std::vector<mrnav::CenterlineSeed> seeds = {
    Seed(image.PatientToIndex(truth.front()).cwiseProduct(grid.spacing), "the source"),
    Seed(image.PatientToIndex(truth.back()).cwiseProduct(grid.spacing), "target 1")
  };
  const mrnav::VoxelBox region =
    mrnav::RegionAroundSeeds(grid, image.intensities, seeds, mrnav::CenterlineOptions{});
  EXPECT_LT(static_cast<double>(region.VoxelCount()) / grid.VoxelCount(), 0.1);
}

TEST(CenterlineStages, RegionIsTheWholeImageWhenASeedIsOffTheFirstLumen)
{
  const Phantom phantom = MakePhantom(mrnav::PhantomShape::Straight);
  const Eigen::Vector3d beside = phantom.truth[0].front() + Eigen::Vector3d(12.0, 0.0, 0.0);
  const mrnav::CenterlineOptions options;
  EXPECT_TRUE(mrnav::RegionAroundSeeds(phantom.grid,
                                       phantom.image.intensities,
                                       { Seed(beside, "s"), Seed(phantom.truth[0].back(), "t") },
                                       options) == mrnav::VoxelBox::Whole(phantom.grid));
}

TEST(CenterlineStages, SeedOffTheLumenSaysHowFarTheLumenIs)
{
  const Phantom phantom = MakePhantom(mrnav::PhantomShape::Straight);
  const mrnav::CenterlineOptions options;
  const std::vector<unsigned char> lumen = mrnav::LumenMask(phantom.image.intensities, 600.0);
  // 8 mm beside the tube's axis (radius 3 mm): the lumen is about 5 mm away.
  const Eigen::Vector3d beside = phantom.truth[0].front() + Eigen::Vector3d(8.0, 0.0, 0.0);
  try {
    mrnav::PlaceSeeds(
      phantom.grid,
      lumen,
      { Seed(beside, "the source (here)"), Seed(phantom.truth[0].back(), "target 1") },
      600.0,
      options);
    FAIL() << "a seed 5 mm off the lumen was placed";
  } catch (const mrnav::CenterlineError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("the source (here) is not in a vessel (threshold 600)"),
              std::string::npos)
      << message;
    const double away = std::stod(message.substr(message.find("is ", message.find("nearest")) + 3));
    EXPECT_NEAR(away, 5.0, 0.8) << message;
  }
}

TEST(CenterlineStages, SeedOffTheLumenSaysWhereTheLumenIsAndWhatWasMeant)
{
  const Phantom phantom = MakePhantom(mrnav::PhantomShape::Straight);
  mrnav::CenterlineOptions options;
  options.describePoint = [](const Eigen::Vector3d& p) {
    return "[" + std::to_string(static_cast<int>(std::lround(p.x()))) + "]";
  };
  const std::vector<unsigned char> lumen = mrnav::LumenMask(phantom.image.intensities, 600.0);
  const Eigen::Vector3d axis = phantom.truth[0].front();
  mrnav::CenterlineSeed source = Seed(axis + Eigen::Vector3d(8.0, 0.0, 0.0), "the source");
  // The point on the axis is what the user meant; one outside the image, and
  // one beside the tube too, are not said to be.
  source.alternatives = { { axis, "the point as meant" },
                          { Eigen::Vector3d(-1e6, 0.0, 0.0), "far outside" },
                          { axis + Eigen::Vector3d(9.0, 0.0, 0.0), "beside" } };
  mrnav::CenterlineOptions surface = options;
  surface.surfaceDistanceInput = true;
  for (const mrnav::CenterlineOptions& o : { options, surface }) {
    try {
      mrnav::PlaceSeeds(
        phantom.grid, lumen, { source, Seed(phantom.truth[0].back(), "target 1") }, 600.0, o);
      FAIL() << "a seed 5 mm off the lumen was placed";
    } catch (const mrnav::CenterlineError& error) {
      const std::string message = error.what();
      // The nearest lumen voxel lies about 5 mm from the seed, towards the axis.
      const std::string nearest =
        "[" + std::to_string(static_cast<int>(std::lround(axis.x() + 3.0))) + "]";
      const std::string nearestNext =
        "[" + std::to_string(static_cast<int>(std::lround(axis.x() + 2.5))) + "]";
      EXPECT_TRUE(message.find("away, at " + nearest) != std::string::npos ||
                  message.find("away, at " + nearestNext) != std::string::npos)
        << message;
      EXPECT_NE(message.find("; the point as meant, [" +
                             std::to_string(static_cast<int>(std::lround(axis.x()))) +
                             "], lies in a vessel"),
                std::string::npos)
        << message;
      EXPECT_EQ(message.find("far outside"), std::string::npos) << message;
      EXPECT_EQ(message.find("beside"), std::string::npos) << message;
      // A surface's level (its signed distance's 0) is not a threshold to show.
      EXPECT_EQ(message.find("threshold") == std::string::npos, o.surfaceDistanceInput) << message;
    }
  }
}

TEST(CenterlineStages, TargetInAnotherVesselIsNotConnectedToTheSource)
{
  VoxelGrid grid;
  grid.dimensions = { 20, 20, 10 };
  std::vector<unsigned char> lumen(grid.VoxelCount(), 0);
  for (int k = 0; k < 10; ++k) {
    lumen[grid.Index(5, 5, k)] = 1;   // one vessel
    lumen[grid.Index(14, 14, k)] = 1; // another, apart from it
  }
  const mrnav::CenterlineOptions options;
  try {
    mrnav::PlaceSeeds(grid,
                      lumen,
                      { Seed(Eigen::Vector3d(5, 5, 0), "the source"),
                        Seed(Eigen::Vector3d(14, 14, 9), "target 1") },
                      1.0,
                      options);
    FAIL() << "a target in another vessel was joined to the source";
  } catch (const mrnav::CenterlineError& error) {
    EXPECT_NE(std::string(error.what()).find("target 1 is not connected to the source"),
              std::string::npos)
      << error.what();
  }
  const mrnav::PlacedSeeds placed = mrnav::PlaceSeeds(
    grid,
    lumen,
    { Seed(Eigen::Vector3d(5, 5, 0), "the source"), Seed(Eigen::Vector3d(5, 6, 9), "target 1") },
    1.0,
    options);
  EXPECT_EQ(placed.source, grid.Index(5, 5, 0));
  ASSERT_EQ(placed.targets.size(), 1u);
  EXPECT_EQ(placed.targets[0], grid.Index(5, 5, 9)); // the nearest voxel, 1 away
  EXPECT_EQ(std::count(placed.component.begin(), placed.component.end(), 1), 10);
}

TEST(CenterlineStages, CostIsLowestOnTheDeepestLineAndBlockedOutside)
{
  VoxelGrid grid;
  grid.dimensions = { 5, 1, 1 };
  const std::vector<unsigned char> component = { 0, 1, 1, 1, 0 };
  mrnav::VolumeOperations operations;
  operations.distanceToOutside = [](const VoxelGrid&, const std::vector<unsigned char>&) {
    return std::vector<double>{ 7.0, 1.0, 2.0, 1.0, 7.0 }; // outside values are ignored
  };
  mrnav::CenterlineOptions options;
  options.costFloor = 0.25;
  const mrnav::WallCost cost = mrnav::WallDistanceCost(grid, component, options, operations);
  EXPECT_EQ(cost.wallDistance[0], 0.0);
  EXPECT_EQ(cost.wallDistance[2], 2.0);
  EXPECT_TRUE(std::isinf(cost.costPerLength[0]));
  EXPECT_TRUE(std::isinf(cost.costPerLength[4]));
  EXPECT_FLOAT_EQ(cost.costPerLength[2], 1.0f / 1.25f);           // depth 1
  EXPECT_FLOAT_EQ(cost.costPerLength[1], 1.0f / (0.25f + 0.25f)); // depth 1/2
}

TEST(CenterlineStages, UnfittedRadiiTakeTheNearestFittedOne)
{
  mrnav::CenteredPath path;
  path.points.assign(6, Eigen::Vector3d::Zero());
  path.radius = { 9, 9, 2, 9, 3, 9 };
  path.fitted = { false, false, true, false, true, false };
  mrnav::FillUnfittedRadii(path);
  // Ties go to the earlier point (index 3 sits between 2 and 4).
  EXPECT_EQ(path.radius, (std::vector<double>{ 2, 2, 2, 2, 3, 3 }));
}

TEST(CenterlineStages, ContrastStrideOnlyChangesFrangisC)
{
  const Phantom phantom = MakePhantom(mrnav::PhantomShape::SCurve);
  const auto operations = PlainOperations(6.0);
  mrnav::CenterlineOptions every, sparse;
  every.contrastSampleStride = 1;
  every.numberOfScales = sparse.numberOfScales = 1;
  sparse.contrastSampleStride = 7;
  const auto all =
    mrnav::MultiScaleVesselness(phantom.grid, phantom.image.intensities, every, operations);
  const auto some =
    mrnav::MultiScaleVesselness(phantom.grid, phantom.image.intensities, sparse, operations);
  // The same c given explicitly: the stride no longer matters at all.
  every.frangi.c = sparse.frangi.c = 50.0;
  EXPECT_EQ(
    mrnav::MultiScaleVesselness(phantom.grid, phantom.image.intensities, every, operations),
    mrnav::MultiScaleVesselness(phantom.grid, phantom.image.intensities, sparse, operations));
  // Sampled, c is at most the full one, so responses only grow, and little.
  double worst = 0.0;
  for (std::size_t v = 0; v < all.size(); ++v) {
    EXPECT_GE(some[v] + 1e-6f, all[v]);
    worst = std::max(worst, static_cast<double>(some[v] - all[v]));
  }
  EXPECT_LT(worst, 0.1);
}

TEST(CenterlineStages, ThreadedLoopGivesTheSerialAnswer)
{
  const Phantom phantom = MakePhantom(mrnav::PhantomShape::SCurve);
  auto serial = PlainOperations(6.0);
  auto threaded = serial;
  threaded.parallelFor = [](std::int64_t count,
                            const std::function<void(std::int64_t, std::int64_t)>& body) {
    std::vector<std::thread> threads;
    const std::int64_t parts = 4;
    for (std::int64_t p = 0; p < parts; ++p) {
      threads.emplace_back(body, count * p / parts, count * (p + 1) / parts);
    }
    for (auto& thread : threads) {
      thread.join();
    }
  };
  const mrnav::CenterlineOptions options;
  EXPECT_EQ(
    mrnav::MultiScaleVesselness(phantom.grid, phantom.image.intensities, options, serial),
    mrnav::MultiScaleVesselness(phantom.grid, phantom.image.intensities, options, threaded));
}

TEST(CenterlineStages, InconsistentInputsAreRefused)
{
  VoxelGrid grid;
  grid.dimensions = { 4, 4, 4 };
  const std::vector<float> tooFew(10, 1.0f);
  const mrnav::CenterlineOptions options;
  EXPECT_THROW(mrnav::ExtractCenterlines(grid, tooFew, {}, options, PlainOperations(2.0)),
               std::invalid_argument);
  mrnav::CenterlineOptions badScales;
  badScales.minimumScale = 3.0;
  badScales.maximumScale = 1.0;
  const std::vector<float> values(64, 1.0f);
  EXPECT_THROW(mrnav::ExtractCenterlines(grid, values, {}, badScales, PlainOperations(2.0)),
               std::invalid_argument);
}

} // namespace
