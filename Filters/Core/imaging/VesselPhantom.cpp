#include "VesselPhantom.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

namespace mrnav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A path in the phantom's local frame (index times spacing, m), sampled as a
// function of a parameter u in [0, 1].
struct LocalPath
{
  std::function<Eigen::Vector3d(double)> position;
  std::function<double(double)> radius;
};

double SmoothStep(double u)
{
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

// Samples the path finely, then re-samples it at equal arc-length steps so
// that the exact centerline has the requested spacing.
PhantomCenterlinePath SampleByArcLength(const LocalPath& path, double spacing)
{
  const int fine = 20000;
  std::vector<Eigen::Vector3d> points(fine + 1);
  std::vector<double> arc(fine + 1, 0.0);
  for (int i = 0; i <= fine; ++i) {
    points[i] = path.position(static_cast<double>(i) / fine);
    if (i > 0) {
      arc[i] = arc[i - 1] + (points[i] - points[i - 1]).norm();
    }
  }
  const double length = arc.back();
  const int count = std::max(2, static_cast<int>(std::ceil(length / spacing)) + 1);
  PhantomCenterlinePath sampled;
  sampled.points_m.reserve(count);
  sampled.radius_m.reserve(count);
  int segment = 0;
  for (int k = 0; k < count; ++k) {
    const double s = length * k / (count - 1);
    while (segment < fine - 1 && arc[segment + 1] < s) {
      ++segment;
    }
    const double span = arc[segment + 1] - arc[segment];
    const double t = span > 0.0 ? std::clamp((s - arc[segment]) / span, 0.0, 1.0) : 0.0;
    const double u = (segment + t) / fine;
    sampled.points_m.push_back(points[segment] + t * (points[segment + 1] - points[segment]));
    sampled.radius_m.push_back(path.radius(u));
  }
  return sampled;
}

std::vector<LocalPath> MakeLocalPaths(const VesselPhantomParameters& p,
                                      const Eigen::Vector3d& extent)
{
  const double cx = 0.5 * extent.x();
  const double cy = 0.5 * extent.y();
  // The tube ends inside the volume, with round caps, so both end points are
  // seedable and lie in lumen.
  const double z0 = 0.08 * extent.z();
  const double z1 = 0.92 * extent.z();
  const double r0 = p.radius_m;
  const double r1 = p.endRadius_m;
  auto constantRadius = [r0](double) { return r0; };

  switch (p.shape) {
    case PhantomShape::Straight:
    case PhantomShape::Aneurysm:
      return { { [=](double u) { return Eigen::Vector3d(cx, cy, z0 + u * (z1 - z0)); },
                 constantRadius } };
    case PhantomShape::Helix: {
      const double a = p.helixRadius_m;
      const double b = p.helixPitch_m / (2.0 * kPi);
      const double turns = (z1 - z0) / b;
      return { { [=](double u) {
                  const double t = u * turns;
                  return Eigen::Vector3d(cx + a * std::cos(t), cy + a * std::sin(t), z0 + b * t);
                },
                 constantRadius } };
    }
    case PhantomShape::SCurve: {
      const double swing = p.helixRadius_m;
      return { { [=](double u) {
                  return Eigen::Vector3d(
                    cx + swing * std::sin(2.0 * kPi * u), cy, z0 + u * (z1 - z0));
                },
                 [=](double u) { return r0 + (r1 - r0) * SmoothStep(u); } } };
    }
    case PhantomShape::Bifurcation: {
      // Trunk up to zb, then each daughter bends away on a hyperbola whose
      // slope tends to tan(angle) within about a trunk radius, so the
      // daughters soon part; Murray's law sets the daughter radius.
      const double zb = z0 + 0.45 * (z1 - z0);
      const double trunk = zb - z0;
      const double branch = z1 - zb;
      const double total = trunk + branch;
      const double slope = std::tan(p.branchAngle_rad);
      const double bend = 0.5 * r0;
      const double daughterRadius = r0 / std::cbrt(2.0);
      std::vector<LocalPath> paths;
      for (double side : { -1.0, 1.0 }) {
        paths.push_back({ [=](double u) {
                           const double z = z0 + u * total;
                           const double dz = std::max(0.0, z - zb);
                           return Eigen::Vector3d(
                             cx + side * slope * (std::hypot(dz, bend) - bend), cy, z);
                         },
                          [=](double u) {
                            const double z = z0 + u * total;
                            const double blend = SmoothStep((z - zb) / (0.25 * branch));
                            return r0 + (daughterRadius - r0) * blend;
                          } });
      }
      return paths;
    }
  }
  throw std::invalid_argument("unknown phantom shape");
}

void Validate(const VesselPhantomParameters& p)
{
  for (int axis = 0; axis < 3; ++axis) {
    if (p.dimensions[axis] < 4) {
      throw std::invalid_argument("phantom dimensions must be at least 4 voxels on every axis");
    }
    if (!(p.spacing_m[axis] > 0.0) || !std::isfinite(p.spacing_m[axis])) {
      throw std::invalid_argument("phantom spacing must be positive and finite");
    }
  }
  if (!p.origin_m.allFinite()) {
    throw std::invalid_argument("phantom origin must be finite");
  }
  if (!p.direction.allFinite() ||
      !(p.direction.transpose() * p.direction).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) {
    throw std::invalid_argument("phantom direction matrix must be orthonormal");
  }
  const double lengths[] = {
    p.radius_m, p.endRadius_m, p.helixRadius_m, p.helixPitch_m, p.aneurysmRadius_m
  };
  for (double length : lengths) {
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw std::invalid_argument("phantom radius, end radius, helix radius, helix pitch and "
                                  "aneurysm radius must be positive");
    }
  }
  if (!(p.branchAngle_rad > 0.0 && p.branchAngle_rad < 1.3)) {
    throw std::invalid_argument("phantom branch angle must lie in (0, 1.3) rad");
  }
  if (!(p.lumenIntensity > p.tissueIntensity)) {
    throw std::invalid_argument("phantom lumen intensity must exceed the tissue intensity");
  }
  if (!(p.noiseSigma >= 0.0) || !(p.biasAmplitude >= 0.0 && p.biasAmplitude < 1.0)) {
    throw std::invalid_argument("phantom noise must be >= 0 and bias amplitude in [0, 1)");
  }
  if (!(p.centerlineSpacing_m > 0.0)) {
    throw std::invalid_argument("phantom centerline spacing must be positive");
  }
}

