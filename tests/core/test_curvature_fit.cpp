// CurvatureFit: curvature and torsion from a C2 fit of a path's nodes, against
// curves of known geometry (circle, helix with irregular spacing, straight-arc-
// straight), noisy voxel-like centerlines, and what pchip's own derivatives
// give on the same points (so these tests fail if the fit is bypassed).
#include "CurvatureFit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

// Counts heap allocations, so a test can show that queries make none. Every
// unaligned form is replaced, so that each allocation meets its own release
// (also under AddressSanitizer, which otherwise supplies the forms left out).
namespace {
std::size_t gAllocations = 0;
void* countedAllocation(std::size_t size) noexcept
{
  ++gAllocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* countedAllocationOrThrow(std::size_t size)
{
  if (void* p = countedAllocation(size)) {
    return p;
  }
  throw std::bad_alloc();
}
} // namespace
void* operator new(std::size_t size)
{
  return countedAllocationOrThrow(size);
}
void* operator new[](std::size_t size)
{
  return countedAllocationOrThrow(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
  return countedAllocation(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
  return countedAllocation(size);
}
void operator delete(void* p) noexcept
{
  std::free(p);
}
void operator delete[](void* p) noexcept
{
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double mm = 1e-3;

// Gaussian numbers from mt19937_64 (whose sequence the standard fixes) by
// Box-Muller, so the noisy cases are the same with every standard library.
class Noise
{
public:
  explicit Noise(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53; }
  double gaussian()
  {
    const double r = std::sqrt(-2.0 * std::log(uniform())), a = 2.0 * kPi * uniform();
    return r * std::cos(a);
  }
  Eigen::Vector3d gaussian3() { return { gaussian(), gaussian(), gaussian() }; }

private:
  std::mt19937_64 engine_;
};

// Arc of a circle of radius R in the plane z = 0.3 mm, every spacing_m along
// it, each point moved by isotropic Gaussian jitter of jitter_m per axis.
mrnav::PathInterpolant circle(double radius_m,
                              double spacing_m,
                              double angle,
                              double jitter_m = 0.0,
                              std::uint64_t seed = 1,
                              double lumenRadius_m = 0.0)
{
  Noise noise(seed);
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  const int n = static_cast<int>(std::lround(angle * radius_m / spacing_m));
  for (int i = 0; i <= n; ++i) {
    const double t = angle * i / n;
    points.push_back(Eigen::Vector3d(radius_m * std::cos(t), radius_m * std::sin(t), 0.3 * mm) +
                     jitter_m * noise.gaussian3());
    if (lumenRadius_m > 0.0) {
      radii.push_back(lumenRadius_m);
    }
  }
  return mrnav::PathInterpolant(points, radii);
}

struct Range
{
  double from, to;
};

// Largest |f(s) / expected - 1| over [from, to], 2000 samples.
template<class F>
double worstRelativeError(F f, double expected, Range range)
{
  double worst = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double s = range.from + (range.to - range.from) * i / 2000.0;
    worst = std::max(worst, std::abs(f(s) / expected - 1.0));
  }
  return worst;
}

// The interior: more than `widths` widths from either end.
Range interior(const mrnav::CurvatureFit& fit, double widths)
{
  return { widths * fit.width_m(), fit.length_m() - widths * fit.width_m() };
}

Range whole(const mrnav::CurvatureFit& fit)
{
  return { 0.0, fit.length_m() };
}

double pchipCurvature(const mrnav::PathInterpolant& path, double s)
{
  const mrnav::CurveDerivatives d = path.derivatives(s);
  return mrnav::curvature(d.first, d.second);
}

void report(const std::string& name, double value)
{
  ::testing::Test::RecordProperty(name, std::to_string(value));
  std::cout << name << " = " << value << "\n";
}

TEST(CurvatureFit, CircleSampledEveryMillimetre)
{
  const double R = 10 * mm;
  const mrnav::PathInterpolant path = circle(R, 1 * mm, 1.5 * kPi);
  const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  EXPECT_NEAR(fit.width_m(), 4 * mm, 0.01 * 4 * mm); // no radius: four node spacings
  const auto k = [&](double s) { return fit.curvature_per_m(s); };
  const double inside = worstRelativeError(k, 1 / R, interior(fit, 2.0));
  const double everywhere = worstRelativeError(k, 1 / R, whole(fit));
  report("circle_K_error_interior", inside);
  report("circle_K_error_with_ends", everywhere);
  EXPECT_LT(inside, 0.01);
  // Exact nodes: the window does not widen at the ends (measured 0.3 %).
  EXPECT_LT(everywhere, 0.01);
  // Planar: no torsion, binormal the plane's normal.
  for (double s = 0.0; s <= fit.length_m(); s += 0.1 * mm) {
    EXPECT_NEAR(fit.torsion_per_m(s), 0.0, 1e-9 / R);
    EXPECT_NEAR(fit.frame(s).binormal.z(), 1.0, 1e-12);
  }
  EXPECT_NEAR(fit.maxCurvature_per_m() * R, 1.0, 0.01);
}

TEST(CurvatureFit, HelixWithIrregularSpacing)
{
  // r(t) = (a cos t, a sin t, c t): K = a / (a^2 + c^2), tau = c / (a^2 + c^2);
  // two turns, nodes spaced 1 mm +-30 % (uniform) along the arc.
  const double a = 10 * mm, c = 4 * mm, rho2 = a * a + c * c;
  const double k = a / rho2, tau = c / rho2;
  for (std::uint64_t seed : { 1, 2, 3 }) {
    Noise noise(seed);
    std::vector<Eigen::Vector3d> points;
    for (double s = 0.0; s < 4 * kPi * std::sqrt(rho2); s += (0.7 + 0.6 * noise.uniform()) * mm) {
      const double t = s / std::sqrt(rho2);
      points.emplace_back(a * std::cos(t), a * std::sin(t), c * t);
    }
    const mrnav::PathInterpolant path(points);
    const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
    const double kError =
      worstRelativeError([&](double s) { return fit.curvature_per_m(s); }, k, interior(fit, 2));
    const double tauError =
      worstRelativeError([&](double s) { return fit.torsion_per_m(s); }, tau, interior(fit, 2));
    const double kEnds =
      worstRelativeError([&](double s) { return fit.curvature_per_m(s); }, k, whole(fit));
    const double tauEnds =
      worstRelativeError([&](double s) { return fit.torsion_per_m(s); }, tau, whole(fit));
    const std::string tag = "helix_seed" + std::to_string(seed);
    report(tag + "_width_mm", fit.width_m() / mm);
    report(tag + "_K_error_interior", kError);
    report(tag + "_tau_error_interior", tauError);
    report(tag + "_K_error_with_ends", kEnds);
    report(tag + "_tau_error_with_ends", tauEnds);
    EXPECT_LT(kError, 0.02);
    EXPECT_LT(tauError, 0.05);
    // Exact nodes keep their width up to the ends (measured 0.24 % and
    // 1.9 %; 1.2 % and 24 % when the ends widened as for noisy nodes).
    EXPECT_LT(kEnds, 0.01);
    EXPECT_LT(tauEnds, 0.05);
    // The frame is the helix's: the normal points at the axis.
    for (double s = 2 * fit.width_m(); s < fit.length_m() - 2 * fit.width_m(); s += 1 * mm) {
      const mrnav::CurveDerivatives d = fit.derivatives(s);
      const Eigen::Vector3d towardAxis = -Eigen::Vector3d(d.position.x(), d.position.y(), 0.0);
      EXPECT_GT(fit.frame(s).normal.dot(towardAxis.normalized()), 0.999);
    }
  }
}

TEST(CurvatureFit, StraightWithIrregularSpacingIsStraightToItsEnds)
{
  // 40 mm along an oblique direction, nodes 0.3-1.7 mm apart: no bend
  // anywhere, the one-sided windows at the ends included (a guard: any
  // window of degree 5 reproduces a line, whatever its width).
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  const Eigen::Vector3d start(12 * mm, -40 * mm, 75 * mm);
  Noise noise(7);
  std::vector<Eigen::Vector3d> points;
  for (double s = 0.0; s < 40 * mm; s += (0.3 + 1.4 * noise.uniform()) * mm) {
    points.push_back(start + s * direction);
  }
  const mrnav::PathInterpolant path(points);
  const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  double worst = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double s = fit.length_m() * i / 4000.0;
    worst = std::max(worst, fit.curvature_per_m(s));
    EXPECT_EQ(fit.torsion_per_m(s), 0.0);
  }
  report("straight_irregular_K_worst_per_mm", worst * mm);
  EXPECT_LE(worst * mm, 0.005);
}

// Straight 20 mm along x, quarter circle of radius 8 mm, straight 20 mm
// along y, nodes every 0.5 mm along the arc.
mrnav::PathInterpolant straightArcStraight(double R, double straight, double spacing)
{
  std::vector<Eigen::Vector3d> points;
  const int n = static_cast<int>(std::lround(straight / spacing));
  for (int i = 0; i < n; ++i) {
    points.emplace_back(i * spacing, 0.0, 0.0);
  }
  const int m = static_cast<int>(std::lround(0.5 * kPi * R / spacing));
  for (int i = 0; i < m; ++i) {
    const double t = 0.5 * kPi * i / m;
    points.emplace_back(straight + R * std::sin(t), R - R * std::cos(t), 0.0);
  }
  for (int i = 0; i <= n; ++i) {
    points.emplace_back(straight + R, R + i * spacing, 0.0);
  }
  return mrnav::PathInterpolant(points);
}

TEST(CurvatureFit, StraightArcStraight)
{
  const double R = 8 * mm, straight = 20 * mm, arc = 0.5 * kPi * R;
  const mrnav::PathInterpolant path = straightArcStraight(R, straight, 0.5 * mm);
  const mrnav::CurvatureFit fit(path, 1.5 * mm);
  const double margin = 3 * fit.width_m();
  double straightWorst = 0.0;
  for (double s = 0.0; s <= fit.length_m(); s += 0.05 * mm) {
    if (s < straight - margin || s > straight + arc + margin) {
      straightWorst = std::max(straightWorst, fit.curvature_per_m(s) * R);
    }
  }
  const double arcError = worstRelativeError([&](double s) { return fit.curvature_per_m(s); },
                                             1 / R,
                                             { straight + margin, straight + arc - margin });
  report("sas_straight_K_times_R_worst", straightWorst);
  report("sas_arc_K_error", arcError);
  EXPECT_LT(straightWorst, 0.01); // K ~ 0: under 1 % of the arc's
  EXPECT_LT(arcError, 0.05);
  // Far from the arc the data are straight to round-off: exactly 0, and so
  // is the torsion.
  EXPECT_EQ(fit.curvature_per_m(2 * mm), 0.0);
  EXPECT_EQ(fit.torsion_per_m(2 * mm), 0.0);
  EXPECT_EQ(fit.curvature_per_m(fit.length_m() - 2 * mm), 0.0);
}

TEST(CurvatureFit, NoisyCircleLikeAVoxelCenterline)
{
  // 0.5 mm node spacing, 0.1 mm jitter per axis, lumen radius 4 mm (default
  // width 6 mm): the curvature stays within 10 % of 1/R away from the ends.
  // (At 3 mm, width 4.5 mm, the jitter left in K is about 3 % rms, and 15 %
  // at worst over these eight paths: K noise falls as width^-2.5.)
  const double R = 10 * mm;
  double worst = 0.0, pchipWorst = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const mrnav::PathInterpolant path = circle(R, 0.5 * mm, 1.5 * kPi, 0.1 * mm, seed, 4 * mm);
    const double width = mrnav::defaultCurvatureWidth_m(path);
    EXPECT_NEAR(width, 6 * mm, 1e-12);
    const mrnav::CurvatureFit fit(path, width);
    worst = std::max(worst,
                     worstRelativeError(
                       [&](double s) { return fit.curvature_per_m(s); }, 1 / R, interior(fit, 2)));
    pchipWorst =
      std::max(pchipWorst,
               worstRelativeError(
                 [&](double s) { return pchipCurvature(path, s); }, 1 / R, interior(fit, 2)));
  }
  report("noisy_circle_K_error", worst);
  report("noisy_circle_pchip_K_error", pchipWorst);
  EXPECT_LT(worst, 0.10);
  EXPECT_GT(pchipWorst, 1.0);
}

TEST(CurvatureFit, NoisyTubeDoesNotFold)
{
  // A straight tube of lumen radius 3 mm whose voxel centerline jitters by
  // 0.15 mm: a tube cannot bend tighter than K R = 1, and the fit does not;
  // pchip's curvature says it folds.
  Noise noise(7);
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i <= 200; ++i) {
    points.push_back(Eigen::Vector3d(0.5 * mm * i, 0.0, 0.0) + 0.15 * mm * noise.gaussian3());
    radii.push_back(3 * mm * (1.0 + 0.05 * noise.gaussian()));
  }
  const mrnav::PathInterpolant path(points, radii);
  const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  double fitWorst = 0.0, pchipWorst = 0.0;
  for (double s = 0.0; s <= path.length_m(); s += 0.05 * mm) {
    fitWorst = std::max(fitWorst, fit.curvature_per_m(s) * path.radius_m(s));
    pchipWorst = std::max(pchipWorst, pchipCurvature(path, s) * path.radius_m(s));
  }
  report("noisy_tube_fit_max_KR", fitWorst);
  report("noisy_tube_pchip_max_KR", pchipWorst);
  EXPECT_LT(fitWorst, 1.0);
  EXPECT_LT(fit.maxCurvature_per_m() * 3 * mm, 1.0);
  EXPECT_GT(pchipWorst, 1.0);
}

