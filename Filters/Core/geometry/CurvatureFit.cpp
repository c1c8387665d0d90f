#include "CurvatureFit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrnav {

namespace {

constexpr int kTerms = CurvatureFit::kDegree + 1;
// A power of u whose part not explained by the lower powers (the Cholesky
// pivot over the diagonal entry: a squared sine) is below this carries no
// information of its own in the window: the degree stops below it.
constexpr double kPivotTolerance = 1e-7;
// Table spacing in widths (before the node cap).
constexpr double kTableStepWidths = 1.0 / 8.0;
// Even the shortest path gets this many table intervals: the Hermite pieces
// must resolve the fit when the width exceeds the length.
constexpr std::size_t kMinTableIntervals = 16;
constexpr std::size_t kMaxTableNodesPerNode = 64;
constexpr double kFactorial[5] = { 1.0, 1.0, 2.0, 6.0, 24.0 };

double median(std::vector<double> values)
{
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

double medianSpacing(const std::vector<double>& abscissas)
{
  std::vector<double> spacing;
  spacing.reserve(abscissas.size());
  for (std::size_t i = 1; i < abscissas.size(); ++i) {
    spacing.push_back(abscissas[i] - abscissas[i - 1]);
  }
  return spacing.empty() ? 0.0 : median(spacing);
}

// Unit vector from a to b, also where b - a or its squared norm would
// overflow (distinct points: never zero).
Eigen::Vector3d direction(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  Eigen::Vector3d d = b - a;
  if (!d.allFinite()) {
    d = 0.5 * b - 0.5 * a;
  }
  const double scale = d.cwiseAbs().maxCoeff();
  return scale > 0.0 ? Eigen::Vector3d(d / scale).normalized() : Eigen::Vector3d::UnitX();
}

struct LocalFit
{
  int degree = -1; // -1: no node in the window
  std::array<Eigen::Vector3d, 5> derivative;
};

// Weighted least squares of the nodes [lo, hi) around c. Moments of the
// weights make the Gram matrix Hankel: m_k = sum w u^k, b_k = sum w u^k y.
LocalFit fitAt(double c,
               double width,
               const std::vector<double>& s,
               const std::vector<Eigen::Vector3d>& p,
               std::size_t lo,
               std::size_t hi)
{
  LocalFit fit;
  for (Eigen::Vector3d& d : fit.derivative) {
    d.setZero();
  }
  if (lo >= hi) {
    return fit;
  }
  // Positions relative to the node nearest c, so the fit sees offsets of
  // the window's size and not the coordinates' magnitude; weights relative
  // to that node's, so that a window far from every node cannot underflow.
  std::size_t nearest = lo;
  for (std::size_t i = lo + 1; i < hi; ++i) {
    if (std::abs(s[i] - c) < std::abs(s[nearest] - c)) {
      nearest = i;
    }
  }
  const Eigen::Vector3d origin = p[nearest];
  const double uNearest = (s[nearest] - c) / width;
  std::array<double, 2 * kTerms - 1> moment{};
  Eigen::Matrix<double, kTerms, 3> rhs = Eigen::Matrix<double, kTerms, 3>::Zero();
  for (std::size_t i = lo; i < hi; ++i) {
    const double u = (s[i] - c) / width;
    const double w = std::exp(-0.5 * (u * u - uNearest * uNearest));
    const Eigen::Vector3d y = p[i] - origin;
    double power = w;
    for (int k = 0; k < 2 * kTerms - 1; ++k) {
      moment[k] += power;
      if (k < kTerms) {
        rhs.row(k) += power * y.transpose();
      }
      power *= u;
    }
  }
  // Cholesky of the Hankel Gram matrix, column by column; the first pivot
  // that fails ends the degree (the leading block's factor is the leading
  // part of the full factor).
  Eigen::Matrix<double, kTerms, kTerms> factor = Eigen::Matrix<double, kTerms, kTerms>::Zero();
  int terms = 0;
  for (int j = 0; j < kTerms; ++j) {
    double pivot = moment[2 * j];
    for (int k = 0; k < j; ++k) {
      pivot -= factor(j, k) * factor(j, k);
    }
    if (!(pivot > kPivotTolerance * moment[2 * j])) {
      break;
    }
    factor(j, j) = std::sqrt(pivot);
    for (int i = j + 1; i < kTerms; ++i) {
      double sum = moment[i + j];
      for (int k = 0; k < j; ++k) {
        sum -= factor(i, k) * factor(j, k);
      }
      factor(i, j) = sum / factor(j, j);
    }
    terms = j + 1;
  }
  if (terms == 0) {
    return fit;
  }
  // Forward then back substitution on the leading block.
  Eigen::Matrix<double, kTerms, 3> beta = rhs;
  for (int j = 0; j < terms; ++j) {
    for (int k = 0; k < j; ++k) {
      beta.row(j) -= factor(j, k) * beta.row(k);
    }
    beta.row(j) /= factor(j, j);
  }
  for (int j = terms - 1; j >= 0; --j) {
    for (int k = j + 1; k < terms; ++k) {
      beta.row(j) -= factor(k, j) * beta.row(k);
    }
    beta.row(j) /= factor(j, j);
  }
  if (!beta.topRows(terms).allFinite()) {
    return fit;
  }
  double scale = 1.0;
  for (int k = 0; k < 5 && k < terms; ++k) {
    fit.derivative[k] = kFactorial[k] * beta.row(k).transpose() / scale;
    scale *= width;
  }
  fit.derivative[0] += origin;
  for (const Eigen::Vector3d& d : fit.derivative) {
    if (!d.allFinite()) {
      return LocalFit{}; // a width or offsets beyond double's range
    }
  }
  fit.degree = terms - 1;
  return fit;
}

} // namespace

double defaultCurvatureWidth_m(const PathInterpolant& path)
{
  const std::vector<double>& s = path.nodeAbscissas_m();
  const double spacing = medianSpacing(s);
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw std::invalid_argument("defaultCurvatureWidth_m: the path's node spacing is not positive");
  }
  if (!path.hasRadius()) {
    return 4.0 * spacing;
  }
  std::vector<double> radius;
  radius.reserve(s.size());
  // The lumen's size, not its clearance: the flow radius where there is one.
  for (double node : s) {
    radius.push_back(path.flowRadius_m(node));
  }
  return std::max(1.5 * median(radius), 2.0 * spacing);
}

