#include "ScannerSafety.h"

#include "ParameterChecks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace mrnav {

namespace {

void requireValidPnsLimits(const ScannerLimits& limits)
{
  requirePositive(limits.dbdtEvaluationRadius_m, "limits.dbdtEvaluationRadius_m");
  requirePositive(limits.pnsRheobase_T_per_s, "limits.pnsRheobase_T_per_s");
  requirePositive(limits.pnsChronaxie_s, "limits.pnsChronaxie_s");
}

// Slews below this fraction of the waveform's largest are rounding noise of
// a flat segment, not a ramp.
constexpr double kRelativeSlewNoise = 1e-12;

double slewNoiseFloor(const std::vector<Eigen::Vector3d>& slews)
{
  double largest = 0.0;
  for (const Eigen::Vector3d& s : slews)
    largest = std::max(largest, s.cwiseAbs().maxCoeff());
  return kRelativeSlewNoise * largest;
}

int signOf(double value, double noise)
{
  return value > noise ? 1 : (value < -noise ? -1 : 0);
}

Eigen::Vector3d peakDbdt(const std::vector<Eigen::Vector3d>& slews, double radius_m)
{
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& s : slews)
    peak = peak.cwiseMax(s.cwiseAbs());
  return peak * radius_m;
}

} // namespace

void GradientWaveform::validate() const
{
  if (time_s.size() != gradient_T_per_m.size()) {
    throw std::invalid_argument("GradientWaveform: time_s and gradient_T_per_m differ in size");
  }
  if (time_s.size() < 2) {
    throw std::invalid_argument("GradientWaveform: needs at least 2 samples");
  }
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i]) || !gradient_T_per_m[i].allFinite()) {
      throw std::invalid_argument("GradientWaveform: sample " + std::to_string(i) +
                                  " is not finite");
    }
    if (i > 0 && !(time_s[i] > time_s[i - 1])) {
      throw std::invalid_argument("GradientWaveform: time_s must be strictly increasing at " +
                                  std::to_string(i));
    }
  }
}

double pnsModeFraction(PnsMode mode)
{
  return mode == PnsMode::Normal ? 0.8 : 1.0;
}

double dbdt_T_per_s(double slewRate_T_per_m_per_s, double radius_m)
{
  requirePositive(radius_m, "radius_m");
  return std::abs(slewRate_T_per_m_per_s) * radius_m;
}

double paperDbdt_T_per_s(double gradientStep_T_per_m, double riseTime_s, double radius_m)
{
  requirePositive(riseTime_s, "riseTime_s");
  return dbdt_T_per_s(gradientStep_T_per_m / riseTime_s, radius_m);
}

double pnsThreshold_T_per_s(double effectiveDuration_s, double rheobase_T_per_s, double chronaxie_s)
{
  requirePositive(effectiveDuration_s, "effectiveDuration_s");
  requirePositive(rheobase_T_per_s, "rheobase_T_per_s");
  requirePositive(chronaxie_s, "chronaxie_s");
  return rheobase_T_per_s * (1.0 + chronaxie_s / effectiveDuration_s);
}

double pnsLimit_T_per_s(double effectiveDuration_s, const ScannerLimits& limits)
{
  return pnsModeFraction(limits.pnsMode) * pnsThreshold_T_per_s(effectiveDuration_s,
                                                                limits.pnsRheobase_T_per_s,
                                                                limits.pnsChronaxie_s);
}

std::vector<Eigen::Vector3d> slewRates_T_per_m_per_s(const GradientWaveform& waveform)
{
  waveform.validate();
  std::vector<Eigen::Vector3d> slews;
  slews.reserve(waveform.time_s.size() - 1);
  for (std::size_t k = 0; k + 1 < waveform.time_s.size(); ++k) {
    slews.emplace_back((waveform.gradient_T_per_m[k + 1] - waveform.gradient_T_per_m[k]) /
                       (waveform.time_s[k + 1] - waveform.time_s[k]));
  }
  return slews;
}

