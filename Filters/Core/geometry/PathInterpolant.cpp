#include "PathInterpolant.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

// 8-point Gauss–Legendre on [-1, 1], symmetric half.
constexpr double kGaussX[4] = { 0.1834346424956498,
                                0.5255324099163290,
                                0.7966664774136267,
                                0.9602898564975363 };
constexpr double kGaussW[4] = { 0.3626837833783620,
                                0.3137066458778873,
                                0.2223810344533745,
                                0.1012285362903763 };
constexpr double kPieceTolerance = 1e-13;
constexpr int kMaxPieceDepth = 12;

struct LocalDerivatives
{
  Eigen::Vector3d r, d1, d2, d3;
};

template<class Segment>
LocalDerivatives evaluate(const Segment& seg, double t)
{
  const auto& a = seg.a;
  return { ((a[3] * t + a[2]) * t + a[1]) * t + a[0],
           (3.0 * a[3] * t + 2.0 * a[2]) * t + a[1],
           6.0 * a[3] * t + 2.0 * a[2],
           6.0 * a[3] };
}

template<class Segment>
double speedAt(const Segment& seg, double t)
{
  const auto& a = seg.a;
  return ((3.0 * a[3] * t + 2.0 * a[2]) * t + a[1]).norm();
}

template<class Segment>
double gaussLength(const Segment& seg, double t0, double t1)
{
  const double c = 0.5 * (t0 + t1), h = 0.5 * (t1 - t0);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    sum += kGaussW[i] * (speedAt(seg, c - h * kGaussX[i]) + speedAt(seg, c + h * kGaussX[i]));
  }
  return sum * h;
}

std::vector<Eigen::Vector3d> rowsOf(const Eigen::MatrixX3d& m)
{
  std::vector<Eigen::Vector3d> rows(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    rows[static_cast<std::size_t>(i)] = m.row(i).transpose();
  }
  return rows;
}

void requireFinite(double v, const char* what)
{
  if (std::isnan(v)) {
    throw std::invalid_argument(std::string("PathInterpolant: ") + what + " is NaN");
  }
}

} // namespace

PathInterpolant::PathInterpolant(const Eigen::MatrixX3d& points_m,
                                 const std::vector<double>& radii_m)
{
  build(rowsOf(points_m), radii_m);
}

PathInterpolant::PathInterpolant(const std::vector<Eigen::Vector3d>& points_m,
                                 const std::vector<double>& radii_m)
{
  build(points_m, radii_m);
}

