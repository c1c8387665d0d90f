// Drag laws, Reynolds number and wall factor against hand values.
//
// Blood ρ = 1060 kg/m³, μ = 3.5e-3 Pa·s, sphere r = 0.3 mm, A = π r² =
// 2.82743e-7 m². The slip speed for a given Re is w = Re μ/(ρ 2r), e.g.
// Re = 18 → w = 18·3.5e-3/(1060·6e-4) = 0.0990566 m/s.
//
// Schiller–Naumann C_d = 24/Re (1 + 0.15 Re^0.687):
//   Re = 0.1:  0.1^0.687 = 0.205558 → 240 · 1.0308337 = 247.401
//   Re = 18:   18^0.687 = 7.28400  → 1.333333 · 2.092600 = 2.79014
//   Re = 55:   55^0.687 = 15.6898  → 0.436364 · 3.353468 = 1.46336
//   Re = 500:  500^0.687 = 71.4838 → 0.048 · 11.72257 = 0.562665
// F = ½ ρ C_d A w²:
//   Re = 18:   ½·1060·2.79014·2.82743e-7·0.0990566² = 4.10262e-6 N
//   Re = 500:  w = 2.75157 m/s → 6.38381e-4 N
// Stokes F = 6πμ r w: Re = 18 → 6π·3.5e-3·3e-4·0.0990566 = 1.96053e-6 N.

#include "Drag.h"
#include "PhysicalConstants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace mrnav;

namespace {

DragModel physicalBlood(DragLaw law)
{
  DragModel model;
  model.law = law;
  model.wallEffect = false;
  model.sphereRadius_m = 0.3e-3;
  model.bloodDensity_kg_per_m3 = 1060.0;
  model.bloodViscosity_Pa_s = 3.5e-3;
  return model;
}

double slipForReynolds(const DragModel& model, double reynolds)
{
  return reynolds * model.bloodViscosity_Pa_s /
         (model.bloodDensity_kg_per_m3 * 2.0 * model.sphereRadius_m);
}

void expectRelativeNear(double actual, double expected, double relative)
{
  EXPECT_NEAR(actual, expected, relative * std::abs(expected)) << "expected " << expected;
}

// The drag coefficients as the literature writes them, independent of
// Drag.cpp: the paper's constant 0.47, Stokes 24/Re, Schiller–Naumann
// 24/Re (1 + 0.15 Re^0.687) up to Re = 1000 and Newton's 0.44 above.
double referenceCoefficient(DragLaw law, double re)
{
  switch (law) {
    case DragLaw::Paper:
      return 0.47;
    case DragLaw::Stokes:
      return 24.0 / re;
    case DragLaw::SchillerNaumann:
      return re > 1000.0 ? 0.44 : 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
  }
  return std::nan("");
}

} // namespace

TEST(Drag, ReynoldsNumberIsDensitySpeedDiameterOverViscosity)
{
  // 1060 · 0.1 · 6e-4 / 3.5e-3 = 18.1714
  expectRelativeNear(reynoldsNumber(0.1, 0.3e-3, 1060.0, 3.5e-3), 18.171429, 1e-6);
  EXPECT_EQ(reynoldsNumber(0.0, 0.3e-3, 1060.0, 3.5e-3), 0.0);
  EXPECT_THROW(reynoldsNumber(-0.1, 0.3e-3, 1060.0, 3.5e-3), std::invalid_argument);
}

TEST(Drag, SchillerNaumannCoefficientMatchesHandValues)
{
  expectRelativeNear(schillerNaumannDragCoefficient(0.1), 247.401, 1e-5);
  expectRelativeNear(schillerNaumannDragCoefficient(18.0), 2.79014, 1e-5);
  expectRelativeNear(schillerNaumannDragCoefficient(55.0), 1.46336, 1e-5);
  expectRelativeNear(schillerNaumannDragCoefficient(500.0), 0.562665, 1e-5);
  // Newton regime above Re = 1000; the law at 1000 gives 0.438, so the switch is
  // nearly continuous.
  EXPECT_DOUBLE_EQ(schillerNaumannDragCoefficient(2000.0), 0.44);
  EXPECT_NEAR(schillerNaumannDragCoefficient(999.999), 0.44, 0.003);
}

