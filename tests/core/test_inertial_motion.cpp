// The inertial Kalman filter's motion model (InertialMotion.h): the
// transition against the closed form of the relaxation and against its own
// composition, the process noise against the composition of shorter
// intervals, and the limit of a vanishing relaxation time, which must be the
// drag-dominated model.
#include "InertialMotion.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace mrnav;

namespace {

double relativeDifference(const InertialMatrix& a, const InertialMatrix& b)
{
  return (a - b).norm() / std::max(a.norm(), b.norm());
}

VelocityRelaxation anisotropic()
{
  VelocityRelaxation r;
  r.across_s = 2.0; // a steel sphere's m/k
  r.along_s = 1.3;  // the tangent stiffer along the slip
  r.slipDirection = Eigen::Vector3d(1.0, 2.0, -0.5);
  return r;
}

} // namespace

TEST(InertialMotion, TheTransitionIsTheRelaxationsClosedForm)
{
  const VelocityRelaxation r = anisotropic();
  const double h = 0.1;
  const Eigen::Vector3d w = r.slipDirection.normalized();
  const Eigen::Vector3d across = Eigen::Vector3d(2.0, -1.0, 0.0).normalized(); // ⊥ w
  // Along ŵ the velocity decays with τ∥, across it with τ⊥.
  EXPECT_NEAR((r.decay(h) * w - std::exp(-h / 1.3) * w).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.decay(h) * across - std::exp(-h / 2.0) * across).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.decayIntegral(h) * w - 1.3 * (1.0 - std::exp(-h / 1.3)) * w).norm(), 0.0, 1e-15);

  // A velocity 3 mm/s away from its target (s + b = 1 mm/s) for 0.1 s: the
  // position moves by the target's h plus τ (1 − e^(−h/τ)) of the excess.
  Eigen::Matrix<double, 9, 1> x;
  x << Eigen::Vector3d::Zero(), 4e-3 * across, 1e-3 * across;
  const InertialMatrix f = inertialTransition(r, Eigen::Matrix3d::Zero(), h);
  const Eigen::Matrix<double, 9, 1> next = f * x;
  const double tau = 2.0, excess = 3e-3;
  EXPECT_NEAR(
    next.head<3>().dot(across), 1e-3 * h + excess * tau * (1.0 - std::exp(-h / tau)), 1e-15);
  EXPECT_NEAR(next.segment<3>(3).dot(across), 1e-3 + excess * std::exp(-h / tau), 1e-15);
  EXPECT_NEAR(next.tail<3>().dot(across), 1e-3, 1e-18);

  // Over 2h it is twice over h (the flow's velocity gradient zero).
  const InertialMatrix twice = inertialTransition(r, Eigen::Matrix3d::Zero(), 2 * h);
  EXPECT_LT(relativeDifference(twice, f * f), 1e-14);
}

TEST(InertialMotion, TheProcessNoiseComposesOverShorterIntervals)
{
  // Q(2h) = F(h) Q(h) F(h)ᵀ + Q(h), and ten tenths make one whole: the
  // noise of a longer interval is that of its parts (the filter's tuning
  // does not move with T_p).
  const VelocityRelaxation r = anisotropic();
  InertialNoiseDensities q;
  q.position = 1e-9 * Eigen::Matrix3d::Identity();
  q.acceleration = 9e-9 * Eigen::Matrix3d::Identity();
  q.biasDrive = 2e-8 * Eigen::Matrix3d::Identity();
  q.biasDrive(0, 1) = q.biasDrive(1, 0) = 5e-9;
  for (double h : { 0.01, 0.1, 1.0 }) {
    const InertialMatrix f = inertialTransition(r, Eigen::Matrix3d::Zero(), h);
    const InertialMatrix once = inertialProcessNoise(r, q, h);
    EXPECT_LT(
      relativeDifference(inertialProcessNoise(r, q, 2 * h), f * once * f.transpose() + once), 1e-8)
      << h;
    const InertialMatrix tenthF = inertialTransition(r, Eigen::Matrix3d::Zero(), h / 10);
    const InertialMatrix tenthQ = inertialProcessNoise(r, q, h / 10);
    InertialMatrix steps = InertialMatrix::Zero();
    for (int i = 0; i < 10; ++i)
      steps = tenthF * steps * tenthF.transpose() + tenthQ;
    EXPECT_LT(relativeDifference(steps, once), 1e-8) << h;
    // Symmetric and positive semi-definite.
    EXPECT_LT((once - once.transpose()).norm(), 1e-30);
    Eigen::SelfAdjointEigenSolver<InertialMatrix> eigen(once);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-20 * eigen.eigenvalues().maxCoeff()) << h;
  }
}

TEST(InertialMotion, AVanishingRelaxationTimeIsTheDragDominatedModel)
{
  // τ → 0: the velocity is the target s + b at once, the position moves by
  // h (s + b): F = [I, 0, hI; 0, 0, I; 0, 0, I] and, with only the bias
  // drive, Q's position and bias blocks are the drag model's q [h³/3, h²/2;
  // h²/2, h] (Tracker.h).
  VelocityRelaxation r;
  r.across_s = 1e-9;
  const double h = 0.1, drive = 4e-8;
  const InertialMatrix f = inertialTransition(r, Eigen::Matrix3d::Zero(), h);
  EXPECT_LT((f.block<3, 3>(0, 3)).norm(), 1e-8);
  EXPECT_NEAR(f(0, 6), h, 1e-8);
  EXPECT_LT((f.block<3, 3>(3, 3)).norm(), 1e-12);
  EXPECT_NEAR(f(3, 6), 1.0, 1e-12);
  InertialNoiseDensities q;
  q.biasDrive = drive * Eigen::Matrix3d::Identity();
  const InertialMatrix noise = inertialProcessNoise(r, q, h);
  EXPECT_NEAR(noise(0, 0), drive * h * h * h / 3.0, 1e-6 * drive * h * h * h);
  EXPECT_NEAR(noise(0, 6), drive * h * h / 2.0, 1e-6 * drive * h * h);
  EXPECT_NEAR(noise(6, 6), drive * h, 1e-9 * drive * h);
}