void PathInterpolant::build(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<double>& radii)
{
  const std::size_t n = points.size();
  if (n < 2) {
    throw std::invalid_argument("PathInterpolant: needs at least 2 points, got " +
                                std::to_string(n));
  }
  if (!radii.empty() && radii.size() != n) {
    throw std::invalid_argument("PathInterpolant: " + std::to_string(radii.size()) + " radii for " +
                                std::to_string(n) + " points");
  }
  chord_.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!points[k].allFinite()) {
      throw std::invalid_argument("PathInterpolant: point " + std::to_string(k) + " is not finite");
    }
    if (!radii.empty() && !(radii[k] > 0.0 && std::isfinite(radii[k]))) {
      throw std::invalid_argument("PathInterpolant: radius " + std::to_string(k) +
                                  " must be positive and finite");
    }
    if (k > 0) {
      const double step = (points[k] - points[k - 1]).norm();
      if (!(step > 0.0)) {
        throw std::invalid_argument("PathInterpolant: points " + std::to_string(k - 1) + " and " +
                                    std::to_string(k) + " coincide");
      }
      chord_[k] = chord_[k - 1] + step;
    }
  }

  std::array<Pchip, 3> coordinate = { Pchip({ 0.0, 1.0 }, { 0.0, 0.0 }),
                                      Pchip({ 0.0, 1.0 }, { 0.0, 0.0 }),
                                      Pchip({ 0.0, 1.0 }, { 0.0, 0.0 }) };
  for (int c = 0; c < 3; ++c) {
    std::vector<double> values(n);
    for (std::size_t k = 0; k < n; ++k) {
      values[k] = points[k][c];
    }
    coordinate[c] = Pchip(chord_, values);
  }
  if (!radii.empty()) {
    radius_ = Pchip(chord_, radii);
    hasRadius_ = true;
  }

  segments_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    Segment& seg = segments_[k];
    seg.u0 = chord_[k];
    seg.h = chord_[k + 1] - chord_[k];
    for (int c = 0; c < 3; ++c) {
      const std::array<double, 4>& a = coordinate[c].coefficients(k);
      for (int j = 0; j < 4; ++j) {
        seg.a[j][c] = a[j];
      }
    }
    // A cubic lies in the convex hull of its Bezier control points, so this
    // box bounds the segment from below in distance queries.
    const LocalDerivatives start = evaluate(seg, 0.0), end = evaluate(seg, seg.h);
    seg.hull = Eigen::AlignedBox3d(start.r);
    seg.hull.extend(end.r);
    seg.hull.extend(start.r + seg.h / 3.0 * start.d1);
    seg.hull.extend(end.r - seg.h / 3.0 * end.d1);
  }

  pieceT0_.clear();
  pieceAbscissa_.clear();
  pieceSegment_.clear();
  firstPiece_.assign(n, 0);
  nodeAbscissa_.assign(n, 0.0);
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    firstPiece_[k] = pieceT0_.size();
    nodeAbscissa_[k] = s;
    const std::size_t before = pieceT0_.size();
    addPieces(k, 0.0, segments_[k].h, 0);
    // addPieces stored piece lengths in pieceAbscissa_; turn them cumulative.
    for (std::size_t p = before; p < pieceT0_.size(); ++p) {
      const double length = pieceAbscissa_[p];
      pieceAbscissa_[p] = s;
      s += length;
    }
  }
  firstPiece_[n - 1] = pieceT0_.size();
  nodeAbscissa_[n - 1] = s;
}

void PathInterpolant::addPieces(std::size_t k, double t0, double t1, int depth)
{
  const Segment& seg = segments_[k];
  const double whole = gaussLength(seg, t0, t1);
  const double mid = 0.5 * (t0 + t1);
  const double halves = gaussLength(seg, t0, mid) + gaussLength(seg, mid, t1);
  if (std::abs(whole - halves) <= kPieceTolerance * halves || depth >= kMaxPieceDepth) {
    // Keep the single-rule value, so that partial integrals from the piece
    // start (the same rule) meet the next piece exactly.
    pieceT0_.push_back(t0);
    pieceAbscissa_.push_back(whole);
    pieceSegment_.push_back(k);
    return;
  }
  addPieces(k, t0, mid, depth + 1);
  addPieces(k, mid, t1, depth + 1);
}

PathInterpolant::Location PathInterpolant::locateChord(double u) const
{
  requireFinite(u, "chord parameter");
  u = std::clamp(u, 0.0, chord_.back());
  const auto it = std::upper_bound(chord_.begin(), chord_.end(), u);
  const std::size_t k = std::min<std::size_t>(
    static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - chord_.begin() - 1, 0)),
    segments_.size() - 1);
  return { k, std::clamp(u - segments_[k].u0, 0.0, segments_[k].h) };
}

double PathInterpolant::abscissaAt(const Location& at) const
{
  std::size_t p = firstPiece_[at.segment];
  while (p + 1 < firstPiece_[at.segment + 1] && pieceT0_[p + 1] <= at.t) {
    ++p;
  }
  return pieceAbscissa_[p] + gaussLength(segments_[at.segment], pieceT0_[p], at.t);
}

