// Radial velocity profiles: flow-rate conservation by quadrature, no slip,
// the Poiseuille limit of Womersley, and the momentum equation itself.
#include "RadialVelocityProfile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBloodDensity = 1060.0;   // kg/m^3
constexpr double kBloodViscosity = 3.5e-3; // Pa s

// int_0^R u 2 pi rho d rho, 16-point Gauss–Legendre on panels that shrink
// towards the wall, where the Womersley boundary layer (width ~ R/alpha) is.
template<class Profile>
double flowThroughSection(const Profile& u, double radius)
{
  static const double x[8] = { 0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                               0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                               0.9445750230732326, 0.9894009349916499 };
  static const double w[8] = { 0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                               0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                               0.0622535239386479, 0.0271524594117541 };
  const double edges[] = { 0.0, 0.5, 0.75, 0.875, 0.9375, 0.96875, 0.984375, 1.0 };
  double q = 0.0;
  for (int p = 0; p + 1 < 8; ++p) {
    const double a = edges[p] * radius, b = edges[p + 1] * radius;
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    for (int i = 0; i < 8; ++i) {
      for (double s : { -1.0, 1.0 }) {
        const double rho = c + s * h * x[i];
        q += w[i] * h * u(rho) * 2.0 * kPi * rho;
      }
    }
  }
  return q;
}

TEST(RadialVelocityProfile, PlugAndPoiseuille)
{
  const double q = 2e-6, r = 2e-3;
  const double mean = q / (kPi * r * r);
  EXPECT_DOUBLE_EQ(mrnav::plugVelocity_m_per_s(q, r), mean);
  EXPECT_DOUBLE_EQ(mrnav::poiseuilleVelocity_m_per_s(q, r, 0.0), 2.0 * mean);
  EXPECT_DOUBLE_EQ(mrnav::poiseuilleVelocity_m_per_s(q, r, 0.5 * r), 1.5 * mean);
  EXPECT_EQ(mrnav::poiseuilleVelocity_m_per_s(q, r, r), 0.0);
  EXPECT_EQ(mrnav::poiseuilleVelocity_m_per_s(q, r, 1.5 * r), 0.0);
  const double flow =
    flowThroughSection([&](double rho) { return mrnav::poiseuilleVelocity_m_per_s(q, r, rho); }, r);
  EXPECT_NEAR(flow, q, 1e-14 * q);
  EXPECT_THROW(mrnav::poiseuilleVelocity_m_per_s(q, r, -1e-4), std::invalid_argument);
  EXPECT_THROW(mrnav::plugVelocity_m_per_s(q, 0.0), std::invalid_argument);
  EXPECT_THROW(mrnav::plugVelocity_m_per_s(std::numeric_limits<double>::quiet_NaN(), r),
               std::invalid_argument);
}

TEST(RadialVelocityProfile, WomersleyConservesFlowRateAtEveryInstant)
{
  // Carotid: R = 3.1 mm, alpha ~ 4.3 at 60 bpm and ~ 6 at 120 bpm, and up to
  // 6 sqrt(32) ~ 34 in the highest harmonic kept.
  for (const mrnav::FlowWaveform& waveform :
       { mrnav::FlowWaveform::normal(6.5e-6, 60.0), mrnav::FlowWaveform::high(6.5e-6, 120.0) }) {
    const mrnav::RadialVelocityProfile profile(
      mrnav::RadialProfileKind::Womersley, waveform, kBloodDensity, kBloodViscosity, 32);
    const double r = 3.1e-3;
    const mrnav::WomersleyProfile fixed(profile.fourierSeries(), r, kBloodDensity, kBloodViscosity);
    EXPECT_NEAR(fixed.womersleyNumber(1),
                r * std::sqrt(2 * kPi / waveform.period_s() * kBloodDensity / kBloodViscosity),
                1e-12);
    for (int k = 0; k < 40; ++k) {
      const double t = waveform.period_s() * (k + 0.37) / 40.0;
      const double flow =
        flowThroughSection([&](double rho) { return profile.axialVelocity_m_per_s(rho, r, t); }, r);
      // Against the series the profile is built from, relative to the mean.
      EXPECT_NEAR(flow, profile.flowRate_m3_per_s(t), 1e-9 * 6.5e-6) << "t = " << t;
      EXPECT_EQ(profile.axialVelocity_m_per_s(r, r, t), 0.0); // no slip
      EXPECT_DOUBLE_EQ(fixed.axialVelocity_m_per_s(0.3 * r, t),
                       profile.axialVelocity_m_per_s(0.3 * r, r, t));
    }
    // The truncated series itself only follows the waveform to the
    // truncation error: 32 harmonics of a C1 piecewise cubic, about 1 % of
    // the mean at the sharpest corners (see RadialVelocityProfile.h).
    for (int k = 0; k < 200; ++k) {
      const double t = waveform.period_s() * k / 200.0;
      EXPECT_NEAR(profile.flowRate_m3_per_s(t), waveform.flowRate_m3_per_s(t), 2e-2 * 6.5e-6);
    }
  }
}