TEST(CurvatureFit, PchipCurvatureIsWorse)
{
  // Helix of 0.08621 /mm every 1 mm: pchip's curvature is off by tens of per
  // cent (its r'' jumps at every node), the fit's by well under 1 %.
  const double a = 10 * mm, c = 4 * mm, rho = std::sqrt(a * a + c * c), k = a / (rho * rho);
  std::vector<Eigen::Vector3d> points;
  for (double s = 0.0; s < 4 * kPi * rho; s += 1 * mm) {
    points.emplace_back(a * std::cos(s / rho), a * std::sin(s / rho), c * s / rho);
  }
  const mrnav::PathInterpolant path(points);
  const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  const Range range = interior(fit, 2);
  const double fitError =
    worstRelativeError([&](double s) { return fit.curvature_per_m(s); }, k, range);
  const double pchipError =
    worstRelativeError([&](double s) { return pchipCurvature(path, s); }, k, range);
  double pchipMax = 0.0;
  for (double s = range.from; s < range.to; s += 0.01 * mm) {
    pchipMax = std::max(pchipMax, pchipCurvature(path, s));
  }
  report("helix_fit_K_error", fitError);
  report("helix_pchip_K_error", pchipError);
  report("helix_pchip_K_max_per_mm", pchipMax * mm);
  report("helix_fit_K_max_per_mm", fit.maxCurvature_per_m() * mm);
  EXPECT_LT(fitError, 0.01);
  EXPECT_GT(pchipError, 0.2);
  EXPECT_GT(pchipError, 20 * fitError);
  EXPECT_LT(fit.maxCurvature_per_m() / k - 1.0, 0.01);
}

