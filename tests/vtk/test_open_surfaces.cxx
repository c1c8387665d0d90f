// vtkMRNavVesselCenterline on clipped (open) lumen surfaces, as VMTK,
// VaMPy and SimVascular users keep them: the open ends are capped, the
// radius at an opening is the vessel's (not zero at the cap), and seeds
// given roughly at an opening start or end the path at its centre.
#include "vtkMRNavVesselCenterline.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkClipPolyData.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Vector = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// An open tube of `radius` along `axis` from `start`: rings of 48 points
// every 0.4 mm, triangles between them, no caps.
vtkSmartPointer<vtkPolyData> OpenTube(double radius,
                                      double length,
                                      const Vector& start,
                                      const Vector& axis,
                                      bool reversed = false)
{
  const Vector u = axis.unitOrthogonal(), v = axis.cross(u);
  const int around = 48;
  const int rings = static_cast<int>(std::ceil(length / 0.4)) + 1;
  vtkNew<vtkPoints> points;
  for (int r = 0; r < rings; ++r) {
    for (int n = 0; n < around; ++n) {
      const double a = 2.0 * kPi * n / around;
      const Vector p =
        start + axis * (length * r / (rings - 1)) + radius * (std::cos(a) * u + std::sin(a) * v);
      points->InsertNextPoint(p.data());
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int n = 0; n < around; ++n) {
      const vtkIdType a = r * around + n, b = r * around + (n + 1) % around;
      vtkIdType first[3] = { a, b, b + around }, second[3] = { a, b + around, a + around };
      if (reversed) {
        std::swap(first[1], first[2]);
        std::swap(second[1], second[2]);
      }
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  }
  auto tube = vtkSmartPointer<vtkPolyData>::New();
  tube->SetPoints(points);
  tube->SetPolys(triangles);
  return tube;
}

double DistanceToSegment(const Vector& p, const Vector& a, const Vector& b)
{
  const Vector ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

struct Branch
{
  Vector from, to; // `to` is the opening's centre
  double radius;
};

// A Y: a parent tube from the inlet into a branch point, two daughters from
// there to their outlets. The lumen is the union of the three tubes, sampled
// on a fine grid and contoured (a closed surface); each end is then clipped
// by the plane normal to its tube, 5 mm before the tube's rounded end, so the
// surface is open there.
vtkSmartPointer<vtkPolyData> OpenY(const std::vector<Branch>& branches)
{
  const double spacing = 0.15;
  Vector low = Vector::Constant(1e9), high = Vector::Constant(-1e9);
  std::vector<std::pair<Vector, Vector>> segments;
  for (const Branch& b : branches) {
    const Vector beyond = b.to + 5.0 * (b.to - b.from).normalized();
    segments.push_back({ b.from, beyond });
    for (const Vector& p : { b.from, beyond }) {
      low = low.cwiseMin(p - Vector::Constant(b.radius + 1.0));
      high = high.cwiseMax(p + Vector::Constant(b.radius + 1.0));
    }
  }
  int dims[3];
  for (int a = 0; a < 3; ++a) {
    dims[a] = static_cast<int>(std::ceil((high[a] - low[a]) / spacing)) + 1;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetOrigin(low.data());
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType v = 0;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i, ++v) {
        const Vector p = low + spacing * Vector(i, j, k);
        double inside = -1e9;
        for (std::size_t s = 0; s < segments.size(); ++s) {
          inside = std::max(inside,
                            branches[s].radius -
                              DistanceToSegment(p, segments[s].first, segments[s].second));
        }
        values->SetValue(v, static_cast<float>(inside));
      }
    }
  }
  values->SetName("inside");
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeScalarsOff();
  contour->Update();

  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
  for (const Branch& b : branches) {
    // Keep the side towards the branch: the plane's function is positive there.
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(b.to.data());
    const Vector inwards = (b.from - b.to).normalized();
    plane->SetNormal(inwards.data());
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(surface);
    clip->SetClipFunction(plane);
    clip->Update();
    surface = clip->GetOutput();
  }
  return surface;
}

struct Opening
{
  Vector centre = Vector::Zero();
  double radius = 0.0; // mean distance of the rim from its centre
};