GradientLimitsReport checkGradientLimits(const GradientWaveform& waveform,
                                         const ScannerLimits& limits)
{
  requirePositive(limits.maxGradient_T_per_m, "limits.maxGradient_T_per_m");
  requirePositive(limits.maxSlewRate_T_per_m_per_s, "limits.maxSlewRate_T_per_m_per_s");
  const std::vector<Eigen::Vector3d> slews = slewRates_T_per_m_per_s(waveform);

  GradientLimitsReport report;
  double maxNorm = 0.0;
  for (const Eigen::Vector3d& g : waveform.gradient_T_per_m) {
    report.maxAbsGradient_T_per_m = report.maxAbsGradient_T_per_m.cwiseMax(g.cwiseAbs());
    maxNorm = std::max(maxNorm, g.norm());
  }
  for (const Eigen::Vector3d& s : slews) {
    report.maxAbsSlewRate_T_per_m_per_s =
      report.maxAbsSlewRate_T_per_m_per_s.cwiseMax(s.cwiseAbs());
  }
  // A hair of tolerance: commands clamped exactly at the limit must pass.
  const double slack = 1.0 + 1e-12;
  const double gmax = limits.maxGradient_T_per_m * slack;
  report.amplitudeWithinLimit = limits.clampMode == GradientClampMode::PerAxis
                                  ? report.maxAbsGradient_T_per_m.maxCoeff() <= gmax
                                  : maxNorm <= gmax;
  report.slewWithinLimit =
    report.maxAbsSlewRate_T_per_m_per_s.maxCoeff() <= limits.maxSlewRate_T_per_m_per_s * slack;
  report.rms = rmsGradientReport(waveform, limits);
  return report;
}

namespace {

/// G² of one axis, or |G|², on one interval: c0 + c1 s + c2 s² in the time s
/// since the interval's start.
struct Quadratic
{
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;

  /// ∫ from 0 to s.
  double integral(double s) const { return s * (c0 + s * (c1 / 2.0 + s * c2 / 3.0)); }
  /// The same polynomial in u = s − d.
  Quadratic shifted(double d) const { return { c0 + d * (c1 + d * c2), c1 + 2.0 * c2 * d, c2 }; }
  Quadratic operator-(const Quadratic& o) const { return { c0 - o.c0, c1 - o.c1, c2 - o.c2 }; }
};

/// G² of a piecewise-linear waveform and its running integral (the energy).
class SquaredGradient
{
public:
  SquaredGradient(const GradientWaveform& waveform, int axis) : time_(waveform.time_s)
  {
    const std::vector<Eigen::Vector3d>& g = waveform.gradient_T_per_m;
    cumulative_.push_back(0.0);
    for (std::size_t k = 0; k + 1 < time_.size(); ++k) {
      const double dt = time_[k + 1] - time_[k];
      Quadratic q;
      for (int a = 0; a < 3; ++a) {
        if (axis != kRmsOfNorm && a != axis)
          continue;
        const double start = g[k][a];
        const double slope = (g[k + 1][a] - start) / dt;
        q.c0 += start * start;
        q.c1 += 2.0 * start * slope;
        q.c2 += slope * slope;
      }
      pieces_.push_back(q);
      cumulative_.push_back(cumulative_.back() + q.integral(dt));
    }
  }

  std::size_t pieceAt(double t) const
  {
    const auto after = std::upper_bound(time_.begin(), time_.end(), t);
    const std::ptrdiff_t k = (after - time_.begin()) - 1;
    return static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(pieces_.size()) - 1));
  }

  /// ∫ G² from the first sample to t (clamped to the waveform).
  double energy(double t) const
  {
    t = std::clamp(t, time_.front(), time_.back());
    const std::size_t k = this->pieceAt(t);
    return cumulative_[k] + pieces_[k].integral(t - time_[k]);
  }

  /// Piece k as a polynomial in u = t − origin.
  Quadratic pieceFrom(std::size_t k, double origin) const
  {
    return pieces_[k].shifted(origin - time_[k]);
  }