PathInterpolant::Location PathInterpolant::locateAbscissa(double s) const
{
  requireFinite(s, "abscissa");
  s = std::clamp(s, 0.0, length_m());
  const auto it = std::upper_bound(pieceAbscissa_.begin(), pieceAbscissa_.end(), s);
  const std::size_t p =
    static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - pieceAbscissa_.begin() - 1, 0));
  const std::size_t k = pieceSegment_[p];
  const Segment& seg = segments_[k];
  const bool lastInSegment = p + 1 >= firstPiece_[k + 1];
  const double ta = pieceT0_[p];
  const double tb = lastInSegment ? seg.h : pieceT0_[p + 1];
  const double sEnd = p + 1 < pieceAbscissa_.size() ? pieceAbscissa_[p + 1] : length_m();
  const double target = s - pieceAbscissa_[p];
  if (!(sEnd > pieceAbscissa_[p])) {
    return { k, ta }; // a piece of zero length (the curve stands still)
  }
  // Initial guess from the cubic Hermite inverse, which knows dt/ds = 1/speed
  // at both ends; then Newton on L(t) = target, L' = speed, inside a
  // shrinking bracket. One or two steps usually suffice.
  const double pieceLength = sEnd - pieceAbscissa_[p];
  const double x = std::clamp(target / pieceLength, 0.0, 1.0);
  const double va = speedAt(seg, ta), vb = speedAt(seg, tb);
  double t = ta + (tb - ta) * x;
  if (va > 0.0 && vb > 0.0) {
    const double x2 = x * x, x3 = x2 * x;
    t = (2 * x3 - 3 * x2 + 1) * ta + (x3 - 2 * x2 + x) * pieceLength / va +
        (-2 * x3 + 3 * x2) * tb + (x3 - x2) * pieceLength / vb;
    t = std::clamp(t, ta, tb);
  }
  double lo = ta, hi = tb;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double f = gaussLength(seg, ta, t) - target;
    if (f == 0.0) {
      break;
    }
    if (f > 0.0) {
      hi = t;
    } else {
      lo = t;
    }
    const double v = speedAt(seg, t);
    double next = v > 0.0 ? t - f / v : 0.5 * (lo + hi);
    if (!(next >= lo && next <= hi)) {
      next = 0.5 * (lo + hi);
    }
    // Newton's error after a step of size d is about (speed'/2 speed) d^2,
    // so a step below 1e-9 of the piece leaves nothing to correct.
    const bool converged = std::abs(next - t) <= 1e-9 * (tb - ta);
    t = next;
    if (converged || hi - lo <= 1e-15 * seg.h) {
      break;
    }
  }
  return { k, t };
}

CurveDerivatives PathInterpolant::chordDerivativesAt(const Location& at) const
{
  const LocalDerivatives d = evaluate(segments_[at.segment], at.t);
  CurveDerivatives out;
  out.position = d.r;
  out.first = d.d1;
  out.second = d.d2;
  out.third = d.d3;
  return out;
}

CurveDerivatives PathInterpolant::chordDerivatives(double chord_m) const
{
  return chordDerivativesAt(locateChord(chord_m));
}

double PathInterpolant::chordParameter(double abscissa_m) const
{
  const Location at = locateAbscissa(abscissa_m);
  return segments_[at.segment].u0 + at.t;
}

double PathInterpolant::abscissaAtChordParameter(double chord_m) const
{
  return abscissaAt(locateChord(chord_m));
}

Eigen::Vector3d PathInterpolant::position(double abscissa_m) const
{
  const Location at = locateAbscissa(abscissa_m);
  return evaluate(segments_[at.segment], at.t).r;
}

