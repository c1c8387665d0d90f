#include "OtsuThreshold.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrnav {

double OtsuThreshold(VoxelValues values, VoxelValues weights, int bins)
{
  if (values.empty()) {
    throw std::invalid_argument("Otsu threshold: no values");
  }
  if (!weights.empty() && weights.size() != values.size()) {
    throw std::invalid_argument("Otsu threshold: one weight per value is needed");
  }
  if (bins < 2) {
    throw std::invalid_argument("Otsu threshold: at least two bins are needed");
  }
  const auto [lowest, highest] = std::minmax_element(values.begin(), values.end());
  const double lo = *lowest, hi = *highest;
  if (!(hi > lo)) {
    throw std::invalid_argument("Otsu threshold: the values are constant");
  }
  std::vector<double> histogram(bins, 0.0);
  const double width = (hi - lo) / bins;
  for (std::size_t n = 0; n < values.size(); ++n) {
    const int bin = std::min(bins - 1, static_cast<int>((values[n] - lo) / width));
    histogram[bin] += weights.empty() ? 1.0 : std::max(0.0f, weights[n]);
  }
  double total = 0.0, totalMoment = 0.0;
  for (int b = 0; b < bins; ++b) {
    total += histogram[b];
    totalMoment += histogram[b] * (b + 0.5);
  }
  if (!(total > 0.0)) {
    throw std::invalid_argument("Otsu threshold: all weights are zero");
  }
  double below = 0.0, belowMoment = 0.0, bestVariance = -1.0;
  int bestBin = bins / 2;
  for (int b = 0; b < bins - 1; ++b) {
    below += histogram[b];
    belowMoment += histogram[b] * (b + 0.5);
    const double above = total - below;
    if (below <= 0.0 || above <= 0.0) {
      continue;
    }
    const double meanBelow = belowMoment / below;
    const double meanAbove = (totalMoment - belowMoment) / above;
    const double variance = below * above * (meanBelow - meanAbove) * (meanBelow - meanAbove);
    if (variance > bestVariance) {
      bestVariance = variance;
      bestBin = b;
    }
  }
  return lo + (bestBin + 1) * width;
}

} // namespace mrnav