TEST(RadialVelocityProfile, WomersleyTendsToQuasiSteadyPoiseuille)
{
  const mrnav::FlowWaveform waveform = mrnav::FlowWaveform::normal(1e-6, 70.0);
  const mrnav::FlowFourierSeries series = waveform.fourierSeries(24);
  const double nu = kBloodViscosity / kBloodDensity;
  const double omega = series.angularFrequency_rad_per_s;
  auto maxDeviation = [&](double alpha1) {
    const double r = alpha1 / std::sqrt(omega / nu);
    const mrnav::WomersleyProfile womersley(series, r, kBloodDensity, kBloodViscosity);
    EXPECT_NEAR(womersley.womersleyNumber(), alpha1, 1e-12 * alpha1);
    const double scale = 1e-6 / (kPi * r * r);
    double e = 0.0;
    for (int k = 0; k < 30; ++k) {
      const double t = waveform.period_s() * k / 30.0;
      const double q = series.flowRate_m3_per_s(t);
      for (double x : { 0.0, 0.3, 0.6, 0.9, 0.99 }) {
        const double u = womersley.axialVelocity_m_per_s(x * r, t);
        e = std::max(e, std::abs(u - mrnav::poiseuilleVelocity_m_per_s(q, r, x * r)) / scale);
      }
    }
    return e;
  };
  const double e1 = maxDeviation(1e-1), e2 = maxDeviation(1e-2), e3 = maxDeviation(1e-3);
  // Inertia enters at order alpha^2.
  EXPECT_NEAR(e1 / e2, 100.0, 10.0);
  EXPECT_NEAR(e2 / e3, 100.0, 10.0);
  EXPECT_LT(e3, 1e-6);
}

TEST(RadialVelocityProfile, WomersleySatisfiesTheMomentumEquation)
{
  // rho_b du/dt - mu (u'' + u'/rho) = -dp/dz must not depend on rho.
  mrnav::FlowFourierSeries series;
  series.angularFrequency_rad_per_s = 2 * kPi * 1.2;
  series.coefficients_m3_per_s = { 2e-6,
                                   std::complex<double>(1.5e-6, -0.7e-6),
                                   std::complex<double>(-0.3e-6, 0.4e-6) };
  for (double r : { 1e-3, 3.1e-3, 1e-2 }) { // alpha_1 = 1.5, 4.7, 15
    const mrnav::WomersleyProfile u(series, r, kBloodDensity, kBloodViscosity);
    const double t = 0.123, ht = 1e-5, hr = 1e-3 * r;
    double lo = 1e300, hi = -1e300, scale = 0.0;
    for (double x : { 0.15, 0.35, 0.55, 0.75, 0.9 }) {
      const double rho = x * r;
      const double dudt =
        (u.axialVelocity_m_per_s(rho, t + ht) - u.axialVelocity_m_per_s(rho, t - ht)) / (2 * ht);
      const double up = u.axialVelocity_m_per_s(rho + hr, t);
      const double u0 = u.axialVelocity_m_per_s(rho, t);
      const double um = u.axialVelocity_m_per_s(rho - hr, t);
      const double laplacian = (up - 2 * u0 + um) / (hr * hr) + (up - um) / (2 * hr) / rho;
      const double g = kBloodDensity * dudt - kBloodViscosity * laplacian;
      lo = std::min(lo, g);
      hi = std::max(hi, g);
      scale =
        std::max({ scale, std::abs(kBloodDensity * dudt), std::abs(kBloodViscosity * laplacian) });
    }
    EXPECT_LT(hi - lo, 1e-5 * scale) << "R = " << r;
  }
}

