// The Pulseq writer's core on arbitrary waveforms and scanner limits:
// withZeroEnds and formatPulseq either work or throw std::invalid_argument,
// and a sequence they do write holds only finite numbers (a "nan" or "inf"
// in a .seq file is a file no scanner can play). Breakpoint times are mostly
// whole multiples of the raster, so that the text is reached; sometimes off
// it, huge, repeated or not finite.
#include "FuzzInput.h"
#include "PulseqSequence.h"
#include "ScannerSafety.h"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

using mrnav_fuzz::fail;

namespace {

void checkText(const std::string& text)
{
  if (text.rfind("# Pulseq sequence file\n", 0) != 0 ||
      text.find("[BLOCKS]\n") == std::string::npos) {
    fail("formatPulseq: no header or no [BLOCKS]");
  }
  for (const char* bad : { "nan", "inf" }) {
    const auto at = text.find(bad);
    if (at != std::string::npos) {
      const auto line = text.rfind('\n', at) + 1;
      std::fprintf(stderr, "%s\n", text.substr(line, text.find('\n', at) - line).c_str());
      fail("formatPulseq wrote a number that is not finite");
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mrnav_fuzz::FuzzInput in(data, size);
  mrnav::ScannerLimits limits;
  const std::uint8_t which = in.byte();
  if (which & 1) {
    limits.maxSlewRate_T_per_m_per_s = in.positive(200.0);
  }
  if (which & 2) {
    limits.pnsRheobase_T_per_s = in.positive(20.0);
    limits.pnsChronaxie_s = in.positive(0.36e-3);
    limits.dbdtEvaluationRadius_m = in.positive(0.5);
  }
  limits.pnsMode = (which & 4) ? mrnav::PnsMode::FirstLevel : mrnav::PnsMode::Normal;

  mrnav::PulseqOptions options;
  if (which & 8) {
    options.gradientRaster_s = in.positive(10e-6);
  }
  if (which & 16) {
    options.blockDurationRaster_s = in.positive(10e-6);
  }
  const double raster = (which & 32) ? in.positive(10e-6) : options.gradientRaster_s;

  mrnav::GradientWaveform waveform;
  const int count = 1 + in.choice(40);
  double t = (which & 64) ? in.number(1.0) : 0.0;
  for (int k = 0; k < count; ++k) {
    waveform.time_s.push_back(t);
    Eigen::Vector3d g;
    for (int axis = 0; axis < 3; ++axis) {
      // Mostly on a 1 mT/m grid within +-40 mT/m, or zero.
      const int kind = in.choice(4);
      g[axis] = kind == 0 ? 0.0 : kind == 3 ? in.number(40e-3) : (in.choice(81) - 40) * 1e-3;
    }
    waveform.gradient_T_per_m.push_back(g);
    const int step = in.choice(8);
    t += step < 6 ? (1 + in.choice(200)) * raster : step == 6 ? 0.0 : in.number(1e-3);
  }
  if (which & 128) {
    waveform.gradient_T_per_m.pop_back(); // sizes that differ
  }

  try {
    checkText(mrnav::formatPulseq(waveform, options));
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto closed = mrnav::withZeroEnds(waveform, limits, raster);
    if (!closed.gradient_T_per_m.front().isZero(0.0) ||
        !closed.gradient_T_per_m.back().isZero(0.0)) {
      fail("withZeroEnds: the waveform does not start and end at zero");
    }
    checkText(mrnav::formatPulseq(closed, options));
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
