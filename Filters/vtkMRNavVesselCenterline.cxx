#include "vtkMRNavVesselCenterline.h"
#include "MRNavPieces.h"

#include "MRNavFailure.h"

#include "MRNavSurfaceVoxels.h"

#include "BoundaryLoops.h"
#include "CenterlineExtraction.h"
#include "CurvatureFit.h"
#include "CurveGeometry.h"
#include "InscribedRadius.h"
#include "PathInterpolant.h"
#include "RecursiveGaussian.h"
#include "SeedLumenDepth.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkImageEuclideanDistance.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkMRNavVesselCenterline);

namespace {

constexpr double kMetresPerMillimetre = 1e-3;
// How far to look for the nearest lumen when reporting a seed off the vessel.
constexpr double kReportSearchRadius_mm = 50.0;
// An open end is extended by its radius and this many voxels before its cap,
// so the cap is farther from the opening than the wall is.
constexpr double kExtensionMarginVoxels = 3.0;
// Surfaces without a voxel size: the first look's voxels across the box,
// the size when no seed is in the lumen, and the most voxels allowed.
constexpr double kCoarseVoxelsAcross = 128.0;
constexpr double kDefaultSurfaceVoxelSize = 0.5;
constexpr double kMaxAutomaticVoxels = 1.0e8;
constexpr int kMaxDeepestMoves = 1000;

using Clock = std::chrono::steady_clock;
double MillisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string FormatPoint(const double p[3])
{
  std::ostringstream text;
  text.precision(4);
  text << "(" << p[0] << ", " << p[1] << ", " << p[2] << ") mm";
  return text.str();
}

// The image's own frame: index (i, j, k) at (i, j, k) * spacing, in mm. All
// image computations run there; outputs are mapped to patient space once.
struct ImageFrame
{
  vtkImageData* image = nullptr;
  mrnav::VoxelGrid grid;
  int extentMin[3] = { 0, 0, 0 };

  Eigen::Vector3d ToFrame(const double patient[3]) const
  {
    double ijk[3];
    image->TransformPhysicalPointToContinuousIndex(patient, ijk);
    return Eigen::Vector3d(ijk[0] - extentMin[0], ijk[1] - extentMin[1], ijk[2] - extentMin[2])
      .cwiseProduct(grid.spacing);
  }
  bool Inside(const Eigen::Vector3d& q) const
  {
    for (int axis = 0; axis < 3; ++axis) {
      const double index = q[axis] / grid.spacing[axis];
      if (index < -0.5 || index > grid.dimensions[axis] - 0.5) {
        return false;
      }
    }
    return true;
  }
  Eigen::Vector3d ToPatient(const Eigen::Vector3d& q) const
  {
    double patient[3];
    image->TransformContinuousIndexToPhysicalPoint(q.x() / grid.spacing[0] + extentMin[0],
                                                   q.y() / grid.spacing[1] + extentMin[1],
                                                   q.z() / grid.spacing[2] + extentMin[2],
                                                   patient);
    return Eigen::Vector3d(patient[0], patient[1], patient[2]);
  }
  Eigen::Vector3d DirectionToPatient(const Eigen::Vector3d& v) const
  {
    const double* m = image->GetDirectionMatrix()->GetData();
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m) * v;
  }
};

/// `values` as the point scalars of `image`, named `name`.
template<typename ArrayType, typename ValueType>
vtkSmartPointer<vtkImageData> WithScalars(vtkSmartPointer<vtkImageData> image,
                                          const std::vector<ValueType>& values,
                                          const char* name)
{
  vtkNew<ArrayType> scalars;
  scalars->SetName(name);
  scalars->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), scalars->GetPointer(0));
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// An image with the same geometry as `like` and the given scalars.
template<typename ArrayType, typename ValueType>
vtkSmartPointer<vtkImageData> ImageLike(vtkImageData* like,
                                        const std::vector<ValueType>& values,
                                        const char* name)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(like);
  return WithScalars<ArrayType>(image, values, name);
}

/// An image on the core's grid (its own frame: origin 0, axes aligned), the
/// geometry VTK's filters need and all they use.
template<typename ArrayType, typename ValueType>
vtkSmartPointer<vtkImageData> ImageOnGrid(const mrnav::VoxelGrid& grid,
                                          const std::vector<ValueType>& values,
                                          const char* name)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(grid.dimensions[0], grid.dimensions[1], grid.dimensions[2]);
  image->SetSpacing(grid.spacing.data());
  return WithScalars<ArrayType>(image, values, name);
}

/// Gaussian smoothing (sigma in mm): VTK's sampled kernel along the axes
/// where sigma is under 4 voxels, the core's recursive filter along the
/// others, where the kernel would be long (RecursiveGaussian.h: 16
/// multiply-adds a voxel against 6 sigma + 1 taps), so the cost stays
/// linear in the voxels on finer images.
std::vector<float> GaussianSmoothed(const mrnav::VoxelGrid& grid,
                                    mrnav::VoxelValues values,
                                    double sigma_mm)
{
  std::array<double, 3> recursive{ 0.0, 0.0, 0.0 }, sampled{ 0.0, 0.0, 0.0 };
  for (int axis = 0; axis < 3; ++axis) {
    const double voxels = sigma_mm / grid.spacing[axis];
    (voxels >= mrnav::kRecursiveGaussianMinimumSigmaVoxels ? recursive : sampled)[axis] = voxels;
  }
  std::vector<float> smoothed(values.begin(), values.end());
  if (recursive[0] > 0.0 || recursive[1] > 0.0 || recursive[2] > 0.0) {
    mrnav::RecursiveGaussian(
      grid,
      smoothed,
      recursive,
      [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
        vtkSMPTools::For(
          0, static_cast<vtkIdType>(n), [&](vtkIdType begin, vtkIdType end) { body(begin, end); });
      });
  }
  if (!(sampled[0] > 0.0 || sampled[1] > 0.0 || sampled[2] > 0.0)) {
    return smoothed;
  }
  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(ImageOnGrid<vtkFloatArray>(grid, smoothed, "values"));
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(sampled[0], sampled[1], sampled[2]); // 0: that axis left alone
  smooth->SetRadiusFactors(3.0, 3.0, 3.0);
  smooth->Update();
  auto* out = vtkFloatArray::SafeDownCast(smooth->GetOutput()->GetPointData()->GetScalars());
  std::copy(out->GetPointer(0), out->GetPointer(0) + values.size(), smoothed.begin());
  return smoothed;
}

