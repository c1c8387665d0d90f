#include "CenterlineExtraction.h"

#include "LumenComponent.h"
#include "LumenSeeds.h"
#include "MinimalPath.h"
#include "OtsuThreshold.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <sstream>

namespace mrnav {

namespace {

using Clock = std::chrono::steady_clock;
double MillisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void CheckOptions(const CenterlineOptions& options)
{
  if (!(options.minimumScale > 0.0) || !(options.maximumScale >= options.minimumScale) ||
      options.numberOfScales < 1) {
    throw std::invalid_argument(
      "centerline: the vesselness scales must be positive, the maximum at least the minimum, and "
      "there must be at least one");
  }
  if (options.contrastSampleStride < 1 || !(options.costFloor > 0.0)) {
    throw std::invalid_argument(
      "centerline: the contrast sample stride must be >= 1 and the cost floor positive");
  }
}

} // namespace

VoxelGrid VoxelBox::Grid(const VoxelGrid& of) const
{
  VoxelGrid grid;
  grid.spacing = of.spacing;
  for (int axis = 0; axis < 3; ++axis) {
    grid.dimensions[axis] = last[axis] - first[axis] + 1;
  }
  return grid;
}

VoxelBox BoundingBox(const VoxelGrid& grid, const std::vector<unsigned char>& mask)
{
  VoxelBox box{ { grid.dimensions[0], grid.dimensions[1], grid.dimensions[2] }, { -1, -1, -1 } };
  for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
    if (mask[v]) {
      const auto ijk = grid.Ijk(v);
      for (int axis = 0; axis < 3; ++axis) {
        box.first[axis] = std::min(box.first[axis], ijk[axis]);
        box.last[axis] = std::max(box.last[axis], ijk[axis]);
      }
    }
  }
  return box;
}

VoxelBox Grown(const VoxelBox& box, const VoxelGrid& grid, const Eigen::Vector3d& margin)
{
  VoxelBox grown;
  for (int axis = 0; axis < 3; ++axis) {
    const int voxels = static_cast<int>(std::ceil(margin[axis] / grid.spacing[axis] - 1e-9));
    grown.first[axis] = std::max(0, box.first[axis] - voxels);
    grown.last[axis] = std::min(grid.dimensions[axis] - 1, box.last[axis] + voxels);
  }
  return grown;
}

namespace {

/// The median of the values, to 1/4096 of their range (a histogram: no
/// copy of a large image).
double ApproximateMedian(VoxelValues values)
{
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  const double lowest = *low, width = (static_cast<double>(*high) - lowest) / 4096.0;
  if (!(width > 0.0)) {
    return lowest;
  }
  std::vector<std::int64_t> counts(4096, 0);
  for (float v : values) {
    ++counts[std::min<std::int64_t>(4095, static_cast<std::int64_t>((v - lowest) / width))];
  }
  std::int64_t below = 0;
  for (int bin = 0; bin < 4096; ++bin) {
    below += counts[bin];
    if (2 * below >= static_cast<std::int64_t>(values.size())) {
      return lowest + (bin + 0.5) * width;
    }
  }
  return *high;
}

/// The brightest 3x3x3 mean within `radius` of `point`: the lumen's level
/// at a seed placed in or near the vessel, the noise averaged down.
double LumenIntensityNear(const VoxelGrid& grid,
                          VoxelValues values,
                          const Eigen::Vector3d& point,
                          double radius)
{
  double brightest = -std::numeric_limits<double>::infinity();
  int first[3], last[3];
  for (int axis = 0; axis < 3; ++axis) {
    first[axis] =
      std::max(1, static_cast<int>(std::floor((point[axis] - radius) / grid.spacing[axis])));
    last[axis] = std::min(grid.dimensions[axis] - 2,
                          static_cast<int>(std::ceil((point[axis] + radius) / grid.spacing[axis])));
  }
  for (int k = first[2]; k <= last[2]; ++k) {
    for (int j = first[1]; j <= last[1]; ++j) {
      for (int i = first[0]; i <= last[0]; ++i) {
        if ((grid.Position(grid.Index(i, j, k)) - point).norm() > radius) {
          continue;
        }
        double sum = 0.0;
        for (int dk = -1; dk <= 1; ++dk) {
          for (int dj = -1; dj <= 1; ++dj) {
            for (int di = -1; di <= 1; ++di) {
              sum += values[grid.Index(i + di, j + dj, k + dk)];
            }
          }
        }
        brightest = std::max(brightest, sum / 27.0);
      }
    }
  }
  return brightest;
}

} // namespace

