#include "FlowWaveform.h"

#include "PhysicalConstants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

constexpr double kPi = constants::pi;

// Template waveform: one cardiac cycle at 73 bpm (period 60/73 s), time from
// the foot of the systolic upstroke, flow in multiples of an arbitrary unit
// (the mean is rescaled anyway).
//
// Where the shape comes from: it is drawn by hand, not digitised from one
// publication, to have the features of a normal common-carotid volume-flow
// waveform: a steep upstroke to a systolic peak about 110 ms after the foot,
// a dicrotic notch at the end of ejection (aortic valve closure), a small
// diastolic wave after it, and a slow decay to end-diastole, with forward
// flow throughout as in a low-resistance (cerebral) bed. Its proportions are
// peak/mean 2.38, pulsatility index (max - min)/mean 1.86 and end-diastolic /
// peak 0.22, within what Doppler and phase-contrast studies of normal
// carotids report (e.g. Holdsworth et al., Physiol. Meas. 20:219, 1999).
// Measured waveforms should be given as samples instead.
//
// The foot (t = 0) and the notch (t = LVET) are local minima, so periodic
// pchip puts zero slope there: stretching systole and diastole by different
// factors then keeps the waveform C1.
constexpr double kTemplatePeriod_s = 60.0 / FlowWaveform::kTemplateHeartRate_bpm;
const std::vector<double> kTemplateTime_s = { 0.000,
                                              0.025,
                                              0.050,
                                              0.075,
                                              0.095,
                                              0.110,
                                              0.130,
                                              0.160,
                                              0.195,
                                              0.230,
                                              0.266,
                                              0.300,
                                              0.335,
                                              0.380,
                                              0.450,
                                              0.540,
                                              0.640,
                                              0.740,
                                              kTemplatePeriod_s };
const std::vector<double> kTemplateFlow = { 0.80, 0.88, 1.70, 3.00, 3.58, 3.68, 3.44,
                                            2.76, 2.02, 1.54, 1.40, 1.62, 1.72, 1.62,
                                            1.40, 1.18, 1.00, 0.87, 0.80 };

// int_{x0}^{x0+h} p(t - x0) exp(-i kappa t) dt for p = a0 + a1 t + a2 t^2 + a3 t^3.
std::complex<double> cubicFourierIntegral(const std::array<double, 4>& a,
                                          double x0,
                                          double h,
                                          double kappa)
{
  using C = std::complex<double>;
  C local = 0.0;
  if (kappa * h <= 1.0) {
    // Few oscillations: 8-point Gauss–Legendre is exact to degree 15, and
    // the exponential's Taylor remainder is below 1e-17 here, whereas the
    // closed form would cancel.
    static const double x[4] = {
      0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363
    };
    static const double w[4] = {
      0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763
    };
    for (int i = 0; i < 4; ++i) {
      for (double sgn : { -1.0, 1.0 }) {
        const double t = 0.5 * h * (1.0 + sgn * x[i]);
        const double p = ((a[3] * t + a[2]) * t + a[1]) * t + a[0];
        local += 0.5 * h * w[i] * p * std::polar(1.0, -kappa * t);
      }
    }
  } else {
    // Repeated integration by parts: int p e^{-ik t} = -e^{-ik t} sum_j p^(j)/(ik)^(j+1).
    const double p0[4] = { a[0], a[1], 2.0 * a[2], 6.0 * a[3] };
    const double ph[4] = { ((a[3] * h + a[2]) * h + a[1]) * h + a[0],
                           (3.0 * a[3] * h + 2.0 * a[2]) * h + a[1],
                           6.0 * a[3] * h + 2.0 * a[2],
                           6.0 * a[3] };
    const C e = std::polar(1.0, -kappa * h);
    const C ik(0.0, kappa);
    C power = ik;
    for (int j = 0; j < 4; ++j) {
      local += (p0[j] - e * ph[j]) / power;
      power *= ik;
    }
  }
  return local * std::polar(1.0, -kappa * x0);
}

void requireFinite(double v, const char* what)
{
  if (!std::isfinite(v)) {
    throw std::invalid_argument(std::string("FlowWaveform: ") + what + " is not finite");
  }
}

} // namespace

double FlowFourierSeries::flowRate_m3_per_s(double time_s) const
{
  requireFinite(time_s, "time");
  double q = 0.0;
  const std::complex<double> step = std::polar(1.0, angularFrequency_rad_per_s * time_s);
  std::complex<double> phase = 1.0;
  for (const std::complex<double>& b : coefficients_m3_per_s) {
    q += (b * phase).real();
    phase *= step;
  }
  return q;
}

