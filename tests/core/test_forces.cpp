// Magnetic force, gravity and buoyancy, and the force balances of PHYSICS.md.
//
// Default sphere: V = 4/3 π (3e-4)³ = 1.130973e-10 m³, m = M V =
// 1.9496e6 · 1.130973e-10 = 2.204946e-4 A·m², mass 8120 V = 9.183504e-7 kg.

#include "Drag.h"
#include "Forces.h"
#include "ModelParameters.h"

#include <gtest/gtest.h>

using namespace mrnav;

TEST(Forces, SphereVolumeMomentAndMass)
{
  const SphereParameters sphere;
  EXPECT_NEAR(sphere.volume_m3(), 1.130973e-10, 1e-16);
  EXPECT_NEAR(sphere.moment_A_m2(), 2.204946e-4, 1e-10);
  EXPECT_NEAR(sphere.mass_kg(), 9.183504e-7, 1e-13);
}

TEST(Forces, MagneticForceIsMomentTimesGradient)
{
  const SphereParameters sphere;
  // 0.22 µN per mT/m (PHYSICS.md).
  const Eigen::Vector3d f = magneticForce_N(sphere, Eigen::Vector3d(1e-3, 0.0, 0.0));
  EXPECT_NEAR(f.x(), 0.2204946e-6, 1e-12);
  EXPECT_EQ(f.y(), 0.0);
  const Eigen::Vector3d g(3e-3, -2e-3, 1e-3);
  EXPECT_TRUE(gradientForForce_T_per_m(sphere, magneticForce_N(sphere, g)).isApprox(g, 1e-15));
}

TEST(Forces, NetGravityIsWeightMinusBuoyancy)
{
  const SphereParameters sphere;
  const BloodParameters blood;
  const Eigen::Vector3d g(0.0, 9.80665, 0.0);
  // (8120 − 1060) · 1.130973e-10 · 9.80665 = 7.830288e-6 N along +Y.
  const Eigen::Vector3d f = netGravityForce_N(sphere, blood, g);
  EXPECT_NEAR(f.y(), 7.830288e-6, 1e-11);
  EXPECT_EQ(f.x(), 0.0);
  // A sphere as dense as blood floats: no net force.
  SphereParameters neutral;
  neutral.density_kg_per_m3 = blood.density_kg_per_m3;
  EXPECT_EQ(netGravityForce_N(neutral, blood, g).norm(), 0.0);
}

TEST(Forces, PresetDecidesWhetherGravityActs)
{
  EXPECT_EQ(netGravityForce_N(makeModelParameters(Preset::Paper)).norm(), 0.0);
  EXPECT_GT(netGravityForce_N(makeModelParameters(Preset::Physical)).y(), 7e-6);
}

TEST(Forces, GravityCancellingGradientIs35mTPerMetreForAnyRadius)
{
  const BloodParameters blood;
  const Eigen::Vector3d g(0.0, 9.80665, 0.0);
  // (8120 − 1060) · 9.80665 / 1.9496e6 = 0.0355124 T/m, opposite to g.
  for (double radius : { 0.1e-3, 0.3e-3, 1.0e-3 }) {
    SphereParameters sphere;
    sphere.radius_m = radius;
    const Eigen::Vector3d cancel = gravityCancellingGradient_T_per_m(sphere, blood, g);
    EXPECT_NEAR(cancel.y(), -0.0355124, 1e-7);
    EXPECT_EQ(cancel.x(), 0.0);
    // Force balance: the magnetic force of that gradient cancels weight − buoyancy.
    const Eigen::Vector3d net =
      magneticForce_N(sphere, cancel) + netGravityForce_N(sphere, blood, g);
    EXPECT_LT(net.norm(), 1e-12 * netGravityForce_N(sphere, blood, g).norm());
  }
}

TEST(Forces, HoldingSpeedInFlowNeedsDragOverMoment)
{
  // Sphere held at 5 mm/s along +x in blood flowing at 60 mm/s along +x:
  // w = −55 mm/s; the gradient must supply −F_drag, i.e. G = −F_drag/(M V).
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.drag.wallEffect = false;
  const DragModel drag = DragModel::fromParameters(p);
  const Eigen::Vector3d v(5e-3, 0.0, 0.0);
  const Eigen::Vector3d u(60e-3, 0.0, 0.0);
  const Eigen::Vector3d g =
    gradientForForce_T_per_m(p.sphere, forceToHoldRelativeVelocity_N(drag, v - u));
  const Eigen::Vector3d total = magneticForce_N(p.sphere, g) + dragForce_N(drag, v - u);
  EXPECT_LT(total.norm(), 1e-15);
  // Hand value: Re = 1060·0.055·6e-4/3.5e-3 = 9.99429, C_d = 24/Re (1 + 0.15
  // Re^0.687) = 4.15275, F = ½·1060·4.15275·2.82743e-7·0.055² = 1.88248e-6 N,
  // G = F/(M V) = 8.53752 mT/m braking (−x).
  EXPECT_NEAR(g.x(), -8.53752e-3, 1e-8);
  EXPECT_EQ(g.y(), 0.0);
}

TEST(Forces, PresetsDifferVisiblyAtTenCentimetresPerSecondSlip)
{
  // PHYSICS.md: at 0.1 m/s slip Schiller–Naumann needs ≈ 19 mT/m where C_d = 0.47
  // needs ≈ 3 mT/m. Hand values: physical (ρ 1060, Re = 18.1714, C_d = 2.77325)
  // F = 4.15582e-6 N → 18.848 mT/m; paper (ρ 1025) F = ½·1025·0.47·2.82743e-7·0.01
  // = 6.81054e-7 N → 3.0888 mT/m.
  for (Preset preset : { Preset::Physical, Preset::Paper }) {
    ModelParameters p = makeModelParameters(preset);
    p.drag.wallEffect = false;
    const DragModel drag = DragModel::fromParameters(p);
    const double gradient = dragForceMagnitude_N(drag, 0.1) / p.sphere.moment_A_m2();
    if (preset == Preset::Physical)
      EXPECT_NEAR(gradient, 18.848e-3, 0.002e-3);
    else
      EXPECT_NEAR(gradient, 3.0888e-3, 0.0002e-3);
  }
}