/// Euclidean distance (mm) of each mask voxel to the nearest voxel outside,
/// 0 outside (Saito's algorithm in VTK; it gives squared distances).
std::vector<double> DistanceToOutside(const mrnav::VoxelGrid& grid,
                                      const std::vector<unsigned char>& mask)
{
  vtkNew<vtkImageEuclideanDistance> distanceTransform;
  distanceTransform->SetInputData(ImageOnGrid<vtkUnsignedCharArray>(grid, mask, "Mask"));
  distanceTransform->ConsiderAnisotropyOn();
  distanceTransform->InitializeOn();
  distanceTransform->SetAlgorithmToSaitoCached();
  distanceTransform->Update();
  vtkDataArray* squared = distanceTransform->GetOutput()->GetPointData()->GetScalars();
  std::vector<double> distance(mask.size(), 0.0);
  for (std::size_t v = 0; v < mask.size(); ++v) {
    if (mask[v]) {
      distance[v] = std::sqrt(squared->GetComponent(static_cast<vtkIdType>(v), 0));
    }
  }
  return distance;
}

/// The lumen radius near a seed: from `start` (a medial voxel's centre of
/// the coarse look, inside), a pattern search for the deepest point on the
/// surface's own distance, halving its step from one coarse voxel to a
/// sixteenth, under the climb's rule (within 1.5 depths plus a voxel of the
/// seed, MedialVoxelNearSeed). The coarse voxel's centre alone sits up to
/// half a voxel off the axis, which would make the radius too small.
double DeepestNear(vtkImplicitPolyDataDistance* wall,
                   const Eigen::Vector3d& start,
                   const std::array<double, 3>& seedPoint,
                   double coarse)
{
  const Eigen::Vector3d seed(seedPoint[0], seedPoint[1], seedPoint[2]);
  Eigen::Vector3d best = start;
  const double insideSign = wall->EvaluateFunction(best.data()) < 0.0 ? -1.0 : 1.0;
  double depth = std::abs(wall->EvaluateFunction(best.data()));
  // Each move deepens; the bound on moves only guards against a surface
  // whose distance keeps rising by ever less.
  int moves = 0;
  for (double step = coarse; step > coarse / 16.0 && moves < kMaxDeepestMoves;) {
    bool moved = false;
    for (int direction = 0; direction < 27; ++direction) {
      const Eigen::Vector3d offset(direction % 3 - 1, (direction / 3) % 3 - 1, direction / 9 - 1);
      if (direction == 13) {
        continue; // no move
      }
      Eigen::Vector3d trial = best + step * offset.normalized();
      const double value = insideSign * wall->EvaluateFunction(trial.data());
      if (value > depth && (trial - seed).norm() <= 1.5 * value + coarse) {
        best = trial;
        depth = value;
        moved = true;
        ++moves;
      }
    }
    if (!moved) {
      step /= 2.0;
    }
  }
  return depth;
}

/// The voxel size of a surface's voxelisation when none is given: the
/// lumen radius at the seeds over kSurfaceVoxelsPerRadius, the radius found
/// on a coarse voxelisation (the medial voxel at each seed) and measured
/// there on the surface itself. Never so fine that the surface's box would
/// need more than kMaxAutomaticVoxels; `note` says so when it had to be.
double AutomaticSurfaceVoxelSize(vtkPolyData* closed,
                                 const std::vector<std::array<double, 3>>& seeds,
                                 double seedTolerance,
                                 std::string& note)
{
  double bounds[6];
  closed->GetBounds(bounds);
  const double extent =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  const double coarse = extent / kCoarseVoxelsAcross;
  std::string error;
  vtkSmartPointer<vtkImageData> look = mrnav::VoxeliseClosedSurface(closed, coarse, error);
  std::vector<double> radii;
  if (look) {
    mrnav::VoxelGrid grid;
    int dims[3];
    look->GetDimensions(dims);
    grid.dimensions = { dims[0], dims[1], dims[2] };
    grid.spacing = Eigen::Vector3d::Constant(coarse);
    const Eigen::Vector3d origin(look->GetOrigin());
    auto* signedDistance = vtkFloatArray::SafeDownCast(look->GetPointData()->GetScalars());
    std::vector<unsigned char> inside(static_cast<std::size_t>(grid.VoxelCount()));
    for (std::size_t v = 0; v < inside.size(); ++v) {
      inside[v] = signedDistance->GetValue(static_cast<vtkIdType>(v)) > 0.0f ? 1 : 0;
    }
    const std::vector<double> depth = DistanceToOutside(grid, inside);
    vtkNew<vtkImplicitPolyDataDistance> wall;
    wall->SetInput(closed);
    for (const std::array<double, 3>& seed : seeds) {
      const std::int64_t medial =
        mrnav::MedialVoxelNearSeed(grid,
                                   depth,
                                   Eigen::Vector3d(seed[0], seed[1], seed[2]) - origin,
                                   std::max(seedTolerance, 2.0 * coarse));
      if (medial >= 0) {
        radii.push_back(DeepestNear(wall, origin + grid.Position(medial), seed, coarse));
      }
    }
  }
  double voxelSize = mrnav::SurfaceVoxelSizeForRadii(radii, kDefaultSurfaceVoxelSize);
  const double box = (bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) * (bounds[5] - bounds[4]);
  const double coarsest = std::cbrt(box / kMaxAutomaticVoxels);
  if (voxelSize < coarsest) {
    std::ostringstream text;
    text << "voxels of " << coarsest << " mm, coarser than the " << voxelSize
         << " mm the lumen at the seeds asks for: the surface's box is large (crop the surface, or "
            "set VoxelSize)";
    note = text.str();
    voxelSize = coarsest;
  }
  return voxelSize;
}

/// The wall of the lumen component as a surface in patient LPS mm: the
/// contour at `threshold` of the component and the voxels face-next to it
/// (so the wall crossing survives), on the component's box grown by two
/// voxels; everything else is set to `floor`, below the level, so other
/// vessels and the box's border add no wall.
vtkSmartPointer<vtkPolyData> LumenContour(const ImageFrame& frame,
                                          const std::vector<unsigned char>& component,
                                          mrnav::VoxelValues values,
                                          float floor,
                                          double threshold)
{
  const mrnav::VoxelGrid& grid = frame.grid;
  const mrnav::VoxelBox box =
    mrnav::Grown(mrnav::BoundingBox(grid, component), grid, 2.0 * grid.spacing);
  const mrnav::VoxelGrid boxGrid = box.Grid(grid);
  std::vector<float> masked(boxGrid.VoxelCount());
  vtkSMPTools::For(0, boxGrid.dimensions[2], [&](vtkIdType firstSlice, vtkIdType endSlice) {
    for (int k = static_cast<int>(firstSlice); k < endSlice; ++k) {
      for (int j = 0; j < boxGrid.dimensions[1]; ++j) {
        for (int i = 0; i < boxGrid.dimensions[0]; ++i) {
          const int ijk[3] = { i + box.first[0], j + box.first[1], k + box.first[2] };
          const std::int64_t v = grid.Index(ijk[0], ijk[1], ijk[2]);
          bool near = component[v];
          for (int axis = 0; axis < 3 && !near; ++axis) {
            for (int step : { -1, 1 }) {
              int n[3] = { ijk[0], ijk[1], ijk[2] };
              n[axis] += step;
              if (grid.Contains(n[0], n[1], n[2]) && component[grid.Index(n[0], n[1], n[2])]) {
                near = true;
              }
            }
          }
          masked[boxGrid.Index(i, j, k)] = near ? values[v] : floor;
        }
      }
    }
  });
  auto boxImage = vtkSmartPointer<vtkImageData>::New();
  boxImage->CopyStructure(frame.image);
  boxImage->SetExtent(frame.extentMin[0] + box.first[0],
                      frame.extentMin[0] + box.last[0],
                      frame.extentMin[1] + box.first[1],
                      frame.extentMin[1] + box.last[1],
                      frame.extentMin[2] + box.first[2],
                      frame.extentMin[2] + box.last[2]);
  WithScalars<vtkFloatArray>(boxImage, masked, "Masked");
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(boxImage);
  contour->SetValue(0, threshold);
  contour->ComputeNormalsOn();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> wall = contour->GetOutput();
  return wall;
}