double weisslerEjectionTime_s(double heartRate_bpm)
{
  requireFinite(heartRate_bpm, "heart rate");
  if (heartRate_bpm < 30.0 || heartRate_bpm > 200.0) {
    throw std::invalid_argument("FlowWaveform: heart rate " + std::to_string(heartRate_bpm) +
                                " bpm is outside 30..200 bpm, where Weissler's relation is used");
  }
  return FlowWaveform::kTemplateEjectionTime_s - 0.0009 * (heartRate_bpm - 73.0);
}

FlowWaveform::FlowWaveform(FlowWaveformKind kind, Pchip spline, double systole_s)
  : kind_(kind), spline_(std::move(spline)),
    period_s_(spline_.knots().back() - spline_.knots().front()), systole_s_(systole_s),
    mean_m3_per_s_(spline_.integral() / period_s_)
{
}

FlowWaveform::FlowWaveform(double flowRate_m3_per_s)
  : kind_(FlowWaveformKind::Constant),
    spline_({ 0.0, 1.0 }, { flowRate_m3_per_s, flowRate_m3_per_s }),
    mean_m3_per_s_(flowRate_m3_per_s)
{
}

FlowWaveform FlowWaveform::constant(double flowRate_m3_per_s)
{
  requireFinite(flowRate_m3_per_s, "flow rate");
  return FlowWaveform(flowRate_m3_per_s);
}

FlowWaveform FlowWaveform::normal(double meanFlowRate_m3_per_s, double heartRate_bpm)
{
  return scaledTemplate(FlowWaveformKind::Normal, meanFlowRate_m3_per_s, heartRate_bpm);
}

FlowWaveform FlowWaveform::high(double meanFlowRate_m3_per_s, double heartRate_bpm)
{
  return scaledTemplate(FlowWaveformKind::High, meanFlowRate_m3_per_s, heartRate_bpm);
}

FlowWaveform FlowWaveform::scaledTemplate(FlowWaveformKind kind,
                                          double meanFlowRate_m3_per_s,
                                          double heartRate_bpm)
{
  requireFinite(meanFlowRate_m3_per_s, "mean flow rate");
  const double period = 60.0 / heartRate_bpm;
  const double systole = weisslerEjectionTime_s(heartRate_bpm);
  const double diastole = period - systole;
  const double templateDiastole = kTemplatePeriod_s - kTemplateEjectionTime_s;

  static const Pchip shape = Pchip::periodic(kTemplateTime_s, kTemplateFlow);
  std::vector<double> t(kTemplateTime_s.size()), q = kTemplateFlow, d(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double tt = kTemplateTime_s[k];
    // Piecewise-linear time warp; slopes scale with d(template time)/dt.
    if (tt <= kTemplateEjectionTime_s) {
      t[k] = tt * systole / kTemplateEjectionTime_s;
      d[k] = shape.slopes()[k] * kTemplateEjectionTime_s / systole;
    } else {
      t[k] = systole + (tt - kTemplateEjectionTime_s) * diastole / templateDiastole;
      d[k] = shape.slopes()[k] * templateDiastole / diastole;
    }
  }
  t.back() = period;
  const double templateMean = Pchip::fromSlopes(t, q, d).integral() / period;
  const double scale = meanFlowRate_m3_per_s / templateMean;
  for (std::size_t k = 0; k < t.size(); ++k) {
    q[k] *= scale;
    d[k] *= scale;
  }
  return FlowWaveform(kind, Pchip::fromSlopes(std::move(t), std::move(q), std::move(d)), systole);
}