CurvatureFit::CurvatureFit(const PathInterpolant& path, double width_m)
  : width_(width_m), length_(path.length_m())
{
  if (!(width_m > 0.0) || !std::isfinite(width_m)) {
    throw std::invalid_argument("CurvatureFit: the width must be positive and finite, not " +
                                std::to_string(width_m) + " m");
  }
  const std::vector<double>& s = path.nodeAbscissas_m();
  std::vector<Eigen::Vector3d> p(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    p[i] = path.position(s[i]);
  }
  // A width far below the node spacing (or a few wide gaps) would ask for
  // more table nodes than the nodes can shape: the fit is straight between
  // them there anyway.
  const std::size_t cap =
    std::min(kMaxTableNodes - 1, kMaxTableNodesPerNode * s.size() + kMinTableIntervals);
  const double wanted = std::ceil(length_ / (kTableStepWidths * width_));
  const std::size_t intervals =
    std::isfinite(wanted)
      ? std::clamp(static_cast<std::size_t>(std::min(wanted, double(cap))), kMinTableIntervals, cap)
      : cap;
  step_ = length_ / static_cast<double>(intervals);
  for (std::vector<Eigen::Vector3d>& d : derivative_) {
    d.resize(intervals + 1);
  }
  chordDirection_.resize(intervals + 1);
  speed_.assign(intervals + 1, 1.0);
  std::vector<double> centre(intervals + 1);
  std::size_t bracket = 0;
  for (std::size_t j = 0; j <= intervals; ++j) {
    centre[j] = j == intervals ? length_ : step_ * static_cast<double>(j);
    while (bracket + 2 < s.size() && s[bracket + 1] <= centre[j]) {
      ++bracket;
    }
    chordDirection_[j] = direction(p[bracket], p[bracket + 1]);
  }

  fitTwice(path, s, p, centre);
  // Smooth nodes (an exact or well-centred centerline) can afford a narrower
  // width in bends tighter than the width, which would otherwise be
  // flattened; noisy ones cannot (K's noise grows as w^-2.5). The pilot fit
  // underestimates K, so the caps are refined once more.
  double squares = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Interval at = locate(footAbscissa(p[i], s[i]));
    squares += (field(at, 0) - p[i]).squaredNorm();
  }
  residual_ = std::sqrt(squares / static_cast<double>(s.size()));
  // Exact nodes have no noise for the widening at the ends to average, only
  // the bias it adds there.
  if (residual_ <= kExactResidualShare * width_) {
    endWidening_ = 0.0;
    fitTwice(path, s, p, centre);
  }
  if (residual_ <= kSmoothResidualShare * width_) {
    for (int round = 0; round < kBendRounds && capWidthToBends(); ++round) {
      fitTwice(path, s, p, centre);
    }
  }

  for (std::size_t j = 0; j < intervals; ++j) {
    for (double t : { 0.0, 0.25, 0.5, 0.75 }) {
      const Interval at{ j, t };
      maxCurvature_ = std::max(maxCurvature_, curvatureOf(field(at, 1), field(at, 2)));
    }
  }
  const Interval end{ intervals - 1, 1.0 };
  maxCurvature_ = std::max(maxCurvature_, curvatureOf(field(end, 1), field(end, 2)));
}