/// The core's point ranges on VTK's SMP threads.
void PointRanges(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType begin, vtkIdType end) {
    body(static_cast<std::size_t>(begin), static_cast<std::size_t>(end));
  });
}

/// The wall nearest a point (patient LPS mm) of a surface, by a static cell
/// locator over its cells.
class SurfaceWallQuery
{
public:
  explicit SurfaceWallQuery(vtkPolyData* wall)
  {
    this->Locator->SetDataSet(wall);
    this->Locator->BuildLocator();
  }
  mrnav::NearestWall operator()(const Eigen::Vector3d& point, double within) const
  {
    double closest[3], distance2 = 0.0;
    vtkIdType cell = -1;
    int subId = 0;
    double query[3] = { point.x(), point.y(), point.z() };
    // Queries with their own cell are thread-safe (the points are measured
    // on the SMP threads).
    vtkNew<vtkGenericCell> scratch;
    if (std::isfinite(within)) {
      int found = 0;
      this->Locator->FindClosestPointWithinRadius(
        query, within, closest, scratch, cell, subId, distance2, found);
    }
    if (cell < 0) {
      this->Locator->FindClosestPoint(query, closest, scratch, cell, subId, distance2);
    }
    mrnav::NearestWall wall;
    if (cell < 0) {
      wall.distance = std::numeric_limits<double>::infinity();
      return wall;
    }
    wall.distance = std::sqrt(distance2);
    const Eigen::Vector3d towards = Eigen::Vector3d(closest) - point;
    if (wall.distance > 0.0) {
      wall.direction = towards / wall.distance;
    }
    return wall;
  }

private:
  // Shared, so that the query can be copied into a std::function.
  vtkSmartPointer<vtkStaticCellLocator> Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
};

/// Why a run stops, in the user's terms: thrown by the steps of
/// RequestData, reported once by it (MRNavFailure.h).
class RunFailure : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

std::string SeedName(std::size_t n)
{
  return n == 0 ? std::string("the source") : "target " + std::to_string(n);
}

/// A surface input as the image the extraction runs on: a binary image of
/// its inside, its open ends capped.
struct VoxelisedSurface
{
  vtkSmartPointer<vtkImageData> image;
  mrnav::CappedSurface capped;
  /// The wall the radii are measured to: the input scaled to mm, without
  /// the caps put on its openings.
  vtkSmartPointer<vtkPolyData> wall;
  int snappedSeeds = 0;
  std::vector<bool> atOpening;
  double voxelSize = 0.0; // mm, the one used, chosen or given
  double time_ms = 0.0;
};

/// Caps the surface's open ends, moves the seeds that mean an opening to
/// its centre, and voxelises the capped surface.
VoxelisedSurface VoxeliseSurface(vtkMRNavVesselCenterline* filter,
                                 vtkPolyData* surface,
                                 std::vector<std::array<double, 3>>& seeds)
{
  if (surface->GetNumberOfPolys() == 0) {
    throw RunFailure("the input surface has no polygons: a closed lumen surface is needed");
  }
  const double unitScale = filter->GetUnitScale();
  const double givenVoxelSize = filter->GetVoxelSize();
  const double seedTolerance = filter->GetSeedTolerance();
  if (!(unitScale > 0.0) || !(givenVoxelSize >= 0.0)) {
    throw RunFailure("the unit scale must be positive and the voxel size positive or 0 "
                     "(automatic)");
  }
  VoxelisedSurface result;
  result.atOpening.assign(seeds.size(), false);
  filter->SetProgressText("Capping the open ends");
  filter->UpdateProgress(0.01);
  vtkNew<vtkTransform> scale;
  scale->Scale(unitScale, unitScale, unitScale);
  vtkNew<vtkTransformPolyDataFilter> scaled;
  scaled->SetInputData(surface);
  scaled->SetTransform(scale);
  scaled->Update();
  result.wall = scaled->GetOutput();
  result.capped = mrnav::CapOpenEnds(
    scaled->GetOutput(),
    kExtensionMarginVoxels * (givenVoxelSize > 0.0 ? givenVoxelSize : kDefaultSurfaceVoxelSize));
  const mrnav::CappedSurface& capped = result.capped;
  // A seed clicked roughly at an opening (a little outside it, in its
  // extension, or just inside the vessel) means the opening: the path
  // starts or ends at its centre.
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    std::array<double, 3>& seed = seeds[s];
    int opening = mrnav::NearestOpening(
      capped.openings, Eigen::Vector3d(seed[0], seed[1], seed[2]), seedTolerance);
    for (std::size_t n = 0; n < capped.openings.size() && opening < 0; ++n) {
      if (mrnav::InExtension(capped.openings[n], capped.extension[n], seed.data())) {
        opening = static_cast<int>(n);
      }
    }
    if (opening >= 0) {
      const Eigen::Vector3d& centre = capped.openings[opening].centroid;
      seed = { centre.x(), centre.y(), centre.z() };
      ++result.snappedSeeds;
      result.atOpening[s] = true;
    }
  }
  const Clock::time_point voxelising = Clock::now();
  result.voxelSize = givenVoxelSize;
  if (result.voxelSize == 0.0) {
    filter->SetProgressText("Choosing the voxel size");
    filter->UpdateProgress(0.02);
    std::string note;
    result.voxelSize = AutomaticSurfaceVoxelSize(capped.surface, seeds, seedTolerance, note);
    if (!note.empty()) {
      vtkWarningWithObjectMacro(filter, << note);
    }
  }
  filter->SetProgressText("Voxelising the surface");
  filter->UpdateProgress(0.03);
  std::string error;
  result.image = mrnav::VoxeliseClosedSurface(
    capped.surface, result.voxelSize, error, [filter](double fraction) {
      filter->UpdateProgress(0.03 + 0.37 * fraction);
    });
  if (!result.image) {
    throw RunFailure(error);
  }
  result.time_ms = MillisecondsSince(voxelising);
  return result;
}