VoxelBox RegionAroundSeeds(const VoxelGrid& grid,
                           VoxelValues values,
                           const std::vector<CenterlineSeed>& seeds,
                           const CenterlineOptions& options)
{
  const VoxelBox whole = VoxelBox::Whole(grid);
  if (seeds.size() < (options.findEnds ? 1u : 2u) || grid.dimensions[0] < 3 ||
      grid.dimensions[1] < 3 || grid.dimensions[2] < 3) {
    return whole;
  }
  // The first look's level: halfway from the background (the median: a
  // vessel is a small part of an angiogram) to the dimmest seed's lumen.
  // Otsu on the whole histogram would split the background's noise once the
  // vessel is a few hundredths of a percent of the image.
  double level = 0.0;
  if (!options.surfaceDistanceInput) {
    double dimmest = std::numeric_limits<double>::infinity();
    for (const CenterlineSeed& seed : seeds) {
      dimmest = std::min(
        dimmest, LumenIntensityNear(grid, values, seed.point, std::max(seed.tolerance, 1.0)));
    }
    const double background = ApproximateMedian(values);
    if (!(dimmest > background)) {
      return whole;
    }
    level = background + 0.5 * (dimmest - background);
  }
  const std::vector<unsigned char> lumen = LumenMask(values, level);
  const std::int64_t source =
    NearestLumenVoxel(grid, lumen, seeds.front().point, seeds.front().tolerance).voxel;
  if (source < 0) {
    return whole;
  }
  // The margin: the largest smoothing's kernel (3 sigma), the Hessian's and
  // the centring's stencils, and a lumen somewhat wider at the final level.
  const double smoothingReach =
    options.surfaceDistanceInput || !options.useVesselness ? 0.0 : 3.0 * options.maximumScale;
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(smoothingReach) + 3.0 * grid.spacing;
  if (options.findEnds) {
    // Every end of the lumen is wanted: the box of the source's whole
    // component (26-connected, as the final stages' component).
    const std::vector<unsigned char> component = ConnectedComponent(grid, lumen, source);
    VoxelBox region{ { grid.dimensions[0], grid.dimensions[1], grid.dimensions[2] },
                     { -1, -1, -1 } };
    for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
      if (!component[static_cast<std::size_t>(v)])
        continue;
      const auto ijk = grid.Ijk(v);
      for (int axis = 0; axis < 3; ++axis) {
        region.first[axis] = std::min(region.first[axis], ijk[axis]);
        region.last[axis] = std::max(region.last[axis], ijk[axis]);
      }
    }
    return Grown(region, grid, margin);
  }
  std::vector<std::int64_t> targets;
  for (std::size_t n = 1; n < seeds.size(); ++n) {
    const std::int64_t target =
      NearestLumenVoxel(grid, lumen, seeds[n].point, seeds[n].tolerance).voxel;
    if (target < 0) {
      return whole;
    }
    targets.push_back(target);
  }

  // Breadth first through the lumen's face neighbours (the components'
  // connectivity) from the source until every target is reached: a shortest
  // path in steps, which hugs the walls at bends (the chords below widen it
  // again). One byte per voxel says which neighbour it was reached from.
  const std::int64_t strides[3] = {
    1, grid.dimensions[0], static_cast<std::int64_t>(grid.dimensions[0]) * grid.dimensions[1]
  };
  std::vector<unsigned char> from(static_cast<std::size_t>(grid.VoxelCount()), 0);
  std::vector<std::int64_t> queue{ source };
  from[source] = 7; // the source: reached from nowhere
  std::size_t head = 0, unreached = static_cast<std::size_t>(std::count_if(
                          targets.begin(), targets.end(), [&](auto t) { return t != source; }));
  while (head < queue.size() && unreached > 0) {
    const std::int64_t v = queue[head++];
    const auto ijk = grid.Ijk(v);
    for (int axis = 0; axis < 3; ++axis) {
      for (int step : { -1, 1 }) {
        const int next = ijk[axis] + step;
        if (next < 0 || next >= grid.dimensions[axis]) {
          continue;
        }
        const std::int64_t w = v + step * strides[axis];
        if (!lumen[w] || from[w]) {
          continue;
        }
        from[w] = static_cast<unsigned char>(1 + 2 * axis + (step > 0 ? 1 : 0));
        queue.push_back(w);
        for (std::int64_t t : targets) {
          unreached -= t == w ? 1 : 0;
        }
      }
    }
  }
  if (unreached > 0) {
    return whole;
  }
  queue = {};

  VoxelBox region{ { grid.dimensions[0], grid.dimensions[1], grid.dimensions[2] }, { -1, -1, -1 } };
  for (std::int64_t target : targets) {
    for (std::int64_t v = target;;) {
      const auto ijk = grid.Ijk(v);
      // The lumen's chords through this voxel along the three axes: the
      // longest may run along the vessel, the middle one spans its section
      // (for a vessel oblique to the grid too). A path that hugs a wall has
      // the rest of the vessel within that span, on any side.
      std::array<double, 3> chord{};
      for (int along = 0; along < 3; ++along) {
        int low = ijk[along], high = ijk[along];
        auto at = ijk;
        while (low > 0 && (at[along] = low - 1, lumen[grid.Index(at[0], at[1], at[2])])) {
          --low;
        }
        at = ijk;
        while (high < grid.dimensions[along] - 1 &&
               (at[along] = high + 1, lumen[grid.Index(at[0], at[1], at[2])])) {
          ++high;
        }
        chord[along] = (high - low + 1) * grid.spacing[along];
      }
      std::sort(chord.begin(), chord.end());
      for (int axis = 0; axis < 3; ++axis) {
        const int reach = static_cast<int>(std::ceil(chord[1] / grid.spacing[axis]));
        region.first[axis] = std::min(region.first[axis], ijk[axis] - reach);
        region.last[axis] = std::max(region.last[axis], ijk[axis] + reach);
      }
      if (from[v] == 7) {
        break; // the source
      }
      const int code = from[v] - 1;
      v -= (code % 2 ? 1 : -1) * strides[code / 2];
    }
  }
  return Grown(region, grid, margin);
}