void CurvatureFit::fitTwice(const PathInterpolant& path,
                            const std::vector<double>& s,
                            const std::vector<Eigen::Vector3d>& p,
                            const std::vector<double>& centre)
{
  const std::size_t intervals = centre.size() - 1;
  speed_.assign(intervals + 1, 1.0);
  // Pass 1 over the interpolant's abscissas, whose jitter-driven speed
  // noise would bias K; pass 2 over the pass-1 curve's own arc length, each
  // node at its foot on that curve (see the header).
  tabulate(path, s, p, centre);
  std::vector<double> arc(intervals + 1, 0.0);
  for (std::size_t j = 0; j < intervals; ++j) {
    arc[j + 1] = arc[j] + arcLength(j, 1.0);
  }
  std::vector<std::pair<double, std::size_t>> foot(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Interval at = locate(footAbscissa(p[i], s[i]));
    foot[i] = { arc[at.node] + arcLength(at.node, at.t), i };
  }
  std::stable_sort(
    foot.begin(), foot.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> a(s.size());
  std::vector<Eigen::Vector3d> q(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    a[i] = foot[i].first;
    q[i] = p[foot[i].second];
  }
  for (std::size_t j = 0; j <= intervals; ++j) {
    const double speed = derivative_[1][j].norm();
    speed_[j] = std::isfinite(speed) ? speed : 0.0;
  }
  tabulate(path, a, q, arc);
}

bool CurvatureFit::capWidthToBends()
{
  const std::size_t nodes = derivative_[0].size();
  std::vector<double> cap(nodes, std::numeric_limits<double>::infinity());
  const double floor = width_ * kMinBendWidthShare;
  for (std::size_t j = 0; j < nodes; ++j) {
    const Interval at = j + 1 < nodes ? Interval{ j, 0.0 } : Interval{ j - 1, 1.0 };
    const double k = curvatureOf(field(at, 1), field(at, 2));
    if (k > 0.0)
      cap[j] = std::max(floor, kBendWidthTimesCurvature / k);
  }
  // Each cap holds over one width either side, so that a bend's whole window
  // is narrowed and the width varies smoothly along the path.
  // A width beyond the whole table (a path much shorter than its lumen is
  // wide) reaches every node; the ratio must not be converted unbounded.
  const double widths = std::ceil(width_ / step_);
  const std::size_t reach =
    widths < static_cast<double>(nodes) ? static_cast<std::size_t>(widths) : nodes;
  std::vector<double> spread(nodes);
  bool narrower = false;
  for (std::size_t j = 0; j < nodes; ++j) {
    const std::size_t lo = j > reach ? j - reach : 0;
    const std::size_t hi = std::min(nodes - 1, j + reach);
    spread[j] = *std::min_element(cap.begin() + static_cast<std::ptrdiff_t>(lo),
                                  cap.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
    const double old = widthCap_.empty() ? std::numeric_limits<double>::infinity() : widthCap_[j];
    narrower = narrower || spread[j] < 0.98 * std::min(old, width_);
  }
  widthCap_ = std::move(spread);
  return narrower;
}

void CurvatureFit::tabulate(const PathInterpolant& path,
                            const std::vector<double>& s,
                            const std::vector<Eigen::Vector3d>& p,
                            const std::vector<double>& centre)
{
  const double first = centre.front(), last = centre.back();
  for (std::size_t j = 0; j < centre.size(); ++j) {
    const double c = centre[j];
    // A bend's cap narrows the base width; the ends still widen it.
    const double base = widthCap_.empty() ? width_ : std::min(width_, widthCap_[j]);
    const double width = base / width_ * widthAt(std::min(c - first, last - c));
    const double reach = kWindowWidths * width;
    const std::size_t lo =
      static_cast<std::size_t>(std::lower_bound(s.begin(), s.end(), c - reach) - s.begin());
    const std::size_t hi =
      static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), c + reach) - s.begin());
    const LocalFit fit = fitAt(c, width, s, p, lo, std::max(lo, hi));
    if (fit.degree >= 1) {
      for (int k = 0; k < 5; ++k) {
        derivative_[k][j] = fit.derivative[k];
      }
    } else {
      // One node (or none) in the window: straight along the chord, through
      // the node if there is one, else through the interpolant.
      derivative_[0][j] =
        fit.degree == 0 ? fit.derivative[0] : path.position(step_ * static_cast<double>(j));
      derivative_[1][j] = chordDirection_[j];
      for (int k = 2; k < 5; ++k) {
        derivative_[k][j].setZero();
      }
    }
  }
}