/// The image's voxels as the core reads them, in the image's own frame.
/// Filled in place and never copied: `values` may view `converted`.
struct ImageVolume
{
  ImageVolume() = default;
  ImageVolume(const ImageVolume&) = delete;
  ImageVolume& operator=(const ImageVolume&) = delete;

  ImageFrame frame;
  std::vector<float> converted;
  mrnav::VoxelValues values;
  float lowest = 0.0f;
};

/// Refuses an image without scalars, not 3D, or constant.
void ReadVolume(vtkImageData* image, ImageVolume& volume)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dimensions[3];
  image->GetDimensions(dimensions);
  if (!scalars || scalars->GetNumberOfTuples() == 0) {
    throw RunFailure("the input image is empty (no point scalars)");
  }
  if (dimensions[0] < 3 || dimensions[1] < 3 || dimensions[2] < 3) {
    std::ostringstream text;
    text << "the input image is not 3D (" << dimensions[0] << " x " << dimensions[1] << " x "
         << dimensions[2] << " voxels): a multi-slice volume is needed";
    throw RunFailure(text.str());
  }
  ImageFrame& frame = volume.frame;
  frame.image = image;
  frame.grid.dimensions = { dimensions[0], dimensions[1], dimensions[2] };
  frame.grid.spacing = Eigen::Vector3d(image->GetSpacing());
  const int* extent = image->GetExtent();
  for (int axis = 0; axis < 3; ++axis) {
    frame.extentMin[axis] = extent[2 * axis];
  }
  const std::int64_t count = frame.grid.VoxelCount();
  // Float scalars are read where they are; others are converted once.
  if (auto* floats = vtkFloatArray::SafeDownCast(scalars);
      floats && floats->GetNumberOfComponents() == 1) {
    volume.values = mrnav::VoxelValues(floats->GetPointer(0), static_cast<std::size_t>(count));
  } else {
    volume.converted.resize(static_cast<std::size_t>(count));
    for (std::int64_t v = 0; v < count; ++v) {
      volume.converted[v] = static_cast<float>(scalars->GetComponent(v, 0));
    }
    volume.values = volume.converted;
  }
  const auto [lowest, highest] = std::minmax_element(volume.values.begin(), volume.values.end());
  if (!(*highest > *lowest)) {
    std::ostringstream text;
    text << "the input image is constant (" << *lowest << "): no vessel to find";
    throw RunFailure(text.str());
  }
  volume.lowest = *lowest;
}

/// What a seed off the lumen may have meant: RAS numbers given as LPS, or
/// a surface in another unit than the one it was scaled from.
using Meant = std::pair<std::array<double, 3>, std::string>;
std::vector<std::vector<Meant>> MeantSeeds(const std::vector<std::array<double, 3>>& seeds,
                                           bool fromSurface,
                                           double unitScale)
{
  std::vector<std::vector<Meant>> meant(seeds.size());
  for (std::size_t n = 0; n < seeds.size(); ++n) {
    const std::array<double, 3>& p = seeds[n];
    meant[n].push_back(
      { { -p[0], -p[1], p[2] }, "the same coordinates read as RAS (x and y negated)" });
    if (!fromSurface) {
      continue;
    }
    if (unitScale != 1.0) {
      std::ostringstream meaning;
      meaning << "the point times the unit scale " << unitScale
              << " (a surface already in mm: unit scale 1)";
      const double f = unitScale;
      meant[n].push_back({ { f * p[0], f * p[1], f * p[2] }, meaning.str() });
    } else {
      meant[n].push_back({ { 0.1 * p[0], 0.1 * p[1], 0.1 * p[2] },
                           "the point in cm (a surface in cm: unit scale 10)" });
      meant[n].push_back({ { 1e-3 * p[0], 1e-3 * p[1], 1e-3 * p[2] },
                           "the point in m (a surface in m: unit scale 1000)" });
    }
  }
  return meant;
}

/// The seeds in the image's frame; a seed outside the image is refused,
/// naming what it may have meant when that lies inside.
std::vector<Eigen::Vector3d> SeedsInFrame(const ImageFrame& frame,
                                          const std::vector<std::array<double, 3>>& seeds,
                                          const std::vector<std::vector<Meant>>& meant,
                                          bool fromSurface,
                                          double unitScale)
{
  std::vector<Eigen::Vector3d> inFrame;
  for (std::size_t n = 0; n < seeds.size(); ++n) {
    inFrame.push_back(frame.ToFrame(seeds[n].data()));
    if (!frame.Inside(inFrame.back())) {
      double bounds[6];
      frame.image->GetBounds(bounds);
      std::ostringstream text;
      text << SeedName(n) << " " << FormatPoint(seeds[n].data()) << " lies outside the "
           << (fromSurface ? "surface's box" : "image") << " (bounds " << bounds[0] << ".."
           << bounds[1] << ", " << bounds[2] << ".." << bounds[3] << ", " << bounds[4] << ".."
           << bounds[5] << " mm";
      if (fromSurface) {
        text << " after unit scale " << unitScale;
      }
      text << ")";
      for (const auto& [point, meaning] : meant[n]) {
        if (frame.Inside(frame.ToFrame(point.data()))) {
          text << "; " << meaning << ", " << FormatPoint(point.data()) << ", lies inside it";
        }
      }
      throw RunFailure(text.str());
    }
  }
  return inFrame;
}

/// The filter's settings as the core's options.
mrnav::CenterlineOptions CoreOptions(vtkMRNavVesselCenterline* filter,
                                     const ImageFrame& frame,
                                     bool fromSurface)
{
  mrnav::CenterlineOptions options;
  options.surfaceDistanceInput = fromSurface;
  options.useVesselness = filter->GetUseVesselness();
  options.minimumScale = filter->GetMinimumScale();
  options.maximumScale = filter->GetMaximumScale();
  options.numberOfScales = filter->GetNumberOfScales();
  options.manualThreshold = filter->GetUseManualThreshold();
  options.threshold = filter->GetThreshold();
  options.reportSearchRadius = kReportSearchRadius_mm;
  options.smoothingLength = filter->GetSmoothingLength();
  options.smoothingRadiusFraction = filter->GetSmoothingRadiusFraction();
  options.restrictToVessel = filter->GetRestrictToVessel();
  options.findEnds = filter->GetFindEnds();
  options.ends.spurFactor = filter->GetEndSpurFactor();
  options.describePoint = [&frame](const Eigen::Vector3d& q) {
    const Eigen::Vector3d p = frame.ToPatient(q);
    return FormatPoint(p.data()) + " LPS";
  };
  return options;
}