TEST(Drag, CoefficientPerLaw)
{
  for (double re : { 0.1, 18.0, 55.0, 500.0 }) {
    EXPECT_DOUBLE_EQ(dragCoefficient(DragLaw::Paper, re), 0.47);
    EXPECT_DOUBLE_EQ(dragCoefficient(DragLaw::Stokes, re), 24.0 / re);
  }
  // Schiller–Naumann through the law switch: the hand values above.
  expectRelativeNear(dragCoefficient(DragLaw::SchillerNaumann, 0.1), 247.401, 1e-5);
  expectRelativeNear(dragCoefficient(DragLaw::SchillerNaumann, 18.0), 2.79014, 1e-5);
  expectRelativeNear(dragCoefficient(DragLaw::SchillerNaumann, 55.0), 1.46336, 1e-5);
  expectRelativeNear(dragCoefficient(DragLaw::SchillerNaumann, 500.0), 0.562665, 1e-5);
  EXPECT_DOUBLE_EQ(dragCoefficient(DragLaw::SchillerNaumann, 2000.0), 0.44);
  EXPECT_THROW(dragCoefficient(DragLaw::Stokes, 0.0), std::invalid_argument);
  EXPECT_THROW(dragCoefficient(DragLaw::Stokes, std::nan("")), std::invalid_argument);
}

TEST(Drag, ForceMagnitudesMatchHandValues)
{
  const DragModel sn = physicalBlood(DragLaw::SchillerNaumann);
  expectRelativeNear(dragForceMagnitude_N(sn, slipForReynolds(sn, 18.0)), 4.10262e-6, 1e-5);
  expectRelativeNear(dragForceMagnitude_N(sn, slipForReynolds(sn, 500.0)), 6.38381e-4, 1e-5);
  const DragModel stokes = physicalBlood(DragLaw::Stokes);
  expectRelativeNear(dragForceMagnitude_N(stokes, slipForReynolds(stokes, 18.0)), 1.96053e-6, 1e-5);
  // Paper, ρ = 1060, Re = 18: ½·1060·0.47·2.82743e-7·0.0990566² = 6.91087e-7 N.
  const DragModel paper = physicalBlood(DragLaw::Paper);
  expectRelativeNear(dragForceMagnitude_N(paper, slipForReynolds(paper, 18.0)), 6.91087e-7, 1e-5);
}

TEST(Drag, EveryLawAgreesWithHalfRhoCdAwSquared)
{
  for (DragLaw law : { DragLaw::Paper, DragLaw::Stokes, DragLaw::SchillerNaumann }) {
    const DragModel model = physicalBlood(law);
    for (double re : { 0.1, 18.0, 55.0, 500.0 }) {
      const double w = slipForReynolds(model, re);
      const double expected =
        0.5 * 1060.0 * referenceCoefficient(law, re) * 3.141592653589793 * 0.3e-3 * 0.3e-3 * w * w;
      expectRelativeNear(dragForceMagnitude_N(model, w), expected, 1e-12);
    }
  }
}

TEST(Drag, ForceOpposesRelativeVelocityAndVanishesAtZeroSlip)
{
  for (DragLaw law : { DragLaw::Paper, DragLaw::Stokes, DragLaw::SchillerNaumann }) {
    DragModel model = physicalBlood(law);
    model.wallEffect = true;
    const Eigen::Vector3d w(0.03, -0.04, 0.0); // |w| = 0.05 m/s
    const Eigen::Vector3d f = dragForce_N(model, w, 2e-3);
    EXPECT_NEAR(f.normalized().dot(w.normalized()), -1.0, 1e-14);
    EXPECT_NEAR(f.norm(), dragForceMagnitude_N(model, 0.05, 2e-3), 1e-18);

    const Eigen::Vector3d zero = dragForce_N(model, Eigen::Vector3d::Zero(), 2e-3);
    EXPECT_TRUE(zero.allFinite());
    EXPECT_EQ(zero.norm(), 0.0);
    EXPECT_TRUE(forceToHoldRelativeVelocity_N(model, w, 2e-3).isApprox(-f, 1e-15));
  }
}

