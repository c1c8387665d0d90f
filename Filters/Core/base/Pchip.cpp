#include "Pchip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

void validateSamples(const std::vector<double>& x, const std::vector<double>& y)
{
  if (x.size() != y.size()) {
    throw std::invalid_argument("Pchip: x has " + std::to_string(x.size()) + " values but y has " +
                                std::to_string(y.size()));
  }
  if (x.size() < 2) {
    throw std::invalid_argument("Pchip: needs at least 2 points, got " + std::to_string(x.size()));
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k]) || !std::isfinite(y[k])) {
      throw std::invalid_argument("Pchip: non-finite value (NaN or infinity) at index " +
                                  std::to_string(k));
    }
    if (k > 0 && !(x[k] > x[k - 1])) {
      throw std::invalid_argument("Pchip: abscissas must be strictly increasing, but x[" +
                                  std::to_string(k) + "] <= x[" + std::to_string(k - 1) + "]");
    }
  }
}

double sign(double v)
{
  return (v > 0.0) - (v < 0.0);
}

// Fritsch–Butland weighted harmonic mean of the neighbouring secants, zero at
// extrema and flat spots so that each interval stays monotone. hPrev/mPrev
// belong to the interval left of the node, h/m to the one on its right.
double interiorSlope(double hPrev, double h, double mPrev, double m)
{
  if (sign(mPrev) != sign(m) || mPrev == 0.0 || m == 0.0) {
    return 0.0;
  }
  const double w1 = 2.0 * h + hPrev;
  const double w2 = h + 2.0 * hPrev;
  // Same operation order as SciPy, so results agree to the last bits.
  const double whmean = (w1 / mPrev + w2 / m) / (w1 + w2);
  return 1.0 / whmean;
}

// Non-centred three-point estimate at an end, limited so the end interval does
// not overshoot (Moler, Numerical Computing with MATLAB, pchiptx).
double endSlope(double h0, double h1, double m0, double m1)
{
  const double d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (sign(d) != sign(m0)) {
    return 0.0;
  }
  if (sign(m0) != sign(m1) && std::abs(d) > 3.0 * std::abs(m0)) {
    return 3.0 * m0;
  }
  return d;
}

std::vector<double> toStd(const Eigen::VectorXd& v)
{
  return std::vector<double>(v.data(), v.data() + v.size());
}

} // namespace

Pchip::Pchip(std::vector<double> x, std::vector<double> y)
{
  validateSamples(x, y);
  std::vector<double> d = pchipSlopes(x, y);
  assign(std::move(x), std::move(y), std::move(d));
}

Pchip Pchip::fromEigen(const Eigen::VectorXd& x, const Eigen::VectorXd& y)
{
  return Pchip(toStd(x), toStd(y));
}

Pchip Pchip::fromSlopes(std::vector<double> x, std::vector<double> y, std::vector<double> slopes)
{
  Pchip p;
  p.assign(std::move(x), std::move(y), std::move(slopes));
  return p;
}

Pchip Pchip::periodic(std::vector<double> x, std::vector<double> y)
{
  validateSamples(x, y);
  std::vector<double> d = periodicPchipSlopes(x, y);
  return fromSlopes(std::move(x), std::move(y), std::move(d));
}

std::vector<double> Pchip::pchipSlopes(const std::vector<double>& x, const std::vector<double>& y)
{
  validateSamples(x, y);
  const std::size_t n = x.size();
  std::vector<double> h(n - 1), m(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    m[k] = (y[k + 1] - y[k]) / h[k];
  }
  std::vector<double> d(n);
  if (n == 2) {
    d[0] = d[1] = m[0];
    return d;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    d[k] = interiorSlope(h[k - 1], h[k], m[k - 1], m[k]);
  }
  d[0] = endSlope(h[0], h[1], m[0], m[1]);
  d[n - 1] = endSlope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
  return d;
}