/// The core's volume operations done by VTK: smoothing, distance transform
/// and the SMP loop.
mrnav::VolumeOperations VtkVolumeOperations()
{
  mrnav::VolumeOperations operations;
  operations.gaussianSmooth = GaussianSmoothed;
  operations.distanceToOutside = DistanceToOutside;
  operations.parallelFor = [](std::int64_t n,
                              const std::function<void(std::int64_t, std::int64_t)>& body) {
    vtkSMPTools::For(
      0, static_cast<vtkIdType>(n), [&](vtkIdType begin, vtkIdType end) { body(begin, end); });
  };
  return operations;
}

/// The seeds as the core places them, each with its description and what
/// it may have meant.
std::vector<mrnav::CenterlineSeed> PlacedSeeds(const ImageFrame& frame,
                                               const std::vector<std::array<double, 3>>& seeds,
                                               const std::vector<Eigen::Vector3d>& seedsInFrame,
                                               const std::vector<bool>& atOpening,
                                               const std::vector<std::vector<Meant>>& meant,
                                               double seedTolerance)
{
  // An opening's centre lies on its cap, up to half a voxel from the
  // nearest voxel centre inside: it is found whatever the tolerance.
  std::vector<mrnav::CenterlineSeed> placed;
  for (std::size_t n = 0; n < seeds.size(); ++n) {
    mrnav::CenterlineSeed seed;
    seed.point = seedsInFrame[n];
    seed.tolerance =
      atOpening[n] ? std::max(seedTolerance, frame.grid.spacing.norm()) : seedTolerance;
    seed.description = SeedName(n) + " " + FormatPoint(seeds[n].data());
    for (const auto& [point, meaning] : meant[n]) {
      seed.alternatives.push_back({ frame.ToFrame(point.data()), meaning });
    }
    placed.push_back(seed);
  }
  return placed;
}

/// The core's extraction, reporting its stages as this filter's progress.
/// A seed off the vessels of a surface's image is told where the surface
/// lies, against a surface in another unit.
mrnav::CenterlineExtraction Extract(vtkMRNavVesselCenterline* filter,
                                    const ImageVolume& volume,
                                    const std::vector<mrnav::CenterlineSeed>& seeds,
                                    const mrnav::CenterlineOptions& options,
                                    const VoxelisedSurface* surface)
{
  const double progressStart = surface ? 0.4 : 0.05;
  try {
    return mrnav::ExtractCenterlines(volume.frame.grid,
                                     volume.values,
                                     seeds,
                                     options,
                                     VtkVolumeOperations(),
                                     [&](const char* stage, double done) {
                                       filter->SetProgressText(stage);
                                       filter->UpdateProgress(progressStart +
                                                              (0.85 - progressStart) * done);
                                     });
  } catch (const std::exception& error) {
    std::string message = error.what();
    if (surface && message.find("not in a vessel") != std::string::npos) {
      double bounds[6];
      surface->wall->GetBounds(bounds);
      std::ostringstream where;
      where.precision(4);
      where << " (the surface spans " << bounds[0] << ".." << bounds[1] << ", " << bounds[2] << ".."
            << bounds[3] << ", " << bounds[4] << ".." << bounds[5] << " mm after unit scale "
            << filter->GetUnitScale() << ")";
      message += where.str();
    }
    throw RunFailure(message);
  }
}

/// What the path step measured, for the report.
struct PathsReport
{
  int pointsOutside = 0;
  double largestCentringShift = 0.0; // mm
  double clearanceTime_ms = 0.0;
};

/// Where a path traced to a lumen's end stops: the points after its last
/// one whose inscribed radius (mm) is at least half the median over the
/// stretch 3 to 15 mm before the tip lie in the end's cap, where the
/// radius falls towards 0. Two points at least are kept.
std::size_t TracedPathEnd(const std::vector<double>& radius_mm, const mrnav::PathInterpolant& path)
{
  const std::vector<double>& along = path.nodeAbscissas_m();
  const double length = along.back();
  std::vector<double> before;
  for (std::size_t n = 0; n < radius_mm.size(); ++n) {
    if (along[n] >= length - 15e-3 && along[n] <= length - 3e-3)
      before.push_back(radius_mm[n]);
  }
  if (before.empty())
    return radius_mm.size();
  std::nth_element(before.begin(), before.begin() + before.size() / 2, before.end());
  const double reference = before[before.size() / 2];
  std::size_t end = radius_mm.size();
  while (end > 2 && radius_mm[end - 1] < 0.5 * reference)
    --end;
  return end;
}