// Running minimum of the signed distance to the tube wall (negative inside)
// and the outward wall normal at the closest point, per voxel.
struct DistanceField
{
  std::vector<double> signedDistance;
  std::vector<Eigen::Vector3d> normal;
};

void RasterizeSegment(const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b,
                      double ra,
                      double rb,
                      const VesselPhantomParameters& p,
                      double pad,
                      DistanceField& field)
{
  const Eigen::Vector3d lo = a.cwiseMin(b).array() - (std::max(ra, rb) + pad);
  const Eigen::Vector3d hi = a.cwiseMax(b).array() + (std::max(ra, rb) + pad);
  std::array<int, 3> first{}, last{};
  for (int axis = 0; axis < 3; ++axis) {
    first[axis] = std::max(0, static_cast<int>(std::floor(lo[axis] / p.spacing_m[axis])));
    last[axis] =
      std::min(p.dimensions[axis] - 1, static_cast<int>(std::ceil(hi[axis] / p.spacing_m[axis])));
  }
  const Eigen::Vector3d ab = b - a;
  const double ab2 = ab.squaredNorm();
  const long nx = p.dimensions[0];
  const long nxy = nx * p.dimensions[1];
  for (int k = first[2]; k <= last[2]; ++k) {
    for (int j = first[1]; j <= last[1]; ++j) {
      for (int i = first[0]; i <= last[0]; ++i) {
        const Eigen::Vector3d q(i * p.spacing_m[0], j * p.spacing_m[1], k * p.spacing_m[2]);
        const double t = ab2 > 0.0 ? std::clamp((q - a).dot(ab) / ab2, 0.0, 1.0) : 0.0;
        const Eigen::Vector3d offset = q - (a + t * ab);
        const double distance = offset.norm();
        const double phi = distance - (ra + t * (rb - ra));
        const long index = i + j * nx + k * nxy;
        if (phi < field.signedDistance[index]) {
          field.signedDistance[index] = phi;
          field.normal[index] =
            distance > 0.0 ? Eigen::Vector3d(offset / distance) : Eigen::Vector3d::UnitX();
        }
      }
    }
  }
}

