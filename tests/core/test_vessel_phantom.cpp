// The phantom must be what it claims: its exact centerline runs through bright
// lumen, the lumen radius measured in the image matches the stated radius,
// orientation maps the centerline consistently, and the noise is Rician.
#include "VesselPhantom.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using mrnav::MakeVesselPhantom;
using mrnav::PhantomShape;
using mrnav::VesselPhantomParameters;
using mrnav::VesselPhantomResult;

double SampleTrilinear(const VesselPhantomResult& image, const Eigen::Vector3d& index)
{
  const auto& d = image.dimensions;
  double value = 0.0;
  const int i0 = static_cast<int>(std::floor(index.x()));
  const int j0 = static_cast<int>(std::floor(index.y()));
  const int k0 = static_cast<int>(std::floor(index.z()));
  for (int corner = 0; corner < 8; ++corner) {
    const int i = std::clamp(i0 + (corner & 1), 0, d[0] - 1);
    const int j = std::clamp(j0 + ((corner >> 1) & 1), 0, d[1] - 1);
    const int k = std::clamp(k0 + ((corner >> 2) & 1), 0, d[2] - 1);
    const double wx = (corner & 1) ? index.x() - i0 : 1.0 - (index.x() - i0);
    const double wy = ((corner >> 1) & 1) ? index.y() - j0 : 1.0 - (index.y() - j0);
    const double wz = ((corner >> 2) & 1) ? index.z() - k0 : 1.0 - (index.z() - k0);
    value += wx * wy * wz * image.intensities[i + d[0] * (j + static_cast<long>(d[1]) * k)];
  }
  return value;
}

double SamplePatient(const VesselPhantomResult& image, const Eigen::Vector3d& point)
{
  return SampleTrilinear(image, image.PatientToIndex(point));
}

// Distance from the centre to the half-intensity crossing along a ray.
double MeasureRadiusAlong(const VesselPhantomResult& image,
                          const Eigen::Vector3d& centre,
                          const Eigen::Vector3d& ray,
                          double halfLevel,
                          double maxRadius)
{
  const double step = 0.01e-3;
  double previous = SamplePatient(image, centre);
  for (double r = step; r < maxRadius; r += step) {
    const double value = SamplePatient(image, centre + r * ray);
    if (value < halfLevel) {
      return r - step * (halfLevel - value) / (previous - value);
    }
    previous = value;
  }
  return maxRadius;
}

Eigen::Matrix3d ObliqueDirection()
{
  return (Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()))
    .toRotationMatrix();
}

struct PhantomCase
{
  PhantomShape shape;
  double noiseSigma;
  bool oblique;
};

class PhantomGeometry : public ::testing::TestWithParam<PhantomCase>
{};