/// Output 0: each centred path resampled in patient space, its radius the
/// distance to `wall`, with its geometry as point data and its measures as
/// field data.
PathsReport WritePaths(vtkMRNavVesselCenterline* filter,
                       const mrnav::CenterlineExtraction& extraction,
                       const ImageVolume& volume,
                       vtkPolyData* wall,
                       const std::vector<mrnav::CenterlineSeed>& placedSeeds,
                       vtkPolyData* output)
{
  const ImageFrame& frame = volume.frame;
  const double threshold = extraction.threshold;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto makeArray = [](const std::string& name, int components) {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name.c_str());
    array->SetNumberOfComponents(components);
    return array;
  };
  auto radiusArray = makeArray(filter->GetRadiusArrayName(), 1);
  auto abscissaArray = makeArray(filter->GetAbscissaArrayName(), 1);
  auto curvatureArray = makeArray(filter->GetCurvatureArrayName(), 1);
  auto torsionArray = makeArray(filter->GetTorsionArrayName(), 1);
  auto tangentArray = makeArray(filter->GetFrenetTangentArrayName(), 3);
  auto normalArray = makeArray(filter->GetFrenetNormalArrayName(), 3);
  auto binormalArray = makeArray(filter->GetFrenetBinormalArrayName(), 3);
  auto lengthArray = makeArray(filter->GetLengthArrayName(), 1);
  auto tortuosityArray = makeArray(filter->GetTortuosityArrayName(), 1);
  auto minRadiusArray = makeArray(filter->GetMinimumRadiusArrayName(), 1);
  auto maxRadiusArray = makeArray(filter->GetMaximumRadiusArrayName(), 1);
  auto curvatureWidthArray = makeArray("CurvatureWidth", 1);
  auto equivalentRadiusArray = makeArray(filter->GetEquivalentRadiusArrayName(), 1);
  const double flip = filter->GetUseRAS() ? -1.0 : 1.0;
  auto toOutput = [&](const Eigen::Vector3d& lps) {
    return Eigen::Vector3d(flip * lps.x(), flip * lps.y(), lps.z());
  };
  const SurfaceWallQuery surfaceWall(wall);
  const mrnav::WallQuery nearestWall = surfaceWall;
  const auto insideLumen = [&](const Eigen::Vector3d& patient_mm) {
    const Eigen::Vector3d q = frame.ToFrame(patient_mm.data());
    return frame.Inside(q) && mrnav::SampleTrilinear(frame.grid, volume.values, q) >= threshold;
  };
  PathsReport report;

  for (std::size_t t = 0; t < extraction.paths.size(); ++t) {
    const mrnav::CenteredPath& centred = extraction.paths[t];
    // Centres pinched by the wall (a smoothed centre cuts the inside of a
    // tight bend, a fitted circle leans into a bulge) moved to where their
    // clearance is locally largest, in patient mm.
    std::vector<Eigen::Vector3d> centres(centred.points.size());
    for (std::size_t n = 0; n < centres.size(); ++n) {
      centres[n] = frame.ToPatient(centred.points[n]);
    }
    const Clock::time_point centring = Clock::now();
    if (centres.size() >= 2) {
      double moved = 0.0;
      mrnav::ClearanceCentringOptions centring;
      centring.ranges = PointRanges;
      centres = mrnav::CentreForClearance(
        centres, centred.radius, nearestWall, insideLumen, centring, &moved);
      report.largestCentringShift = std::max(report.largestCentringShift, moved);
    }
    report.clearanceTime_ms += MillisecondsSince(centring);
    // Patient space in metres for the interpolant; drop repeated points.
    std::vector<Eigen::Vector3d> patient_m;
    std::vector<double> radius_m;
    for (std::size_t n = 0; n < centred.points.size(); ++n) {
      const Eigen::Vector3d p = centres[n] * kMetresPerMillimetre;
      if (!patient_m.empty() && (p - patient_m.back()).norm() < 1e-7) {
        continue;
      }
      patient_m.push_back(p);
      radius_m.push_back(centred.radius[n] * kMetresPerMillimetre);
    }
    if (patient_m.size() < 2) {
      throw RunFailure(
        (t + 1 < placedSeeds.size() ? placedSeeds[t + 1].description : "a lumen end") +
        std::string(" is too close to the source for a path"));
    }
    const mrnav::PathInterpolant path(patient_m, radius_m);
    const mrnav::PathSamples samples =
      path.resample(filter->GetResampleSpacing() * kMetresPerMillimetre);
    const double curvatureWidth_m = filter->GetCurvatureWidth() > 0.0
                                      ? filter->GetCurvatureWidth() * kMetresPerMillimetre
                                      : mrnav::defaultCurvatureWidth_m(path);
    const std::vector<mrnav::CurveGeometrySample> geometry =
      mrnav::sampleCurveGeometry(mrnav::CurvatureFit(path, curvatureWidth_m), samples.abscissa_m);
    curvatureWidthArray->InsertNextValue(curvatureWidth_m / kMetresPerMillimetre);

    std::vector<Eigen::Vector3d> centres_mm;
    std::vector<double> equivalent_mm;
    for (std::size_t n = 0; n < samples.position_m.size(); ++n) {
      centres_mm.push_back(samples.position_m[n] / kMetresPerMillimetre);
      equivalent_mm.push_back(samples.radius_m[n] / kMetresPerMillimetre);
    }
    const Clock::time_point measuring = Clock::now();
    mrnav::InscribedRadiusOptions clearance;
    clearance.ranges = PointRanges;
    const mrnav::InscribedRadii inscribed =
      mrnav::ComputeInscribedRadii(centres_mm, equivalent_mm, nearestWall, insideLumen, clearance);
    report.clearanceTime_ms += MillisecondsSince(measuring);
    report.pointsOutside += inscribed.pointsOutside;
    // A path traced to a lumen's end runs into the cap where the lumen
    // closes (or leaves the image): that tail is not vessel to navigate.
    std::vector<Eigen::Vector3d> kept_m = samples.position_m;
    if (filter->GetFindEnds()) {
      kept_m.resize(TracedPathEnd(inscribed.radius, mrnav::PathInterpolant(kept_m)));
    }
    // Lengths along the points written, as every later stage (the corridor,
    // the simulator, the plan) measures them: one length for one path.
    const mrnav::PathInterpolant written(kept_m);

    lines->InsertNextCell(static_cast<vtkIdType>(kept_m.size()));
    double minRadius = std::numeric_limits<double>::infinity(), maxRadius = 0.0;
    for (std::size_t n = 0; n < kept_m.size(); ++n) {
      const Eigen::Vector3d p = toOutput(centres_mm[n]);
      lines->InsertCellPoint(points->InsertNextPoint(p.data()));
      const double r = inscribed.radius[n];
      minRadius = std::min(minRadius, r);
      maxRadius = std::max(maxRadius, r);
      radiusArray->InsertNextValue(r);
      equivalentRadiusArray->InsertNextValue(equivalent_mm[n]);
      abscissaArray->InsertNextValue(written.nodeAbscissas_m()[n] / kMetresPerMillimetre);
      curvatureArray->InsertNextValue(geometry[n].curvature_per_m * kMetresPerMillimetre);
      torsionArray->InsertNextValue(geometry[n].torsion_per_m * kMetresPerMillimetre);
      tangentArray->InsertNextTuple(toOutput(geometry[n].frame.tangent).data());
      normalArray->InsertNextTuple(toOutput(geometry[n].frame.normal).data());
      binormalArray->InsertNextTuple(toOutput(geometry[n].frame.binormal).data());
    }
    lengthArray->InsertNextValue(written.length_m() / kMetresPerMillimetre);
    tortuosityArray->InsertNextValue(mrnav::tortuosity(written));
    minRadiusArray->InsertNextValue(minRadius);
    maxRadiusArray->InsertNextValue(maxRadius);
  }

  output->SetPoints(points);
  output->SetLines(lines);
  if (report.pointsOutside > 0) {
    vtkWarningWithObjectMacro(
      filter,
      << report.pointsOutside
      << " centerline points lie outside the lumen: their radius is 0 "
         "(a centre smoothed across a tight bend; a smaller SmoothingRadiusFraction "
         "keeps it inside)");
  }
  for (vtkDoubleArray* array : { radiusArray.Get(),
                                 equivalentRadiusArray.Get(),
                                 abscissaArray.Get(),
                                 curvatureArray.Get(),
                                 torsionArray.Get(),
                                 tangentArray.Get(),
                                 normalArray.Get(),
                                 binormalArray.Get() }) {
    output->GetPointData()->AddArray(array);
  }
  output->GetPointData()->SetActiveScalars(filter->GetRadiusArrayName());
  for (vtkDoubleArray* array : { lengthArray.Get(),
                                 tortuosityArray.Get(),
                                 minRadiusArray.Get(),
                                 maxRadiusArray.Get(),
                                 curvatureWidthArray.Get() }) {
    output->GetFieldData()->AddArray(array);
  }
  return report;
}