private:
  const std::vector<double>& time_;
  std::vector<Quadratic> pieces_;
  std::vector<double> cumulative_;
};

/// Roots of d in (0, length), in increasing order. Near-degenerate
/// polynomials may give spurious roots: they only add points to look at.
std::vector<double> rootsWithin(const Quadratic& d, double length)
{
  std::vector<double> roots;
  const double scale = std::abs(d.c0) + std::abs(d.c1) * length + std::abs(d.c2) * length * length;
  const double negligible = 1e-14 * scale;
  if (scale == 0.0)
    return roots;
  if (std::abs(d.c2) * length * length <= negligible) {
    if (std::abs(d.c1) * length > negligible)
      roots.push_back(-d.c0 / d.c1);
  } else {
    const double discriminant = d.c1 * d.c1 - 4.0 * d.c2 * d.c0;
    if (discriminant < 0.0)
      return roots;
    // The form without cancellation between c1 and the root.
    const double q = -0.5 * (d.c1 + std::copysign(std::sqrt(discriminant), d.c1));
    roots.push_back(q / d.c2);
    if (q != 0.0)
      roots.push_back(d.c0 / q);
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::remove_if(roots.begin(),
                             roots.end(),
                             [length](double u) { return !(u > 0.0 && u < length); }),
              roots.end());
  return roots;
}

void requireRmsAxis(int axis)
{
  if (axis != kRmsOfNorm && (axis < 0 || axis > 2)) {
    throw std::invalid_argument("RMS axis must be 0, 1, 2 or kRmsOfNorm, got " +
                                std::to_string(axis));
  }
}

/// The largest RMS and where its window ends; the earliest of near ties, so
/// that a plateau is reported where it starts.
std::pair<double, double> peakOf(const MovingRms& rms)
{
  const double peak = *std::max_element(rms.rms_T_per_m.begin(), rms.rms_T_per_m.end());
  for (std::size_t i = 0; i < rms.rms_T_per_m.size(); ++i) {
    if (rms.rms_T_per_m[i] >= peak * (1.0 - 1e-9))
      return { peak, rms.windowEnd_s[i] };
  }
  return { peak, rms.windowEnd_s.back() };
}

} // namespace