// The openings' rims as vtkFeatureEdges finds them (boundary edges only),
// each edge given to the nearest expected centre; their centres and mean
// radii, measured on the surface itself.
std::vector<Opening> MeasureOpenings(vtkPolyData* surface, const std::vector<Vector>& expected)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->BoundaryEdgesOn();
  edges->FeatureEdgesOff();
  edges->NonManifoldEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  vtkPolyData* rims = edges->GetOutput();
  std::vector<std::vector<Vector>> points(expected.size());
  for (vtkIdType n = 0; n < rims->GetNumberOfPoints(); ++n) {
    const Vector p(rims->GetPoint(n));
    std::size_t nearest = 0;
    for (std::size_t e = 1; e < expected.size(); ++e) {
      if ((p - expected[e]).norm() < (p - expected[nearest]).norm()) {
        nearest = e;
      }
    }
    points[nearest].push_back(p);
  }
  std::vector<Opening> openings(expected.size());
  for (std::size_t e = 0; e < expected.size(); ++e) {
    if (points[e].empty()) {
      continue;
    }
    for (const Vector& p : points[e]) {
      openings[e].centre += p / static_cast<double>(points[e].size());
    }
    for (const Vector& p : points[e]) {
      openings[e].radius += (p - openings[e].centre).norm() / points[e].size();
    }
  }
  return openings;
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

struct Path
{
  std::vector<Vector> points;
  std::vector<double> radius;
};

std::vector<Path> RunCenterline(vtkPolyData* surface,
                                const Vector& source,
                                const std::vector<Vector>& targets,
                                vtkSmartPointer<vtkPolyData>* output = nullptr,
                                double unitScale = 1.0,
                                double voxelSize = 0.5,
                                double seedTolerance = 3.0)
{
  vtkNew<vtkMRNavVesselCenterline> filter;
  filter->SetInputData(surface);
  filter->SetSeedTolerance(seedTolerance);
  filter->SetUnitScale(unitScale);
  filter->SetVoxelSize(voxelSize);
  filter->SetGenerateSurface(false);
  filter->SetSourcePoint(source[0], source[1], source[2]);
  for (const Vector& t : targets) {
    filter->AddTargetPoint(t[0], t[1], t[2]);
  }
  filter->Update();
  vtkPolyData* lines = filter->GetOutput();
  EXPECT_EQ(std::string(filter->GetLastErrorMessage()), "");
  std::vector<Path> paths;
  vtkDataArray* radius = lines->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c) {
    vtkNew<vtkIdList> ids;
    lines->GetCellPoints(c, ids);
    Path path;
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      path.points.push_back(Vector(lines->GetPoint(ids->GetId(n))));
      path.radius.push_back(radius->GetTuple1(ids->GetId(n)));
    }
    paths.push_back(path);
  }
  if (output) {
    *output = vtkSmartPointer<vtkPolyData>::New();
    (*output)->DeepCopy(lines);
  }
  return paths;
}

// Radius where the path is at least `margin` from both of its ends.
std::pair<double, double> MiddleRadiusRange(const Path& path, double margin)
{
  double low = 1e9, high = 0.0;
  for (std::size_t n = 0; n < path.points.size(); ++n) {
    if ((path.points[n] - path.points.front()).norm() > margin &&
        (path.points[n] - path.points.back()).norm() > margin) {
      low = std::min(low, path.radius[n]);
      high = std::max(high, path.radius[n]);
    }
  }
  return { low, high };
}

// Tubes across the voxelisation's rays and along them (the rays then enter
// through the caps), their cells facing out or in.
class OpenTubes : public testing::TestWithParam<std::tuple<Vector, bool>>
{};