// The aneurysm's sphere: its centre and radius in the local frame (m).
struct Sphere
{
  Eigen::Vector3d centre;
  double radius;
};

Sphere AneurysmSphere(const VesselPhantomParameters& p, const Eigen::Vector3d& extent)
{
  const double offset = p.radius_m + 0.5 * p.aneurysmRadius_m;
  return { Eigen::Vector3d(0.5 * extent.x() + offset, 0.5 * extent.y(), 0.5 * extent.z()),
           p.aneurysmRadius_m };
}

void RasterizeSphere(const Sphere& sphere,
                     const VesselPhantomParameters& p,
                     double pad,
                     DistanceField& field)
{
  const long nx = p.dimensions[0];
  const long nxy = nx * p.dimensions[1];
  std::array<int, 3> first{}, last{};
  for (int axis = 0; axis < 3; ++axis) {
    first[axis] = std::max(0,
                           static_cast<int>(std::floor((sphere.centre[axis] - sphere.radius - pad) /
                                                       p.spacing_m[axis])));
    last[axis] = std::min(
      p.dimensions[axis] - 1,
      static_cast<int>(std::ceil((sphere.centre[axis] + sphere.radius + pad) / p.spacing_m[axis])));
  }
  for (int k = first[2]; k <= last[2]; ++k) {
    for (int j = first[1]; j <= last[1]; ++j) {
      for (int i = first[0]; i <= last[0]; ++i) {
        const Eigen::Vector3d q(i * p.spacing_m[0], j * p.spacing_m[1], k * p.spacing_m[2]);
        const Eigen::Vector3d offset = q - sphere.centre;
        const double distance = offset.norm();
        const double phi = distance - sphere.radius;
        const long index = i + j * nx + k * nxy;
        if (phi < field.signedDistance[index]) {
          field.signedDistance[index] = phi;
          field.normal[index] =
            distance > 0.0 ? Eigen::Vector3d(offset / distance) : Eigen::Vector3d::UnitX();
        }
      }
    }
  }
}

} // namespace

PhantomShape ParsePhantomShape(const std::string& name)
{
  return parseNamed(kPhantomShapeNames, name, "phantom shape");
}

const char* PhantomShapeName(PhantomShape shape)
{
  for (const NamedValue<PhantomShape>& entry : kPhantomShapeNames) {
    if (entry.value == shape)
      return entry.name;
  }
  return "unknown";
}

Eigen::Vector3d VesselPhantomResult::IndexToPatient(const Eigen::Vector3d& index) const
{
  return origin_m + direction * spacing_m.cwiseProduct(index);
}

Eigen::Vector3d VesselPhantomResult::PatientToIndex(const Eigen::Vector3d& point_m) const
{
  return (direction.transpose() * (point_m - origin_m)).cwiseQuotient(spacing_m);
}