void AddFieldScalar(vtkFieldData* field, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  field->AddArray(array);
}

void AddFieldInteger(vtkFieldData* field, const char* name, int value)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  field->AddArray(array);
}

/// Output 0's report: the threshold and voxel size used, what the path
/// step measured, the stage timings, the openings and the frame.
void WriteReport(vtkFieldData* field,
                 const mrnav::CenterlineExtraction& extraction,
                 const ImageFrame& frame,
                 const PathsReport& paths,
                 const VoxelisedSurface* surface,
                 bool useRAS)
{
  AddFieldScalar(field, "Threshold", extraction.threshold);
  AddFieldScalar(field, "FoundEnds", extraction.foundEnds);
  AddFieldScalar(field, "EndsTruncated", extraction.endsTruncated ? 1.0 : 0.0);
  AddFieldScalar(field, "EndsBehindSource", extraction.endsBehind);
  AddFieldScalar(field, "LoopsClosed", extraction.loopsClosed);
  AddFieldScalar(field, "PointsOutsideLumen", paths.pointsOutside);
  AddFieldScalar(field, "LargestClearanceCentringShift", paths.largestCentringShift);
  // The share of the image the stages after the region worked on.
  AddFieldScalar(field,
                 "RegionVoxelFraction",
                 static_cast<double>(extraction.region.VoxelCount()) / frame.grid.VoxelCount());
  if (surface) {
    AddFieldScalar(field, "VoxelSize", surface->voxelSize);
  }
  AddFieldScalar(field, "TimeVoxelisationMs", surface ? surface->time_ms : 0.0);
  AddFieldScalar(field, "TimeRegionMs", extraction.timings.region_ms);
  AddFieldScalar(field, "TimeVesselnessMs", extraction.timings.vesselness_ms);
  AddFieldScalar(field, "TimeThresholdMs", extraction.timings.threshold_ms);
  AddFieldScalar(field, "TimeDistanceMs", extraction.timings.distance_ms);
  AddFieldScalar(field, "TimeMinimalPathMs", extraction.timings.minimalPath_ms);
  AddFieldScalar(field, "TimeCenteringMs", extraction.timings.centering_ms);
  AddFieldScalar(field, "TimeClearanceMs", paths.clearanceTime_ms);
  AddFieldInteger(
    field, "NumberOfOpenEnds", surface ? static_cast<int>(surface->capped.openings.size()) : 0);
  AddFieldInteger(field, "SeedsAtOpenEnds", surface ? surface->snappedSeeds : 0);
  AddFieldInteger(field, "CoordinateSystemIsRAS", useRAS ? 1 : 0);
}

/// Outputs 1 and 2: the lumen surface and the label image of the seeds'
/// component, without the extensions in front of a surface's openings,
/// which are not vessel. `component` loses those extensions.
void WriteLumen(vtkMRNavVesselCenterline* filter,
                std::vector<unsigned char>& component,
                const ImageVolume& volume,
                double threshold,
                const VoxelisedSurface* surface,
                vtkPolyData* wall,
                vtkPolyData* surfaceOutput,
                vtkImageData* labelOutput)
{
  const ImageFrame& frame = volume.frame;
  filter->SetProgressText("Lumen surface");
  auto componentImage = ImageLike<vtkUnsignedCharArray>(frame.image, component, "Component");
  if (surface && !surface->capped.openings.empty()) {
    const mrnav::CappedSurface& capped = surface->capped;
    auto componentArray =
      vtkUnsignedCharArray::SafeDownCast(componentImage->GetPointData()->GetScalars());
    for (std::int64_t v = 0; v < frame.grid.VoxelCount(); ++v) {
      if (!component[v]) {
        continue;
      }
      const Eigen::Vector3d p = frame.ToPatient(frame.grid.Position(v));
      for (std::size_t n = 0; n < capped.openings.size(); ++n) {
        if (mrnav::InExtension(capped.openings[n], capped.extension[n], p.data())) {
          component[v] = 0;
          componentArray->SetValue(v, 0);
          break;
        }
      }
    }
  }
  labelOutput->ShallowCopy(componentImage);
  labelOutput->GetPointData()->GetScalars()->SetName(filter->GetLabelArrayName());
  if (!filter->GetGenerateSurface()) {
    return;
  }
  // An image's contour is the wall the radii were measured to; a
  // surface's component has just lost the extensions at its openings.
  vtkSmartPointer<vtkPolyData> lumen = wall;
  if (surface) {
    lumen = LumenContour(frame, component, volume.values, volume.lowest, threshold);
  }
  surfaceOutput->ShallowCopy(lumen);
  if (filter->GetUseRAS()) {
    vtkNew<vtkTransform> toRAS;
    toRAS->Scale(-1.0, -1.0, 1.0);
    vtkNew<vtkTransformPolyDataFilter> transform;
    transform->SetInputData(lumen);
    transform->SetTransform(toRAS);
    transform->Update();
    surfaceOutput->ShallowCopy(transform->GetOutput());
  }
}

} // namespace

vtkMRNavVesselCenterline::vtkMRNavVesselCenterline()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(3);
  const mrnav::CenterlineOptions options;
  this->UseVesselness = options.useVesselness;
  this->MinimumScale = options.minimumScale;
  this->MaximumScale = options.maximumScale;
  this->NumberOfScales = options.numberOfScales;
  this->RestrictToVessel = options.restrictToVessel;
  this->FindEnds = options.findEnds;
  this->EndSpurFactor = options.ends.spurFactor;
  this->SmoothingLength = options.smoothingLength;
  this->SmoothingRadiusFraction = options.smoothingRadiusFraction;
  this->SeedTolerance = mrnav::CenterlineSeed().tolerance;
}

const double* vtkMRNavVesselCenterline::GetTargetPoint()
{
  for (int axis = 0; axis < 3; ++axis) {
    this->FirstTargetPoint[axis] = this->TargetPoints.empty() ? 0.0 : this->TargetPoints[axis];
  }
  return this->FirstTargetPoint;
}

void vtkMRNavVesselCenterline::SetNumberOfTargetPoints(int count)
{
  if (count >= 0 && static_cast<std::size_t>(3 * count) != this->TargetPoints.size()) {
    this->TargetPoints.resize(3 * count, 0.0);
    this->Modified();
  }
}

void vtkMRNavVesselCenterline::SetTargetPoint(int index, double x, double y, double z)
{
  if (index >= this->GetNumberOfTargetPoints()) {
    this->SetNumberOfTargetPoints(index + 1);
  }
  double* p = &this->TargetPoints[3 * index];
  if (p[0] != x || p[1] != y || p[2] != z) {
    p[0] = x;
    p[1] = y;
    p[2] = z;
    this->Modified();
  }
}