TEST(RadialVelocityProfile, ShapeFunctionLimits)
{
  const std::complex<double> dir = std::polar(1.0, 0.75 * kPi);
  // Continuous where the series hands over to the Bessel form.
  for (double x : { 0.0, 0.4, 0.8, 0.999 }) {
    // |dF/d alpha| < 1 there, so a step of 2e-13 moves F by less than 1e-12.
    const auto below = mrnav::WomersleyProfile::shapeFunction((4.0 - 1e-13) * dir, x);
    const auto above = mrnav::WomersleyProfile::shapeFunction((4.0 + 1e-13) * dir, x);
    EXPECT_LT(std::abs(below - above), 1e-12) << x;
    EXPECT_LT(std::abs(mrnav::WomersleyProfile::shapeFunction(1e-8 * dir, x) - 2 * (1 - x * x)),
              1e-14);
  }
  // Large alpha: flat core carrying the mean, F(G, 0) = 1 + O(2/|G|).
  const auto core = mrnav::WomersleyProfile::shapeFunction(200.0 * dir, 0.0);
  EXPECT_LT(std::abs(core - 1.0), 0.015);
  EXPECT_GT(std::abs(core - 1.0), 0.005);
  // Huge alpha must not overflow.
  const auto huge = mrnav::WomersleyProfile::shapeFunction(5000.0 * dir, 0.5);
  EXPECT_TRUE(std::isfinite(huge.real()) && std::isfinite(huge.imag()));
  EXPECT_LT(std::abs(huge - 1.0), 1e-3);
}

TEST(RadialVelocityProfile, TabulatedRayShapeMatchesExactBessel)
{
  const std::complex<double> dir = std::polar(1.0, 0.75 * kPi);
  double worst = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double alpha = 0.01 + 80.0 * i / 400.0 + 1e-3 * (i % 7);
    for (double x : { 0.0, 0.013, 0.25, 0.5, 0.77, 0.9, 0.97, 0.999 }) {
      const auto exact = mrnav::WomersleyProfile::shapeFunction(alpha * dir, x);
      const auto fast = mrnav::WomersleyProfile::rayShapeFunction(alpha, x);
      // F is O(1) in the core and -> 0 at the wall; compare on the core scale.
      const double e = std::abs(fast - exact) / std::max(1.0, std::abs(exact));
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-10) << "alpha " << alpha << " x " << x;
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(RadialVelocityProfile, ProfileKindsAgreeOnSteadyFlow)
{
  const mrnav::FlowWaveform steady = mrnav::FlowWaveform::constant(1e-6);
  const double r = 2e-3;
  const mrnav::RadialVelocityProfile plug(
    mrnav::RadialProfileKind::Plug, steady, kBloodDensity, kBloodViscosity);
  const mrnav::RadialVelocityProfile poiseuille(
    mrnav::RadialProfileKind::Poiseuille, steady, kBloodDensity, kBloodViscosity);
  const mrnav::RadialVelocityProfile womersley(
    mrnav::RadialProfileKind::Womersley, steady, kBloodDensity, kBloodViscosity);
  for (double x : { 0.0, 0.2, 0.7, 0.95 }) {
    EXPECT_DOUBLE_EQ(plug.axialVelocity_m_per_s(x * r, r, 1.0), 1e-6 / (kPi * r * r));
    EXPECT_NEAR(womersley.axialVelocity_m_per_s(x * r, r, 1.0),
                poiseuille.axialVelocity_m_per_s(x * r, r, 1.0),
                1e-15);
  }
  EXPECT_EQ(plug.axialVelocity_m_per_s(r, r, 0.0), 0.0);
  EXPECT_THROW(poiseuille.axialVelocity_m_per_s(-1e-3, r, 0.0), std::invalid_argument);
  EXPECT_THROW(
    mrnav::RadialVelocityProfile(mrnav::RadialProfileKind::Womersley, steady, 0.0, kBloodViscosity),
    std::invalid_argument);
}

} // namespace