VesselPhantomResult MakeVesselPhantom(const VesselPhantomParameters& p)
{
  Validate(p);
  const Eigen::Vector3d extent((p.dimensions[0] - 1) * p.spacing_m[0],
                               (p.dimensions[1] - 1) * p.spacing_m[1],
                               (p.dimensions[2] - 1) * p.spacing_m[2]);

  std::vector<PhantomCenterlinePath> localPaths;
  for (const LocalPath& path : MakeLocalPaths(p, extent)) {
    localPaths.push_back(SampleByArcLength(path, p.centerlineSpacing_m));
  }
  for (const PhantomCenterlinePath& path : localPaths) {
    for (std::size_t n = 0; n < path.points_m.size(); ++n) {
      const Eigen::Vector3d margin = Eigen::Vector3d::Constant(path.radius_m[n]);
      if ((path.points_m[n] - margin).minCoeff() < 0.0 ||
          ((extent - path.points_m[n]) - margin).minCoeff() < 0.0) {
        throw std::invalid_argument("the phantom vessel does not fit in the volume: increase the "
                                    "dimensions or spacing, or reduce the radii");
      }
    }
  }

  const Sphere aneurysm = AneurysmSphere(p, extent);
  if (p.shape == PhantomShape::Aneurysm &&
      ((aneurysm.centre.array() - aneurysm.radius).minCoeff() < 0.0 ||
       (extent - aneurysm.centre).minCoeff() < aneurysm.radius)) {
    throw std::invalid_argument("the phantom aneurysm does not fit in the volume: increase the "
                                "dimensions or spacing, or reduce the radii");
  }
  const long voxelCount =
    static_cast<long>(p.dimensions[0]) * p.dimensions[1] * static_cast<long>(p.dimensions[2]);
  DistanceField field{ std::vector<double>(voxelCount, std::numeric_limits<double>::infinity()),
                       std::vector<Eigen::Vector3d>(voxelCount, Eigen::Vector3d::UnitX()) };
  const double pad = p.spacing_m.sum();
  for (const PhantomCenterlinePath& path : localPaths) {
    for (std::size_t n = 0; n + 1 < path.points_m.size(); ++n) {
      RasterizeSegment(path.points_m[n],
                       path.points_m[n + 1],
                       path.radius_m[n],
                       path.radius_m[n + 1],
                       p,
                       pad,
                       field);
    }
  }

  if (p.shape == PhantomShape::Aneurysm) {
    RasterizeSphere(aneurysm, p, pad, field);
  }

  VesselPhantomResult result;
  result.dimensions = p.dimensions;
  result.spacing_m = p.spacing_m;
  result.origin_m = p.origin_m;
  result.direction = p.direction;
  result.intensities.resize(voxelCount);

  std::mt19937_64 random(p.seed);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  const long nx = p.dimensions[0];
  const long nxy = nx * p.dimensions[1];
  for (long index = 0; index < voxelCount; ++index) {
    const Eigen::Vector3d q((index % nx) * p.spacing_m[0],
                            ((index / nx) % p.dimensions[1]) * p.spacing_m[1],
                            (index / nxy) * p.spacing_m[2]);
    // Partial volume: the lumen fraction of a box voxel cut by a plane is
    // close to a linear ramp across the voxel's width along the wall normal.
    double fraction = 0.0;
    const double phi = field.signedDistance[index];
    if (std::isfinite(phi)) {
      const double width = field.normal[index].cwiseAbs().dot(p.spacing_m);
      fraction = std::clamp(0.5 - phi / width, 0.0, 1.0);
    }
    double signal = p.tissueIntensity + (p.lumenIntensity - p.tissueIntensity) * fraction;
    if (p.biasAmplitude > 0.0) {
      const Eigen::Vector3d u = q.cwiseQuotient(extent);
      signal *= 1.0 + p.biasAmplitude * (0.6 * (2.0 * u.x() - 1.0) * std::cos(kPi * u.y()) +
                                         0.4 * std::sin(kPi * u.z()));
    }
    if (p.noiseSigma > 0.0) {
      const double real = signal + p.noiseSigma * gaussian(random);
      const double imaginary = p.noiseSigma * gaussian(random);
      signal = std::hypot(real, imaginary);
    }
    result.intensities[index] = static_cast<float>(signal);
  }

  for (PhantomCenterlinePath& path : localPaths) {
    for (Eigen::Vector3d& point : path.points_m) {
      point = p.origin_m + p.direction * point;
    }
  }
  result.centerline = std::move(localPaths);
  return result;
}

} // namespace mrnav