std::vector<float> MultiScaleVesselness(const VoxelGrid& grid,
                                        VoxelValues values,
                                        const CenterlineOptions& options,
                                        const VolumeOperations& operations,
                                        const std::function<void(double)>& progress)
{
  CheckOptions(options);
  const std::int64_t count = grid.VoxelCount();
  std::vector<float> vesselness(count, 0.0f);
  const double candidateLevel = OtsuThreshold(values, {});
  std::vector<std::int64_t> candidates;
  for (std::int64_t v = 0; v < count; ++v) {
    if (values[v] >= candidateLevel) {
      candidates.push_back(v);
    }
  }
  const std::int64_t candidateCount = static_cast<std::int64_t>(candidates.size());
  const std::int64_t stride = options.contrastSampleStride;
  for (int s = 0; s < options.numberOfScales; ++s) {
    const double sigma =
      options.numberOfScales == 1
        ? options.minimumScale
        : options.minimumScale * std::pow(options.maximumScale / options.minimumScale,
                                          s / (options.numberOfScales - 1.0));
    const std::vector<float> smoothed = operations.gaussianSmooth(grid, values, sigma);
    // The largest over ranges is the same in any order: one lock per range.
    std::mutex largestLock;
    double largest = 0.0;
    operations.ForRanges(
      (candidateCount + stride - 1) / stride, [&](std::int64_t begin, std::int64_t end) {
        double local = 0.0;
        for (std::int64_t n = begin; n < end; ++n) {
          const std::int64_t v = candidates[stride * n];
          local = std::max(local, LargestHessianNorm(grid, smoothed, sigma, v, v + 1));
        }
        const std::lock_guard<std::mutex> hold(largestLock);
        largest = std::max(largest, local);
      });
    const double c = options.frangi.c > 0.0 ? options.frangi.c : 0.5 * largest;
    operations.ForRanges(candidateCount, [&](std::int64_t begin, std::int64_t end) {
      AccumulateFrangiVesselness(
        grid, smoothed, sigma, options.frangi, c, candidates, begin, end, vesselness);
    });
    if (progress) {
      progress((s + 1.0) / options.numberOfScales);
    }
  }
  return vesselness;
}