TEST_P(PhantomGeometry, CenterlineLiesInLumenAndRadiusMatchesImage)
{
  VesselPhantomParameters parameters;
  parameters.shape = GetParam().shape;
  parameters.noiseSigma = GetParam().noiseSigma;
  parameters.dimensions = { 72, 72, 48 };
  parameters.origin_m = Eigen::Vector3d(-0.02, 0.013, 0.1);
  if (GetParam().oblique) {
    parameters.direction = ObliqueDirection();
  }
  const VesselPhantomResult image = MakeVesselPhantom(parameters);
  const double halfLevel = 0.5 * (parameters.lumenIntensity + parameters.tissueIntensity);

  ASSERT_FALSE(image.centerline.empty());
  // Where the two daughters of a bifurcation part (their paths share the
  // trunk up to there), the lumen is not a tube: 2.5 trunk radii around it
  // are left out.
  std::vector<Eigen::Vector3d> carina;
  if (image.centerline.size() == 2) {
    const auto& a = image.centerline[0].points_m;
    const auto& b = image.centerline[1].points_m;
    std::size_t n = 0;
    while (n < a.size() && (a[n] - b[n]).norm() < 1e-9) {
      ++n;
    }
    carina.push_back(a[std::min(n, a.size() - 1)]);
  }
  auto nearCarina = [&](const Eigen::Vector3d& p) {
    return !carina.empty() && (p - carina.front()).norm() < 2.5 * parameters.radius_m;
  };
  int measured = 0;
  for (const auto& path : image.centerline) {
    ASSERT_EQ(path.points_m.size(), path.radius_m.size());
    for (std::size_t n = 0; n < path.points_m.size(); ++n) {
      EXPECT_GT(SamplePatient(image, path.points_m[n]), halfLevel) << "point " << n;
    }
    // Away from the caps and the branch point: cast rays normal to the path.
    for (std::size_t n = path.points_m.size() / 10; n < path.points_m.size() * 9 / 10; n += 7) {
      if (nearCarina(path.points_m[n])) {
        continue; // the sister branch is within reach of some rays there
      }
      const Eigen::Vector3d tangent = (path.points_m[n + 1] - path.points_m[n - 1]).normalized();
      const Eigen::Vector3d u = tangent.unitOrthogonal();
      const Eigen::Vector3d v = tangent.cross(u);
      double sum = 0.0;
      const int rays = 16;
      for (int r = 0; r < rays; ++r) {
        const double angle = 2.0 * M_PI * r / rays;
        sum += MeasureRadiusAlong(image,
                                  path.points_m[n],
                                  std::cos(angle) * u + std::sin(angle) * v,
                                  halfLevel,
                                  3.0 * path.radius_m[n]);
      }
      const double radius = sum / rays;
      EXPECT_NEAR(radius, path.radius_m[n], 0.1 * path.radius_m[n]) << "point " << n;
      ++measured;
    }
  }
  EXPECT_GT(measured, 10);
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         PhantomGeometry,
                         ::testing::Values(PhantomCase{ PhantomShape::Straight, 0.0, false },
                                           PhantomCase{ PhantomShape::Straight, 20.0, true },
                                           PhantomCase{ PhantomShape::Helix, 20.0, false },
                                           PhantomCase{ PhantomShape::Helix, 0.0, true },
                                           PhantomCase{ PhantomShape::SCurve, 20.0, true },
                                           PhantomCase{ PhantomShape::Bifurcation, 20.0, true }));

TEST(VesselPhantom, OrientationMovesThePatientGeometryRigidly)
{
  VesselPhantomParameters parameters;
  const VesselPhantomResult axial = MakeVesselPhantom(parameters);
  parameters.direction = ObliqueDirection();
  parameters.origin_m = Eigen::Vector3d(0.1, -0.2, 0.3);
  const VesselPhantomResult oblique = MakeVesselPhantom(parameters);

  // Same voxels, same index-space path; patient coordinates differ by the rigid map.
  EXPECT_EQ(axial.intensities, oblique.intensities);
  const auto& a = axial.centerline.front().points_m;
  const auto& b = oblique.centerline.front().points_m;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t n = 0; n < a.size(); n += 13) {
    EXPECT_LT((axial.PatientToIndex(a[n]) - oblique.PatientToIndex(b[n])).norm(), 1e-9);
    EXPECT_LT((b[n] - (parameters.origin_m + parameters.direction * a[n])).norm(), 1e-12);
  }
}

TEST(VesselPhantom, CenterlineIsSampledAtTheRequestedArcLength)
{
  VesselPhantomParameters parameters;
  parameters.shape = PhantomShape::Helix;
  const VesselPhantomResult image = MakeVesselPhantom(parameters);
  const auto& points = image.centerline.front().points_m;
  for (std::size_t n = 1; n < points.size(); ++n) {
    EXPECT_NEAR((points[n] - points[n - 1]).norm(),
                parameters.centerlineSpacing_m,
                0.05 * parameters.centerlineSpacing_m);
  }
}