TEST(Drag, SchillerNaumannTendsToStokesAtLowReynolds)
{
  const DragModel sn = physicalBlood(DragLaw::SchillerNaumann);
  const DragModel stokes = physicalBlood(DragLaw::Stokes);
  double previous = INFINITY;
  for (double re : { 1.0, 1e-2, 1e-4, 1e-6, 1e-8 }) {
    const double w = slipForReynolds(sn, re);
    const double difference = dragForceMagnitude_N(sn, w) / dragForceMagnitude_N(stokes, w) - 1.0;
    // The excess is exactly the 0.15 Re^0.687 correction, which → 0.
    EXPECT_NEAR(difference, 0.15 * std::pow(re, 0.687), 1e-12);
    EXPECT_LT(difference, previous);
    previous = difference;
  }
  EXPECT_LT(previous, 1e-6);
  // And the per-unit-slip coefficient is continuous into w = 0.
  EXPECT_DOUBLE_EQ(dragPerUnitSlip_N_s_per_m(sn, 0.0), 6.0 * constants::pi * 3.5e-3 * 0.3e-3);
}

TEST(Drag, HabermanSayreTable)
{
  EXPECT_DOUBLE_EQ(habermanSayreWallFactor(0.0), 1.0);
  EXPECT_NEAR(habermanSayreWallFactor(0.1), 1.26, 0.005);
  EXPECT_NEAR(habermanSayreWallFactor(0.2), 1.68, 0.005);
  EXPECT_NEAR(habermanSayreWallFactor(0.3), 2.37, 0.005);
  EXPECT_NEAR(habermanSayreWallFactor(0.5), 5.87, 0.005);
  EXPECT_THROW(habermanSayreWallFactor(1.0), std::invalid_argument);
  EXPECT_THROW(habermanSayreWallFactor(-0.1), std::invalid_argument);
  EXPECT_THROW(habermanSayreWallFactor(std::nan("")), std::invalid_argument);
}

TEST(Drag, WallFactorWeakensWithReynoldsAsDocumented)
{
  // Creeping flow: the Haberman–Sayre value itself.
  EXPECT_DOUBLE_EQ(wallFactorAtReynolds(0.3, 0.0), habermanSayreWallFactor(0.3));
  // Re = 18: Di Felice exponent (3.3 + 1.53)/(1 + 1.8) = 1.725, ratio 0.522727;
  // 1.263302^0.522727 = 1.129954.
  EXPECT_NEAR(wallFactorAtReynolds(0.1, 18.0), 1.129954, 1e-6);
  double previous = INFINITY;
  for (double re : { 0.0, 1.0, 10.0, 50.0, 500.0 }) {
    const double k = wallFactorAtReynolds(0.3, re);
    EXPECT_LT(k, previous);
    EXPECT_GT(k, 1.0);
    previous = k;
  }
}

TEST(Drag, WallEffectMultipliesDrag)
{
  DragModel stokes = physicalBlood(DragLaw::Stokes);
  const double free = dragForceMagnitude_N(stokes, 0.01);
  stokes.wallEffect = true;
  // λ = 0.3 mm / 3 mm = 0.1: the creeping-flow factor exactly, for Stokes.
  EXPECT_NEAR(dragForceMagnitude_N(stokes, 0.01, 3e-3) / free, habermanSayreWallFactor(0.1), 1e-12);
  EXPECT_DOUBLE_EQ(dragForceMagnitude_N(stokes, 0.01, kNoWall), free);

  DragModel sn = physicalBlood(DragLaw::SchillerNaumann);
  const double w = slipForReynolds(sn, 18.0);
  const double snFree = dragForceMagnitude_N(sn, w);
  sn.wallEffect = true;
  EXPECT_NEAR(dragForceMagnitude_N(sn, w, 3e-3) / snFree, 1.129954, 1e-6);
  EXPECT_THROW(dragForceMagnitude_N(sn, w, 0.2e-3), std::invalid_argument); // sphere too big
  EXPECT_THROW(dragForceMagnitude_N(sn, w, -1.0), std::invalid_argument);
}

