// The core functions that take a user's centerline: Pchip on radii and
// abscissas, PathInterpolant on points and radii, CurveGeometry on the
// interpolant and on raw derivatives, and ComputeCorridor. The bytes become
// a short polyline (1 to 24 points) whose points may repeat, be NaN or
// infinite, or lie on a line, with radii that may be negative, zero or NaN,
// and queries at odd abscissas. Each call either works or throws
// std::invalid_argument; any other exception, a crash, UB or a hang is a
// finding.
#include "Corridor.h"
#include "CurvatureFit.h"
#include "CurveGeometry.h"
#include "FuzzInput.h"
#include "PathInterpolant.h"
#include "Pchip.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using mrnav_fuzz::fail;
using mrnav_fuzz::FuzzInput;

constexpr double kTypicalStep_m = 1e-3; // a voxel of an angiogram

template<class F>
void mayRefuse(F&& f)
{
  try {
    f();
  } catch (const std::invalid_argument&) {
  }
}

Eigen::Vector3d nextPoint(FuzzInput& in, const std::vector<Eigen::Vector3d>& points)
{
  const Eigen::Vector3d last = points.empty() ? Eigen::Vector3d::Zero() : points.back();
  switch (in.choice(8)) {
    case 0: // the same point again
      return last;
    case 1: // any coordinates, palette included
      return { in.number(kTypicalStep_m), in.number(kTypicalStep_m), in.number(kTypicalStep_m) };
    case 2: // back to an earlier point: a loop or a hairpin
      return points.empty() ? last : points[in.choice(static_cast<int>(points.size()))];
    case 3: // a tiny step, near rounding
      return last + Eigen::Vector3d(in.positive(1e-15), 0.0, 0.0);
    default: { // a step on a grid, so that collinear runs are common
      const auto step = [&] { return (in.choice(5) - 2) * kTypicalStep_m; };
      const double dx = step(), dy = step(), dz = step();
      return last + Eigen::Vector3d(dx, dy, dz);
    }
  }
}

void checkPchip(FuzzInput& in, const std::vector<double>& x, const std::vector<double>& y)
{
  mayRefuse([&] {
    const mrnav::Pchip spline(x, y);
    spline.integral();
    for (int q = 0; q < 4; ++q) {
      const double at = in.number(x.back());
      spline.value(at);
      spline.derivative(at, in.choice(5));
      spline.segmentIndex(at);
    }
  });
  mayRefuse([&] {
    std::vector<double> closed = y;
    if (!closed.empty()) {
      closed.back() = closed.front();
    }
    const auto spline = mrnav::Pchip::periodic(x, closed);
    spline.value(0.5 * (x.front() + x.back()));
  });
}