TEST_P(OpenTubes, AStraightOpenTubeKeepsItsRadiusToBothEnds)
{
  const double radius = 1.5, length = 30.0;
  const Vector start(3.0, -7.0, 12.0);
  const Vector axis = std::get<0>(GetParam()).normalized();
  const Vector end = start + length * axis;
  vtkSmartPointer<vtkPolyData> tube =
    OpenTube(radius, length, start, axis, std::get<1>(GetParam()));
  const std::vector<Opening> openings = MeasureOpenings(tube, { start, end });

  vtkSmartPointer<vtkPolyData> output;
  const std::vector<Path> paths = RunCenterline(tube, start, { end }, &output);
  ASSERT_EQ(paths.size(), 1u);
  const Path& path = paths[0];
  EXPECT_EQ(FieldValue(output, "NumberOfOpenEnds"), 2.0);
  EXPECT_LT((path.points.front() - start).norm(), 0.5) << "the path starts at the inlet";
  EXPECT_LT((path.points.back() - end).norm(), 0.5) << "and ends at the outlet";
  EXPECT_NEAR(path.radius.front(), openings[0].radius, 0.2 * openings[0].radius);
  EXPECT_NEAR(path.radius.back(), openings[1].radius, 0.2 * openings[1].radius);
  const auto [low, high] = MiddleRadiusRange(path, 5.0);
  EXPECT_NEAR(low, radius, 0.1 * radius);
  EXPECT_NEAR(high, radius, 0.1 * radius);
  std::cout << "open tube along " << axis.transpose() << ": inlet rim radius " << openings[0].radius
            << " mm, path radius " << path.radius.front() << " mm; outlet rim "
            << openings[1].radius << " mm, path " << path.radius.back() << " mm; middle " << low
            << ".." << high << " mm (tube " << radius << " mm)\n";
}

INSTANTIATE_TEST_SUITE_P(OpenSurfaceCenterline,
                         OpenTubes,
                         testing::Combine(testing::Values(Vector(1.0, 0.35, 0.2),
                                                          Vector(0.3, 0.12, 1.0),
                                                          Vector(0.0, 0.0, 1.0)),
                                          testing::Bool()),
                         [](const testing::TestParamInfo<std::tuple<Vector, bool>>& info) {
                           const Vector& axis = std::get<0>(info.param);
                           const std::string direction = axis.x() > 0.5   ? "AcrossTheRays"
                                                         : axis.x() > 0.0 ? "ObliqueToTheRays"
                                                                          : "AlongTheRays";
                           return direction +
                                  (std::get<1>(info.param) ? "CellsFacingIn" : "CellsFacingOut");
                         });

TEST(OpenSurfaceCenterline, ABranchedOpenSurfaceRunsFromTheInletToEachOutlet)
{
  const Vector inlet(0.0, 0.0, 0.0), branch(0.0, 0.0, 20.0);
  const double angle = 35.0 * kPi / 180.0;
  const Vector left = branch + 18.0 * Vector(-std::sin(angle), 0.1, std::cos(angle)).normalized();
  const Vector right = branch + 18.0 * Vector(std::sin(angle), -0.1, std::cos(angle)).normalized();
  const double parentRadius = 1.56, daughterRadius = 1.25;
  vtkSmartPointer<vtkPolyData> surface = OpenY({ { branch, inlet, parentRadius },
                                                 { branch, left, daughterRadius },
                                                 { branch, right, daughterRadius } });
  ASSERT_GT(surface->GetNumberOfPolys(), 1000);
  const std::vector<Vector> ends = { inlet, left, right };
  const std::vector<Opening> openings = MeasureOpenings(surface, ends);
  for (std::size_t e = 0; e < ends.size(); ++e) {
    ASSERT_GT(openings[e].radius, 0.0) << "opening " << e << " has no rim: not clipped open";
  }

  vtkSmartPointer<vtkPolyData> output;
  const std::vector<Path> paths = RunCenterline(surface, inlet, { left, right }, &output);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(FieldValue(output, "NumberOfOpenEnds"), 3.0);
  for (std::size_t t = 0; t < 2; ++t) {
    const Path& path = paths[t];
    const Opening& outlet = openings[t + 1];
    EXPECT_LT((path.points.front() - openings[0].centre).norm(), 0.5);
    EXPECT_LT((path.points.back() - outlet.centre).norm(), 0.5);
    EXPECT_NEAR(path.radius.front(), openings[0].radius, 0.2 * openings[0].radius);
    EXPECT_NEAR(path.radius.back(), outlet.radius, 0.2 * outlet.radius);
    // Middle of the daughter: 4 mm from the outlet to 4 mm from the branch.
    double low = 1e9, high = 0.0;
    for (std::size_t n = 0; n < path.points.size(); ++n) {
      const double fromBranch = (path.points[n] - branch).norm();
      const double fromOutlet = (path.points[n] - ends[t + 1]).norm();
      if (fromBranch > 6.0 && fromOutlet > 4.0 && path.points[n].z() > branch.z()) {
        low = std::min(low, path.radius[n]);
        high = std::max(high, path.radius[n]);
      }
    }
    EXPECT_NEAR(low, daughterRadius, 0.1 * daughterRadius);
    EXPECT_NEAR(high, daughterRadius, 0.1 * daughterRadius);
    std::cout << "open Y, path " << t << ": inlet rim " << openings[0].radius << " mm, path "
              << path.radius.front() << " mm; outlet rim " << outlet.radius << " mm, path "
              << path.radius.back() << " mm; daughter " << low << ".." << high << " mm (tube "
              << daughterRadius << " mm)\n";
  }
  // The parent, 4 mm from the inlet to 6 mm before the branch.
  double low = 1e9, high = 0.0;
  for (std::size_t n = 0; n < paths[0].points.size(); ++n) {
    const double z = paths[0].points[n].z();
    if (z > 4.0 && z < branch.z() - 6.0) {
      low = std::min(low, paths[0].radius[n]);
      high = std::max(high, paths[0].radius[n]);
    }
  }
  EXPECT_NEAR(low, parentRadius, 0.1 * parentRadius);
  EXPECT_NEAR(high, parentRadius, 0.1 * parentRadius);
  std::cout << "open Y, parent " << low << ".." << high << " mm (tube " << parentRadius << " mm)\n";
}

