// The mean command over the steady middle of a simulated run, shared by the
// simulator tests that compare two runs' holds.
#pragma once

#include "NavigationResult.h"

#include <gtest/gtest.h>

#include <Eigen/Core>

namespace mrnav_test {

/// The mean gradient command after the first second and before the last
/// half second (the start's transient and the stop left out); at least
/// `minimumSamples` samples there.
inline Eigen::Vector3d steadyCommand(const mrnav::NavigationResult& result, int minimumSamples = 5)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  const double end = result.summary.simulatedTime_s;
  for (const mrnav::NavigationSample& s : result.samples) {
    if (s.time_s > 1.0 && s.time_s < end - 0.5) {
      sum += s.gradient_T_per_m;
      ++count;
    }
  }
  EXPECT_GE(count, minimumSamples);
  return count > 0 ? Eigen::Vector3d(sum / count) : sum;
}

} // namespace mrnav_test