double LumenThreshold(const VoxelGrid& grid,
                      VoxelValues values,
                      const std::vector<float>& vesselness,
                      const CenterlineOptions& options,
                      const VolumeOperations& operations)
{
  if (options.surfaceDistanceInput) {
    return 0.0;
  }
  if (options.manualThreshold) {
    return options.threshold;
  }
  std::vector<float> weights;
  if (!vesselness.empty()) {
    weights = operations.gaussianSmooth(grid, vesselness, options.maximumScale);
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    if (!(total > 0.0)) {
      weights.clear();
    }
  }
  return OtsuThreshold(values, weights);
}

std::vector<unsigned char> LumenMask(VoxelValues values, double threshold)
{
  std::vector<unsigned char> lumen(values.size());
  for (std::size_t v = 0; v < values.size(); ++v) {
    lumen[v] = values[v] >= threshold ? 1 : 0;
  }
  return lumen;
}

namespace {

// " (threshold 123)" for an image; nothing for a surface's signed distance,
// whose level 0 says nothing to a user.
std::string LevelText(double threshold, const CenterlineOptions& options)
{
  if (options.surfaceDistanceInput) {
    return "";
  }
  std::ostringstream text;
  text << " (threshold " << threshold << ")";
  return text.str();
}

std::string PointText(const Eigen::Vector3d& point, const CenterlineOptions& options)
{
  if (options.describePoint) {
    return options.describePoint(point);
  }
  std::ostringstream text;
  text.precision(4);
  text << "(" << point.x() << ", " << point.y() << ", " << point.z() << ") mm in the image's frame";
  return text.str();
}

// "; <meaning> <point> lies in a vessel" for each alternative of the seed on
// `lumen`.
std::string AlternativesText(const VoxelGrid& grid,
                             const std::vector<unsigned char>& lumen,
                             const CenterlineSeed& seed,
                             const CenterlineOptions& options)
{
  std::ostringstream text;
  const Eigen::Vector3d size = grid.spacing.cwiseProduct(
    Eigen::Vector3d(grid.dimensions[0], grid.dimensions[1], grid.dimensions[2]));
  for (const CenterlineSeed::Alternative& alternative : seed.alternatives) {
    const Eigen::Vector3d& p = alternative.point;
    const bool near = p.allFinite() && (p.array() > -seed.tolerance).all() &&
                      (p.array() < size.array() + seed.tolerance).all();
    if (near && NearestLumenVoxel(grid, lumen, p, seed.tolerance).voxel >= 0) {
      text << "; " << alternative.meaning << ", " << PointText(p, options) << ", lies in a vessel";
    }
  }
  return text.str();
}

} // namespace

