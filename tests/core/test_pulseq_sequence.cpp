// The Pulseq text of a waveform: sections, raster units, Hz/m amplitudes and
// the blocks that rebuild the waveform. The full file with its signature is
// parsed back independently (Python) in tests/pvpython.
#include "PulseqSequence.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

using mrnav::GradientWaveform;
using mrnav::kPulseqGamma_Hz_per_T;

namespace {

GradientWaveform Trapezoid()
{
  GradientWaveform w;
  w.time_s = { 0.0, 100e-6, 1100e-6, 1200e-6 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(),
                         Eigen::Vector3d(10e-3, -20e-3, 0),
                         Eigen::Vector3d(10e-3, -20e-3, 0),
                         Eigen::Vector3d::Zero() };
  return w;
}

std::vector<std::string> Section(const std::string& text, const std::string& name)
{
  std::istringstream in(text.substr(text.find("[" + name + "]")));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> rows;
  while (std::getline(in, line) && !line.empty() && line[0] != '[') {
    if (line[0] != '#') {
      rows.push_back(line);
    }
  }
  return rows;
}

} // namespace

TEST(PulseqSequence, WritesVersionDefinitionsAndOneBlockPerLinearPiece)
{
  mrnav::PulseqOptions options;
  options.definitions.emplace_back("MRNavSafetyInterlock", "passed");
  const std::string text = mrnav::formatPulseq(Trapezoid(), options);
  EXPECT_NE(text.find("[VERSION]\nmajor 1\nminor 4\nrevision 1\n"), std::string::npos);
  const auto definitions = Section(text, "DEFINITIONS");
  std::map<std::string, std::string> value;
  for (const auto& row : definitions) {
    value[row.substr(0, row.find(' '))] = row.substr(row.find(' ') + 1);
  }
  EXPECT_EQ(value["GradientRasterTime"], "1e-05");
  EXPECT_EQ(value["BlockDurationRaster"], "1e-05");
  EXPECT_EQ(value["TotalDuration"], "0.0012");
  EXPECT_EQ(value["MRNavSafetyInterlock"], "passed");

  const auto blocks = Section(text, "BLOCKS");
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0], "1 10 0 1 2 0 0 0"); // ramp up: x and y events, no z
  EXPECT_EQ(blocks[1].substr(0, 7), "2 100 0");
  EXPECT_EQ(blocks[2].substr(0, 6), "3 10 0");

  // Amplitudes in Hz/m; the hold's events are distinct from the ramps'.
  const auto gradients = Section(text, "GRADIENTS");
  ASSERT_GE(gradients.size(), 4u);
  std::istringstream first(gradients[1]);
  int id = 0, amplitudeShape = 0, timeShape = 0;
  double amplitude = 0.0, delay = 1.0;
  first >> id >> amplitude >> amplitudeShape >> timeShape >> delay;
  EXPECT_EQ(id, 2);
  EXPECT_NEAR(amplitude, -20e-3 * kPulseqGamma_Hz_per_T, 1e-3);
  EXPECT_EQ(delay, 0.0);
  EXPECT_NE(text.find("[SHAPES]"), std::string::npos);
}

TEST(PulseqSequence, RefusesWaveformsOffTheRasterOrNotAtRest)
{
  mrnav::PulseqOptions options;
  GradientWaveform offRaster = Trapezoid();
  offRaster.time_s[1] = 105e-6;
  EXPECT_THROW(mrnav::formatPulseq(offRaster, options), std::invalid_argument);
  GradientWaveform notAtRest = Trapezoid();
  notAtRest.time_s.pop_back();
  notAtRest.gradient_T_per_m.pop_back();
  EXPECT_THROW(mrnav::formatPulseq(notAtRest, options), std::invalid_argument);
}

TEST(PulseqSequence, RefusesAWaveformWhoseWholeDurationOverflows)
{
  // Every piece is one raster long, but the whole lasts 2e308 s: the
  // definitions would read "TotalDuration inf" (found by fuzz_pulseq).
  mrnav::PulseqOptions options;
  options.gradientRaster_s = options.blockDurationRaster_s = 1e308;
  GradientWaveform w;
  w.time_s = { -1e308, 0.0, 1e308 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(),
                         Eigen::Vector3d(1e-3, 0, 0),
                         Eigen::Vector3d::Zero() };
  try {
    mrnav::formatPulseq(w, options);
    FAIL() << "formatPulseq wrote a sequence that lasts longer than the largest double";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("too long"), std::string::npos) << error.what();
  }
}

TEST(PulseqSequence, ZeroEndsRampAtTheSlewLimitOrSlowerForNerves)
{
  mrnav::ScannerLimits limits; // 200 T/m/s, normal mode, r 0.5 m, r_b 20 T/s, c 0.36 ms
  const auto hold = [](double g) {
    GradientWaveform w;
    w.time_s = { 0.0, 0.1 };
    w.gradient_T_per_m = { Eigen::Vector3d(0, g, 0), Eigen::Vector3d(0, g, 0) };
    return w;
  };
  // 4 mT/m at 200 T/m/s: 20 µs each way.
  const GradientWaveform small = mrnav::withZeroEnds(hold(4e-3), limits, 10e-6);
  ASSERT_EQ(small.time_s.size(), 4u);
  EXPECT_NEAR(small.time_s[0], -20e-6, 1e-12);
  EXPECT_NEAR(small.time_s[3] - 0.1, 20e-6, 1e-12);
  // 40 mT/m: the PNS-safe 0.956 ms, not 0.2 ms, rounded up to 0.96 ms.
  const GradientWaveform large = mrnav::withZeroEnds(hold(40e-3), limits, 10e-6);
  ASSERT_EQ(large.time_s.size(), 4u);
  EXPECT_NEAR(large.time_s[0], -0.96e-3, 1e-12);
  EXPECT_NEAR(large.time_s[3] - 0.1, 0.96e-3, 1e-12);
  EXPECT_TRUE(large.gradient_T_per_m.front().isZero(0.0));
  EXPECT_TRUE(large.gradient_T_per_m.back().isZero(0.0));
  EXPECT_LE(mrnav::hyperbolicPnsReport(large, limits).percentOfLimitTotal, 95.0 + 1e-6);
  // Already at rest: unchanged.
  EXPECT_EQ(mrnav::withZeroEnds(Trapezoid(), limits, 10e-6).time_s, Trapezoid().time_s);
}

TEST(PulseqSequence, SignatureSectionCarriesTheDigest)
{
  const std::string signature = mrnav::pulseqSignature("0123456789abcdef0123456789abcdef");
  EXPECT_EQ(signature.rfind("\n[SIGNATURE]\n", 0), 0u);
  EXPECT_NE(signature.find("Type md5\nHash 0123456789abcdef0123456789abcdef\n"), std::string::npos);
}