std::vector<double> Pchip::periodicPchipSlopes(const std::vector<double>& x,
                                               const std::vector<double>& y)
{
  validateSamples(x, y);
  const std::size_t n = x.size();
  if (n < 3) {
    throw std::invalid_argument("Pchip::periodic: needs at least 3 points (2 intervals), got " +
                                std::to_string(n));
  }
  if (y.front() != y.back()) {
    throw std::invalid_argument(
      "Pchip::periodic: first and last values must be equal (the last sample closes the period)");
  }
  std::vector<double> h(n - 1), m(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    m[k] = (y[k + 1] - y[k]) / h[k];
  }
  std::vector<double> d(n);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    d[k] = interiorSlope(h[k - 1], h[k], m[k - 1], m[k]);
  }
  // The seam node sees the last interval on its left and the first on its right.
  d[0] = d[n - 1] = interiorSlope(h[n - 2], h[0], m[n - 2], m[0]);
  return d;
}

void Pchip::assign(std::vector<double> x, std::vector<double> y, std::vector<double> slopes)
{
  validateSamples(x, y);
  if (slopes.size() != x.size()) {
    throw std::invalid_argument("Pchip: " + std::to_string(slopes.size()) + " slopes for " +
                                std::to_string(x.size()) + " points");
  }
  for (std::size_t k = 0; k < slopes.size(); ++k) {
    if (!std::isfinite(slopes[k])) {
      throw std::invalid_argument("Pchip: non-finite slope at index " + std::to_string(k));
    }
  }
  x_ = std::move(x);
  y_ = std::move(y);
  d_ = std::move(slopes);
  coefficients_.resize(x_.size() - 1);
  for (std::size_t k = 0; k + 1 < x_.size(); ++k) {
    // SciPy's CubicHermiteSpline coefficients, same operation order.
    const double h = x_[k + 1] - x_[k];
    const double slope = (y_[k + 1] - y_[k]) / h;
    const double t = (d_[k] + d_[k + 1] - 2.0 * slope) / h;
    coefficients_[k] = { y_[k], d_[k], (slope - d_[k]) / h - t, t / h };
    // Finite samples and slopes can still overflow here (values near 1e308,
    // or a huge step over a tiny interval): an interpolant that returns inf
    // or NaN between finite samples is refused instead.
    for (double c : coefficients_[k]) {
      if (!std::isfinite(c)) {
        throw std::invalid_argument("Pchip: the cubic of interval " + std::to_string(k) +
                                    " overflows (values too large for their spacing)");
      }
    }
  }
}

std::size_t Pchip::segmentIndex(double x) const
{
  if (std::isnan(x)) {
    throw std::invalid_argument("Pchip: evaluation at NaN");
  }
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::ptrdiff_t k = (it - x_.begin()) - 1;
  return static_cast<std::size_t>(
    std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(coefficients_.size()) - 1));
}

double Pchip::value(double x) const
{
  return derivative(x, 0);
}

double Pchip::derivative(double x, int order) const
{
  if (order < 0) {
    throw std::invalid_argument("Pchip::derivative: negative order " + std::to_string(order));
  }
  const std::size_t k = segmentIndex(x);
  const std::array<double, 4>& a = coefficients_[k];
  const double t = x - x_[k];
  switch (order) {
    case 0:
      return ((a[3] * t + a[2]) * t + a[1]) * t + a[0];
    case 1:
      return (3.0 * a[3] * t + 2.0 * a[2]) * t + a[1];
    case 2:
      return 6.0 * a[3] * t + 2.0 * a[2];
    case 3:
      return 6.0 * a[3];
    default:
      return 0.0;
  }
}

double Pchip::integral() const
{
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < x_.size(); ++k) {
    const double h = x_[k + 1] - x_[k];
    sum += h * (y_[k] + y_[k + 1]) / 2.0 + h * h * (d_[k] - d_[k + 1]) / 12.0;
  }
  return sum;
}

} // namespace mrnav
