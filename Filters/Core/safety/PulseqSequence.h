// A three-axis gradient waveform as a Pulseq 1.4.1 sequence, the open format
// that scanner interpreters (Siemens, GE, Philips and the simulators) play.
//
// The waveform is piecewise linear with every breakpoint on the gradient
// raster (as rasteriseWaveform makes it). Each linear piece becomes one
// block; on each axis it is an extended trapezoid: a gradient event with an
// amplitude shape (the two end values over the peak) and a time shape (0 and
// the piece's length in raster units). Blocks join without jumps, as Pulseq
// requires of gradients that do not start or end at zero. Shapes and events
// that repeat are written once.
//
// The [SIGNATURE] section (an MD5 of everything before it) is added by the
// caller: the core has no hashing.
#pragma once

#include "ScannerSafety.h"

#include <string>
#include <utility>
#include <vector>

namespace mrnav {

/// Pulseq's gyromagnetic ratio of ¹H [Hz/T]: amplitudes are written in Hz/m.
constexpr double kPulseqGamma_Hz_per_T = 42.576e6;

struct PulseqOptions
{
  double gradientRaster_s = kDefaultGradientRaster_s;
  double blockDurationRaster_s = kDefaultGradientRaster_s;
  std::string name = "mrnav-navigation";
  std::string createdBy = "MRNav";
  /// Further [DEFINITIONS] lines, key and value, in this order.
  std::vector<std::pair<std::string, std::string>> definitions;
};

/// The waveform ramped up from zero before its first sample and down to zero
/// after its last one where it does not start or end there — a sequence must
/// leave the coils at rest — in coilRampTime_s, rounded up to the raster.
GradientWaveform withZeroEnds(const GradientWaveform& waveform,
                              const ScannerLimits& limits,
                              double raster_s);

/// The sequence text up to, not including, the [SIGNATURE] section.
/// Throws std::invalid_argument when the waveform is invalid, does not start
/// and end at zero, or has a breakpoint off the raster.
std::string formatPulseq(const GradientWaveform& waveform, const PulseqOptions& options);

/// The [SIGNATURE] section for the MD5 hex digest of formatPulseq's text.
/// Appended directly after it, its leading newline belongs to the signature,
/// as the specification defines.
std::string pulseqSignature(const std::string& md5Hex);

} // namespace mrnav
