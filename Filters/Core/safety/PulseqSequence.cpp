#include "PulseqSequence.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace mrnav {

namespace {

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value == 0.0 ? 0.0 : value); // no "-0"
  return text;
}

/// value / raster as a whole number, or an error naming what is off the raster.
long long rasterUnits(double value_s, double raster_s, const char* what)
{
  const double units = value_s / raster_s;
  // Beyond 2^53 rasters the count is neither exact nor, further on, a long
  // long (converting it would be undefined): no sequence lasts that long.
  if (!(std::abs(units) <= 9007199254740992.0)) {
    std::ostringstream message;
    message << what << " " << value_s << " s is too long for the raster " << raster_s << " s";
    throw std::invalid_argument(message.str());
  }
  const double whole = std::round(units);
  if (std::abs(units - whole) > 1e-6 * std::max(1.0, std::abs(units))) {
    std::ostringstream message;
    message << what << " " << value_s << " s is not a multiple of the raster " << raster_s << " s";
    throw std::invalid_argument(message.str());
  }
  return static_cast<long long>(whole);
}

/// Numbers the distinct rows of one section in order of first use.
class Library
{
public:
  int id(const std::string& row)
  {
    const auto found = ids_.find(row);
    if (found != ids_.end()) {
      return found->second;
    }
    rows_.push_back(row);
    return ids_[row] = static_cast<int>(rows_.size());
  }
  const std::vector<std::string>& rows() const { return rows_; }

private:
  std::map<std::string, int> ids_;
  std::vector<std::string> rows_;
};

} // namespace

GradientWaveform withZeroEnds(const GradientWaveform& waveform,
                              const ScannerLimits& limits,
                              double raster_s)
{
  waveform.validate();
  if (!(limits.maxSlewRate_T_per_m_per_s > 0.0) || !(raster_s > 0.0) || !std::isfinite(raster_s)) {
    throw std::invalid_argument(
      "withZeroEnds: the slew rate and the raster must be positive (the raster finite)");
  }
  const auto rampTime = [&](const Eigen::Vector3d& g) {
    return std::max(1.0, std::ceil(coilRampTime_s(g, limits) / raster_s - 1e-9)) * raster_s;
  };
  GradientWaveform closed;
  if (!waveform.gradient_T_per_m.front().isZero(0.0)) {
    closed.time_s.push_back(waveform.time_s.front() - rampTime(waveform.gradient_T_per_m.front()));
    closed.gradient_T_per_m.push_back(Eigen::Vector3d::Zero());
  }
  closed.time_s.insert(closed.time_s.end(), waveform.time_s.begin(), waveform.time_s.end());
  closed.gradient_T_per_m.insert(closed.gradient_T_per_m.end(),
                                 waveform.gradient_T_per_m.begin(),
                                 waveform.gradient_T_per_m.end());
  if (!waveform.gradient_T_per_m.back().isZero(0.0)) {
    closed.time_s.push_back(waveform.time_s.back() + rampTime(waveform.gradient_T_per_m.back()));
    closed.gradient_T_per_m.push_back(Eigen::Vector3d::Zero());
  }
  return closed;
}