MovingRms movingRmsGradient(const GradientWaveform& waveform, double window_s, int axis)
{
  waveform.validate();
  requirePositive(window_s, "RMS window");
  requireRmsAxis(axis);
  const SquaredGradient squared(waveform, axis);
  const std::vector<double>& time = waveform.time_s;
  const double start = time.front(), end = time.back();

  MovingRms result;
  if (end - start < window_s) {
    result.wholeRun = true;
    result.window_s = end - start;
    result.windowEnd_s = { end };
    result.rms_T_per_m = { std::sqrt(std::max(0.0, squared.energy(end)) / result.window_s) };
    return result;
  }
  result.window_s = window_s;
  const double firstEnd = start + window_s;
  std::vector<double> breaks = { firstEnd, end };
  for (double t : time) {
    for (double b : { t, t + window_s }) {
      if (b > firstEnd && b < end)
        breaks.push_back(b);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  // Between breaks both ends of the window stay on one piece each, so the
  // window's energy is cubic and peaks where G²(t) = G²(t − W).
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double from = breaks[i], length = breaks[i + 1] - from;
    result.windowEnd_s.push_back(from);
    const double middle = from + 0.5 * length;
    const Quadratic leading = squared.pieceFrom(squared.pieceAt(middle), from);
    const Quadratic trailing =
      squared.pieceFrom(squared.pieceAt(middle - window_s), from - window_s);
    for (double u : rootsWithin(leading - trailing, length))
      result.windowEnd_s.push_back(from + u);
  }
  result.windowEnd_s.push_back(breaks.back());
  for (double t : result.windowEnd_s) {
    const double energy = squared.energy(t) - squared.energy(t - window_s);
    result.rms_T_per_m.push_back(std::sqrt(std::max(0.0, energy) / window_s));
  }
  return result;
}

std::vector<RmsExcess> rmsExcesses(const GradientWaveform& waveform,
                                   double window_s,
                                   int axis,
                                   double level_T_per_m)
{
  requireNonNegative(level_T_per_m, "RMS level");
  const MovingRms rms = movingRmsGradient(waveform, window_s, axis);
  const std::vector<double>& ends = rms.windowEnd_s;
  const std::vector<double>& values = rms.rms_T_per_m;
  std::vector<RmsExcess> excesses;
  if (rms.wholeRun) {
    if (values.front() > level_T_per_m) {
      const double start = waveform.time_s.front(), end = waveform.time_s.back();
      excesses.push_back({ start, end, end, end, values.front(), end });
    }
    return excesses;
  }

  const SquaredGradient squared(waveform, axis);
  const double levelEnergy = level_T_per_m * level_T_per_m * window_s;
  const auto above = [&](double t) {
    return squared.energy(t) - squared.energy(t - window_s) > levelEnergy;
  };
  // The window's energy is monotone between consecutive ends: one crossing.
  const auto crossing = [&](double below, double over) {
    while (std::abs(over - below) > 1e-9 * window_s) {
      const double middle = 0.5 * (below + over);
      (above(middle) ? over : below) = middle;
    }
    return over;
  };
  for (std::size_t i = 0; i < ends.size();) {
    if (!(values[i] > level_T_per_m)) {
      ++i;
      continue;
    }
    std::size_t last = i;
    while (last + 1 < ends.size() && values[last + 1] > level_T_per_m)
      ++last;
    RmsExcess e;
    e.firstEnd_s = i > 0 ? crossing(ends[i - 1], ends[i]) : ends[i];
    e.lastEnd_s = last + 1 < ends.size() ? crossing(ends[last + 1], ends[last]) : ends[last];
    e.from_s = e.firstEnd_s - window_s;
    e.to_s = e.lastEnd_s;
    MovingRms run;
    run.windowEnd_s.assign(ends.begin() + i, ends.begin() + last + 1);
    run.rms_T_per_m.assign(values.begin() + i, values.begin() + last + 1);
    std::tie(e.peak_T_per_m, e.peakEnd_s) = peakOf(run);
    // Windows that overlap heat one stretch of the path.
    if (!excesses.empty() && e.from_s <= excesses.back().to_s) {
      RmsExcess& previous = excesses.back();
      previous.to_s = e.to_s;
      previous.lastEnd_s = e.lastEnd_s;
      if (e.peak_T_per_m > previous.peak_T_per_m) {
        previous.peak_T_per_m = e.peak_T_per_m;
        previous.peakEnd_s = e.peakEnd_s;
      }
    } else {
      excesses.push_back(e);
    }
    i = last + 1;
  }
  return excesses;
}

double rmsLimit_T_per_m(const ScannerLimits& limits)
{
  requirePositive(limits.maxGradient_T_per_m, "limits.maxGradient_T_per_m");
  requirePositive(limits.maxRmsFraction, "limits.maxRmsFraction");
  return limits.maxRmsFraction * limits.maxGradient_T_per_m;
}

RmsReport rmsGradientReport(const GradientWaveform& waveform, const ScannerLimits& limits)
{
  const double limit = rmsLimit_T_per_m(limits);
  requirePositive(limits.rmsWindow_s, "limits.rmsWindow_s");
  RmsReport report;
  for (int axis : { 0, 1, 2, kRmsOfNorm }) {
    const MovingRms rms = movingRmsGradient(waveform, limits.rmsWindow_s, axis);
    const auto [peak, at] = peakOf(rms);
    report.window_s = rms.window_s;
    report.wholeRun = rms.wholeRun;
    if (axis == kRmsOfNorm) {
      report.maxNorm_T_per_m = peak;
      report.worstEndNorm_s = at;
    } else {
      report.maxPerAxis_T_per_m[axis] = peak;
      report.worstEndPerAxis_s[axis] = at;
    }
  }
  // The same hair of tolerance as G_max: a limit reached exactly passes.
  const double allowed = limit * (1.0 + 1e-12);
  report.withinLimit = limits.clampMode == GradientClampMode::PerAxis
                         ? report.maxPerAxis_T_per_m.maxCoeff() <= allowed
                         : report.maxNorm_T_per_m <= allowed;
  return report;
}

PnsReport hyperbolicPnsReport(const GradientWaveform& waveform, const ScannerLimits& limits)
{
  requireValidPnsLimits(limits);
  const std::vector<Eigen::Vector3d> slews = slewRates_T_per_m_per_s(waveform);
  const double noise = slewNoiseFloor(slews);
  const double r = limits.dbdtEvaluationRadius_m;
  const std::size_t intervals = slews.size();

  // percent[k] per axis on interval k, each ramp judged by its own τ_eff.
  std::vector<Eigen::Vector3d> percent(intervals, Eigen::Vector3d::Zero());
  for (int a = 0; a < 3; ++a) {
    std::size_t k = 0;
    while (k < intervals) {
      const int sign = signOf(slews[k][a], noise);
      if (sign == 0) {
        ++k;
        continue;
      }
      std::size_t end = k;
      double peakSlew = 0.0;
      while (end < intervals && signOf(slews[end][a], noise) == sign) {
        peakSlew = std::max(peakSlew, std::abs(slews[end][a]));
        ++end;
      }
      const double rampStep =
        std::abs(waveform.gradient_T_per_m[end][a] - waveform.gradient_T_per_m[k][a]);
      const double limit = pnsLimit_T_per_s(rampStep / peakSlew, limits);
      for (std::size_t i = k; i < end; ++i)
        percent[i][a] = 100.0 * std::abs(slews[i][a]) * r / limit;
      k = end;
    }
  }

  PnsReport report;
  report.peakDbdt_T_per_s = peakDbdt(slews, r);
  for (std::size_t k = 0; k < intervals; ++k) {
    report.percentOfLimitPerAxis = report.percentOfLimitPerAxis.cwiseMax(percent[k]);
    const double total = percent[k].norm();
    if (total > report.percentOfLimitTotal) {
      report.percentOfLimitTotal = total;
      report.worstTime_s = waveform.time_s[k + 1];
    }
  }
  report.withinLimit = report.percentOfLimitTotal <= 100.0;
  return report;
}

namespace {

// A run of intervals with one slew vector; its nerve response is exact.
struct SlewSegment
{
  double start_s;
  double end_s;
  Eigen::Vector3d weightedDbdt_T_per_s;
};

std::vector<SlewSegment> weightedSlewSegments(const GradientWaveform& waveform,
                                              const std::vector<Eigen::Vector3d>& slews,
                                              const Eigen::Vector3d& weightedRadius)
{
  const double noise = slewNoiseFloor(slews);
  std::vector<SlewSegment> segments;
  for (std::size_t k = 0; k < slews.size(); ++k) {
    if (slews[k].cwiseAbs().maxCoeff() <= noise)
      continue; // flat: no stimulus
    const double start = waveform.time_s[k];
    const double end = waveform.time_s[k + 1];
    const bool continuesPrevious = !segments.empty() && segments.back().end_s == start && k > 0 &&
                                   (slews[k] - slews[k - 1]).cwiseAbs().maxCoeff() <= noise;
    if (continuesPrevious)
      segments.back().end_s = end;
    else
      segments.push_back({ start, end, slews[k].cwiseProduct(weightedRadius) });
  }
  return segments;
}

} // namespace

std::vector<Eigen::Vector3d> nerveResponse_T_per_s(const GradientWaveform& waveform,
                                                   const ScannerLimits& limits,
                                                   const NerveResponseOptions& options)
{
  requireValidPnsLimits(limits);
  requirePositive(options.memory_s, "options.memory_s");
  if (!options.axisWeights.allFinite() || options.axisWeights.minCoeff() < 0.0) {
    throw std::invalid_argument("options.axisWeights must be non-negative and finite");
  }
  const std::vector<Eigen::Vector3d> slews = slewRates_T_per_m_per_s(waveform);
  const std::vector<SlewSegment> segments =
    weightedSlewSegments(waveform, slews, options.axisWeights * limits.dbdtEvaluationRadius_m);
  const double c = limits.pnsChronaxie_s;
  // ∫ over [t − u_far, t − u_near] of c/(c + u)² du = f(u_near) − f(u_far).
  const auto kernelTail = [c](double u) { return c / (c + u); };

  std::vector<Eigen::Vector3d> response(waveform.time_s.size(), Eigen::Vector3d::Zero());
  std::size_t first = 0;
  for (std::size_t n = 0; n < waveform.time_s.size(); ++n) {
    const double t = waveform.time_s[n];
    while (first < segments.size() && segments[first].end_s < t - options.memory_s)
      ++first;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t j = first; j < segments.size() && segments[j].start_s < t; ++j) {
      const SlewSegment& s = segments[j];
      const double weight = kernelTail(std::max(0.0, t - s.end_s)) - kernelTail(t - s.start_s);
      sum += weight * s.weightedDbdt_T_per_s;
    }
    response[n] = sum;
  }
  return response;
}