TEST(OpenSurfaceCenterline, SeedsGivenRoughlyAtAnOpeningStartAtItsCentre)
{
  const double radius = 1.5, length = 25.0;
  const Vector start(-4.0, 2.0, 1.0);
  const Vector axis = Vector(0.3, 1.0, -0.25).normalized();
  const Vector end = start + length * axis;
  vtkSmartPointer<vtkPolyData> tube = OpenTube(radius, length, start, axis);
  // 1 mm outside the inlet, and off-centre just inside the outlet.
  const Vector outside = start - 1.0 * axis;
  const Vector side = axis.unitOrthogonal();
  const Vector inside = end - 0.8 * axis + 0.6 * side;
  vtkSmartPointer<vtkPolyData> output;
  const std::vector<Path> paths = RunCenterline(tube, outside, { inside }, &output);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(FieldValue(output, "SeedsAtOpenEnds"), 2.0);
  EXPECT_LT((paths[0].points.front() - start).norm(), 0.3) << "snapped to the inlet's centre";
  EXPECT_LT((paths[0].points.back() - end).norm(), 0.3) << "snapped to the outlet's centre";
  EXPECT_NEAR(paths[0].radius.front(), radius, 0.2 * radius);
  EXPECT_NEAR(paths[0].radius.back(), radius, 0.2 * radius);
  std::cout << "seeds at the openings: start " << (paths[0].points.front() - start).norm()
            << " mm from the inlet centre, end " << (paths[0].points.back() - end).norm()
            << " mm from the outlet centre\n";

  // With no tolerance for seeds off the lumen, seeds at the openings still
  // find it.
  const std::vector<Path> strict = RunCenterline(tube, outside, { inside }, &output, 1.0, 0.5, 0.0);
  ASSERT_EQ(strict.size(), 1u);
  EXPECT_LT((strict[0].points.front() - start).norm(), 0.3);
  EXPECT_LT((strict[0].points.back() - end).norm(), 0.3);

  // Far from any opening a seed stays where it is.
  const Vector midway = start + 12.0 * axis;
  const std::vector<Path> short_ = RunCenterline(tube, start, { midway }, &output);
  ASSERT_EQ(short_.size(), 1u);
  EXPECT_EQ(FieldValue(output, "SeedsAtOpenEnds"), 1.0);
  EXPECT_LT((short_[0].points.back() - midway).norm(), 0.5);
}