double CurvatureFit::widthAt(double fromEnd) const
{
  const double inside = std::max(0.0, 1.0 - fromEnd / (kEndWidths * width_));
  return width_ * (1.0 + endWidening_ * inside * inside);
}

double CurvatureFit::arcLength(std::size_t node, double t) const
{
  // 4-point Gauss-Legendre over the first t of the interval.
  constexpr double x[2] = { 0.3399810435848563, 0.8611363115940526 };
  constexpr double w[2] = { 0.6521451548625461, 0.3478548451374538 };
  double sum = 0.0;
  for (int k = 0; k < 2; ++k) {
    for (double sign : { -1.0, 1.0 }) {
      sum += w[k] * field({ node, 0.5 * t * (1.0 + sign * x[k]) }, 1).norm();
    }
  }
  return 0.5 * t * step_ * sum;
}

double CurvatureFit::footAbscissa(const Eigen::Vector3d& point, double start) const
{
  // Newton on (r(c) - point) . r'(c) = 0 from the node's own abscissa, in
  // steps of at most a width; a foot more than a width away (a hairpin's
  // other limb, a fit that does not reach the point) is not trusted.
  double c = start;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Interval at = locate(c);
    const Eigen::Vector3d offset = field(at, 0) - point;
    const Eigen::Vector3d first = field(at, 1);
    const double slope = first.squaredNorm() + offset.dot(field(at, 2));
    const double newton = -offset.dot(first) / slope;
    if (!(slope > 0.0) || !std::isfinite(newton)) {
      break;
    }
    const double step = std::clamp(newton, -width_, width_);
    c = std::clamp(c + step, 0.0, length_);
    if (std::abs(step) < 1e-12 * width_) {
      break;
    }
  }
  return std::abs(c - start) <= width_ && std::isfinite(c) ? c : start;
}

CurvatureFit::Interval CurvatureFit::locate(double abscissa_m) const
{
  const std::size_t intervals = derivative_[0].size() - 1;
  if (std::isnan(abscissa_m)) {
    throw std::invalid_argument("CurvatureFit: the abscissa is NaN");
  }
  const double x = std::clamp(abscissa_m, 0.0, length_) / step_;
  const std::size_t j = std::min(static_cast<std::size_t>(x), intervals - 1);
  return { j, std::min(x - static_cast<double>(j), 1.0) };
}

