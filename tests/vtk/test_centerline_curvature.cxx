// Curvature of the centerlines that vtkMRNavVesselCenterline extracts from
// the phantoms' images, and that vtkMRNavCenterlinePath computes on the
// phantoms' exact centerlines, against the phantoms' analytic curvature
// (helix: a / (a^2 + b^2); S-curve: that of x = swing sin(2 pi u) along z,
// at the exact centerline's point nearest each output point), away from the
// ends; and the CurvatureWidth property and field data.
#include "vtkMRNavCenterlinePath.h"
#include "vtkMRNavVesselCenterline.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Case
{
  int shape;
  double noise;
  bool oblique;
  double sliceThickness;
};

std::string Name(const Case& c)
{
  return std::string(c.shape == vtkMRNavVesselPhantom::HELIX ? "helix" : "s-curve") +
         (c.oblique ? " oblique" : "") + " noise " + std::to_string(int(c.noise)) + " slice " +
         std::to_string(c.sliceThickness).substr(0, 3);
}

// Rotation by 35 degrees about (1, 1, 2) / sqrt(6), row-major.
std::array<double, 9> ObliqueDirection()
{
  const double angle = vtkMath::RadiansFromDegrees(35.0);
  double axis[3] = { 1, 1, 2 };
  vtkMath::Normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return { t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
           t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
           t * x * z - s * y, t * y * z + s * x, t * z * z + c };
}

// The phantom and its geometry, in mm, as VesselPhantom.cpp lays it out: the
// path runs in the local frame (index times spacing) from z0 = 0.08 to
// z1 = 0.92 of the extent along the third axis.
struct Phantom
{
  vtkSmartPointer<vtkMRNavVesselPhantom> source = vtkSmartPointer<vtkMRNavVesselPhantom>::New();
  std::array<double, 9> direction{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double origin[3] = { 12.0, -30.0, 55.5 };
  double extent[3] = { 0, 0, 0 };

  explicit Phantom(const Case& c)
  {
    source->SetShape(c.shape);
    source->SetNoiseSigma(c.noise);
    source->SetSpacing(0.5, 0.5, c.sliceThickness);
    const int slices = static_cast<int>(std::lround(48.0 / c.sliceThickness));
    source->SetDimensions(64, 64, slices);
    source->SetOrigin(origin);
    if (c.oblique) {
      direction = ObliqueDirection();
      source->SetDirection(direction.data());
    }
    source->Update();
    extent[0] = 63 * 0.5;
    extent[1] = 63 * 0.5;
    extent[2] = (slices - 1) * c.sliceThickness;
  }

  vtkPolyData* truth() const { return vtkPolyData::SafeDownCast(source->GetOutputDataObject(1)); }

  // The analytic curvature (1/mm) at the point of the path nearest p.
  double curvature(const double p[3]) const { return exactCurvature(nearest(p).data()); }

  // The point of the exact centerline (the phantom's polyline, 0.25 mm
  // steps) nearest p.
  std::array<double, 3> nearest(const double p[3]) const
  {
    vtkPolyData* line = truth();
    std::array<double, 3> best{};
    double bestDistance = 1e300;
    for (vtkIdType n = 0; n + 1 < line->GetNumberOfPoints(); ++n) {
      double a[3], b[3], ab[3], ap[3];
      line->GetPoint(n, a);
      line->GetPoint(n + 1, b);
      vtkMath::Subtract(b, a, ab);
      vtkMath::Subtract(p, a, ap);
      const double t = std::clamp(vtkMath::Dot(ap, ab) / vtkMath::Dot(ab, ab), 0.0, 1.0);
      const std::array<double, 3> q = { a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2] };
      const double d = vtkMath::Distance2BetweenPoints(p, q.data());
      if (d < bestDistance) {
        bestDistance = d;
        best = q;
      }
    }
    return best;
  }