PlacedSeeds PlaceSeeds(const VoxelGrid& grid,
                       const std::vector<unsigned char>& lumen,
                       const std::vector<CenterlineSeed>& seeds,
                       double threshold,
                       const CenterlineOptions& options)
{
  if (seeds.empty() || (seeds.size() < 2 && !options.findEnds)) {
    throw std::invalid_argument("centerline: a source and at least one target are needed");
  }
  const double reportRadius = options.reportSearchRadius;
  PlacedSeeds placed;
  const CenterlineSeed& sourceSeed = seeds.front();
  placed.source = NearestLumenVoxel(grid, lumen, sourceSeed.point, sourceSeed.tolerance).voxel;
  if (placed.source < 0) {
    const SeedOnLumen nearest = NearestLumenVoxel(grid, lumen, sourceSeed.point, reportRadius);
    std::ostringstream text;
    text.precision(3);
    text << sourceSeed.description << " is not in a vessel" << LevelText(threshold, options)
         << ": ";
    if (nearest.voxel >= 0) {
      text << "the nearest lumen is " << nearest.distance << " mm away, at "
           << PointText(grid.Position(nearest.voxel), options);
    } else {
      text << "no lumen within " << reportRadius << " mm";
    }
    text << AlternativesText(grid, lumen, sourceSeed, options);
    throw CenterlineError(text.str());
  }
  placed.component = ConnectedComponent(grid, lumen, placed.source);

  for (std::size_t n = 1; n < seeds.size(); ++n) {
    const CenterlineSeed& seed = seeds[n];
    const SeedOnLumen target =
      NearestLumenVoxel(grid, placed.component, seed.point, seed.tolerance);
    if (target.voxel >= 0) {
      placed.targets.push_back(target.voxel);
      continue;
    }
    const SeedOnLumen anyLumen = NearestLumenVoxel(grid, lumen, seed.point, seed.tolerance);
    std::ostringstream text;
    text.precision(3);
    if (anyLumen.voxel >= 0) {
      text << seed.description << " is not connected to the source: it lies in a vessel that "
           << "the lumen" << LevelText(threshold, options) << " does not join to the source's";
    } else {
      const SeedOnLumen nearest =
        NearestLumenVoxel(grid, placed.component, seed.point, reportRadius);
      text << seed.description << " is not in a vessel" << LevelText(threshold, options) << ": ";
      if (nearest.voxel >= 0) {
        text << "the nearest lumen connected to the source is " << nearest.distance
             << " mm away, at " << PointText(grid.Position(nearest.voxel), options);
      } else {
        text << "no lumen connected to the source within " << reportRadius << " mm";
      }
      text << AlternativesText(grid, placed.component, seed, options);
    }
    throw CenterlineError(text.str());
  }
  return placed;
}

WallCost WallDistanceCost(const VoxelGrid& grid,
                          const std::vector<unsigned char>& component,
                          const CenterlineOptions& options,
                          const VolumeOperations& operations)
{
  CheckOptions(options);
  WallCost result;
  result.wallDistance = operations.distanceToOutside(grid, component);
  if (result.wallDistance.size() != component.size()) {
    throw std::invalid_argument("centerline: the distance transform returned the wrong size");
  }
  double deepest = 0.0;
  for (std::size_t v = 0; v < component.size(); ++v) {
    if (component[v]) {
      deepest = std::max(deepest, result.wallDistance[v]);
    } else {
      result.wallDistance[v] = 0.0;
    }
  }
  result.costPerLength.assign(component.size(), std::numeric_limits<float>::infinity());
  for (std::size_t v = 0; v < component.size(); ++v) {
    if (component[v]) {
      const double depth = result.wallDistance[v] / deepest;
      result.costPerLength[v] = static_cast<float>(1.0 / (options.costFloor + depth * depth));
    }
  }
  return result;
}

void FillUnfittedRadii(CenteredPath& path)
{
  const std::size_t size = path.points.size();
  for (std::size_t n = 0; n < size; ++n) {
    if (path.fitted[n]) {
      continue;
    }
    for (std::size_t offset = 1; offset < size; ++offset) {
      if (n >= offset && path.fitted[n - offset]) {
        path.radius[n] = path.radius[n - offset];
        break;
      }
      if (n + offset < size && path.fitted[n + offset]) {
        path.radius[n] = path.radius[n + offset];
        break;
      }
    }
  }
}

CenteredPath CentreVoxelPath(const VoxelGrid& grid,
                             VoxelValues values,
                             double threshold,
                             const std::vector<std::int64_t>& voxels,
                             const std::vector<double>& wallDistance,
                             const CenterlineOptions& options)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> guess;
  const double smallestGuess = 0.5 * grid.spacing.minCoeff();
  for (std::int64_t v : voxels) {
    points.push_back(grid.Position(v));
    guess.push_back(std::max(wallDistance[v], smallestGuess));
  }
  CenteredPath centred =
    CenterPathInLumen(grid, values, threshold, points, guess, options.centering);
  FillUnfittedRadii(centred);
  SmoothAlongPath(centred, options.smoothingLength, options.smoothingRadiusFraction);
  return centred;
}