Eigen::Vector3d CurvatureFit::field(const Interval& at, int order) const
{
  // The fields are derivatives with respect to the fit's own arc length a;
  // along the table's abscissa s their slope is (da/ds) times the next one.
  const double t = at.t, t2 = t * t, t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + t;
  const double h01 = -2.0 * t3 + 3.0 * t2, h11 = t3 - t2;
  const std::size_t j = at.node;
  const std::vector<Eigen::Vector3d>& value = derivative_[order];
  const std::vector<Eigen::Vector3d>& slope = derivative_[order + 1];
  return h00 * value[j] + (h10 * step_ * speed_[j]) * slope[j] + h01 * value[j + 1] +
         (h11 * step_ * speed_[j + 1]) * slope[j + 1];
}

double CurvatureFit::curvatureOf(const Eigen::Vector3d& first, const Eigen::Vector3d& second) const
{
  const double speed = first.norm();
  if (!(speed > 0.0)) {
    return 0.0; // the fit stands still: no direction, no bend to report
  }
  const double k = first.cross(second).norm() / (speed * speed * speed);
  return k * width_ < kStraightCurvatureTimesWidth ? 0.0 : k;
}

Eigen::Vector3d CurvatureFit::tangentOf(const Interval& at, const Eigen::Vector3d& first) const
{
  if (first.squaredNorm() > 0.0 && first.allFinite()) {
    return first;
  }
  return chordDirection_[at.t < 0.5 ? at.node : at.node + 1];
}

double CurvatureFit::curvature_per_m(double abscissa_m) const
{
  const Interval at = locate(abscissa_m);
  return curvatureOf(field(at, 1), field(at, 2));
}

double CurvatureFit::torsion_per_m(double abscissa_m) const
{
  const Interval at = locate(abscissa_m);
  const Eigen::Vector3d first = field(at, 1), second = field(at, 2);
  if (!(curvatureOf(first, second) > 0.0)) {
    return 0.0;
  }
  const Eigen::Vector3d cross = first.cross(second);
  return cross.dot(field(at, 3)) / cross.squaredNorm();
}

CurveDerivatives CurvatureFit::derivatives(double abscissa_m) const
{
  const Interval at = locate(abscissa_m);
  CurveDerivatives d;
  d.position = field(at, 0);
  d.first = field(at, 1);
  d.second = field(at, 2);
  d.third = field(at, 3);
  return d;
}

FrenetFrame CurvatureFit::frame(double abscissa_m, const Eigen::Vector3d& previousNormal) const
{
  const Interval at = locate(abscissa_m);
  const Eigen::Vector3d first = tangentOf(at, field(at, 1));
  const Eigen::Vector3d second = field(at, 2);
  const bool straight = !(curvatureOf(first, second) > 0.0);
  return frenetFrame(
    first, straight ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : second, previousNormal);
}

std::vector<CurveGeometrySample> sampleCurveGeometry(const CurvatureFit& fit,
                                                     const std::vector<double>& abscissas_m)
{
  std::vector<CurveGeometrySample> out;
  out.reserve(abscissas_m.size());
  Eigen::Vector3d previousNormal = Eigen::Vector3d::Zero();
  for (double s : abscissas_m) {
    CurveGeometrySample sample;
    sample.abscissa_m = s;
    sample.curvature_per_m = fit.curvature_per_m(s);
    sample.torsion_per_m = fit.torsion_per_m(s);
    sample.frame = fit.frame(s, previousNormal);
    previousNormal = sample.frame.normal;
    out.push_back(sample);
  }
  return out;
}

std::vector<CurveGeometrySample> sampleCurveGeometry(const PathInterpolant& path,
                                                     const std::vector<double>& abscissas_m,
                                                     double width_m)
{
  return sampleCurveGeometry(CurvatureFit(path, width_m), abscissas_m);
}

std::vector<CurveGeometrySample> sampleCurveGeometry(const PathInterpolant& path,
                                                     const std::vector<double>& abscissas_m)
{
  return sampleCurveGeometry(path, abscissas_m, defaultCurvatureWidth_m(path));
}

} // namespace mrnav