TEST(CurvatureFit, ContinuousAlongThePath)
{
  // Noisy circle: halving the step halves the largest change of K, T, N
  // between neighbouring samples (no jumps), also across the table's nodes.
  const mrnav::PathInterpolant path = circle(10 * mm, 0.5 * mm, 1.5 * kPi, 0.1 * mm, 3, 3 * mm);
  const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  const auto largestStep = [&](double step) {
    double k = 0.0, tau = 0.0, frame = 0.0;
    mrnav::FrenetFrame last = fit.frame(0.0);
    for (double s = step; s <= fit.length_m(); s += step) {
      const mrnav::FrenetFrame f = fit.frame(s, last.normal);
      k = std::max(k, std::abs(fit.curvature_per_m(s) - fit.curvature_per_m(s - step)));
      tau = std::max(tau, std::abs(fit.torsion_per_m(s) - fit.torsion_per_m(s - step)));
      frame =
        std::max({ frame, (f.tangent - last.tangent).norm(), (f.normal - last.normal).norm() });
      last = f;
    }
    return std::array<double, 3>{ k, tau, frame };
  };
  const double step = 0.01 * mm;
  const std::array<double, 3> coarse = largestStep(step), fine = largestStep(0.5 * step);
  for (int q = 0; q < 3; ++q) {
    EXPECT_GT(coarse[q], 0.0);
    EXPECT_NEAR(fine[q] / coarse[q], 0.5, 0.1) << "quantity " << q;
  }
  EXPECT_LT(coarse[0] * 10 * mm, 1e-3);
  // Either side of a table node.
  for (int j = 1; j < 20; ++j) {
    const double s = j * fit.tableSpacing_m();
    const double below = fit.curvature_per_m(std::nextafter(s, 0.0));
    const double above = fit.curvature_per_m(std::nextafter(s, 1.0));
    EXPECT_NEAR(below, above, 1e-10 * above);
  }
}