CurveDerivatives PathInterpolant::derivatives(double abscissa_m) const
{
  const Location at = locateAbscissa(abscissa_m);
  const LocalDerivatives d = evaluate(segments_[at.segment], at.t);
  // Chain rule with u(s): sigma = |r_u|, u' = 1/sigma, u'' = -sigma_u/sigma^3,
  // u''' = -sigma_uu/sigma^4 + 3 sigma_u^2/sigma^5.
  const double sigma = d.d1.norm();
  CurveDerivatives out;
  out.position = d.r;
  if (!(sigma > 0.0)) {
    return out; // the curve stands still here; no direction to report
  }
  const double sigmaU = d.d1.dot(d.d2) / sigma;
  const double sigmaUU = (d.d2.squaredNorm() + d.d1.dot(d.d3) - sigmaU * sigmaU) / sigma;
  const double u1 = 1.0 / sigma;
  const double u2 = -sigmaU / (sigma * sigma * sigma);
  const double u3 = -sigmaUU * u1 * u1 * u1 * u1 + 3.0 * sigmaU * sigmaU * u1 * u1 * u1 * u1 * u1;
  out.first = d.d1 * u1;
  out.second = d.d2 * (u1 * u1) + d.d1 * u2;
  out.third = d.d3 * (u1 * u1 * u1) + 3.0 * d.d2 * (u1 * u2) + d.d1 * u3;
  return out;
}

double PathInterpolant::radius_m(double abscissa_m) const
{
  if (!hasRadius_) {
    throw std::invalid_argument("PathInterpolant: the path was built without radii");
  }
  return radius_.value(chordParameter(abscissa_m));
}

double PathInterpolant::radiusSlope(double abscissa_m) const
{
  if (!hasRadius_) {
    throw std::invalid_argument("PathInterpolant: the path was built without radii");
  }
  const Location at = locateAbscissa(abscissa_m);
  const Segment& seg = segments_[at.segment];
  const double sigma = speedAt(seg, at.t);
  return sigma > 0.0 ? radius_.derivative(seg.u0 + at.t, 1) / sigma : 0.0;
}

void PathInterpolant::setFlowRadii(const std::vector<double>& flowRadii_m)
{
  if (flowRadii_m.size() != chord_.size()) {
    throw std::invalid_argument("PathInterpolant: " + std::to_string(flowRadii_m.size()) +
                                " flow radii for " + std::to_string(chord_.size()) + " points");
  }
  for (std::size_t k = 0; k < flowRadii_m.size(); ++k) {
    if (!(flowRadii_m[k] > 0.0 && std::isfinite(flowRadii_m[k]))) {
      throw std::invalid_argument("PathInterpolant: flow radius " + std::to_string(k) +
                                  " must be positive and finite");
    }
  }
  flowRadius_ = Pchip(chord_, flowRadii_m);
  hasFlowRadius_ = true;
}

double PathInterpolant::flowRadius_m(double abscissa_m) const
{
  return hasFlowRadius_ ? flowRadius_.value(chordParameter(abscissa_m)) : radius_m(abscissa_m);
}

double PathInterpolant::flowRadiusSlope(double abscissa_m) const
{
  if (!hasFlowRadius_) {
    return radiusSlope(abscissa_m);
  }
  const Location at = locateAbscissa(abscissa_m);
  const Segment& seg = segments_[at.segment];
  const double sigma = speedAt(seg, at.t);
  return sigma > 0.0 ? flowRadius_.derivative(seg.u0 + at.t, 1) / sigma : 0.0;
}

void PathInterpolant::setFlowShares(const std::vector<double>& shares)
{
  if (shares.size() != chord_.size()) {
    throw std::invalid_argument("PathInterpolant: " + std::to_string(shares.size()) +
                                " flow shares for " + std::to_string(chord_.size()) + " points");
  }
  for (std::size_t k = 0; k < shares.size(); ++k) {
    if (!std::isfinite(shares[k])) {
      throw std::invalid_argument("PathInterpolant: flow share " + std::to_string(k) +
                                  " is not finite");
    }
  }
  // pchip keeps a step of the share at a junction monotone: no overshoot
  // to a flow that no branch carries.
  flowShare_ = Pchip(chord_, shares);
  hasFlowShare_ = true;
}

double PathInterpolant::flowShare(double abscissa_m) const
{
  return hasFlowShare_ ? flowShare_.value(chordParameter(abscissa_m)) : 1.0;
}

