// What the scanner would play, and whether it may: the commanded gradients
// turned into coil waveforms on the gradient raster, checked against the
// amplitude, slew, RMS (coil heating) and nerve-stimulation limits, with cues
// that say where along the path a limit is reached.
#pragma once

#include "InterleaveGate.h"
#include "ModelParameters.h"
#include "SafetyVerdict.h"
#include "ScannerSafety.h"

#include <optional>
#include <string>
#include <vector>

namespace mrnav {

/// The share of G_max kept for control [1]: commands above (1 − margin)
/// G_max are flagged (assessCommands).
constexpr double kDefaultControlMargin = 0.1;

/// Moves every breakpoint of a piecewise-linear waveform up to the next
/// multiple of `raster_s` (keeping them strictly increasing), so that ramps
/// start and end on the raster and never get steeper.
GradientWaveform rasteriseWaveform(const GradientWaveform& waveform, double raster_s);

enum class CueSeverity
{
  Info,
  Warning,
  Error
};
const char* cueSeverityName(CueSeverity severity); ///< "info" | "warning" | "error"

/// Findings of one kind closer than this along the path are one cue [m].
constexpr double kCueMergeGap_m = 2e-3;

/// One finding about the plan, located along the path where it applies.
struct Cue
{
  CueSeverity severity = CueSeverity::Info;
  std::string kind;    ///< "amplitude", "slew", "rms", "pns", "corridor", ...
  double from_m = 0.0; ///< abscissa range
  double to_m = 0.0;
  std::string message;
};

/// Per controller sample, what the cues need from a simulated run.
struct CommandSample
{
  double time_s = 0.0;
  double abscissa_m = 0.0;
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero();
  bool saturated = false;
  bool insideCorridor = true;
};

struct WaveformAssessment
{
  GradientWaveform waveform; ///< on the raster, what the coils play
  GradientLimitsReport limits;
  PnsReport hyperbolicPns;
  PnsReport nerveResponsePns;
  std::vector<Cue> cues;
  /// The run as judged (completeRunOutcome), when one was given.
  std::optional<RunOutcome> run;
  /// judgeSafety of the waveform as played (withZeroEnds) and of the run;
  /// every reason it gives has an error cue.
  SafetyVerdict verdict;
};

/// The run's outcome for the verdict, completed by what the samples show:
/// the clamped commands are counted, and exits from the corridor are at
/// least the stretches outside it.
RunOutcome completeRunOutcome(RunOutcome run, const std::vector<CommandSample>& samples);

/// Builds the coil waveform of the commands (ramped at the slew limit, held,
/// rasterised), assesses it as played (ramped from and to zero) and judges it
/// with the run (judgeSafety; see completeRunOutcome; without a run the plan
/// is not safe). `controlMargin` is the fraction of G_max kept for control:
/// commands above (1 − margin) G_max are flagged as warnings, clamped ones
/// (saturated) as errors. Where the RMS over the window exceeds its limit,
/// an "rms" error cue spans the path played during those windows (the
/// whole path for a run shorter than the window).
/// With an interleave (`gate` active), the waveform is the commands switched
/// into propulsion windows (InterleaveGate::play), and every limit is judged
/// on that.
WaveformAssessment assessCommands(const std::vector<CommandSample>& samples,
                                  const ScannerLimits& limits,
                                  double raster_s = kDefaultGradientRaster_s,
                                  double controlMargin = kDefaultControlMargin,
                                  const std::optional<RunOutcome>& run = std::nullopt,
                                  const InterleaveGate& gate = {});

} // namespace mrnav
