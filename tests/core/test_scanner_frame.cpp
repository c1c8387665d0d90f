// The scanner's frame, B0 and the duty cycle against hand calculations
// (PHYSICS.md, "Scanner frame and duty cycle").
#include "Forces.h"
#include "NavigationSimulator.h"
#include "PatientFrame.h"
#include "PhysicalConstants.h"
#include "SteadyCommand.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace mrnav;

namespace {

const PatientPosition kAllPositions[] = { PatientPosition::HFS,  PatientPosition::HFP,
                                          PatientPosition::FFS,  PatientPosition::FFP,
                                          PatientPosition::HFDL, PatientPosition::HFDR,
                                          PatientPosition::FFDL, PatientPosition::FFDR };

PathInterpolant straightPath(double length_m, double radius_m)
{
  return mrnav_test::straightVessel(length_m, radius_m);
}

Eigen::Vector3d steadyCommand(const NavigationResult& result)
{
  return mrnav_test::steadyCommand(result, 11);
}

} // namespace

TEST(PatientFrame, HeadFirstSupineIsTheIdentityAndEveryPositionARotation)
{
  EXPECT_TRUE(scannerFromPatient(PatientPosition::HFS).isIdentity(0.0));
  for (PatientPosition position : kAllPositions) {
    const Eigen::Matrix3d m = scannerFromPatient(position);
    EXPECT_TRUE((m * m.transpose()).isIdentity(1e-15)) << patientPositionName(position);
    EXPECT_DOUBLE_EQ(m.determinant(), 1.0) << patientPositionName(position);
    // Signed permutation: per-axis limits are the same in either frame.
    EXPECT_DOUBLE_EQ(m.cwiseAbs().sum(), 3.0);
    // Gravity is scanner +y (down) in every position.
    EXPECT_TRUE((m * gravityDirectionInPatient(position)).isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_EQ(parsePatientPosition(patientPositionName(position)), position);
  }
}

TEST(PatientFrame, PositionsMapAsPhysicsDescribes)
{
  const Eigen::Vector3d g(1.0, 2.0, 3.0); // L, P, S components
  // FFS: 180° about the vertical: x = −L, z = −S.
  EXPECT_TRUE((scannerFromPatient(PatientPosition::FFS) * g).isApprox(Eigen::Vector3d(-1, 2, -3)));
  // HFP: 180° about the bore: x = −L, y = −P.
  EXPECT_TRUE((scannerFromPatient(PatientPosition::HFP) * g).isApprox(Eigen::Vector3d(-1, -2, 3)));
  // FFP: both: y = −P, z = −S.
  EXPECT_TRUE((scannerFromPatient(PatientPosition::FFP) * g).isApprox(Eigen::Vector3d(1, -2, -3)));
  // HFDL: left side down, scanner y = L, so x = −P.
  EXPECT_TRUE((scannerFromPatient(PatientPosition::HFDL) * g).isApprox(Eigen::Vector3d(-2, 1, 3)));
  EXPECT_TRUE(gravityDirectionInPatient(PatientPosition::HFS).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(gravityDirectionInPatient(PatientPosition::HFP).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(gravityDirectionInPatient(PatientPosition::HFDR).isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_THROW(parsePatientPosition("hfs"), std::invalid_argument);
  EXPECT_THROW(parsePatientPosition("SUPINE"), std::invalid_argument);
}

TEST(PatientFrame, FeetFirstRunMirrorsHeadFirstInScannerXAndZ)
{
  // Same vessel, same patient: the run in patient axes is the same (gravity
  // +P in both), and the scanner sees x and z mirrored.
  const PathInterpolant path = straightPath(20e-3, 3e-3);
  ModelParameters head = makeModelParameters(Preset::Physical);
  ModelParameters feet = head;
  feet.operation.patientPosition = PatientPosition::FFS;
  NavigationOptions options;
  options.gravityDirection = gravityDirectionInPatient(PatientPosition::FFS);
  const NavigationResult a = simulateNavigation(path, head, options);
  const NavigationResult b = simulateNavigation(path, feet, options);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  const Eigen::Matrix3d hfs = scannerFromPatient(PatientPosition::HFS);
  const Eigen::Matrix3d ffs = scannerFromPatient(PatientPosition::FFS);
  for (std::size_t n = 0; n < a.samples.size(); ++n) {
    const Eigen::Vector3d x = hfs * a.samples[n].gradient_T_per_m;
    const Eigen::Vector3d y = ffs * b.samples[n].gradient_T_per_m;
    EXPECT_DOUBLE_EQ(y.x(), -x.x());
    EXPECT_DOUBLE_EQ(y.y(), x.y());
    EXPECT_DOUBLE_EQ(y.z(), -x.z());
  }
}

TEST(ScannerField, SphereSaturatesOnlyAboveAThirdOfMu0Ms)
{
  SphereParameters sphere;
  const double saturation_T =
    constants::vacuumPermeability_H_per_m * sphere.magnetisation_A_per_m / 3.0;
  EXPECT_NEAR(saturation_T, 0.8166, 1e-4); // PHYSICS.md: 0.82 T for permendur
  sphere.b0_T = 3.0;
  EXPECT_DOUBLE_EQ(sphere.effectiveMagnetisation_A_per_m(), sphere.magnetisation_A_per_m);
  sphere.b0_T = 1.5;
  EXPECT_DOUBLE_EQ(sphere.effectiveMagnetisation_A_per_m(), sphere.magnetisation_A_per_m);
  sphere.b0_T = 0.5; // below saturation: M = 3 B0/μ0 = 1.1937e6 A/m
  EXPECT_NEAR(sphere.effectiveMagnetisation_A_per_m(), 1.19366e6, 10.0);
  const Eigen::Vector3d g(0.0, 1e-3, 0.0);
  SphereParameters saturated;
  EXPECT_NEAR(
    magneticForce_N(sphere, g).y() / magneticForce_N(saturated, g).y(), 1.19366e6 / 1.9496e6, 1e-5);
}

TEST(ScannerField, AtHalfATeslaTheCommandGrowsAsTheMagnetisationFalls)
{
  // No gravity (the 35.5 mT/m hold would need 58 mT/m at 0.5 T): the steady
  // axial command scales with 1/M, and the run is otherwise the same.
  const PathInterpolant path = straightPath(30e-3, 3e-3);
  ModelParameters strong = makeModelParameters(Preset::Physical);
  strong.gravity.enabled = false;
  ModelParameters weak = strong;
  weak.sphere.b0_T = 0.5;
  const NavigationResult a = simulateNavigation(path, strong);
  const NavigationResult b = simulateNavigation(path, weak);
  ASSERT_TRUE(a.summary.reachedTarget && b.summary.reachedTarget);
  const double ratio = steadyCommand(b).x() / steadyCommand(a).x();
  EXPECT_NEAR(ratio, 1.9496e6 / 1.19366e6, 1e-3 * ratio);
}

TEST(DutyCycle, HalfTheDutyCycleAsksTwiceTheHoldingGradient)
{
  // The interleave as played is tested in test_interleave.cpp. With gravity
  // on, D = 0.5 asks 2 × 35.5 mT/m: beyond a 40 mT/m scanner.
  const PathInterpolant path = straightPath(30e-3, 3e-3);
  ModelParameters heavy = makeModelParameters(Preset::Physical);
  heavy.operation.dutyCycle = 0.5;
  const NavigationResult c = simulateNavigation(path, heavy);
  EXPECT_GT(c.summary.saturationFraction, 0.5);
  EXPECT_THROW(
    [] {
      ModelParameters bad;
      bad.operation.dutyCycle = 1.5;
      bad.validate();
    }(),
    std::invalid_argument);
}