void checkPath(FuzzInput& in, const mrnav::PathInterpolant& path)
{
  const double length = path.length_m();
  const auto& nodes = path.nodeAbscissas_m();
  if (nodes.size() != path.pointCount()) {
    fail("PathInterpolant: one node abscissa per point");
  }
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    if (nodes[k] < nodes[k - 1]) {
      fail("PathInterpolant: node abscissas decrease");
    }
  }
  std::vector<double> queries;
  for (int q = 0; q < 6; ++q) {
    const double s = in.flag() ? length * in.choice(9) / 8.0 : in.number(length);
    queries.push_back(s);
    mayRefuse([&] {
      path.position(s);
      path.derivatives(s);
      path.chordParameter(s);
      path.abscissaAtChordParameter(s);
      path.chordDerivatives(s);
      if (path.hasRadius()) {
        path.radius_m(s);
        path.radiusSlope(s);
      }
    });
    mayRefuse([&] {
      const Eigen::Vector3d p(
        in.number(kTypicalStep_m), in.number(kTypicalStep_m), in.number(kTypicalStep_m));
      path.closestPoint(p);
      path.closestPoint(p, s, in.positive(1e-3));
    });
  }
  mayRefuse([&] {
    // At most a few hundred samples along the path, or a spacing that must be
    // refused (zero, negative, NaN, infinite).
    const double spacing = in.flag() ? length / (1 + in.choice(200)) : in.positive(1e-3);
    if (std::isfinite(spacing) && spacing > 0.0 && length / spacing > 500) {
      return; // legal but slow: not what the fuzzer is for
    }
    const auto samples = path.resample(spacing);
    if (samples.abscissa_m.size() != samples.position_m.size()) {
      fail("PathInterpolant::resample: one position per abscissa");
    }
  });
  mayRefuse([&] { mrnav::sampleCurveGeometry(path, queries); });
  mayRefuse([&] { mrnav::tortuosity(path); });
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput in(data, size);
  const int count = 1 + in.choice(24);
  const std::uint8_t radiusMode = in.byte();
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int k = 0; k < count; ++k) {
    points.push_back(nextPoint(in, points));
    // Radii: mostly positive, some zero, negative or not finite.
    radii.push_back(in.flag() ? in.positive(2e-3) : in.number(1e-3));
  }
  if (radiusMode & 1) {
    radii.clear(); // a path without radii
  } else if (radiusMode & 2) {
    radii.pop_back(); // one radius short
  }

  // Raw derivatives, as the geometry functions take them.
  const Eigen::Vector3d first(in.number(1.0), in.number(1.0), in.number(1.0));
  const Eigen::Vector3d second(in.number(1.0), in.number(1.0), in.number(1.0));
  const Eigen::Vector3d third(in.number(1.0), in.number(1.0), in.number(1.0));
  mayRefuse([&] { mrnav::curvature(first, second); });
  mayRefuse([&] { mrnav::torsion(first, second, third); });
  mayRefuse([&] {
    const auto frame = mrnav::frenetFrame(first, second, third);
    // Documented: always right-handed and orthonormal.
    const Eigen::Matrix3d axes =
      (Eigen::Matrix3d() << frame.tangent, frame.normal, frame.binormal).finished();
    if (!((axes.transpose() * axes - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9) ||
        !(axes.determinant() > 0.0)) {
      std::fprintf(stderr,
                   "first %.17g %.17g %.17g second %.17g %.17g %.17g\n",
                   first.x(),
                   first.y(),
                   first.z(),
                   second.x(),
                   second.y(),
                   second.z());
      fail("frenetFrame: the frame is not orthonormal and right-handed");
    }
  });
  mayRefuse([&] { mrnav::tortuosity(in.number(1.0), in.number(1.0)); });

  // Pchip straight on the user's numbers: x from the point coordinates.
  std::vector<double> x, y;
  for (std::size_t k = 0; k < points.size(); ++k) {
    x.push_back(points[k].x());
    y.push_back(k < radii.size() ? radii[k] : points[k].y());
  }
  checkPchip(in, x, y);

  // The corridor on the user's abscissas and radii (any), and on the path's.
  mrnav::CorridorParameters corridor;
  corridor.sphereRadius_m = in.positive(0.3e-3);
  corridor.safetyMargin_m = in.flag() ? 0.1e-3 : in.number(0.1e-3);
  mayRefuse([&] { mrnav::ComputeCorridor(x, radii, corridor); });

  std::vector<Eigen::Vector3d> pathPoints = points;
  mayRefuse([&] {
    const mrnav::PathInterpolant path(pathPoints, radii);
    checkPath(in, path);
    if (path.hasRadius()) {
      const auto profile = mrnav::ComputeCorridor(path.nodeAbscissas_m(), radii, corridor);
      if (profile.corridorRadius_m.size() != radii.size()) {
        fail("ComputeCorridor: one corridor radius per abscissa");
      }
    }
  });
  // The Eigen-matrix constructor takes the same points.
  mayRefuse([&] {
    Eigen::MatrixX3d matrix(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t k = 0; k < points.size(); ++k) {
      matrix.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
    }
    mrnav::PathInterpolant path(matrix, radii);
    path.position(path.length_m());
  });
  return 0;
}
