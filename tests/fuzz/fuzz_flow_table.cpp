// The flow-waveform text parser (FlowTable.h) on arbitrary text and
// options, and FlowWaveform::fromSamples on what it accepts: each either
// works or throws std::invalid_argument. The first bytes choose the options
// (invalid ones included), the rest is the file's text.
#include "FlowTable.h"
#include "FlowWaveform.h"
#include "FuzzInput.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

using mrnav_fuzz::fail;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mrnav_fuzz::FuzzInput in(data, size);
  mrnav::FlowTableOptions options;
  const std::uint8_t mode = in.byte();
  // Mostly valid options, so that the text is what gets fuzzed.
  if (mode & 0x80) {
    options.delimiterMode = in.choice(6) - 1;
    options.timeColumn = in.choice(5) - 1;
    options.flowColumn = in.choice(5) - 1;
    options.flowUnit = in.choice(6) - 1;
    options.meanFlow_ml_per_s = in.positive(6.5);
    options.timeScale = in.positive(1.0);
  } else {
    options.delimiterMode = mode & 3;
    options.flowUnit = (((mode >> 2) & 3) + 1) & 3; // 0: ml/s, the default
    options.flowColumn = 1 + ((mode >> 4) & 1);
    options.timeScale = (mode & 0x20) ? 0.001 : 1.0;
  }
  const double period = (mode & 0x40) ? in.positive(1.0) : 0.0;
  const std::string text = in.rest();

  mrnav::FlowTable table;
  try {
    table = mrnav::parseFlowTable(text, options, "fuzz.csv");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const std::size_t n = table.time_s.size();
  if (n < 2 || table.flow_ml_per_s.size() != n) {
    fail("parseFlowTable returned fewer than 2 samples or unequal columns");
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(table.time_s[k]) || !std::isfinite(table.flow_ml_per_s[k])) {
      fail("parseFlowTable returned a non-finite sample");
    }
    if (k > 0 && !(table.time_s[k] > table.time_s[k - 1])) {
      fail("parseFlowTable returned times that do not increase");
    }
  }
  if (table.period_s != table.time_s.back() - table.time_s.front() ||
      !(table.minimumFlow_ml_per_s <= table.maximumFlow_ml_per_s)) {
    fail("parseFlowTable's period or flow range disagrees with its samples");
  }

  // What the simulator does with a table: one period of samples, in m3/s.
  std::vector<double> flow_m3_per_s(n);
  for (std::size_t k = 0; k < n; ++k) {
    flow_m3_per_s[k] = table.flow_ml_per_s[k] * 1e-6;
  }
  try {
    const auto waveform = mrnav::FlowWaveform::fromSamples(table.time_s, flow_m3_per_s, period);
    for (double t : { table.time_s.front(),
                      0.5 * (table.time_s.front() + table.time_s.back()),
                      table.time_s.back() + 0.3 * waveform.period_s(),
                      -1e6,
                      1e6 }) {
      if (!std::isfinite(t)) {
        continue;
      }
      const double q = waveform.flowRate_m3_per_s(t);
      waveform.flowRateDerivative_m3_per_s2(t);
      if (!std::isfinite(q)) {
        fail("FlowWaveform::fromSamples accepted samples whose flow is not finite");
      }
    }
    waveform.fourierSeries(8);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