TEST(OpenSurfaceCenterlineRealData, TheSimVascularAortaWithItsCapsRemoved)
{
  const std::string path = std::string(MRNAV_SHARED_DATA_DIR) + "/simvascular/model_surface.vtp";
  if (!std::ifstream(path)) {
    GTEST_SKIP() << "real data not available: " << path;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* model = reader->GetOutput();
  ASSERT_GT(model->GetNumberOfCells(), 0) << "the .vtp did not load (raw appended data?)";
  vtkDataArray* face = model->GetCellData()->GetArray("ModelFaceID");
  ASSERT_NE(face, nullptr);
  // The caps are the planar faces (their cell normals agree); without them
  // the model is what a clipped VMTK or VaMPy surface is: the wall alone.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(model);
  normals->ComputeCellNormalsOn();
  normals->ComputePointNormalsOff();
  normals->AutoOrientNormalsOn();
  normals->SplittingOff();
  normals->Update();
  ASSERT_EQ(normals->GetOutput()->GetNumberOfCells(), model->GetNumberOfCells());
  vtkDataArray* cellNormals = normals->GetOutput()->GetCellData()->GetNormals();
  std::map<int, std::pair<Vector, int>> faces; // summed normal, cells
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c) {
    auto& f = faces[static_cast<int>(face->GetTuple1(c))];
    if (f.second == 0) {
      f.first = Vector::Zero();
    }
    f.first += Vector(cellNormals->GetTuple3(c));
    ++f.second;
  }
  std::map<int, bool> isCap;
  for (const auto& [id, f] : faces) {
    isCap[id] = f.first.norm() > 0.98 * f.second;
  }
  vtkNew<vtkCellArray> wall;
  std::map<int, std::pair<Vector, int>> capCentres; // summed centre (mm), cells
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c) {
    const int id = static_cast<int>(face->GetTuple1(c));
    vtkNew<vtkIdList> ids;
    model->GetCellPoints(c, ids);
    if (!isCap[id]) {
      wall->InsertNextCell(ids);
      continue;
    }
    auto& centre = capCentres[id];
    if (centre.second == 0) {
      centre.first = Vector::Zero();
    }
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      centre.first += 10.0 * Vector(model->GetPoint(ids->GetId(n))) / ids->GetNumberOfIds();
    }
    ++centre.second;
  }
  ASSERT_GE(capCentres.size(), 3u);
  vtkNew<vtkPolyData> open;
  open->SetPoints(model->GetPoints());
  open->SetPolys(wall);

  // The inlet is the largest cap; the outlets the others.
  std::vector<std::pair<Vector, int>> caps;
  for (const auto& [id, c] : capCentres) {
    caps.push_back({ c.first / c.second, c.second });
  }
  std::sort(caps.begin(), caps.end(), [](auto& a, auto& b) { return a.second > b.second; });
  std::vector<Vector> ends, targets;
  for (const auto& c : caps) {
    ends.push_back(c.first);
  }
  targets.assign(ends.begin() + 1, ends.end());
  vtkNew<vtkPolyData> openMm; // the rims in mm, to measure them
  {
    vtkNew<vtkPoints> points;
    for (vtkIdType n = 0; n < model->GetNumberOfPoints(); ++n) {
      points->InsertNextPoint((10.0 * Vector(model->GetPoint(n))).eval().data());
    }
    openMm->SetPoints(points);
    openMm->SetPolys(wall);
  }
  const std::vector<Opening> openings = MeasureOpenings(openMm, ends);

  vtkSmartPointer<vtkPolyData> output;
  const std::vector<Path> paths = RunCenterline(open, ends[0], targets, &output, 10.0, 1.5);
  ASSERT_EQ(paths.size(), targets.size());
  EXPECT_EQ(FieldValue(output, "NumberOfOpenEnds"), static_cast<double>(ends.size()));
  for (std::size_t t = 0; t < paths.size(); ++t) {
    const Opening& outlet = openings[t + 1];
    EXPECT_LT((paths[t].points.front() - openings[0].centre).norm(), 1.5);
    EXPECT_LT((paths[t].points.back() - outlet.centre).norm(), 1.5);
    EXPECT_NEAR(paths[t].radius.front(), openings[0].radius, 0.2 * openings[0].radius);
    EXPECT_NEAR(paths[t].radius.back(), outlet.radius, 0.2 * outlet.radius);
    std::cout << "SimVascular aorta without caps, path " << t + 1 << ": inlet rim "
              << openings[0].radius << " mm, path " << paths[t].radius.front() << " mm; outlet rim "
              << outlet.radius << " mm, path " << paths[t].radius.back() << " mm\n";
  }
}

} // namespace