double PathInterpolant::flowShareSlope(double abscissa_m) const
{
  if (!hasFlowShare_) {
    return 0.0;
  }
  const Location at = locateAbscissa(abscissa_m);
  const Segment& seg = segments_[at.segment];
  const double sigma = speedAt(seg, at.t);
  return sigma > 0.0 ? flowShare_.derivative(seg.u0 + at.t, 1) / sigma : 0.0;
}

PathSamples PathInterpolant::resample(double spacing_m) const
{
  if (!(spacing_m > 0.0) || !std::isfinite(spacing_m)) {
    throw std::invalid_argument("PathInterpolant::resample: spacing must be positive and finite");
  }
  const double length = length_m();
  if (length / spacing_m > 1e8) {
    throw std::invalid_argument("PathInterpolant::resample: spacing gives more than 1e8 samples");
  }
  PathSamples out;
  for (std::size_t i = 0;; ++i) {
    const double s = static_cast<double>(i) * spacing_m;
    if (s >= length - 1e-6 * spacing_m) {
      break;
    }
    out.abscissa_m.push_back(s);
  }
  out.abscissa_m.push_back(length);
  for (double s : out.abscissa_m) {
    const Location at = locateAbscissa(s);
    out.position_m.push_back(evaluate(segments_[at.segment], at.t).r);
    if (hasRadius_) {
      out.radius_m.push_back(radius_.value(segments_[at.segment].u0 + at.t));
    }
  }
  return out;
}

PathInterpolant::Candidate PathInterpolant::nearestOnSegment(std::size_t k,
                                                             const Eigen::Vector3d& p) const
{
  const Segment& seg = segments_[k];
  // Coarse samples pick the basin, Newton on (r - p).r' = 0 polishes it.
  Candidate best;
  best.squaredDistance = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 4; ++i) {
    const double t = seg.h * i / 4.0;
    const Eigen::Vector3d r = evaluate(seg, t).r;
    const double d2 = (r - p).squaredNorm();
    if (d2 < best.squaredDistance) {
      best = { { k, t }, d2, r };
    }
  }
  double t = best.at.t;
  for (int iteration = 0; iteration < 12; ++iteration) {
    const LocalDerivatives d = evaluate(seg, t);
    const Eigen::Vector3d offset = d.r - p;
    const double g = offset.dot(d.d1);
    const double gPrime = d.d1.squaredNorm() + offset.dot(d.d2);
    if (!(gPrime > 0.0)) {
      break; // not a minimum nearby; keep the best sample
    }
    const double next = std::clamp(t - g / gPrime, 0.0, seg.h);
    const bool converged = std::abs(next - t) <= 1e-14 * seg.h;
    t = next;
    if (converged) {
      break;
    }
  }
  const Eigen::Vector3d r = evaluate(seg, t).r;
  const double d2 = (r - p).squaredNorm();
  if (d2 < best.squaredDistance) {
    best = { { k, t }, d2, r };
  }
  return best;
}

PathInterpolant::Candidate PathInterpolant::globalNearest(const Eigen::Vector3d& p,
                                                          Candidate best) const
{
  if (!std::isfinite(best.squaredDistance)) {
    // Seed with the segment whose hull is nearest, so pruning bites at once.
    std::size_t seed = 0;
    double seedBound = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < segments_.size(); ++k) {
      const double bound = segments_[k].hull.squaredExteriorDistance(p);
      if (bound < seedBound) {
        seedBound = bound;
        seed = k;
      }
    }
    best = nearestOnSegment(seed, p);
  }
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    if (segments_[k].hull.squaredExteriorDistance(p) < best.squaredDistance) {
      const Candidate c = nearestOnSegment(k, p);
      if (c.squaredDistance < best.squaredDistance) {
        best = c;
      }
    }
  }
  return best;
}

ClosestPathPoint PathInterpolant::toResult(const Candidate& c) const
{
  ClosestPathPoint out;
  out.abscissa_m = abscissaAt(c.at);
  out.distance_m = std::sqrt(c.squaredDistance);
  out.point_m = c.point;
  return out;
}

