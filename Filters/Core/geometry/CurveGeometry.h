// Differential geometry of a space curve from its derivatives: curvature
// K = |r' x r''| / |r'|^3 (the paper's formula), torsion
// tau = (r' x r'') . r''' / |r' x r''|^2, the Frenet frame, and VMTK's
// tortuosity. The formulas hold for any regular parameterisation, so they
// take the derivatives (of the analytic interpolant, or of an analytic test
// curve) rather than a particular curve type (CurvatureFit.h samples a
// path's geometry with them).
#pragma once

#include "PathInterpolant.h"

#include <Eigen/Core>

#include <vector>

namespace mrnav {

struct FrenetFrame
{
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  Eigen::Vector3d binormal = Eigen::Vector3d::UnitZ();
};

// r' x r'' counts as zero (a straight stretch: no osculating plane) when its
// norm is below this fraction of |r'| |r''|, i.e. when r' and r'' are
// parallel to within about 1e-10 rad, or when r'' vanishes.
constexpr double kStraightTolerance = 1e-10;

// 1/m when the derivatives are in metres (with respect to any parameter).
// Throws std::invalid_argument if first is zero or not finite.
double curvature(const Eigen::Vector3d& first, const Eigen::Vector3d& second);
// 1/m. 0 on straight stretches, where torsion is undefined.
double torsion(const Eigen::Vector3d& first,
               const Eigen::Vector3d& second,
               const Eigen::Vector3d& third);

// Tangent r'/|r'|, normal towards the centre of curvature, binormal T x N.
// On straight stretches the normal is taken from previousNormal projected
// normal to the tangent (so a frame carried along a path stays continuous),
// or, when that is absent or parallel to the tangent, from the coordinate axis
// least aligned with the tangent. The frame is always right-handed and
// orthonormal.
FrenetFrame frenetFrame(const Eigen::Vector3d& first,
                        const Eigen::Vector3d& second,
                        const Eigen::Vector3d& previousNormal = Eigen::Vector3d::Zero());

// length / chord - 1 (VMTK). Infinite when the chord is 0 (a closed path).
// Throws when length < chord, a negative or non-finite value.
double tortuosity(double length_m, double chord_m);
double tortuosity(const PathInterpolant& path);

} // namespace mrnav