namespace {

/// Whether `component` (over `box`'s own grid `region`) has a voxel on a
/// side of the box that is not a side of the whole grid.
bool ReachesInnerSide(const VoxelGrid& region,
                      const VoxelBox& box,
                      const VoxelGrid& grid,
                      const std::vector<unsigned char>& component)
{
  for (std::int64_t v = 0; v < region.VoxelCount(); ++v) {
    if (!component[static_cast<std::size_t>(v)])
      continue;
    const auto ijk = region.Ijk(v);
    for (int axis = 0; axis < 3; ++axis) {
      if ((ijk[axis] == 0 && box.first[axis] > 0) ||
          (ijk[axis] == region.dimensions[axis] - 1 && box.last[axis] < grid.dimensions[axis] - 1))
        return true;
    }
  }
  return false;
}

} // namespace

CenterlineExtraction ExtractCenterlines(
  const VoxelGrid& grid,
  VoxelValues values,
  const std::vector<CenterlineSeed>& seeds,
  const CenterlineOptions& options,
  const VolumeOperations& operations,
  const std::function<void(const char* stage, double fraction)>& progress)
{
  CheckOptions(options);
  if (static_cast<std::int64_t>(values.size()) != grid.VoxelCount() || values.empty()) {
    throw std::invalid_argument("centerline: the values do not fill the grid");
  }
  const auto report = [&](const char* stage, double fraction) {
    if (progress) {
      progress(stage, fraction);
    }
  };
  CenterlineExtraction result;

  Clock::time_point stage = Clock::now();
  report("Finding the vessel", 0.0);
  result.region = options.restrictToVessel ? RegionAroundSeeds(grid, values, seeds, options)
                                           : VoxelBox::Whole(grid);
  const bool cropped = !(result.region == VoxelBox::Whole(grid));
  const VoxelGrid region = result.region.Grid(grid);
  // The region's copy of the values is dropped while the distance map and
  // the paths take their memory, and made again for the centring
  // (cropRegionValues: the view of the values in the region, cropped anew
  // when dropped).
  std::vector<float> croppedValues;
  const auto cropRegionValues = [&]() -> VoxelValues {
    if (!cropped) {
      return values;
    }
    if (croppedValues.empty()) {
      croppedValues = result.region.Crop(grid, values);
    }
    return croppedValues;
  };
  VoxelValues regionValues = cropRegionValues();
  const Eigen::Vector3d offset = result.region.ToWhole(grid, Eigen::Vector3d::Zero());
  std::vector<CenterlineSeed> regionSeeds = seeds;
  for (CenterlineSeed& seed : regionSeeds) {
    seed.point -= offset;
    for (CenterlineSeed::Alternative& alternative : seed.alternatives) {
      alternative.point -= offset;
    }
  }
  // Errors name points of the whole grid.
  CenterlineOptions regionOptions = options;
  regionOptions.describePoint = [&options, offset](const Eigen::Vector3d& point) {
    return PointText(point + offset, options);
  };
  result.timings.region_ms = MillisecondsSince(stage);

  stage = Clock::now();
  std::vector<float> vesselness;
  if (options.useVesselness && !options.surfaceDistanceInput) {
    report("Vesselness", 0.05);
    vesselness = MultiScaleVesselness(region, regionValues, options, operations, [&](double done) {
      report("Vesselness", 0.05 + 0.45 * done);
    });
  }
  result.timings.vesselness_ms = MillisecondsSince(stage);

  stage = Clock::now();
  report("Lumen and seeds", 0.5);
  result.threshold = LumenThreshold(region, regionValues, vesselness, options, operations);
  std::vector<float>().swap(vesselness); // freed: `= {}` would keep its memory
  PlacedSeeds placed = PlaceSeeds(region,
                                  LumenMask(regionValues, result.threshold),
                                  regionSeeds,
                                  result.threshold,
                                  regionOptions);
  if (options.findEnds && cropped &&
      ReachesInnerSide(region, result.region, grid, placed.component)) {
    // The lumen at the final level runs on beyond the first look's box:
    // its ends may lie outside it, so the whole image is searched.
    CenterlineOptions whole = options;
    whole.restrictToVessel = false;
    return ExtractCenterlines(grid, values, seeds, whole, operations, progress);
  }
  std::vector<float>().swap(croppedValues);
  regionValues = {};
  result.timings.threshold_ms = MillisecondsSince(stage);

  {
    // The distance map, its cost and the paths' arrays are freed before the
    // whole image's flood fill below.
    stage = Clock::now();
    report("Distance to the wall", 0.6);
    const WallCost wall = WallDistanceCost(region, placed.component, options, operations);
    result.timings.distance_ms = MillisecondsSince(stage);
    std::vector<std::string> described;
    for (std::size_t t = 1; t < seeds.size(); ++t)
      described.push_back(seeds[t].description);
    // Per target: the voxels that take its path on to the way it closes a
    // loop with (the lumen's ends that meet another way), else none.
    std::vector<std::vector<std::int64_t>> closing(placed.targets.size());
    if (options.findEnds) {
      report("Finding the lumen's ends", 0.65);
      const LumenExtremities ends = FindLumenExtremities(
        region, placed.component, wall.wallDistance, placed.source, options.ends);
      result.foundEnds = static_cast<int>(ends.ends.size());
      result.endsTruncated = ends.truncated;
      result.endsBehind = ends.behind;
      for (std::size_t e = 0; e < ends.ends.size(); ++e) {
        const std::int64_t end = ends.ends[e];
        placed.targets.push_back(end);
        described.push_back("the lumen's end at " +
                            PointText(region.Position(end) + offset, options));
        std::vector<std::int64_t> on;
        if (ends.closures[e] >= 0) {
          on = ends.closureRuns[e];
          on.push_back(ends.closures[e]);
          ++result.loopsClosed;
        }
        closing.push_back(std::move(on));
      }
    }

    stage = Clock::now();
    report("Minimal paths", 0.7);
    const MinimalPathResult minimal =
      FindMinimalPaths(region, wall.costPerLength, placed.source, placed.targets);
    result.timings.minimalPath_ms = MillisecondsSince(stage);

    stage = Clock::now();
    report("Centring the paths", 0.85);
    regionValues = cropRegionValues();
    for (std::size_t t = 0; t < minimal.paths.size(); ++t) {
      if (minimal.paths[t].empty()) {
        throw CenterlineError(described[t] + " could not be reached from the source");
      }
      std::vector<std::int64_t> voxels = minimal.paths[t];
      if (!closing[t].empty()) {
        // The end that closes a loop lies at the wall by the way it meets
        // (the farthest voxel): the path leaves its way where it comes
        // as near the joint as that end, and runs straight to the joint.
        const std::int64_t joint = closing[t].back();
        const Eigen::Vector3d at = region.Position(joint);
        const double reach = (region.Position(voxels.back()) - at).norm();
        std::vector<std::int64_t> run;
        for (std::size_t n = 0; n < voxels.size(); ++n) {
          if ((region.Position(voxels[n]) - at).norm() <= reach &&
              StraightLumenRun(region, placed.component, voxels[n], joint, run)) {
            voxels.resize(n + 1);
            voxels.insert(voxels.end(), run.begin(), run.end());
            voxels.push_back(joint);
            break;
          }
        }
        if (voxels.back() != joint)
          voxels.insert(voxels.end(), closing[t].begin(), closing[t].end());
      }
      CenteredPath path =
        CentreVoxelPath(region, regionValues, result.threshold, voxels, wall.wallDistance, options);
      for (Eigen::Vector3d& point : path.points) {
        point += offset;
      }
      result.paths.push_back(std::move(path));
    }
    result.timings.centering_ms = MillisecondsSince(stage);
  }
  if (cropped) {
    // The vascular bed over the whole image, as without the region: the
    // flood fill at the final level is cheap (the smoothing was not).
    const auto ijk = region.Ijk(placed.source);
    const std::int64_t source = grid.Index(ijk[0] + result.region.first[0],
                                           ijk[1] + result.region.first[1],
                                           ijk[2] + result.region.first[2]);
    result.component = ConnectedComponent(grid, LumenMask(values, result.threshold), source);
  } else {
    result.component = std::move(placed.component);
  }
  report("Centring the paths", 1.0);
  return result;
}

} // namespace mrnav