ClosestPathPoint PathInterpolant::closestPoint(const Eigen::Vector3d& point_m) const
{
  if (!point_m.allFinite()) {
    throw std::invalid_argument("PathInterpolant::closestPoint: query point is not finite");
  }
  Candidate none;
  none.squaredDistance = std::numeric_limits<double>::infinity();
  return toResult(globalNearest(point_m, none));
}

PathInterpolant::Candidate PathInterpolant::descend(Location at,
                                                    const Eigen::Vector3d& p,
                                                    bool& converged) const
{
  // Safeguarded Newton on g(u) = (r(u) - p) . r'(u) along the chord
  // parameter, crossing segment ends as needed, each step at most one segment
  // long and accepted only if the distance does not grow.
  converged = false;
  auto squaredDistance = [&](const Location& l) {
    return (evaluate(segments_[l.segment], l.t).r - p).squaredNorm();
  };
  auto moveBy = [&](Location l, double du) {
    l.t += du;
    while (l.t < 0.0 && l.segment > 0) {
      --l.segment;
      l.t += segments_[l.segment].h;
    }
    while (l.t > segments_[l.segment].h && l.segment + 1 < segments_.size()) {
      l.t -= segments_[l.segment].h;
      ++l.segment;
    }
    l.t = std::clamp(l.t, 0.0, segments_[l.segment].h);
    return l;
  };
  double f = squaredDistance(at);
  for (int iteration = 0; iteration < 64; ++iteration) {
    const Segment& seg = segments_[at.segment];
    const LocalDerivatives d = evaluate(seg, at.t);
    const Eigen::Vector3d offset = d.r - p;
    const double g = offset.dot(d.d1);
    if (g == 0.0) {
      converged = true;
      break;
    }
    const double gPrime = d.d1.squaredNorm() + offset.dot(d.d2);
    double step = gPrime > 0.0 ? -g / gPrime : (g > 0.0 ? -seg.h : seg.h);
    step = std::clamp(step, -seg.h, seg.h);
    Location next = moveBy(at, step);
    double fNext = squaredDistance(next);
    // Close to the minimum f changes by less than its rounding, so only
    // larger steps are checked for descent; Newton is safe for the small ones.
    const bool small = gPrime > 0.0 && std::abs(step) <= 1e-3 * seg.h;
    if (small) {
      fNext = std::min(fNext, f);
    }
    for (int halving = 0; fNext > f && halving < 40; ++halving) {
      step *= 0.5;
      next = moveBy(at, step);
      fNext = squaredDistance(next);
    }
    // Positions carry rounding of about 1e-16 of the coordinates, so steps
    // stall near 1e-13 of a segment; 1e-11 of it is far below any tolerance.
    const bool settled = next.segment == at.segment && std::abs(next.t - at.t) <= 1e-11 * seg.h;
    if (fNext <= f) {
      at = next;
      f = squaredDistance(next);
    }
    if (settled) {
      converged = true;
      break;
    }
  }
  Candidate c;
  c.at = at;
  c.point = evaluate(segments_[at.segment], at.t).r;
  c.squaredDistance = (c.point - p).squaredNorm();
  return c;
}

ClosestPathPoint PathInterpolant::closestPoint(const Eigen::Vector3d& point_m,
                                               double hintAbscissa_m,
                                               double fallbackDistance_m) const
{
  if (!point_m.allFinite()) {
    throw std::invalid_argument("PathInterpolant::closestPoint: query point is not finite");
  }
  requireFinite(fallbackDistance_m, "fallback distance");
  bool converged = false;
  Candidate best = descend(locateAbscissa(hintAbscissa_m), point_m, converged);
  if (!converged || std::sqrt(best.squaredDistance) > fallbackDistance_m) {
    best = globalNearest(point_m, best);
  }
  return toResult(best);
}

} // namespace mrnav