TEST(Drag, SlipForForceInvertsTheLaw)
{
  for (DragLaw law : { DragLaw::Paper, DragLaw::Stokes, DragLaw::SchillerNaumann }) {
    DragModel model = physicalBlood(law);
    model.wallEffect = true;
    for (double w : { 1e-4, 0.01, 0.1, 3.0 }) {
      const double force = dragForceMagnitude_N(model, w, 1.5e-3);
      EXPECT_NEAR(slipSpeedForDragForce_m_per_s(model, force, 1.5e-3), w, 1e-9 * w);
    }
    EXPECT_EQ(slipSpeedForDragForce_m_per_s(model, 0.0), 0.0);
    EXPECT_THROW(slipSpeedForDragForce_m_per_s(model, -1e-6), std::invalid_argument);
  }
}

TEST(Drag, StiffnessIsTheSlopeOfTheLaw)
{
  // Stokes: exactly 6πμr. Quadratic Cd: d(½ρCdA w²)/dw = ρ Cd A w.
  const DragModel stokes = physicalBlood(DragLaw::Stokes);
  EXPECT_NEAR(dragStiffness_N_s_per_m(stokes, 0.05), 6.0 * constants::pi * 3.5e-3 * 0.3e-3, 1e-12);
  const DragModel paper = physicalBlood(DragLaw::Paper);
  EXPECT_NEAR(dragStiffness_N_s_per_m(paper, 0.05),
              1060.0 * 0.47 * constants::pi * 9e-8 * 0.05,
              1e-6 * 1060.0 * 0.47 * constants::pi * 9e-8 * 0.05);
}

TEST(Drag, ModelValidation)
{
  DragModel model;
  EXPECT_NO_THROW(model.validate());
  model.bloodViscosity_Pa_s = 0.0;
  EXPECT_THROW(model.validate(), std::invalid_argument);
  model = DragModel();
  model.sphereRadius_m = -1e-3;
  EXPECT_THROW(model.validate(), std::invalid_argument);
}

TEST(HabermanSayreLag, TableValuesAndTheLimits)
{
  // PHYSICS.md: 0.99, 0.94, 0.85 at λ = 0.1, 0.3, 0.5 (the full expression;
  // its leading term 1 − ⅔λ² gives 0.833 at 0.5).
  EXPECT_NEAR(habermanSayreLag(0.1), 0.99, 0.005);
  EXPECT_NEAR(habermanSayreLag(0.3), 0.94, 0.005);
  EXPECT_NEAR(habermanSayreLag(0.5), 0.85, 0.005);
  EXPECT_NEAR(habermanSayreLag(0.5),
              (1.0 - 0.5 * 0.5 * 2.0 / 3.0 - 0.20217 * 0.03125) / (1.0 - 0.75857 * 0.03125),
              1e-15);
  EXPECT_DOUBLE_EQ(habermanSayreLag(0.0), 1.0);
  EXPECT_THROW(habermanSayreLag(1.0), std::invalid_argument);
  EXPECT_THROW(habermanSayreLag(-0.1), std::invalid_argument);
  DragModel model;
  model.sphereRadius_m = 0.3e-3;
  EXPECT_NEAR(flowLagFactor(model, 1e-3), habermanSayreLag(0.3), 1e-15);
  EXPECT_DOUBLE_EQ(flowLagFactor(model, kNoWall), 1.0);
  model.wallEffect = false;
  EXPECT_DOUBLE_EQ(flowLagFactor(model, 1e-3), 1.0);
}
