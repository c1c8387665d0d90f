// A straight test vessel shared by the simulator tests.
#pragma once

#include "PathInterpolant.h"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace mrnav_test {

/// A straight vessel along +x (horizontal when gravity is along y) of one
/// lumen radius, a node every millimetre.
inline mrnav::PathInterpolant straightVessel(double length_m, double radius_m)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  const int n = static_cast<int>(std::round(length_m / 1e-3));
  for (int i = 0; i <= n; ++i) {
    points.emplace_back(length_m * i / n, 0.0, 0.0);
    radii.push_back(radius_m);
  }
  return mrnav::PathInterpolant(points, radii);
}

} // namespace mrnav_test
