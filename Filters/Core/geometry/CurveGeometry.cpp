#include "CurveGeometry.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

void requireRegular(const Eigen::Vector3d& first, const Eigen::Vector3d& second)
{
  if (!first.allFinite() || !second.allFinite()) {
    throw std::invalid_argument("CurveGeometry: derivatives are not finite");
  }
  if (!(first.squaredNorm() > 0.0)) {
    throw std::invalid_argument(
      "CurveGeometry: first derivative is zero (the parameterisation is not regular)");
  }
}

bool isStraight(const Eigen::Vector3d& first,
                const Eigen::Vector3d& second,
                const Eigen::Vector3d& cross)
{
  const double scale = first.norm() * second.norm();
  return !(scale > 0.0) || cross.norm() <= kStraightTolerance * scale;
}

// The direction of v, also when its squared norm would overflow or
// underflow (components beyond about 1e154 or below 1e-154), where
// normalized() returns a vector that is not a unit one. Zero stays zero.
Eigen::Vector3d direction(const Eigen::Vector3d& v)
{
  const double scale = v.cwiseAbs().maxCoeff();
  return scale > 0.0 ? Eigen::Vector3d(v / scale).normalized() : v;
}

} // namespace

double curvature(const Eigen::Vector3d& first, const Eigen::Vector3d& second)
{
  requireRegular(first, second);
  const double speed = first.norm();
  return first.cross(second).norm() / (speed * speed * speed);
}

double torsion(const Eigen::Vector3d& first,
               const Eigen::Vector3d& second,
               const Eigen::Vector3d& third)
{
  requireRegular(first, second);
  if (!third.allFinite()) {
    throw std::invalid_argument("CurveGeometry: third derivative is not finite");
  }
  const Eigen::Vector3d cross = first.cross(second);
  if (isStraight(first, second, cross)) {
    return 0.0;
  }
  return cross.dot(third) / cross.squaredNorm();
}

FrenetFrame frenetFrame(const Eigen::Vector3d& first,
                        const Eigen::Vector3d& second,
                        const Eigen::Vector3d& previousNormal)
{
  requireRegular(first, second);
  FrenetFrame frame;
  // On the directions: the frame does not depend on the derivatives'
  // scale, and their cross product cannot overflow.
  frame.tangent = direction(first);
  const Eigen::Vector3d secondDirection = direction(second);
  const Eigen::Vector3d cross = frame.tangent.cross(secondDirection);
  if (!isStraight(frame.tangent, secondDirection, cross)) {
    frame.binormal = direction(cross);
    frame.normal = frame.binormal.cross(frame.tangent);
    return frame;
  }
  const Eigen::Vector3d& t = frame.tangent;
  Eigen::Vector3d n = previousNormal - previousNormal.dot(t) * t;
  if (!(n.norm() > 1e-6 * previousNormal.norm()) || !n.allFinite()) {
    Eigen::Index axis = 0;
    t.cwiseAbs().minCoeff(&axis);
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    n = e - e.dot(t) * t;
  }
  frame.normal = direction(n);
  frame.binormal = frame.tangent.cross(frame.normal);
  return frame;
}

double tortuosity(double length_m, double chord_m)
{
  if (!std::isfinite(length_m) || !std::isfinite(chord_m) || chord_m < 0.0) {
    throw std::invalid_argument("tortuosity: length and chord must be finite, chord >= 0");
  }
  // Rounding in an integrated length may put a straight path a hair below its chord.
  if (length_m < chord_m * (1.0 - 1e-12)) {
    throw std::invalid_argument("tortuosity: length " + std::to_string(length_m) +
                                " m is shorter than the chord " + std::to_string(chord_m) + " m");
  }
  if (chord_m == 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  return std::max(0.0, length_m / chord_m - 1.0);
}

double tortuosity(const PathInterpolant& path)
{
  const double chord = (path.position(path.length_m()) - path.position(0.0)).norm();
  return tortuosity(path.length_m(), chord);
}

} // namespace mrnav
