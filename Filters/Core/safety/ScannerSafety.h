#pragma once

// Scanner-side checks of a gradient waveform (PHYSICS.md, "Scanner limits
// and safety"): amplitude and slew against the hardware, dB/dt at a distance
// from isocentre, and peripheral nerve stimulation (PNS) by two models.
//
// Waveforms are piecewise linear between samples (as gradient hardware and
// Pulseq shapes are), so the slew rate is constant on each interval.
//
// dB/dt of a linear gradient at distance r: |dB/dt| = |dG/dt| · r.
//
// Coil heating (PHYSICS.md, "Scanner frame and duty cycle"): the RMS gradient
// over any window of rmsWindow_s may be at most maxRmsFraction · G_max, per
// axis (or of |G| in Norm mode). G is linear on each interval, so G² is
// quadratic there and the energy ∫G² of a sliding window is cubic between
// the breakpoints of G(t) and G(t − W): its maximum is found exactly.
//
// Hyperbolic model (IEC 60601-2-33): threshold dB/dt_thr(τ) = r_b (1 + c/τ),
// τ the effective stimulus duration; the normal mode allows 80 % of it, the
// first-level mode 100 %. τ of each ramp (a run of intervals whose slew keeps
// one sign on an axis) is the IEC effective duration ΔG_ramp / max|slew| —
// the ramp time for a constant-slew ramp. Percent of limit is evaluated on
// each interval per axis; the total is the root-sum-square of the axes'
// percentages (equal to |dB/dt| against the limit when the axes share τ).
//
// Nerve-response model (the 2022 convolution form): per axis
//   R_a(t) = w_a ∫ dB_a/dt(t') · c/(c + t − t')² dt',
// weights w = (x 0.8, y 1.0, z 0.7), total R = √(Σ R_a²). The kernel
// integrates to 1 over [0, ∞), so a long ramp at constant dB/dt = D gives
// R → D: a long ramp at the rheobase gives 100 % of the threshold r_b (i.e.
// 100 % in first-level mode, 125 % of the normal-mode limit). Percent of
// limit = 100 R / (mode fraction · r_b). A single ramp of duration τ peaks at
// D τ/(c + τ), so on the y axis this model reproduces the hyperbolic law
// exactly. The convolution is exact for piecewise-linear waveforms, evaluated
// at the samples; past ramps older than a memory (default 1 s ≈ 2800 c,
// whose tails are below 0.04 % of their dB/dt) are dropped.
//
// The paper's measure: S = (G_p / T_r) · r, G_p the step between two
// consecutive gradient commands, T_r the rise time.

#include "ModelParameters.h"

#include <Eigen/Core>

#include <vector>

namespace mrnav {

/// The gradient raster time the waveform is played on and a Pulseq file
/// is written with [s]: 10 µs, the Pulseq and vendor default.
constexpr double kDefaultGradientRaster_s = 10e-6;

/// Samples of G(t), linear in between.
struct GradientWaveform
{
  std::vector<double> time_s;                    ///< strictly increasing
  std::vector<Eigen::Vector3d> gradient_T_per_m; ///< one per time

