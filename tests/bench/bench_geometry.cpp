// Path queries the simulator makes every physics step: closest point with a
// hint (tracking), global closest point (fallback), evaluation at s, and the
// curvature fit's queries.
// Path: 8380 samples (the paper's trajectory size) of a wiggly 3D vessel.
#include "CurvatureFit.h"
#include "CurveGeometry.h"
#include "PathInterpolant.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

const mrnav::PathInterpolant& paperSizedPath()
{
  static const mrnav::PathInterpolant path = [] {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 8380; ++i) {
      const double t = 0.001 * i; // 1 mm-ish spacing over ~10 cm
      points.emplace_back(
        0.01 * t + 0.004 * std::sin(3 * t), 0.006 * std::cos(2 * t), 0.003 * std::sin(5 * t));
    }
    return mrnav::PathInterpolant(points);
  }();
  return path;
}

void BM_ClosestPointTracking(benchmark::State& state)
{
  const mrnav::PathInterpolant& path = paperSizedPath();
  double s = 0.3 * path.length_m();
  const double step = 1e-5; // sphere moves 10 um per step
  for (auto _ : state) {
    const mrnav::CurveDerivatives d = path.derivatives(s);
    const Eigen::Vector3d sphere = d.position + 2e-4 * Eigen::Vector3d(0.0, 0.6, 0.8);
    const mrnav::ClosestPathPoint c = path.closestPoint(sphere, s);
    benchmark::DoNotOptimize(c);
    s += step;
    if (s > 0.7 * path.length_m()) {
      s = 0.3 * path.length_m();
    }
  }
}
BENCHMARK(BM_ClosestPointTracking);

void BM_ClosestPointGlobal(benchmark::State& state)
{
  const mrnav::PathInterpolant& path = paperSizedPath();
  int i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d q =
      path.position(path.length_m() * ((i++ % 97) / 97.0)) + Eigen::Vector3d(1e-3, -5e-4, 2e-4);
    benchmark::DoNotOptimize(path.closestPoint(q));
  }
}
BENCHMARK(BM_ClosestPointGlobal);

void BM_DerivativesAtAbscissa(benchmark::State& state)
{
  const mrnav::PathInterpolant& path = paperSizedPath();
  double s = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.derivatives(s));
    s += 1.234e-5;
    if (s > path.length_m()) {
      s = 0.0;
    }
  }
}
BENCHMARK(BM_DerivativesAtAbscissa);

void BM_CurvatureAtAbscissa(benchmark::State& state)
{
  const mrnav::PathInterpolant& path = paperSizedPath();
  double s = 0.0;
  for (auto _ : state) {
    const mrnav::CurveDerivatives d = path.derivatives(s);
    benchmark::DoNotOptimize(mrnav::curvature(d.first, d.second));
    s += 1.234e-5;
    if (s > path.length_m()) {
      s = 0.0;
    }
  }
}
BENCHMARK(BM_CurvatureAtAbscissa);

void BM_BuildPaperSizedPath(benchmark::State& state)
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8380; ++i) {
    const double t = 0.001 * i;
    points.emplace_back(0.01 * t, 0.006 * std::cos(2 * t), 0.003 * std::sin(5 * t));
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(mrnav::PathInterpolant(points));
  }
}
BENCHMARK(BM_BuildPaperSizedPath)->Unit(benchmark::kMillisecond);

// The curvature fit of the paper-sized path (its default width): building
// it, and one query of curvature, torsion, third derivative and frame at s.
void BM_CurvatureFitBuild(benchmark::State& state)
{
  const mrnav::PathInterpolant& path = paperSizedPath();
  for (auto _ : state) {
    benchmark::DoNotOptimize(mrnav::CurvatureFit(path, mrnav::defaultCurvatureWidth_m(path)));
  }
}
BENCHMARK(BM_CurvatureFitBuild)->Unit(benchmark::kMillisecond);

void BM_CurvatureFitQuery(benchmark::State& state)
{
  const mrnav::PathInterpolant& path = paperSizedPath();
  static const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int i = 0;
  const int queries = 200000;
  for (auto _ : state) {
    const double s = fit.length_m() * ((i * 7919) % queries) / queries;
    i = (i + 1) % queries;
    benchmark::DoNotOptimize(fit.curvature_per_m(s) + fit.torsion_per_m(s) +
                             fit.derivatives(s).third.x());
    normal = fit.frame(s, normal).normal;
    benchmark::DoNotOptimize(normal);
  }
}
BENCHMARK(BM_CurvatureFitQuery);

} // namespace