TEST(CurvatureFit, AWidthFarBeyondThePathIsAStraightFit)
{
  // A width of a kilometre on a 3 mm arc (smooth nodes, so the bend caps
  // are worked out): every window holds every node; found by the fuzzer.
  const mrnav::PathInterpolant path = circle(10 * mm, 1 * mm, 0.3);
  const mrnav::CurvatureFit fit(path, 1e3);
  for (double s = 0.0; s <= fit.length_m(); s += 0.1 * mm) {
    EXPECT_TRUE(std::isfinite(fit.curvature_per_m(s)));
  }
}

TEST(CurvatureFit, RefusesBadWidthsAndNaN)
{
  const mrnav::PathInterpolant path = circle(10 * mm, 1 * mm, kPi);
  for (double w : { 0.0,
                    -1 * mm,
                    std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity() }) {
    EXPECT_THROW(mrnav::CurvatureFit(path, w), std::invalid_argument) << w;
  }
  const mrnav::CurvatureFit fit(path, 3 * mm);
  EXPECT_EQ(fit.width_m(), 3 * mm);
  EXPECT_DOUBLE_EQ(fit.length_m(), path.length_m());
  EXPECT_THROW(fit.curvature_per_m(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  // Abscissas outside the path are its ends.
  EXPECT_EQ(fit.curvature_per_m(-1.0), fit.curvature_per_m(0.0));
  EXPECT_EQ(fit.curvature_per_m(1.0), fit.curvature_per_m(fit.length_m()));
  EXPECT_EQ(fit.derivatives(1.0).position, fit.derivatives(fit.length_m()).position);
}

TEST(CurvatureFit, StraightLinesAndShortPaths)
{
  const Eigen::Vector3d dir = Eigen::Vector3d(1, -2, 2) / 3.0;
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 50; ++i) {
    line.push_back(Eigen::Vector3d(0.1, 0.2, -0.05) + (0.7 + 0.1 * (i % 3)) * mm * i * dir);
  }
  const mrnav::PathInterpolant path(line);
  const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  mrnav::FrenetFrame last = fit.frame(0.0);
  for (double s = 0.0; s <= fit.length_m(); s += 0.1 * mm) {
    EXPECT_EQ(fit.curvature_per_m(s), 0.0);
    EXPECT_EQ(fit.torsion_per_m(s), 0.0);
    const mrnav::FrenetFrame f = fit.frame(s, last.normal);
    EXPECT_LT((f.tangent - dir).norm(), 1e-9);
    EXPECT_LT((f.normal - last.normal).norm(), 1e-12);
    last = f;
  }
  EXPECT_EQ(fit.maxCurvature_per_m(), 0.0);

  // Two, three and four nodes, and widths far below and above the spacing:
  // finite answers, never a throw.
  const std::vector<Eigen::Vector3d> few = {
    { 0, 0, 0 }, { 1 * mm, 0, 0 }, { 2 * mm, 1 * mm, 0 }, { 2 * mm, 2 * mm, 0.5 * mm }
  };
  for (std::size_t n = 2; n <= few.size(); ++n) {
    const mrnav::PathInterpolant shortPath(
      std::vector<Eigen::Vector3d>(few.begin(), few.begin() + n));
    for (double w : { 1e-3 * mm, 0.3 * mm, mrnav::defaultCurvatureWidth_m(shortPath), 1.0 }) {
      const mrnav::CurvatureFit f(shortPath, w);
      for (double s = 0.0; s <= f.length_m(); s += 0.01 * mm) {
        EXPECT_TRUE(std::isfinite(f.curvature_per_m(s)));
        EXPECT_TRUE(std::isfinite(f.torsion_per_m(s)));
        const mrnav::FrenetFrame fr = f.frame(s);
        EXPECT_NEAR(fr.tangent.norm(), 1.0, 1e-12);
        EXPECT_NEAR(fr.normal.dot(fr.tangent), 0.0, 1e-12);
      }
      if (n == 2) {
        EXPECT_EQ(f.maxCurvature_per_m(), 0.0) << w;
      }
    }
  }
}

TEST(CurvatureFit, DerivativesAreThoseOfTheFittedCurve)
{
  const double R = 10 * mm;
  const mrnav::PathInterpolant path = circle(R, 0.5 * mm, 1.5 * kPi);
  const mrnav::CurvatureFit fit(path, 2 * mm);
  const double h = 1e-3 * mm;
  for (double s = 5 * mm; s < fit.length_m() - 5 * mm; s += 0.37 * mm) {
    const mrnav::CurveDerivatives d = fit.derivatives(s);
    const mrnav::CurveDerivatives up = fit.derivatives(s + h), down = fit.derivatives(s - h);
    // On the circle, to the fit's bias, and unit speed along arc length.
    EXPECT_NEAR(d.position.head<2>().norm(), R, 1e-4 * R);
    EXPECT_NEAR(d.first.norm(), 1.0, 1e-4);
    EXPECT_NEAR(d.second.norm() * R, 1.0, 1e-3);
    EXPECT_NEAR(d.third.norm() * R * R, 1.0, 1e-2);
    // Each is the derivative of the one before (central differences), to
    // the difference between the fit's arc length and the abscissa.
    EXPECT_LT(((up.position - down.position) / (2 * h) - d.first).norm(), 1e-4);
    EXPECT_LT(((up.first - down.first) / (2 * h) - d.second).norm() * R, 1e-3);
    EXPECT_LT(((up.second - down.second) / (2 * h) - d.third).norm() * R * R, 1e-2);
    EXPECT_NEAR(fit.curvature_per_m(s), mrnav::curvature(d.first, d.second), 1e-12 / R);
  }
}

TEST(CurvatureFit, DefaultWidthRule)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> wide, narrow;
  for (int i = 0; i <= 40; ++i) {
    points.emplace_back(0.5 * mm * i, 0.1 * mm * std::sin(0.3 * i), 0.0);
    wide.push_back((i % 2 ? 3.0 : 2.0) * mm); // median 2 mm
    narrow.push_back(0.2 * mm);
  }
  const mrnav::PathInterpolant plain(points), withWide(points, wide), withNarrow(points, narrow);
  std::vector<double> spacing;
  for (std::size_t i = 1; i < plain.nodeAbscissas_m().size(); ++i) {
    spacing.push_back(plain.nodeAbscissas_m()[i] - plain.nodeAbscissas_m()[i - 1]);
  }
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  const double h = spacing[spacing.size() / 2];
  EXPECT_DOUBLE_EQ(mrnav::defaultCurvatureWidth_m(plain), 4 * h);
  EXPECT_DOUBLE_EQ(mrnav::defaultCurvatureWidth_m(withWide), 1.5 * 2 * mm);
  EXPECT_DOUBLE_EQ(mrnav::defaultCurvatureWidth_m(withNarrow), 2 * h); // never below 2 h
}

TEST(CurvatureFit, QueriesAllocateNothing)
{
  // The simulator queries the fit every physics step: no query may touch the
  // heap. (How long a query takes is measured by bench_geometry's
  // BM_CurvatureFitQuery, not asserted here.)
  const mrnav::PathInterpolant path = circle(10 * mm, 0.5 * mm, 1.5 * kPi, 0.1 * mm, 5, 3 * mm);
  const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  const int queries = 20000;
  double sink = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  const std::size_t before = gAllocations;
  for (int i = 0; i < queries; ++i) {
    const double s = fit.length_m() * ((i * 7919) % queries) / queries;
    sink += fit.curvature_per_m(s) + fit.torsion_per_m(s) + fit.derivatives(s).third.x();
    normal = fit.frame(s, normal).normal;
  }
  EXPECT_EQ(gAllocations, before);
  EXPECT_TRUE(std::isfinite(sink));
}

} // namespace
