// Shear-thinning blood (PHYSICS.md, "Terms still missing"): Carreau–Yasuda
// with Cho & Kensey's parameters against PHYSICS.md's values, the shear rate
// a sphere sees against its two limits by hand, and the plant's drag that
// follows it.
#include "BloodRheology.h"
#include "NavigationModel.h"
#include "NavigationSimulator.h"
#include "Plant.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mrnav;

TEST(BloodRheology, CarreauYasudaIsChoAndKenseysBlood)
{
  // PHYSICS.md: 6.0 mPa·s at 33 1/s, 4.0 mPa·s at 333 1/s.
  EXPECT_NEAR(carreauYasudaViscosity_Pa_s(33.0), 6.0e-3, 0.05e-3);
  EXPECT_NEAR(carreauYasudaViscosity_Pa_s(333.0), 4.0e-3, 0.05e-3);
  // By hand at 33 1/s: 3.45 + 52.55 (1 + 109.33²)^(−0.3216) = 6.016 mPa·s.
  const double x = 3.313 * 33.0;
  EXPECT_NEAR(carreauYasudaViscosity_Pa_s(33.0),
              3.45e-3 + 52.55e-3 * std::pow(1.0 + x * x, (0.3568 - 1.0) / 2.0),
              1e-15);
  EXPECT_DOUBLE_EQ(carreauYasudaViscosity_Pa_s(0.0), 56e-3);
  EXPECT_NEAR(carreauYasudaViscosity_Pa_s(1e7), 3.45e-3, 0.01e-3);
  EXPECT_THROW(carreauYasudaViscosity_Pa_s(-1.0), std::invalid_argument);
}

TEST(BloodRheology, TheSphereSeesTheProfileAcrossItAndItsOwnSlip)
{
  // Poiseuille with mean 0.1 m/s in a 3 mm lumen: |du/dρ| = 4ū ρ/R².
  const double mean = 0.1, R = 3e-3, a = 0.3e-3;
  EXPECT_NEAR(sphereShearRate_per_s(mean, 1.5e-3, R, a, 0.0), 4 * 0.1 * 1.5e-3 / (R * R), 1e-9);
  // On the axis the mean of |ρ'| over the diameter is a/2.
  EXPECT_NEAR(sphereShearRate_per_s(mean, 0.0, R, a, 0.0), 4 * 0.1 * 0.5 * a / (R * R), 1e-9);
  // Its own slip through still blood: 3|w|/(2a) = 250 1/s at 0.05 m/s.
  EXPECT_NEAR(sphereShearRate_per_s(0.0, 1e-3, R, a, 0.05), 250.0, 1e-9);
  EXPECT_NEAR(sphereShearRate_per_s(mean, 1.5e-3, R, a, 0.05), std::hypot(66.667, 250.0), 1e-2);
}

TEST(BloodRheology, ThePlantsDragFollowsTheShearRateAtEachSample)
{
  const PathInterpolant path = mrnav_test::straightVessel(30e-3, 3e-3);
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.blood.model = BloodModel::Carreau;
  // 33 1/s from the profile alone: ū = 0.1 m/s, ρ = 33 R²/(4 ū) = 0.7425 mm,
  // the sphere carried at the blood's (lagged) speed there.
  NavigationOptions options;
  const double mean = 0.1;
  options.flow.waveform = FlowWaveform::constant(mean * 3.14159265358979323846 * 9e-6);
  const NavigationModel model(path, p, options);
  Plant plant(model);
  const double rho = 33.0 * 9e-6 / (4.0 * mean);
  const Eigen::Vector3d at(0.015, rho, 0.0);
  const double blood = 2.0 * mean * (1.0 - rho * rho / 9e-6);
  const double lag = flowLagFactor(plant.drag(), model.dragRadius_m(3e-3));
  plant.reset(at, Eigen::Vector3d(lag * blood, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(plant.drag().bloodViscosity_Pa_s, 3.5e-3); // until the first sample
  plant.prepareFlow(0.0);
  EXPECT_NEAR(plant.drag().bloodViscosity_Pa_s, carreauYasudaViscosity_Pa_s(33.0), 1e-9);
  EXPECT_NEAR(plant.drag().bloodViscosity_Pa_s, 6.0e-3, 0.05e-3);

  // A whole run: the controller plans with 3.5 mPa·s; the thicker blood
  // carries the sphere along with it faster than the model expects (the
  // flow is with the travel), and the path is held.
  const NavigationResult newtonian =
    simulateNavigation(path, makeModelParameters(Preset::Physical));
  const NavigationResult carreau = simulateNavigation(path, p);
  ASSERT_TRUE(newtonian.summary.reachedTarget && carreau.summary.reachedTarget);
  EXPECT_LT(carreau.summary.maxDeviation_m, 0.5e-3);
  EXPECT_LT(*carreau.summary.transitTime_s, 0.95 * *newtonian.summary.transitTime_s);
  std::printf("shear-thinning blood on the straight vessel: max deviation %.3f mm (Newtonian "
              "%.3f mm), transit %.2f s (%.2f s)\n",
              1e3 * carreau.summary.maxDeviation_m,
              1e3 * newtonian.summary.maxDeviation_m,
              *carreau.summary.transitTime_s,
              *newtonian.summary.transitTime_s);
}
