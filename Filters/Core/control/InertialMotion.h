#pragma once

// The Kalman filter's motion model for an inertia-dominated sphere
// (Tracker.h). Where m/k is long against the sample period (a 3 mm steel
// sphere: m/k ≈ 2 s), the sphere does not reach the steady velocity of the
// force in force within an interval: its velocity relaxes towards it,
//   dv/dt = −A (v − s − b),   A = J / m,
// with s the steady velocity the commands in force hold (flow-carried part
// plus the slip their force keeps against the drag), b the bias of that
// steady velocity (what the force model gets wrong, a random walk), and
// J = k I + (k' − k) ŵŵᵀ the drag linearised about the slip (its secant k
// across the slip ŵ, its tangent k' along it). The state is (p, v, b); the
// velocity is a state of its own, which the drag-dominated model does not
// need (there v = s + b over the interval). Over an interval h with s held:
//   E = e^(−A h),  Φ = ∫₀ʰ e^(−A r) dr = A⁻¹ (I − E)
//   v⁺ = s + b + E (v − s − b)
//   p⁺ = p + h (s + b) + Φ (v − s − b)
// exactly, so F = [I + hG, Φ, hI − Φ; 0, E, I − E; 0, 0, I], G the input's
// velocity gradient (the flow turning with the path). As m/k → 0, E and Φ
// vanish and the model is the drag-dominated one.
//
// Process noise, continuous white noise in the same units as Tracker.h's
// (RMS over the reference period τ, density q = σ² τ): an acceleration q_a
// on v (forces the model lacks that change within an interval), the bias
// drive Q_b on b, and a white velocity error W on p (the flow's speed at the
// sphere). Integrated over the interval with the transition,
//   Q = ∫₀ʰ F(r) Q_c F(r)ᵀ dr
// by Simpson's rule on at least 16 intervals and at least 64 per shorter
// relaxation time, with F(r) in closed form: Q over 2h is the composition
// of two over h, and Q over h that of ten over h/10, to 1e-8 (tested).

#include <Eigen/Core>

namespace mrnav {

/// The drag's relaxation of the velocity: m/k across the slip, m/k' along it.
struct VelocityRelaxation
{
  double across_s = 0.0;                                   ///< m / k [s]
  double along_s = 0.0;                                    ///< m / k' [s]
  Eigen::Vector3d slipDirection = Eigen::Vector3d::Zero(); ///< ŵ; zero: isotropic (across_s)

  /// e^(−A h) and ∫₀ʰ e^(−A r) dr.
  Eigen::Matrix3d decay(double h_s) const;
  Eigen::Matrix3d decayIntegral(double h_s) const;
};

using InertialMatrix = Eigen::Matrix<double, 9, 9>;

/// F over h (the velocity gradient G on the position block).
InertialMatrix inertialTransition(const VelocityRelaxation& relaxation,
                                  const Eigen::Matrix3d& velocityGradient_per_s,
                                  double h_s);

/// F P Fᵀ for a transition F of inertialTransition's form (its blocks below
/// the diagonal zero): the product Eigen forms, bit for bit, without the
/// zero blocks' terms.
InertialMatrix propagateCovariance(const InertialMatrix& f, const InertialMatrix& covariance);

/// The continuous noise densities of (p, v, b): W [m²/s], q_a [m²/s³], Q_b [m²/s³].
struct InertialNoiseDensities
{
  Eigen::Matrix3d position = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d acceleration = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d biasDrive = Eigen::Matrix3d::Zero();
};

/// Q over h.
InertialMatrix inertialProcessNoise(const VelocityRelaxation& relaxation,
                                    const InertialNoiseDensities& densities,
                                    double h_s);

} // namespace mrnav
