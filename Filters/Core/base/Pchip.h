// Piecewise cubic Hermite interpolating polynomial (pchip), the construction
// of SciPy's PchipInterpolator / MATLAB's pchip, operation for operation in
// the slopes and coefficients (agreement to ~1e-15, tested): Fritsch–Butland
// weighted-harmonic-mean slopes inside, the non-centred three-point formula
// with the sign and 3m rules at the ends, linear for two points
// (see PHYSICS.md, "Path geometry").
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace mrnav {

class Pchip
{
public:
  // Throws std::invalid_argument for fewer than 2 points, sizes that differ,
  // non-finite values or abscissas that are not strictly increasing.
  Pchip(std::vector<double> x, std::vector<double> y);
  // A named factory rather than a constructor: Eigen 3.4 vectors also accept
  // braced lists, which would make Pchip({..}, {..}) ambiguous.
  static Pchip fromEigen(const Eigen::VectorXd& x, const Eigen::VectorXd& y);

  // Cubic Hermite spline through (x, y) with the given node slopes, e.g. the
  // periodic slopes below. Same validation, plus slopes.size() == x.size().
  static Pchip fromSlopes(std::vector<double> x, std::vector<double> y, std::vector<double> slopes);

  // Pchip of a periodic sequence: y.front() must equal y.back() (the closing
  // sample), and every node, including the seam, gets the interior
  // Fritsch–Butland slope computed with wrapped neighbours. Each interval then
  // stays between its two end values (no overshoot), and the curve is C1
  // across the seam. Needs at least 3 points.
  static Pchip periodic(std::vector<double> x, std::vector<double> y);

  // Slopes pchip chooses for (x, y), exposed for tests and for callers that
  // build related splines.
  static std::vector<double> pchipSlopes(const std::vector<double>& x,
                                         const std::vector<double>& y);
  static std::vector<double> periodicPchipSlopes(const std::vector<double>& x,
                                                 const std::vector<double>& y);

  // Outside [x.front(), x.back()] the end cubics are continued, like SciPy's
  // extrapolate=True. A NaN argument throws std::invalid_argument.
  double value(double x) const;
  // order 0..3; higher orders are 0 everywhere and accepted for convenience.
  double derivative(double x, int order = 1) const;

  // Exact integral of the interpolant over [x.front(), x.back()].
  double integral() const;

  const std::vector<double>& knots() const { return x_; }
  const std::vector<double>& values() const { return y_; }
  const std::vector<double>& slopes() const { return d_; }
  std::size_t segmentCount() const { return coefficients_.size(); }

  // Index of the interval holding x: x_k <= x < x_{k+1}, the ends clamped
  // (SciPy's convention, so third derivatives agree at the nodes too).
  std::size_t segmentIndex(double x) const;

  // Local polynomial of interval k: a0 + a1 t + a2 t^2 + a3 t^3, t = x - x_k.
  const std::array<double, 4>& coefficients(std::size_t k) const { return coefficients_[k]; }

private:
  Pchip() = default;
  // Validates, stores and precomputes the local polynomials.
  void assign(std::vector<double> x, std::vector<double> y, std::vector<double> slopes);

  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> d_;
  std::vector<std::array<double, 4>> coefficients_;
};

} // namespace mrnav
