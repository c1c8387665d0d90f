// Blood volume flow rate Q(t) through a vessel, in m^3/s: the paper's constant
// flow, heart-rate-scaled pulsatile waveforms, and user samples; plus the
// Fourier series that the Womersley profile is driven by.
#pragma once

#include "Pchip.h"

#include <complex>
#include <vector>

namespace mrnav {

enum class FlowWaveformKind
{
  Constant, // steady flow (the paper's constant case)
  Normal,   // template waveform at a resting heart rate
  High,     // template waveform at an elevated heart rate
  Samples   // user-supplied (time, flow) samples
};

// Q(t) = Re sum_{n>=0} B_n exp(i n omega t), t in seconds from the waveform's
// time origin. B_0 is the (real) mean flow. Steady flow has omega = 0 and
// only B_0.
struct FlowFourierSeries
{
  double angularFrequency_rad_per_s = 0.0;
  std::vector<std::complex<double>> coefficients_m3_per_s;

  double flowRate_m3_per_s(double time_s) const;
};

// Weissler's left-ventricular ejection time, as PHYSICS.md gives it:
// LVET = 0.266 - 0.0009 (HR - 73) s. Throws outside 30..200 bpm.
double weisslerEjectionTime_s(double heartRate_bpm);

class FlowWaveform
{
public:
  static constexpr double kPaperConstantFlowRate_m3_per_s = 1e-6; // 1 ml/s
  static constexpr double kNormalHeartRate_bpm = 70.0;
  static constexpr double kHighHeartRate_bpm = 120.0;
  // Heart rate at which the template below is defined, and its systole.
  static constexpr double kTemplateHeartRate_bpm = 73.0;
  static constexpr double kTemplateEjectionTime_s = 0.266;

  static FlowWaveform constant(double flowRate_m3_per_s = kPaperConstantFlowRate_m3_per_s);

  // The template waveform (see FlowWaveform.cpp for its shape and origin) at
  // heartRate_bpm, scaled so that its mean is meanFlowRate_m3_per_s. The
  // period is 60/HR; systole (upstroke to dicrotic notch) lasts
  // weisslerEjectionTime_s(HR) and diastole takes the rest, each stretched
  // linearly. Time 0 is the foot of the systolic upstroke.
  static FlowWaveform normal(double meanFlowRate_m3_per_s = kPaperConstantFlowRate_m3_per_s,
                             double heartRate_bpm = kNormalHeartRate_bpm);
  static FlowWaveform high(double meanFlowRate_m3_per_s = kPaperConstantFlowRate_m3_per_s,
                           double heartRate_bpm = kHighHeartRate_bpm);

  // One period of samples, repeated for all time and interpolated with a
  // periodic pchip (C1, and each interval stays between its two samples).
  // period_s = 0: the samples span exactly one period, the last sample
  //   repeats the first (their flows must agree to 1e-9 of the largest).
  // period_s > span: the samples cover part of the period; the interval from
  //   the last sample back to the first one of the next period is added.
  // Throws std::invalid_argument on fewer than 2 samples (3 when closed),
  // non-increasing or non-finite times, non-finite flows, or a bad period.
  static FlowWaveform fromSamples(std::vector<double> time_s,
                                  std::vector<double> flowRate_m3_per_s,
                                  double period_s = 0.0);

  FlowWaveformKind kind() const { return kind_; }
  bool isSteady() const { return kind_ == FlowWaveformKind::Constant; }

  double flowRate_m3_per_s(double time_s) const;
  double flowRateDerivative_m3_per_s2(double time_s) const;
  double meanFlowRate_m3_per_s() const { return mean_m3_per_s_; }

  // 0 for steady flow.
  double period_s() const { return period_s_; }
  double heartRate_bpm() const { return period_s_ > 0.0 ? 60.0 / period_s_ : 0.0; }
  // Ejection time of the template waveforms; 0 for steady flow and samples.
  double systolicDuration_s() const { return systole_s_; }

  // Same shape, every flow multiplied so that the mean becomes the given one.
  // Throws if the current mean is 0.
  FlowWaveform scaledToMean(double meanFlowRate_m3_per_s) const;

  // B_0..B_harmonics of the waveform, integrated exactly over its cubic pieces
  // (not by a DFT of samples, whose aliasing would leave errors of ~1e-9 of
  // the mean: a C1 piecewise cubic has coefficients falling only as n^-3).
  // Steady flow returns B_0 alone with omega = 0.
  FlowFourierSeries fourierSeries(int harmonics) const;

  // The periodic spline over [t0, t0 + period] (not defined for steady flow).
  const Pchip& spline() const { return spline_; }

private:
  FlowWaveform(FlowWaveformKind kind, Pchip spline, double systole_s);
  explicit FlowWaveform(double flowRate_m3_per_s);

  static FlowWaveform scaledTemplate(FlowWaveformKind kind,
                                     double meanFlowRate_m3_per_s,
                                     double heartRate_bpm);
  double wrap(double time_s) const;

  FlowWaveformKind kind_;
  Pchip spline_;
  double period_s_ = 0.0;
  double systole_s_ = 0.0;
  double mean_m3_per_s_ = 0.0;
};

} // namespace mrnav
