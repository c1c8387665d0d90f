#include "VelocitySetpoint.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

void require(bool condition, const char* name, const char* what, double value)
{
  if (!condition) {
    throw std::invalid_argument(std::string(name) + " must be " + what + ", got " +
                                std::to_string(value));
  }
}

} // namespace

double curvatureSlowdown(const SetpointParameters& parameters, double curvature_per_m)
{
  require(std::isfinite(curvature_per_m) && curvature_per_m >= 0.0,
          "curvature_per_m",
          "non-negative and finite",
          curvature_per_m);
  const double k0 = parameters.curvatureScale_per_m;
  require(std::isfinite(k0) && k0 > 0.0, "curvatureScale_per_m", "positive and finite", k0);
  return 1.0 / (1.0 + curvature_per_m / k0);
}

SpeedSetpoint speedSetpoint(const SetpointParameters& parameters,
                            double curvature_per_m,
                            double corridorRadius_m,
                            double sphereRadius_m)
{
  require(std::isfinite(corridorRadius_m) && corridorRadius_m > 0.0,
          "corridorRadius_m",
          "positive and finite",
          corridorRadius_m);
  require(std::isfinite(sphereRadius_m) && sphereRadius_m > 0.0,
          "sphereRadius_m",
          "positive and finite",
          sphereRadius_m);
  const double v0 = parameters.baseSpeed_m_per_s;
  require(std::isfinite(v0) && v0 >= 0.0, "baseSpeed_m_per_s", "non-negative and finite", v0);
  const double r0 = parameters.clearanceScale_m;
  require(std::isfinite(r0) && r0 > 0.0, "clearanceScale_m", "positive and finite", r0);

  const double curved = v0 * curvatureSlowdown(parameters, curvature_per_m);
  double speed = 0.0;
  switch (parameters.form) {
    case SetpointForm::PaperAdditive: {
      const double vr = parameters.additiveRadiusSpeed_m_per_s;
      require(std::isfinite(vr) && vr >= 0.0,
              "additiveRadiusSpeed_m_per_s",
              "non-negative and finite",
              vr);
      speed = curved + (sphereRadius_m - corridorRadius_m) / r0 * vr;
      break;
    }
    case SetpointForm::ProductCapped:
      // The corridor radius is already the room for the sphere's centre
      // (R − r_s − margin): subtracting r_s again would stop a sphere that
      // still has room.
      speed = curved * std::min(1.0, corridorRadius_m / r0);
      break;
  }

  SpeedSetpoint result;
  result.clampedAtZero = speed < 0.0;
  result.speed_m_per_s = std::max(0.0, speed);
  return result;
}

Eigen::Vector3d velocitySetpoint_m_per_s(double speed_m_per_s, const Eigen::Vector3d& tangent)
{
  const double length = tangent.norm();
  require(
    std::isfinite(length) && length > 0.0, "tangent", "a non-zero finite vector, |t| =", length);
  return speed_m_per_s / length * tangent;
}

} // namespace mrnav
