#include "Vesselness.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mrnav {
namespace {

// Hessian by central differences, one-sided at the border (clamped index).
Eigen::Matrix3d Hessian(const VoxelGrid& grid, const std::vector<float>& f, int i, int j, int k)
{
  const auto& d = grid.dimensions;
  auto at = [&](int a, int b, int c) {
    a = std::clamp(a, 0, d[0] - 1);
    b = std::clamp(b, 0, d[1] - 1);
    c = std::clamp(c, 0, d[2] - 1);
    return static_cast<double>(f[grid.Index(a, b, c)]);
  };
  const double h0 = grid.spacing[0], h1 = grid.spacing[1], h2 = grid.spacing[2];
  const double centre = at(i, j, k);
  Eigen::Matrix3d H;
  H(0, 0) = (at(i + 1, j, k) - 2.0 * centre + at(i - 1, j, k)) / (h0 * h0);
  H(1, 1) = (at(i, j + 1, k) - 2.0 * centre + at(i, j - 1, k)) / (h1 * h1);
  H(2, 2) = (at(i, j, k + 1) - 2.0 * centre + at(i, j, k - 1)) / (h2 * h2);
  H(0, 1) = H(1, 0) =
    (at(i + 1, j + 1, k) - at(i + 1, j - 1, k) - at(i - 1, j + 1, k) + at(i - 1, j - 1, k)) /
    (4.0 * h0 * h1);
  H(0, 2) = H(2, 0) =
    (at(i + 1, j, k + 1) - at(i + 1, j, k - 1) - at(i - 1, j, k + 1) + at(i - 1, j, k - 1)) /
    (4.0 * h0 * h2);
  H(1, 2) = H(2, 1) =
    (at(i, j + 1, k + 1) - at(i, j + 1, k - 1) - at(i, j - 1, k + 1) + at(i, j - 1, k - 1)) /
    (4.0 * h1 * h2);
  return H;
}

} // namespace

double LargestHessianNorm(const VoxelGrid& grid,
                          const std::vector<float>& smoothed,
                          double sigma,
                          std::int64_t begin,
                          std::int64_t end)
{
  double largest = 0.0;
  for (std::int64_t v = begin; v < end; ++v) {
    const auto ijk = grid.Ijk(v);
    largest =
      std::max(largest, sigma * sigma * Hessian(grid, smoothed, ijk[0], ijk[1], ijk[2]).norm());
  }
  return largest;
}

namespace {

// Frangi's response for bright tubes from the scale-normalised Hessian.
float FrangiResponse(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& solver,
                     const Eigen::Matrix3d& H,
                     double twoAlpha2,
                     double twoBeta2,
                     double twoC2)
{
  solver.computeDirect(H, Eigen::EigenvaluesOnly);
  Eigen::Vector3d lambda = solver.eigenvalues();
  std::sort(
    lambda.data(), lambda.data() + 3, [](double a, double b) { return std::abs(a) < std::abs(b); });
  const double l1 = lambda[0], l2 = lambda[1], l3 = lambda[2];
  if (l2 >= 0.0 || l3 >= 0.0) {
    return 0.0f; // not a bright tube
  }
  const double ra = std::abs(l2) / std::abs(l3);
  const double rb = std::abs(l1) / std::sqrt(std::abs(l2 * l3));
  const double s2 = l1 * l1 + l2 * l2 + l3 * l3;
  return static_cast<float>((1.0 - std::exp(-ra * ra / twoAlpha2)) * std::exp(-rb * rb / twoBeta2) *
                            (1.0 - std::exp(-s2 / twoC2)));
}

} // namespace

void AccumulateFrangiVesselness(const VoxelGrid& grid,
                                const std::vector<float>& smoothed,
                                double sigma,
                                const FrangiParameters& p,
                                double c,
                                const std::vector<std::int64_t>& candidates,
                                std::int64_t begin,
                                std::int64_t end,
                                std::vector<float>& out)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  for (std::int64_t n = begin; n < end; ++n) {
    const std::int64_t v = candidates[n];
    const auto ijk = grid.Ijk(v);
    const Eigen::Matrix3d H = sigma * sigma * Hessian(grid, smoothed, ijk[0], ijk[1], ijk[2]);
    out[v] = std::max(
      out[v],
      FrangiResponse(solver, H, 2.0 * p.alpha * p.alpha, 2.0 * p.beta * p.beta, 2.0 * c * c));
  }
}

} // namespace mrnav
