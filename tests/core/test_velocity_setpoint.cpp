// Speed setpoint V(s) in both forms against hand values. Defaults: V0 = 10 mm/s,
// K0 = 100 1/m (0.1 1/mm), R0 = 1 mm, v_R = 1 mm/s; sphere R_s = 0.3 mm.

#include "VelocitySetpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace mrnav;

namespace {

constexpr double kSphere_m = 0.3e-3;

SetpointParameters form(SetpointForm f)
{
  SetpointParameters p;
  p.form = f;
  return p;
}

double speed(const SetpointParameters& p, double curvature_per_m, double corridor_m)
{
  return speedSetpoint(p, curvature_per_m, corridor_m, kSphere_m).speed_m_per_s;
}

} // namespace

TEST(VelocitySetpoint, DefaultsAreDocumented)
{
  const SetpointParameters p;
  EXPECT_EQ(p.baseSpeed_m_per_s, 10e-3);
  EXPECT_EQ(p.curvatureScale_per_m, 100.0);
  EXPECT_EQ(p.clearanceScale_m, 1e-3);
  EXPECT_EQ(p.additiveRadiusSpeed_m_per_s, 1e-3);
}

TEST(VelocitySetpoint, CurvatureHalvesSpeedAtK0)
{
  const SetpointParameters p = form(SetpointForm::ProductCapped);
  EXPECT_DOUBLE_EQ(curvatureSlowdown(p, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(curvatureSlowdown(p, 100.0), 0.5); // 0.1 1/mm: radius of curvature 10 mm
  EXPECT_DOUBLE_EQ(curvatureSlowdown(p, 300.0), 0.25);
}

TEST(VelocitySetpoint, ProductFormHandValues)
{
  const SetpointParameters p = form(SetpointForm::ProductCapped);
  // Corridor (room for the centre) 2 mm ≥ R0: capped at 1 → V0.
  EXPECT_NEAR(speed(p, 0.0, 2e-3), 10e-3, 1e-15);
  EXPECT_NEAR(speed(p, 100.0, 2e-3), 5e-3, 1e-15);
  EXPECT_NEAR(speed(p, 300.0, 2e-3), 2.5e-3, 1e-15);
  // Corridor 0.5 mm: factor R_c/R0 = 0.5, whatever the sphere's radius.
  EXPECT_NEAR(speed(p, 0.0, 0.5e-3), 5e-3, 1e-15);
  EXPECT_NEAR(speed(p, 100.0, 0.5e-3), 2.5e-3, 1e-15);
  EXPECT_NEAR(speedSetpoint(p, 0.0, 0.5e-3, 1e-3).speed_m_per_s, 5e-3, 1e-15);
  EXPECT_FALSE(speedSetpoint(p, 0.0, 2e-3, kSphere_m).clampedAtZero);
}

TEST(VelocitySetpoint, SlowsButMovesWhileTheCorridorHasRoom)
{
  // A 0.6 mm vessel radius, sphere 0.3 mm, no margin: R_c = 0.3 mm of room.
  // The form that took r_s off again stopped here ((0.3 − 0.3)/R0 = 0).
  const SetpointParameters p = form(SetpointForm::ProductCapped);
  const double vessel = 0.6e-3, margin = 0.0;
  const SpeedSetpoint roomy = speedSetpoint(p, 0.0, vessel - kSphere_m - margin, kSphere_m);
  EXPECT_NEAR(roomy.speed_m_per_s, 3e-3, 1e-15);
  EXPECT_FALSE(roomy.clampedAtZero);
  // R − r − margin just above zero (10 µm): a crawl, not a stop.
  const SpeedSetpoint tight = speedSetpoint(p, 0.0, 10e-6, kSphere_m);
  EXPECT_GT(tight.speed_m_per_s, 0.0);
  EXPECT_NEAR(tight.speed_m_per_s, 10e-3 * 1e-2, 1e-15);
  EXPECT_FALSE(tight.clampedAtZero);
}

TEST(VelocitySetpoint, PaperAdditiveFormAsPrinted)
{
  const SetpointParameters p = form(SetpointForm::PaperAdditive);
  // 10 mm/s + (0.3 − 2)/1 · 1 mm/s = 8.3 mm/s.
  EXPECT_NEAR(speed(p, 0.0, 2e-3), 8.3e-3, 1e-15);
  // 5 mm/s − 1.7 mm/s = 3.3 mm/s.
  EXPECT_NEAR(speed(p, 100.0, 2e-3), 3.3e-3, 1e-15);
  // Corridor equal to the sphere: the radius term vanishes.
  EXPECT_NEAR(speed(p, 0.0, kSphere_m), 10e-3, 1e-15);
  // Wide corridor in a bend: 5 − 11.7 = −6.7 mm/s → 0, flagged.
  const SpeedSetpoint negative = speedSetpoint(p, 100.0, 12e-3, kSphere_m);
  EXPECT_EQ(negative.speed_m_per_s, 0.0);
  EXPECT_TRUE(negative.clampedAtZero);
}

TEST(VelocitySetpoint, SweepGivesClinicalSpeedsAndTheDocumentedTrends)
{
  // Curvature 0–0.5 1/mm, corridor 0.4–3 mm: speeds stay within 0–V0 (mm/s
  // scale), fall with curvature in both forms; the product form rises with
  // clearance, the printed additive form falls with it (the sign slip).
  const SetpointParameters product = form(SetpointForm::ProductCapped);
  const SetpointParameters additive = form(SetpointForm::PaperAdditive);
  for (double corridor = 0.4e-3; corridor <= 3e-3; corridor += 0.2e-3) {
    double previousProduct = INFINITY;
    double previousAdditive = INFINITY;
    for (double k = 0.0; k <= 500.0; k += 50.0) {
      const double vp = speed(product, k, corridor);
      const double va = speed(additive, k, corridor);
      EXPECT_GE(vp, 0.0);
      EXPECT_LE(vp, 10e-3);
      EXPECT_LE(va, 10e-3);
      EXPECT_LT(vp, previousProduct);
      EXPECT_LE(va, previousAdditive);
      previousProduct = vp;
      previousAdditive = va;
      EXPECT_GE(speed(product, k, corridor + 0.1e-3), vp);
      EXPECT_LE(speed(additive, k, corridor + 0.1e-3), va);
    }
  }
  // A straight, roomy vessel runs at V0 = 10 mm/s; a tight bend (K = 0.5 1/mm) at 1.67 mm/s.
  EXPECT_NEAR(speed(product, 500.0, 3e-3), 10e-3 / 6.0, 1e-15);
}

TEST(VelocitySetpoint, VectorFollowsTheTangent)
{
  const Eigen::Vector3d v = velocitySetpoint_m_per_s(5e-3, Eigen::Vector3d(0.0, 3.0, 4.0));
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d(0.0, 3e-3, 4e-3), 1e-15));
  EXPECT_THROW(velocitySetpoint_m_per_s(5e-3, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(VelocitySetpoint, RejectsBadInputs)
{
  SetpointParameters p;
  EXPECT_THROW(speedSetpoint(p, -1.0, 2e-3, kSphere_m), std::invalid_argument);
  EXPECT_THROW(speedSetpoint(p, std::nan(""), 2e-3, kSphere_m), std::invalid_argument);
  EXPECT_THROW(speedSetpoint(p, 0.0, 0.0, kSphere_m), std::invalid_argument);
  EXPECT_THROW(speedSetpoint(p, 0.0, 2e-3, -kSphere_m), std::invalid_argument);
  p.curvatureScale_per_m = 0.0;
  EXPECT_THROW(speedSetpoint(p, 0.0, 2e-3, kSphere_m), std::invalid_argument);
  p = SetpointParameters();
  p.clearanceScale_m = -1e-3;
  EXPECT_THROW(speedSetpoint(p, 0.0, 2e-3, kSphere_m), std::invalid_argument);
}