FlowWaveform FlowWaveform::fromSamples(std::vector<double> time_s,
                                       std::vector<double> flowRate_m3_per_s,
                                       double period_s)
{
  if (time_s.size() != flowRate_m3_per_s.size()) {
    throw std::invalid_argument("FlowWaveform: " + std::to_string(time_s.size()) + " times but " +
                                std::to_string(flowRate_m3_per_s.size()) + " flow samples");
  }
  requireFinite(period_s, "period");
  if (period_s < 0.0) {
    throw std::invalid_argument("FlowWaveform: negative period");
  }
  const bool closed = period_s == 0.0;
  if (time_s.size() < (closed ? 3u : 2u)) {
    throw std::invalid_argument(
      "FlowWaveform: needs at least 3 samples (2 plus the closing one) or 2 and a period, got " +
      std::to_string(time_s.size()));
  }
  for (std::size_t k = 0; k < time_s.size(); ++k) {
    requireFinite(time_s[k], "sample time");
    requireFinite(flowRate_m3_per_s[k], "flow sample");
    if (k > 0 && !(time_s[k] > time_s[k - 1])) {
      throw std::invalid_argument(
        "FlowWaveform: sample times must be strictly increasing (sample " + std::to_string(k) +
        ")");
    }
  }
  const double span = time_s.back() - time_s.front();
  if (closed) {
    double largest = 0.0;
    for (double q : flowRate_m3_per_s) {
      largest = std::max(largest, std::abs(q));
    }
    if (std::abs(flowRate_m3_per_s.back() - flowRate_m3_per_s.front()) > 1e-9 * largest) {
      throw std::invalid_argument(
        "FlowWaveform: the last flow sample differs from the first, so the samples do not close "
        "a period; give the period explicitly (longer than the sample span)");
    }
    flowRate_m3_per_s.back() = flowRate_m3_per_s.front();
  } else {
    if (period_s <= span * (1.0 + 1e-12)) {
      throw std::invalid_argument("FlowWaveform: period " + std::to_string(period_s) +
                                  " s is not longer than the samples' span " +
                                  std::to_string(span) + " s");
    }
    time_s.push_back(time_s.front() + period_s);
    flowRate_m3_per_s.push_back(flowRate_m3_per_s.front());
  }
  return FlowWaveform(FlowWaveformKind::Samples,
                      Pchip::periodic(std::move(time_s), std::move(flowRate_m3_per_s)),
                      0.0);
}

double FlowWaveform::wrap(double time_s) const
{
  requireFinite(time_s, "time");
  const double t0 = spline_.knots().front();
  double t = time_s - period_s_ * std::floor((time_s - t0) / period_s_);
  // Rounding can land exactly on t0 + period; both ends carry the same value.
  return std::min(t, spline_.knots().back());
}

double FlowWaveform::flowRate_m3_per_s(double time_s) const
{
  if (isSteady()) {
    requireFinite(time_s, "time");
    return mean_m3_per_s_;
  }
  return spline_.value(wrap(time_s));
}

double FlowWaveform::flowRateDerivative_m3_per_s2(double time_s) const
{
  if (isSteady()) {
    requireFinite(time_s, "time");
    return 0.0;
  }
  return spline_.derivative(wrap(time_s), 1);
}

FlowWaveform FlowWaveform::scaledToMean(double meanFlowRate_m3_per_s) const
{
  requireFinite(meanFlowRate_m3_per_s, "mean flow rate");
  if (isSteady()) {
    return constant(meanFlowRate_m3_per_s);
  }
  if (mean_m3_per_s_ == 0.0) {
    throw std::invalid_argument("FlowWaveform: cannot rescale a waveform whose mean is 0");
  }
  const double scale = meanFlowRate_m3_per_s / mean_m3_per_s_;
  std::vector<double> q = spline_.values(), d = spline_.slopes();
  for (std::size_t k = 0; k < q.size(); ++k) {
    q[k] *= scale;
    d[k] *= scale;
  }
  return FlowWaveform(
    kind_, Pchip::fromSlopes(spline_.knots(), std::move(q), std::move(d)), systole_s_);
}

FlowFourierSeries FlowWaveform::fourierSeries(int harmonics) const
{
  if (harmonics < 0) {
    throw std::invalid_argument("FlowWaveform::fourierSeries: negative number of harmonics");
  }
  FlowFourierSeries series;
  series.coefficients_m3_per_s.push_back(mean_m3_per_s_);
  if (isSteady()) {
    return series;
  }
  const double omega = 2.0 * kPi / period_s_;
  series.angularFrequency_rad_per_s = omega;
  for (int m = 1; m <= harmonics; ++m) {
    std::complex<double> sum = 0.0;
    for (std::size_t k = 0; k < spline_.segmentCount(); ++k) {
      sum += cubicFourierIntegral(spline_.coefficients(k),
                                  spline_.knots()[k],
                                  spline_.knots()[k + 1] - spline_.knots()[k],
                                  m * omega);
    }
    series.coefficients_m3_per_s.push_back(2.0 / period_s_ * sum);
  }
  return series;
}

} // namespace mrnav
