// The lab's published heavy-sphere scenario, shared by the gain-design tests
// and the bench: a 3 mm steel sphere (8000 kg/m³, 1.27 MA/m) in a 4 mm
// lumen on a semicircle of radius 50 mm in the x-z plane (157 mm of path),
// G_max 10 T/m, no gravity, no wall factor, positions every 10 ms; m/c ≈ 2 s.
#pragma once

#include "ModelParameters.h"
#include "PathInterpolant.h"
#include "PhysicalConstants.h"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace mrnav_test {

inline mrnav::ModelParameters labSphere(double updatePeriod_s)
{
  mrnav::ModelParameters p = mrnav::makeModelParameters(mrnav::Preset::Physical);
  p.sphere.radius_m = 3e-3;
  p.sphere.density_kg_per_m3 = 8000.0;
  p.sphere.magnetisation_A_per_m = 1.27e6;
  p.scanner.maxGradient_T_per_m = 10.0;
  p.gravity.enabled = false;
  p.drag.wallEffect = false;
  p.timing.samplePeriod_s = 0.01;
  p.timing.gradientUpdatePeriod_s = updatePeriod_s;
  return p;
}

/// The semicircle, a node every degree, lumen radius 4 mm.
inline mrnav::PathInterpolant labSemicircle()
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 180; ++i) {
    const double angle = mrnav::constants::pi * i / 180;
    points.emplace_back(0.05 * std::sin(angle), 0.0, 0.05 * (1.0 - std::cos(angle)));
  }
  return mrnav::PathInterpolant(points, std::vector<double>(points.size(), 4e-3));
}

} // namespace mrnav_test
