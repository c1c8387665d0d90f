// The navigator tests' straight scenario: reached in a few seconds on the
// built-in scanner or a peer's.
#pragma once

#include "NavigationModel.h"
#include "PathInterpolant.h"

#include <Eigen/Core>

#include <vector>

namespace mrnav_test {

/// 20 mm straight along x, lumen radius 2 mm (corridor radius 1.6 mm with
/// the margin below), a node every millimetre.
inline mrnav::PathInterpolant straightScenarioVessel()
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 20; ++i)
    points.emplace_back(i * 1e-3, 0.0, 0.0);
  return mrnav::PathInterpolant(points, std::vector<double>(points.size(), 2e-3));
}

/// 0.5 ml/s constant, a 0.1 mm margin, 20 s at most.
inline mrnav::NavigationOptions straightScenarioOptions()
{
  mrnav::NavigationOptions o;
  o.safetyMargin_m = 0.1e-3;
  o.timeLimit_s = 20.0;
  o.flow.waveform = mrnav::FlowWaveform::constant(0.5e-6);
  return o;
}

} // namespace mrnav_test