PnsReport nerveResponsePnsReport(const GradientWaveform& waveform,
                                 const ScannerLimits& limits,
                                 const NerveResponseOptions& options)
{
  const std::vector<Eigen::Vector3d> response = nerveResponse_T_per_s(waveform, limits, options);
  const double limit = pnsModeFraction(limits.pnsMode) * limits.pnsRheobase_T_per_s;

  PnsReport report;
  report.peakDbdt_T_per_s =
    peakDbdt(slewRates_T_per_m_per_s(waveform), limits.dbdtEvaluationRadius_m);
  for (std::size_t n = 0; n < response.size(); ++n) {
    const Eigen::Vector3d percent = 100.0 * response[n].cwiseAbs() / limit;
    report.percentOfLimitPerAxis = report.percentOfLimitPerAxis.cwiseMax(percent);
    const double total = percent.norm();
    if (total > report.percentOfLimitTotal) {
      report.percentOfLimitTotal = total;
      report.worstTime_s = waveform.time_s[n];
    }
  }
  report.withinLimit = report.percentOfLimitTotal <= 100.0;
  return report;
}

Eigen::Vector3d rampedGradient_T_per_m(const Eigen::Vector3d& from,
                                       const Eigen::Vector3d& to,
                                       double maxSlewRate_T_per_m_per_s,
                                       double elapsed_s)
{
  requirePositive(maxSlewRate_T_per_m_per_s, "maxSlewRate_T_per_m_per_s");
  if (!(elapsed_s >= 0.0)) {
    throw std::invalid_argument("elapsed_s must be non-negative, got " + std::to_string(elapsed_s));
  }
  const double largestStep = (to - from).cwiseAbs().maxCoeff();
  const double rampTime = largestStep / maxSlewRate_T_per_m_per_s;
  if (elapsed_s >= rampTime)
    return to;
  return from + (elapsed_s / rampTime) * (to - from);
}