  /// Throws std::invalid_argument when sizes differ, fewer than 2 samples,
  /// time not strictly increasing, or any value is not finite.
  void validate() const;
};

/// 0.8 (normal) or 1.0 (first level).
double pnsModeFraction(PnsMode mode);

/// |dB/dt| = slew · r [T/s].
double dbdt_T_per_s(double slewRate_T_per_m_per_s, double radius_m);

/// The paper's S = (G_p / T_r) · r [T/s].
double paperDbdt_T_per_s(double gradientStep_T_per_m, double riseTime_s, double radius_m);

/// Hyperbolic strength–duration threshold r_b (1 + c/τ) [T/s].
double pnsThreshold_T_per_s(double effectiveDuration_s,
                            double rheobase_T_per_s,
                            double chronaxie_s);

/// The operating mode's share of the threshold for the scanner's r_b and c [T/s].
double pnsLimit_T_per_s(double effectiveDuration_s, const ScannerLimits& limits);

/// Slew on each interval, (G_{k+1} − G_k)/(t_{k+1} − t_k) [T/m/s]; N − 1 values.
std::vector<Eigen::Vector3d> slewRates_T_per_m_per_s(const GradientWaveform& waveform);

/// Coil heating: the RMS of G over a window of `window_s` sliding along a
/// piecewise-linear waveform, G² integrated exactly on every piece. `axis`
/// 0, 1, 2 takes that axis, kRmsOfNorm the vector norm |G|. Windows lie inside
/// the waveform (earlier ones, partly before the first sample, hold less
/// energy than the first whole one, since the coils rest before a sequence).
/// A waveform shorter than the window is taken whole: its RMS over its own
/// length, the only figure that it can be judged by.
constexpr int kRmsOfNorm = -1;

struct MovingRms
{
  double window_s = 0.0; ///< the window used: as asked, or the waveform's length when shorter
  bool wholeRun = false; ///< the waveform is shorter than the window asked for
  /// Where windows end, at least wherever the RMS could peak: the ends of
  /// the range, the breakpoints of G(t) and of G(t − window), and between
  /// them where the window's energy is stationary. Between two consecutive
  /// times the RMS is monotone.
  std::vector<double> windowEnd_s;
  std::vector<double> rms_T_per_m; ///< of the window ending at each time
};

/// Throws std::invalid_argument on an invalid waveform, window or axis.
MovingRms movingRmsGradient(const GradientWaveform& waveform, double window_s, int axis);

/// A stretch of time whose windows exceed a level: window ends from
/// firstEnd_s to lastEnd_s (crossings to 1e-9 of the window) exceed it, so
/// the gradients played from firstEnd_s − window to lastEnd_s are too strong
/// on average (the whole waveform when it is shorter than the window).
struct RmsExcess
{
  double from_s = 0.0;
  double to_s = 0.0;
  double firstEnd_s = 0.0;
  double lastEnd_s = 0.0;
  double peak_T_per_m = 0.0; ///< the largest RMS of those windows
  double peakEnd_s = 0.0;    ///< where its window ends (the earliest where ties)
};

std::vector<RmsExcess> rmsExcesses(const GradientWaveform& waveform,
                                   double window_s,
                                   int axis,
                                   double level_T_per_m);

/// The RMS limit, maxRmsFraction · G_max [T/m].
double rmsLimit_T_per_m(const ScannerLimits& limits);

struct RmsReport
{
  double window_s = 0.0; ///< the window used (see MovingRms)
  bool wholeRun = false; ///< the waveform is shorter than limits.rmsWindow_s
  Eigen::Vector3d maxPerAxis_T_per_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d worstEndPerAxis_s = Eigen::Vector3d::Zero(); ///< window ends of the maxima
  double maxNorm_T_per_m = 0.0;                                ///< of |G|
  double worstEndNorm_s = 0.0;
  /// Per axis (or |G| in Norm mode) within rmsLimit_T_per_m.
  bool withinLimit = true;
};

/// The moving-window RMS of each axis and of |G| over limits.rmsWindow_s.
RmsReport rmsGradientReport(const GradientWaveform& waveform, const ScannerLimits& limits);

struct GradientLimitsReport
{
  Eigen::Vector3d maxAbsGradient_T_per_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d maxAbsSlewRate_T_per_m_per_s = Eigen::Vector3d::Zero();
  bool amplitudeWithinLimit = true; ///< per axis |G| ≤ G_max (or |G| ≤ G_max in Norm mode)
  bool slewWithinLimit = true;      ///< per axis |dG/dt| ≤ slew limit
  RmsReport rms;                    ///< coil heating (rmsGradientReport)
};

/// Amplitude, slew and moving-window RMS of a waveform against the hardware
/// limits.
GradientLimitsReport checkGradientLimits(const GradientWaveform& waveform,
                                         const ScannerLimits& limits);

struct PnsReport
{
  Eigen::Vector3d percentOfLimitPerAxis = Eigen::Vector3d::Zero(); ///< worst over time
  double percentOfLimitTotal = 0.0;                                ///< worst over time
  double worstTime_s = 0.0;                                        ///< where the total is worst
  Eigen::Vector3d peakDbdt_T_per_s = Eigen::Vector3d::Zero();      ///< max |dB/dt| per axis at r
  bool withinLimit = true;                                         ///< total ≤ 100 %
};

/// IEC hyperbolic-threshold evaluation at the scanner's r, mode, r_b and c.
PnsReport hyperbolicPnsReport(const GradientWaveform& waveform, const ScannerLimits& limits);

struct NerveResponseOptions
{
  Eigen::Vector3d axisWeights = Eigen::Vector3d(0.8, 1.0, 0.7); ///< x, y, z [1]
  double memory_s = 1.0; ///< ramps that ended longer ago are dropped [s]
};

/// Weighted nerve response R_a at each sample [T/s] (zero at the first).
std::vector<Eigen::Vector3d> nerveResponse_T_per_s(const GradientWaveform& waveform,
                                                   const ScannerLimits& limits,
                                                   const NerveResponseOptions& options = {});

/// Convolution-model evaluation; peakDbdt as in hyperbolicPnsReport.
PnsReport nerveResponsePnsReport(const GradientWaveform& waveform,
                                 const ScannerLimits& limits,
                                 const NerveResponseOptions& options = {});

/// The gradient elapsed_s after a command change from `from` to `to`, every
/// axis ramping at up to maxSlew so that all reach `to` together.
Eigen::Vector3d rampedGradient_T_per_m(const Eigen::Vector3d& from,
                                       const Eigen::Vector3d& to,
                                       double maxSlewRate_T_per_m_per_s,
                                       double elapsed_s);

/// The waveform the coils play for commands sent at commandTime_s: each
/// command is ramped to (as rampedGradient_T_per_m) from the value the coils
/// carry when it arrives, then held. Starts from initial at the first time.
GradientWaveform commandWaveform(const std::vector<double>& commandTime_s,
                                 const std::vector<Eigen::Vector3d>& command_T_per_m,
                                 double maxSlewRate_T_per_m_per_s,
                                 double endTime_s,
                                 const Eigen::Vector3d& initial_T_per_m = Eigen::Vector3d::Zero());

/// The shortest ramp of a step `step_T_per_m` (all axes together) whose
/// dB/dt at the scanner's evaluation radius stays within `share` of the PNS
/// limit by the hyperbolic law: |ΔG| r / τ ≤ share · f r_b (1 + c/τ), i.e.
/// τ ≥ |ΔG| r / (share f r_b) − c. Zero when any ramp time passes [s].
double pnsSafeRampTime_s(const Eigen::Vector3d& step_T_per_m,
                         const ScannerLimits& limits,
                         double share = 0.95);

/// How long the coils take for a step: at the slew limit, all axes arriving
/// together, or longer where that would stimulate nerves (pnsSafeRampTime_s)
/// [s]. The simulator's coils, the assessed waveform and the exported
/// sequence all ramp so.
double coilRampTime_s(const Eigen::Vector3d& step_T_per_m, const ScannerLimits& limits);

/// As commandWaveform, but each ramp lasts coilRampTime_s: large steps are
/// ramped below the slew limit so that they do not stimulate nerves (small
/// ones still ramp at the slew limit).
GradientWaveform pnsSafeCommandWaveform(
  const std::vector<double>& commandTime_s,
  const std::vector<Eigen::Vector3d>& command_T_per_m,
  const ScannerLimits& limits,
  double endTime_s,
  const Eigen::Vector3d& initial_T_per_m = Eigen::Vector3d::Zero());

} // namespace mrnav
