// The blood's convective acceleration in a bend (PHYSICS.md, "Terms still
// missing"): the blood turning with the vessel accelerates at u²κ towards the
// centre of curvature, and the pressure gradient that turns it pushes the
// sphere with ρ_b V (1 + C_a) u²κ n. Hand check: 0.4 m/s in a 15 mm bend is
// 10.7 m/s², the force of 5.8 mT/m on the permendur sphere.
#include "NavigationModel.h"
#include "NavigationSimulator.h"
#include "Plant.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mrnav;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A quarter circle of radius 15 mm in the x-y plane about (0, 15 mm, 0),
// lumen radius 3 mm, a node every degree.
PathInterpolant carotidBend()
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 90; ++i) {
    const double angle = kPi / 2.0 * i / 90.0;
    points.emplace_back(0.015 * std::sin(angle), 0.015 * (1.0 - std::cos(angle)), 0.0);
  }
  return PathInterpolant(points, std::vector<double>(points.size(), 3e-3));
}

// Steady Poiseuille flow with 0.4 m/s on the centre line of a 3 mm lumen.
NavigationOptions centrelineSpeed(double speed_m_per_s)
{
  NavigationOptions options;
  options.flow.waveform = FlowWaveform::constant(0.5 * speed_m_per_s * kPi * 3e-3 * 3e-3);
  return options;
}

} // namespace

TEST(ConvectiveAcceleration, TheBloodTurningInABendPushesTheSphereToItsCentre)
{
  const PathInterpolant path = carotidBend();
  const ModelParameters p = makeModelParameters(Preset::Physical);
  ASSERT_TRUE(p.convectiveAcceleration);
  const NavigationModel model(path, p, centrelineSpeed(0.4));
  Plant plant(model);
  // On the centre line at 45°.
  const Eigen::Vector3d at(0.015 * std::sin(kPi / 4), 0.015 * (1.0 - std::cos(kPi / 4)), 0.0);
  plant.reset(at, Eigen::Vector3d::Zero());
  plant.prepareFlow(0.0);
  const LocalFlow flow = plant.physicsFlow(0.0);
  EXPECT_NEAR(flow.bloodVelocity_m_per_s.norm(), 0.4, 1e-3);
  // u²/R = 0.16/0.015 = 10.67 m/s², towards (0, 15 mm, 0).
  const Eigen::Vector3d a = flow.bloodAcceleration_m_per_s2;
  const Eigen::Vector3d inward = (Eigen::Vector3d(0.0, 0.015, 0.0) - at).normalized();
  EXPECT_NEAR(a.norm(), 0.16 / 0.015, 0.01 * 0.16 / 0.015);
  EXPECT_GT(a.normalized().dot(inward), 0.9999);
  // As a gradient on the sphere: ρ_b |a| / M = 1060 × 10.67 / 1.9496e6.
  const double equivalent_T_per_m =
    p.blood.density_kg_per_m3 * a.norm() / p.sphere.effectiveMagnetisation_A_per_m();
  EXPECT_NEAR(equivalent_T_per_m, 5.8e-3, 0.1e-3);

  // A straight vessel has none; the paper preset neglects it.
  const PathInterpolant straight = mrnav_test::straightVessel(30e-3, 3e-3);
  const NavigationModel straightModel(straight, p, centrelineSpeed(0.4));
  Plant straightPlant(straightModel);
  straightPlant.reset(Eigen::Vector3d(0.015, 0.0, 0.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(straightPlant.physicsFlow(0.0).bloodAcceleration_m_per_s2.norm(), 0.0);
  const NavigationModel paperModel(path, makeModelParameters(Preset::Paper), centrelineSpeed(0.4));
  Plant paperPlant(paperModel);
  paperPlant.reset(at, Eigen::Vector3d::Zero());
  EXPECT_EQ(paperPlant.physicsFlow(0.0).bloodAcceleration_m_per_s2.norm(), 0.0);
}

TEST(ConvectiveAcceleration, TheControllerAnswersItWithTheBendsGradient)
{
  // Through the bend with 0.1 m/s on the centre line and no gravity: with
  // the term the feed-forward asks less towards the centre of the bend, by
  // ρ_b u² κ / M for the blood speed u at the sphere (0.36 mT/m here).
  const PathInterpolant path = carotidBend();
  ModelParameters on = makeModelParameters(Preset::Physical);
  on.gravity.enabled = false;
  ModelParameters off = on;
  off.convectiveAcceleration = false;
  const NavigationOptions options = centrelineSpeed(0.1);
  const NavigationResult a = simulateNavigation(path, on, options);
  const NavigationResult b = simulateNavigation(path, off, options);
  ASSERT_TRUE(a.summary.reachedTarget && b.summary.reachedTarget);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double difference = 0.0, expected = 0.0;
  int count = 0;
  for (std::size_t n = 0; n < a.samples.size(); ++n) {
    const NavigationSample& s = a.samples[n];
    const double angle = std::atan2(s.position_m.x(), 0.015 - s.position_m.y());
    if (angle < kPi / 8 || angle > 3 * kPi / 8)
      continue; // the middle of the bend
    const Eigen::Vector3d inward = (Eigen::Vector3d(0.0, 0.015, 0.0) - s.position_m).normalized();
    difference += (b.samples[n].gradient_T_per_m - s.gradient_T_per_m).dot(inward);
    expected += on.blood.density_kg_per_m3 * s.bloodSpeed_m_per_s * s.bloodSpeed_m_per_s / 0.015 /
                on.sphere.effectiveMagnetisation_A_per_m();
    ++count;
  }
  ASSERT_GT(count, 3);
  EXPECT_NEAR(difference / count, expected / count, 0.1 * expected / count);
  EXPECT_LT(a.summary.maxDeviation_m, 0.2e-3);
  std::printf("bend at 0.1 m/s: the term lowers the inward command by %.3f mT/m (hand %.3f), "
              "max deviation %.3f mm (without the term %.3f mm)\n",
              1e3 * difference / count,
              1e3 * expected / count,
              1e3 * a.summary.maxDeviation_m,
              1e3 * b.summary.maxDeviation_m);
}