namespace {

/// commandWaveform with the ramp time of each step given by rampTime(step).
GradientWaveform rampedCommands(const std::vector<double>& commandTime_s,
                                const std::vector<Eigen::Vector3d>& command_T_per_m,
                                const std::function<double(const Eigen::Vector3d&)>& rampTime,
                                double endTime_s,
                                const Eigen::Vector3d& initial_T_per_m)
{
  if (commandTime_s.size() != command_T_per_m.size() || commandTime_s.empty()) {
    throw std::invalid_argument("commandTime_s and command_T_per_m must be non-empty and match");
  }
  for (std::size_t i = 0; i < commandTime_s.size(); ++i) {
    if (!std::isfinite(commandTime_s[i]) || !command_T_per_m[i].allFinite() ||
        (i > 0 && !(commandTime_s[i] > commandTime_s[i - 1]))) {
      throw std::invalid_argument("commandTime_s must be finite and strictly increasing, "
                                  "commands finite (index " +
                                  std::to_string(i) + ")");
    }
  }
  if (!(endTime_s > commandTime_s.back()) || !initial_T_per_m.allFinite()) {
    throw std::invalid_argument("endTime_s must follow the last command; initial must be finite");
  }

  GradientWaveform waveform;
  const auto add = [&waveform](double t, const Eigen::Vector3d& g) {
    if (waveform.time_s.empty() || t > waveform.time_s.back()) {
      waveform.time_s.push_back(t);
      waveform.gradient_T_per_m.push_back(g);
    }
  };
  Eigen::Vector3d current = initial_T_per_m;
  for (std::size_t i = 0; i < commandTime_s.size(); ++i) {
    const double start = commandTime_s[i];
    const double next = i + 1 < commandTime_s.size() ? commandTime_s[i + 1] : endTime_s;
    add(start, current);
    const Eigen::Vector3d& target = command_T_per_m[i];
    const double ramp = rampTime(target - current);
    if (start + ramp < next) {
      add(start + ramp, target);
      current = target;
    } else {
      // The next command arrives mid-ramp: the coils carry what they reached.
      current += ((next - start) / ramp) * (target - current);
    }
  }
  add(endTime_s, current);
  waveform.validate();
  return waveform;
}

} // namespace