  // The analytic curvature at a point of the exact centerline.
  double exactCurvature(const double p[3]) const
  {
    double local[3] = { 0, 0, 0 };
    for (int axis = 0; axis < 3; ++axis) {
      for (int row = 0; row < 3; ++row) {
        local[axis] += direction[3 * row + axis] * (p[row] - origin[row]);
      }
    }
    const double z0 = 0.08 * extent[2], span = 0.84 * extent[2];
    const double a = source->GetHelixRadius();
    if (source->GetShape() == vtkMRNavVesselPhantom::HELIX) {
      const double b = source->GetHelixPitch() / (2 * kPi);
      return a / (a * a + b * b);
    }
    // x(u) = cx + a sin(2 pi u), z(u) = z0 + u span: K = |x'' z'| / (x'^2 + z'^2)^1.5.
    const double u = std::clamp((local[2] - z0) / span, 0.0, 1.0), w = 2 * kPi;
    const double x1 = a * w * std::cos(w * u), x2 = -a * w * w * std::sin(w * u);
    return std::abs(x2 * span) / std::pow(x1 * x1 + span * span, 1.5);
  }

  // The largest analytic curvature along the path.
  double maxCurvature() const
  {
    double k = 0.0;
    vtkPolyData* line = truth();
    for (vtkIdType n = 0; n < line->GetNumberOfPoints(); ++n) {
      k = std::max(k, exactCurvature(line->GetPoint(n)));
    }
    return k;
  }

  std::array<double, 3> end(bool last) const
  {
    vtkNew<vtkIdList> ids;
    truth()->GetCellPoints(0, ids);
    std::array<double, 3> p{};
    truth()->GetPoint(ids->GetId(last ? ids->GetNumberOfIds() - 1 : 0), p.data());
    return p;
  }
};

double FieldValue(vtkPolyData* data, const char* name, int tuple = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(tuple) : std::nan("");
}

struct Comparison
{
  double worst = 0.0; // largest |K - K_true| / K_max
  int compared = 0;
};

// Compares the Curvature array with the analytic curvature more than
// `margin` mm of arc from either end.
Comparison Compare(const Phantom& phantom, vtkPolyData* line, double margin)
{
  vtkDataArray* curvature = line->GetPointData()->GetArray("Curvature");
  vtkDataArray* abscissa = line->GetPointData()->GetArray("Abscissas");
  const double length = abscissa->GetTuple1(line->GetNumberOfPoints() - 1);
  const double kMax = phantom.maxCurvature();
  Comparison c;
  for (vtkIdType n = 0; n < line->GetNumberOfPoints(); ++n) {
    const double s = abscissa->GetTuple1(n);
    if (s < margin || s > length - margin) {
      continue;
    }
    const double k = curvature->GetTuple1(n), truth = phantom.curvature(line->GetPoint(n));
    c.worst = std::max(c.worst, std::abs(k - truth) / kMax);
    ++c.compared;
  }
  return c;
}

vtkSmartPointer<vtkPolyData> Extract(const Phantom& phantom, double curvatureWidth)
{
  const std::array<double, 3> source = phantom.end(false), target = phantom.end(true);
  vtkNew<vtkMRNavVesselCenterline> filter;
  filter->SetInputConnection(phantom.source->GetOutputPort(0));
  filter->SetSourcePoint(source[0], source[1], source[2]);
  filter->AddTargetPoint(target[0], target[1], target[2]);
  filter->SetCurvatureWidth(curvatureWidth);
  filter->Update();
  auto found = vtkSmartPointer<vtkPolyData>::New();
  found->DeepCopy(filter->GetOutput());
  EXPECT_EQ(found->GetNumberOfCells(), 1) << filter->GetLastErrorMessage();
  return found;
}

class HelixCurvature : public ::testing::TestWithParam<Case>
{};

