#include "InertialMotion.h"

#include <algorithm>
#include <cmath>

namespace mrnav {

namespace {

/// ∫₀ʰ e^(−r/τ) dr = τ (1 − e^(−h/τ)) (τ > 0), without the cancellation of 1 − e for h ≪ τ.
double decayIntegralOf(double tau_s, double h_s)
{
  return -tau_s * std::expm1(-h_s / tau_s);
}

/// P∥ = ŵŵᵀ and P⊥ = I − P∥ (P∥ zero when the slip has no direction).
void projectors(const VelocityRelaxation& r, Eigen::Matrix3d& along, Eigen::Matrix3d& across)
{
  const double norm = r.slipDirection.norm();
  along.setZero();
  if (norm > 0.0 && r.along_s > 0.0) {
    const Eigen::Vector3d w = r.slipDirection / norm;
    along = w * w.transpose();
  }
  across = Eigen::Matrix3d::Identity() - along;
}

} // namespace

Eigen::Matrix3d VelocityRelaxation::decay(double h_s) const
{
  Eigen::Matrix3d along, across;
  projectors(*this, along, across);
  Eigen::Matrix3d e = std::exp(-h_s / across_s) * across;
  if (!along.isZero())
    e += std::exp(-h_s / along_s) * along;
  return e;
}

Eigen::Matrix3d VelocityRelaxation::decayIntegral(double h_s) const
{
  Eigen::Matrix3d along, across;
  projectors(*this, along, across);
  Eigen::Matrix3d phi = decayIntegralOf(across_s, h_s) * across;
  if (!along.isZero())
    phi += decayIntegralOf(along_s, h_s) * along;
  return phi;
}

InertialMatrix inertialTransition(const VelocityRelaxation& relaxation,
                                  const Eigen::Matrix3d& velocityGradient_per_s,
                                  double h_s)
{
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d e = relaxation.decay(h_s);
  const Eigen::Matrix3d phi = relaxation.decayIntegral(h_s);
  InertialMatrix f = InertialMatrix::Zero();
  f.block<3, 3>(0, 0) = identity + h_s * velocityGradient_per_s;
  f.block<3, 3>(0, 3) = phi;
  f.block<3, 3>(0, 6) = h_s * identity - phi;
  f.block<3, 3>(3, 3) = e;
  f.block<3, 3>(3, 6) = identity - e;
  f.block<3, 3>(6, 6) = identity;
  return f;
}

InertialMatrix inertialProcessNoise(const VelocityRelaxation& relaxation,
                                    const InertialNoiseDensities& densities,
                                    double h_s)
{
  InertialMatrix qc = InertialMatrix::Zero();
  qc.block<3, 3>(0, 0) = densities.position;
  qc.block<3, 3>(3, 3) = densities.acceleration;
  qc.block<3, 3>(6, 6) = densities.biasDrive;
  // Simpson's rule: the integrand is smooth (exponentials and polynomials
  // in r); 16 intervals, more where h is long against the shorter
  // relaxation time (a dropped sample's longer interval).
  double shortest = relaxation.across_s;
  if (relaxation.along_s > 0.0 && relaxation.slipDirection.norm() > 0.0)
    shortest = std::min(shortest, relaxation.along_s);
  const int intervals =
    2 * static_cast<int>(std::min(512.0, std::max(8.0, std::ceil(32.0 * h_s / shortest))));
  const double step = h_s / intervals;
  InertialMatrix q = InertialMatrix::Zero();
  for (int i = 0; i <= intervals; ++i) {
    const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const InertialMatrix f = inertialTransition(relaxation, Eigen::Matrix3d::Zero(), i * step);
    q += weight * (f * qc * f.transpose());
  }
  q *= step / 3.0;
  return 0.5 * (q + q.transpose());
}

} // namespace mrnav