GradientWaveform commandWaveform(const std::vector<double>& commandTime_s,
                                 const std::vector<Eigen::Vector3d>& command_T_per_m,
                                 double maxSlewRate_T_per_m_per_s,
                                 double endTime_s,
                                 const Eigen::Vector3d& initial_T_per_m)
{
  requirePositive(maxSlewRate_T_per_m_per_s, "maxSlewRate_T_per_m_per_s");
  return rampedCommands(
    commandTime_s,
    command_T_per_m,
    [=](const Eigen::Vector3d& step) {
      return step.cwiseAbs().maxCoeff() / maxSlewRate_T_per_m_per_s;
    },
    endTime_s,
    initial_T_per_m);
}

double pnsSafeRampTime_s(const Eigen::Vector3d& step_T_per_m,
                         const ScannerLimits& limits,
                         double share)
{
  requirePositive(share, "share");
  requirePositive(limits.pnsRheobase_T_per_s, "pnsRheobase_T_per_s");
  const double allowed = share * pnsModeFraction(limits.pnsMode) * limits.pnsRheobase_T_per_s;
  return std::max(
    0.0, step_T_per_m.norm() * limits.dbdtEvaluationRadius_m / allowed - limits.pnsChronaxie_s);
}

double coilRampTime_s(const Eigen::Vector3d& step_T_per_m, const ScannerLimits& limits)
{
  requirePositive(limits.maxSlewRate_T_per_m_per_s, "maxSlewRate_T_per_m_per_s");
  return std::max(step_T_per_m.cwiseAbs().maxCoeff() / limits.maxSlewRate_T_per_m_per_s,
                  pnsSafeRampTime_s(step_T_per_m, limits));
}

GradientWaveform pnsSafeCommandWaveform(const std::vector<double>& commandTime_s,
                                        const std::vector<Eigen::Vector3d>& command_T_per_m,
                                        const ScannerLimits& limits,
                                        double endTime_s,
                                        const Eigen::Vector3d& initial_T_per_m)
{
  requirePositive(limits.maxSlewRate_T_per_m_per_s, "maxSlewRate_T_per_m_per_s");
  return rampedCommands(
    commandTime_s,
    command_T_per_m,
    [&](const Eigen::Vector3d& step) { return coilRampTime_s(step, limits); },
    endTime_s,
    initial_T_per_m);
}

} // namespace mrnav