TEST_P(HelixCurvature, ExtractedCenterlineHasTheAnalyticCurvature)
{
  // The helix's K = a / (a^2 + b^2) = 0.1079 /mm (a = 8 mm, pitch 20 mm),
  // K R = 0.32: with the automatic width (1.5 times the 3 mm radius).
  const Phantom phantom(GetParam());
  vtkSmartPointer<vtkPolyData> found = Extract(phantom, 0.0);
  ASSERT_EQ(found->GetNumberOfCells(), 1);
  const double width = FieldValue(found, "CurvatureWidth");
  EXPECT_NEAR(width, 1.5 * phantom.source->GetRadius(), 0.1 * phantom.source->GetRadius());
  // The fit is one-sided within about two widths of an end, and the tube's
  // round caps take 3 mm more.
  const Comparison c = Compare(phantom, found, 2 * width + 3.0);
  std::cout << Name(GetParam()) << ": width " << width << " mm, largest K error " << 100 * c.worst
            << " % over " << c.compared << " points\n";
  ASSERT_GT(c.compared, 100);
  EXPECT_LT(c.worst, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Phantoms,
                         HelixCurvature,
                         ::testing::Values(Case{ vtkMRNavVesselPhantom::HELIX, 20.0, false, 1.0 },
                                           Case{ vtkMRNavVesselPhantom::HELIX, 20.0, true, 1.2 },
                                           Case{ vtkMRNavVesselPhantom::HELIX, 40.0, true, 1.5 }));

TEST(VesselCenterlineCurvature, SCurveBendsNeedANarrowerWidth)
{
  // The S-curve's two bends have a radius of curvature of 4.9 mm against a
  // lumen radius of 2.8 and 2.0 mm (K R up to 0.55), over about 6 mm of arc:
  // 1.5 times the median radius (3.6 mm) flattens them by about a fifth; the
  // automatic width narrows in the bends of this smooth centerline, which
  // leaves 13 %, and 1.5 mm keeps them: what is left (8 %) is the
  // centering's, which no width removes (the fit of the exact centerline
  // below is within 5 %).
  const Phantom phantom(Case{ vtkMRNavVesselPhantom::S_CURVE, 0.0, false, 1.2 });
  vtkSmartPointer<vtkPolyData> automatic = Extract(phantom, 0.0);
  vtkSmartPointer<vtkPolyData> narrow = Extract(phantom, 1.5);
  ASSERT_EQ(narrow->GetNumberOfCells(), 1);
  const double margin = 2 * FieldValue(automatic, "CurvatureWidth") + 3.0;
  const Comparison wide = Compare(phantom, automatic, margin);
  const Comparison c = Compare(phantom, narrow, margin);
  std::cout << "s-curve: largest K error " << 100 * wide.worst << " % of the largest (width "
            << FieldValue(automatic, "CurvatureWidth") << " mm), " << 100 * c.worst
            << " % (width 1.5 mm)\n";
  ASSERT_GT(c.compared, 40);
  EXPECT_LT(c.worst, 0.10);
  EXPECT_LT(c.worst, wide.worst);
}

TEST(CenterlinePathCurvature, ExactPhantomCenterlinesHaveTheAnalyticCurvature)
{
  // The phantoms' exact centerlines (0.25 mm steps) through
  // vtkMRNavCenterlinePath with the automatic width: smooth nodes, so the
  // width narrows in the S-curve's bends (CurvatureFit::kBendWidthTimesCurvature),
  // which 1.5 times the lumen radius would flatten by 18 % (measured 8.5 %
  // with the cap); and the S-curve at 1 mm, within 2 %.
  for (int shape : { vtkMRNavVesselPhantom::HELIX, vtkMRNavVesselPhantom::S_CURVE }) {
    const bool helix = shape == vtkMRNavVesselPhantom::HELIX;
    const Phantom phantom(Case{ shape, 0.0, true, 1.2 });
    vtkNew<vtkMRNavCenterlinePath> filter;
    filter->SetInputData(phantom.truth());
    filter->SetCurvatureWidth(0.0);
    filter->Update();
    vtkPolyData* path = filter->GetOutput();
    ASSERT_GT(path->GetNumberOfPoints(), 100) << filter->GetLastErrorMessage();
    const double width = FieldValue(path, "CurvatureWidth");
    const Comparison c = Compare(phantom, path, 2 * width);
    std::cout << (helix ? "helix" : "s-curve") << " exact centerline: width " << width
              << " mm, largest K error " << 100 * c.worst << " % of the largest\n";
    EXPECT_LT(c.worst, helix ? 0.01 : 0.10);
  }
  const Phantom phantom(Case{ vtkMRNavVesselPhantom::S_CURVE, 0.0, true, 1.2 });
  vtkNew<vtkMRNavCenterlinePath> filter;
  filter->SetInputData(phantom.truth());
  filter->SetCurvatureWidth(1.0);
  filter->Update();
  const Comparison c = Compare(phantom, filter->GetOutput(), 2.0);
  std::cout << "s-curve exact centerline: width 1 mm, largest K error " << 100 * c.worst
            << " % of the largest\n";
  EXPECT_LT(c.worst, 0.02);
}

TEST(CenterlinePathCurvature, WidthPropertyAndFieldData)
{
  const Phantom phantom(Case{ vtkMRNavVesselPhantom::HELIX, 0.0, false, 1.2 });
  vtkNew<vtkMRNavCenterlinePath> filter;
  filter->SetInputData(phantom.truth());
  EXPECT_EQ(filter->GetCurvatureWidth(), 0.0); // automatic by default
  filter->Update();
  // 1.5 times the radius, 3 mm along the whole helix.
  EXPECT_NEAR(FieldValue(filter->GetOutput(), "CurvatureWidth"), 4.5, 1e-6);

  filter->SetCurvatureWidth(2.0);
  filter->Update();
  EXPECT_DOUBLE_EQ(FieldValue(filter->GetOutput(), "CurvatureWidth"), 2.0);
  vtkDataArray* narrow = filter->GetOutput()->GetPointData()->GetArray("Curvature");
  std::vector<double> k2;
  for (vtkIdType n = 0; n < narrow->GetNumberOfTuples(); ++n) {
    k2.push_back(narrow->GetTuple1(n));
  }
  filter->SetCurvatureWidth(6.0);
  filter->Update();
  vtkDataArray* wide = filter->GetOutput()->GetPointData()->GetArray("Curvature");
  double differs = 0.0;
  for (vtkIdType n = 0; n < wide->GetNumberOfTuples(); ++n) {
    differs = std::max(differs, std::abs(wide->GetTuple1(n) - k2[n]));
  }
  EXPECT_GT(differs, 0.0) << "the width reaches the fit";

  filter->SetCurvatureWidth(-1.0);
  filter->Update();
  EXPECT_NE(std::string(filter->GetLastErrorMessage()).find("curvature width"), std::string::npos);
}

TEST(VesselCenterlineCurvature, WidthPropertyAndFieldData)
{
  const Phantom phantom(Case{ vtkMRNavVesselPhantom::HELIX, 20.0, false, 1.2 });
  const std::array<double, 3> source = phantom.end(false), target = phantom.end(true);
  vtkNew<vtkMRNavVesselCenterline> filter;
  filter->SetInputConnection(phantom.source->GetOutputPort(0));
  filter->SetSourcePoint(source[0], source[1], source[2]);
  filter->AddTargetPoint(target[0], target[1], target[2]);
  EXPECT_EQ(filter->GetCurvatureWidth(), 0.0);
  filter->SetCurvatureWidth(3.5);
  filter->Update();
  vtkDataArray* widths = filter->GetOutput()->GetFieldData()->GetArray("CurvatureWidth");
  ASSERT_NE(widths, nullptr);
  ASSERT_EQ(widths->GetNumberOfTuples(), 1); // one per path
  EXPECT_DOUBLE_EQ(widths->GetTuple1(0), 3.5);

  filter->SetCurvatureWidth(-0.5);
  filter->Update();
  EXPECT_NE(std::string(filter->GetLastErrorMessage()).find("curvature width"), std::string::npos);
}

} // namespace
