// A sphere that gravity pins to the floor of the lumen, pushed along it
// (PHYSICS.md, "Terms still missing"): Coulomb friction μ N and the
// lubrication drag of the film under it. Hand check with Stokes drag: it
// slides at v = (F − μ N) / (f · 6π μ_b a), f = 3.41 for a film of a/100,
// and does not move while F ≤ μ N.
#include "NavigationModel.h"
#include "Plant.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mrnav;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Slide
{
  double speed_m_per_s = 0.0;
  double floorOffset_m = 0.0; // how far below the centre line (along gravity)
  bool inContact = false;
};

// The sphere starts on the floor of a horizontal 6 mm vessel in still blood,
// pushed along the vessel by `gradient_T_per_m` for 0.5 s.
Slide slide(const ModelParameters& p, double gradient_T_per_m)
{
  const PathInterpolant path = mrnav_test::straightVessel(60e-3, 3e-3);
  NavigationOptions still;
  still.flow.waveform = FlowWaveform::constant(0.0);
  const NavigationModel model(path, p, still);
  Plant plant(model);
  plant.reset(Eigen::Vector3d(0.01, 3e-3, 0.0), Eigen::Vector3d::Zero()); // put on the wall
  const Eigen::Vector3d command(gradient_T_per_m, 0.0, 0.0);
  for (long n = 0; n < 5000; ++n)
    plant.step(n, command);
  return { plant.state().velocity_m_per_s.x(), plant.state().position_m.y(), plant.inContact() };
}

ModelParameters stokesWithGravity()
{
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.drag.law = DragLaw::Stokes;
  p.drag.wallEffect = false;
  return p;
}

} // namespace

TEST(WallFriction, TheLubricationFactorIsGoldmanCoxAndBrenners)
{
  EXPECT_NEAR(lubricationFactor(0.01), -(8.0 / 15.0) * std::log(0.01) + 0.9588, 1e-12);
  EXPECT_NEAR(lubricationFactor(0.01), 3.415, 1e-3);
  EXPECT_DOUBLE_EQ(lubricationFactor(1.0), 1.0); // far from the wall: no more than Stokes
}

TEST(WallFriction, ASpherePinnedToTheFloorSlidesAtTheHandSpeed)
{
  ModelParameters p = stokesWithGravity();
  const double a = p.sphere.radius_m;
  const double V = 4.0 / 3.0 * kPi * a * a * a;
  const double weight =
    (p.sphere.density_kg_per_m3 - p.blood.density_kg_per_m3) * V * 9.80665; // N = 7.8 µN
  const double stokes = 6.0 * kPi * p.blood.viscosity_Pa_s * a;
  const double push = 10e-3; // 10 mT/m along the vessel
  const double force = p.sphere.effectiveMagnetisation_A_per_m() * V * push; // 2.2 µN

  // Frictionless: Stokes' speed F / 6πμa = 0.111 m/s.
  const Slide free = slide(p, push);
  EXPECT_TRUE(free.inContact);
  EXPECT_NEAR(free.floorOffset_m, 3e-3 - a, 1e-9);
  EXPECT_NEAR(free.speed_m_per_s, force / stokes, 1e-3 * force / stokes);

  // μ = 0.2: μ N = 1.57 µN, so it slides at (F − μ N) / (3.41 · 6πμa), 9 mm/s.
  p.drag.wallFriction = 0.2;
  const Slide rough = slide(p, push);
  const double expected = (force - 0.2 * weight) / (lubricationFactor(0.01) * stokes);
  EXPECT_TRUE(rough.inContact);
  EXPECT_NEAR(rough.speed_m_per_s, expected, 0.01 * expected);

  // Half the push (1.1 µN < μ N): it stays where it is.
  const Slide stuck = slide(p, 5e-3);
  EXPECT_NEAR(stuck.speed_m_per_s, 0.0, 1e-12);

  // μ = 0: the film alone, F / (3.41 · 6πμa).
  p.drag.wallFriction = 0.0;
  EXPECT_NEAR(slide(p, push).speed_m_per_s,
              force / (lubricationFactor(0.01) * stokes),
              0.01 * force / (lubricationFactor(0.01) * stokes));
  std::printf("on the floor at 10 mT/m: frictionless %.4f m/s, mu 0.2 %.4f m/s (hand %.4f), "
              "at 5 mT/m %.2g m/s\n",
              free.speed_m_per_s,
              rough.speed_m_per_s,
              expected,
              stuck.speed_m_per_s);
}