void vtkMRNavVesselCenterline::AddTargetPoint(double x, double y, double z)
{
  this->SetTargetPoint(this->GetNumberOfTargetPoints(), x, y, z);
}

void vtkMRNavVesselCenterline::RemoveAllTargetPoints()
{
  if (!this->TargetPoints.empty()) {
    this->TargetPoints.clear();
    this->Modified();
  }
}

void vtkMRNavVesselCenterline::AddAdditionalTargetPoint(double x, double y, double z)
{
  if (this->TargetPoints.empty()) {
    this->SetTargetPoint(0, 0.0, 0.0, 0.0);
  }
  this->AddTargetPoint(x, y, z);
}

void vtkMRNavVesselCenterline::RemoveAllAdditionalTargetPoints()
{
  this->SetNumberOfTargetPoints(std::min(1, this->GetNumberOfTargetPoints()));
}

int vtkMRNavVesselCenterline::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMRNavVesselCenterline::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkMRNavVesselCenterline::RequestData(vtkInformation*,
                                          vtkInformationVector** inputVector,
                                          vtkInformationVector* outputVector)
{
  if (mrnav::IsLaterPiece(outputVector)) {
    return 1; // rank 0 holds the whole result (MRNavPieces.h)
  }
  this->LastErrorMessage.clear();
  const Clock::time_point started = Clock::now();
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surfaceOutput = vtkPolyData::GetData(outputVector, 1);
  vtkImageData* labelOutput = vtkImageData::GetData(outputVector, 2);

  if (this->GetNumberOfTargetPoints() == 0 && !this->FindEnds) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "no target point: give at least one target (or Find Ends)");
  }
  if (!(this->EndSpurFactor >= 0.0) || !std::isfinite(this->EndSpurFactor)) {
    return mrnav::ReportFailure(
      this, this->LastErrorMessage, "the end spur factor must be a number, not negative");
  }
  if (!(this->ResampleSpacing > 0.0) || !(this->SeedTolerance >= 0.0)) {
    return mrnav::ReportFailure(
      this,
      this->LastErrorMessage,
      "the resample spacing must be positive and the seed tolerance >= 0");
  }
  if (!(this->CurvatureWidth >= 0.0) || !std::isfinite(this->CurvatureWidth)) {
    return mrnav::ReportFailure(this,
                                this->LastErrorMessage,
                                "the curvature width must be 0 (automatic) or a positive number "
                                "of mm");
  }

  try {
    // Input: the seeds in patient LPS, and the image the extraction runs on
    // (a surface's binary image, its seeds moved to the openings they mean).
    std::vector<std::array<double, 3>> seeds;
    seeds.push_back({ this->SourcePoint[0], this->SourcePoint[1], this->SourcePoint[2] });
    // With FindEnds the lumen's ends are the targets (the target points,
    // whose defaults a GUI sets, are not asked for).
    for (int t = 0; t < this->GetNumberOfTargetPoints() && !this->FindEnds; ++t) {
      const double* p = &this->TargetPoints[3 * t];
      seeds.push_back({ p[0], p[1], p[2] });
    }
    vtkSmartPointer<vtkImageData> image = vtkImageData::SafeDownCast(input);
    std::optional<VoxelisedSurface> surface;
    if (auto* polygons = vtkPolyData::SafeDownCast(input)) {
      surface = VoxeliseSurface(this, polygons, seeds);
      image = surface->image;
    }
    if (!image) {
      throw RunFailure("the input is neither an image nor a surface");
    }
    const VoxelisedSurface* const fromSurface = surface ? &*surface : nullptr;
    ImageVolume volume;
    ReadVolume(image, volume);
    const std::vector<std::vector<Meant>> meant =
      MeantSeeds(seeds, fromSurface != nullptr, this->UnitScale);
    const std::vector<Eigen::Vector3d> seedsInFrame =
      SeedsInFrame(volume.frame, seeds, meant, fromSurface != nullptr, this->UnitScale);
    this->UpdateProgress(fromSurface ? 0.4 : 0.05);

    // Core options, and the run (CenterlineExtraction.h).
    const mrnav::CenterlineOptions options =
      CoreOptions(this, volume.frame, fromSurface != nullptr);
    const std::vector<mrnav::CenterlineSeed> placedSeeds =
      PlacedSeeds(volume.frame,
                  seeds,
                  seedsInFrame,
                  fromSurface ? fromSurface->atOpening : std::vector<bool>(seeds.size(), false),
                  meant,
                  this->SeedTolerance);
    mrnav::CenterlineExtraction extraction =
      Extract(this, volume, placedSeeds, options, fromSurface);

    // Outputs. The radius is the distance to the nearest wall
    // (InscribedRadius.h), measured on the surface the lumen is: the
    // input's, or the contour at the threshold of the image's component
    // (also the lumen surface output).
    this->SetProgressText("Measuring the lumen's clearance");
    const vtkSmartPointer<vtkPolyData> wall =
      fromSurface
        ? fromSurface->wall
        : LumenContour(
            volume.frame, extraction.component, volume.values, volume.lowest, extraction.threshold);
    if (!wall || wall->GetNumberOfCells() == 0) {
      throw RunFailure("the lumen has no wall to measure the radius to");
    }
    const PathsReport paths = WritePaths(this, extraction, volume, wall, placedSeeds, output);
    WriteReport(output->GetFieldData(), extraction, volume.frame, paths, fromSurface, this->UseRAS);
    this->UpdateProgress(0.9);
    WriteLumen(this,
               extraction.component,
               volume,
               extraction.threshold,
               fromSurface,
               wall,
               surfaceOutput,
               labelOutput);
  } catch (const RunFailure& failure) {
    return mrnav::ReportFailure(this, this->LastErrorMessage, failure.what());
  }
  AddFieldScalar(output->GetFieldData(), "TimeTotalMs", MillisecondsSince(started));
  this->SetProgressText("Done");
  return 1;
}

void vtkMRNavVesselCenterline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourcePoint: " << FormatPoint(this->SourcePoint) << "\n";
  os << indent << "NumberOfTargetPoints: " << this->GetNumberOfTargetPoints() << "\n";
  os << indent << "UseRAS: " << this->UseRAS << "\n";
  os << indent << "Threshold: " << (this->UseManualThreshold ? "manual " : "automatic ")
     << this->Threshold << "\n";
  os << indent << "Scales (mm): " << this->MinimumScale << " .. " << this->MaximumScale << " in "
     << this->NumberOfScales << "\n";
  os << indent << "RestrictToVessel: " << this->RestrictToVessel << "\n";
  os << indent << "FindEnds: " << this->FindEnds << "\n";
  os << indent << "ResampleSpacing (mm): " << this->ResampleSpacing << "\n";
  os << indent << "CurvatureWidth (mm, 0 automatic): " << this->CurvatureWidth << "\n";
}