std::string formatPulseq(const GradientWaveform& waveform, const PulseqOptions& options)
{
  waveform.validate();
  if (!waveform.gradient_T_per_m.front().isZero(0.0) ||
      !waveform.gradient_T_per_m.back().isZero(0.0)) {
    throw std::invalid_argument(
      "formatPulseq: the waveform must start and end at zero (see withZeroEnds)");
  }
  const double raster = options.gradientRaster_s;
  if (!(raster > 0.0) || !(options.blockDurationRaster_s > 0.0) || !std::isfinite(raster) ||
      !std::isfinite(options.blockDurationRaster_s)) {
    throw std::invalid_argument("formatPulseq: the raster times must be positive and finite");
  }

  // Each piece can be on the raster while the whole overflows (times near
  // the largest double): no "inf" in the definitions.
  const double totalDuration = waveform.time_s.back() - waveform.time_s.front();
  if (!std::isfinite(totalDuration)) {
    throw std::invalid_argument("formatPulseq: the waveform lasts too long to be written (from " +
                                number(waveform.time_s.front()) + " s to " +
                                number(waveform.time_s.back()) + " s)");
  }

  Library shapes, gradients;
  std::ostringstream blocks;
  const std::size_t pieces = waveform.time_s.size() - 1;
  for (std::size_t k = 0; k < pieces; ++k) {
    const double duration = waveform.time_s[k + 1] - waveform.time_s[k];
    const long long units = rasterUnits(duration, raster, "a waveform piece of");
    const long long blockUnits = rasterUnits(duration, options.blockDurationRaster_s, "a block of");
    int ids[3] = { 0, 0, 0 };
    for (int axis = 0; axis < 3; ++axis) {
      const double from = waveform.gradient_T_per_m[k][axis] * kPulseqGamma_Hz_per_T;
      const double to = waveform.gradient_T_per_m[k + 1][axis] * kPulseqGamma_Hz_per_T;
      const double peak = std::abs(from) > std::abs(to) ? from : to;
      if (peak == 0.0) {
        continue;
      }
      // A finite T/m value can overflow in Hz/m; "inf" is no amplitude.
      if (!std::isfinite(peak)) {
        std::ostringstream message;
        message << "formatPulseq: a gradient of "
                << (std::abs(from) > std::abs(to) ? waveform.gradient_T_per_m[k][axis]
                                                  : waveform.gradient_T_per_m[k + 1][axis])
                << " T/m is beyond what a sequence can hold";
        throw std::invalid_argument(message.str());
      }
      const int amplitudeShape =
        shapes.id("num_samples 2\n" + number(from / peak) + "\n" + number(to / peak) + "\n");
      const int timeShape = shapes.id("num_samples 2\n0\n" + std::to_string(units) + "\n");
      ids[axis] = gradients.id(number(peak) + " " + std::to_string(amplitudeShape) + " " +
                               std::to_string(timeShape) + " 0");
    }
    blocks << (k + 1) << " " << blockUnits << " 0 " << ids[0] << " " << ids[1] << " " << ids[2]
           << " 0 0\n";
  }

  std::ostringstream text;
  text << "# Pulseq sequence file\n"
       << "# Created by " << options.createdBy << "\n\n"
       << "[VERSION]\nmajor 1\nminor 4\nrevision 1\n\n"
       << "[DEFINITIONS]\n"
       << "AdcRasterTime 1e-07\n"
       << "BlockDurationRaster " << number(options.blockDurationRaster_s) << "\n"
       << "GradientRasterTime " << number(raster) << "\n"
       << "RadiofrequencyRasterTime 1e-06\n"
       << "Name " << options.name << "\n"
       << "TotalDuration " << number(totalDuration) << "\n";
  for (const auto& [key, value] : options.definitions) {
    text << key << " " << value << "\n";
  }
  text << "\n# Format of blocks:\n# NUM DUR RF  GX  GY  GZ  ADC  EXT\n[BLOCKS]\n" << blocks.str();
  if (!gradients.rows().empty()) {
    text << "\n# Format of arbitrary gradients:\n"
         << "#   time_shape_id of 0 means default timing (stepping with grad_raster starting "
            "at 1/2 of grad_raster)\n"
         << "# id amplitude amp_shape_id time_shape_id delay\n"
         << "# ..      Hz/m       ..         ..          us\n[GRADIENTS]\n";
    for (std::size_t n = 0; n < gradients.rows().size(); ++n) {
      text << (n + 1) << " " << gradients.rows()[n] << "\n";
    }
    text << "\n# Sequence Shapes\n[SHAPES]\n\n";
    for (std::size_t n = 0; n < shapes.rows().size(); ++n) {
      text << "shape_id " << (n + 1) << "\n" << shapes.rows()[n] << "\n";
    }
  }
  return text.str();
}

std::string pulseqSignature(const std::string& md5Hex)
{
  return "\n[SIGNATURE]\n"
         "# This is the hash of the Pulseq file, calculated right before the [SIGNATURE] "
         "section was added\n"
         "# It can be reproduced/verified with md5sum if the file trimmed to the position "
         "right above [SIGNATURE]\n"
         "# The new line character preceding [SIGNATURE] BELONGS to the signature (and needs "
         "to be stripped away for recalculating/verification)\n"
         "Type md5\n"
         "Hash " +
         md5Hex + "\n";
}

} // namespace mrnav