TEST(VesselPhantom, BifurcationHasTwoPathsSharingTheTrunkWithMurrayRadii)
{
  VesselPhantomParameters parameters;
  parameters.shape = PhantomShape::Bifurcation;
  const VesselPhantomResult image = MakeVesselPhantom(parameters);
  ASSERT_EQ(image.centerline.size(), 2u);
  const auto& left = image.centerline[0];
  const auto& right = image.centerline[1];
  EXPECT_LT((left.points_m.front() - right.points_m.front()).norm(), 1e-12);
  const double daughterRadius = parameters.radius_m / std::cbrt(2.0);
  // The outlets are separate lumens: their walls do not touch.
  EXPECT_GT((left.points_m.back() - right.points_m.back()).norm(), 2.0 * daughterRadius);
  EXPECT_NEAR(left.radius_m.front(), parameters.radius_m, 1e-12);
  EXPECT_NEAR(left.radius_m.back(), daughterRadius, 1e-12);
}

TEST(VesselPhantom, BackgroundNoiseIsRicianWithTheRequestedSigma)
{
  VesselPhantomParameters parameters;
  parameters.shape = PhantomShape::Straight;
  parameters.radius_m = 1.0e-3;
  parameters.noiseSigma = 40.0;
  const VesselPhantomResult image = MakeVesselPhantom(parameters);
  // Corner voxels are pure tissue: the Rician mean is about sqrt(A^2 + sigma^2)
  // for A >> sigma, the spread about sigma.
  double sum = 0.0, sum2 = 0.0;
  int count = 0;
  for (int k = 0; k < image.dimensions[2]; ++k) {
    for (int j = 0; j < 10; ++j) {
      for (int i = 0; i < 10; ++i) {
        const double value =
          image.intensities[i +
                            image.dimensions[0] * (j + static_cast<long>(image.dimensions[1]) * k)];
        sum += value;
        sum2 += value * value;
        ++count;
      }
    }
  }
  const double mean = sum / count;
  const double sigma = std::sqrt(sum2 / count - mean * mean);
  const double a = parameters.tissueIntensity;
  EXPECT_NEAR(mean, std::sqrt(a * a + parameters.noiseSigma * parameters.noiseSigma), 3.0);
  EXPECT_NEAR(sigma, parameters.noiseSigma, 0.06 * parameters.noiseSigma);
}

TEST(VesselPhantom, SameSeedSameImageOtherSeedOtherNoise)
{
  VesselPhantomParameters parameters;
  const auto first = MakeVesselPhantom(parameters);
  EXPECT_EQ(first.intensities, MakeVesselPhantom(parameters).intensities);
  parameters.seed = 2;
  EXPECT_NE(first.intensities, MakeVesselPhantom(parameters).intensities);
}

TEST(VesselPhantom, BiasChangesIntensityOnlySmoothly)
{
  VesselPhantomParameters parameters;
  parameters.noiseSigma = 0.0;
  const auto flat = MakeVesselPhantom(parameters);
  parameters.biasAmplitude = 0.3;
  const auto biased = MakeVesselPhantom(parameters);
  double maxRatio = 0.0, minRatio = 10.0;
  for (std::size_t n = 0; n < flat.intensities.size(); ++n) {
    const double ratio = biased.intensities[n] / flat.intensities[n];
    maxRatio = std::max(maxRatio, ratio);
    minRatio = std::min(minRatio, ratio);
  }
  EXPECT_LE(maxRatio, 1.3 + 1e-6);
  EXPECT_GE(minRatio, 0.7 - 1e-6);
  EXPECT_GT(maxRatio - minRatio, 0.2);
}

TEST(VesselPhantom, RejectsUnusableParameters)
{
  VesselPhantomParameters parameters;
  parameters.radius_m = 20e-3;
  EXPECT_THROW(MakeVesselPhantom(parameters), std::invalid_argument);
  parameters = {};
  parameters.spacing_m.z() = 0.0;
  EXPECT_THROW(MakeVesselPhantom(parameters), std::invalid_argument);
  parameters = {};
  parameters.direction(0, 0) = 2.0;
  EXPECT_THROW(MakeVesselPhantom(parameters), std::invalid_argument);
  parameters = {};
  parameters.dimensions[1] = 2;
  EXPECT_THROW(MakeVesselPhantom(parameters), std::invalid_argument);
  EXPECT_THROW(mrnav::ParsePhantomShape("torus"), std::invalid_argument);
  EXPECT_EQ(mrnav::ParsePhantomShape("s-curve"), PhantomShape::SCurve);
}

} // namespace
