#include "RadialVelocityProfile.h"

#include "BesselComplex.h"
#include "PhysicalConstants.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrnav {

namespace {

constexpr double kPi = constants::pi;
// Below this |Gamma| the shape function is summed from its series.
constexpr double kSeriesLimit = 4.0;

void requirePositive(double v, const char* what)
{
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("RadialVelocityProfile: ") + what +
                                " must be positive and finite, got " + std::to_string(v));
  }
}

void requireRadialPosition(double rho)
{
  if (!(rho >= 0.0) || !std::isfinite(rho)) {
    throw std::invalid_argument(
      "RadialVelocityProfile: radial position must be finite and non-negative, got " +
      std::to_string(rho));
  }
}

void requireFinite(double v, const char* what)
{
  if (!std::isfinite(v)) {
    throw std::invalid_argument(std::string("RadialVelocityProfile: ") + what + " is not finite");
  }
}

const std::complex<double> kRay = std::polar(1.0, 0.75 * kPi); // i^{3/2}

// F from its power series, |G| <= 4. With q = G^2/4:
// J0(G) - J0(Gx) = -q sum (-q)^(k-1) (1 - x^2k)/(k!)^2 and
// G J0(G) - 2 J1(G) = -q G sum (-q)^(k-1) k/((k!)^2 (k+1)); the common factor
// -q G cancels analytically instead of numerically.
std::complex<double> shapeSeries(std::complex<double> gamma, double x)
{
  const std::complex<double> minusQ = -0.25 * gamma * gamma;
  std::complex<double> power = 1.0, numerator = 0.0, denominator = 0.0;
  double factorialSquared = 1.0, xPower = 1.0;
  const double x2 = x * x;
  for (int k = 1; k <= 40; ++k) {
    factorialSquared *= double(k) * double(k);
    xPower *= x2;
    const std::complex<double> n = power * ((1.0 - xPower) / factorialSquared);
    const std::complex<double> d = power * (double(k) / (factorialSquared * (k + 1)));
    numerator += n;
    denominator += d;
    if (std::norm(d) < 1e-36 * std::norm(denominator) &&
        std::norm(n) <= 1e-36 * std::norm(numerator)) {
      break;
    }
    power *= minusQ;
  }
  return numerator / denominator;
}

// F from scaled Bessel values J(G) e^{-|Im G|} and J0(Gx) e^{-|Im G| x}: the
// common factor e^{|Im G|} is divided out, leaving e^{-|Im G|(1-x)} <= 1.
std::complex<double> shapeFromBessel(std::complex<double> gamma,
                                     const BesselJ01& atWall,
                                     std::complex<double> inside,
                                     double x)
{
  const double decay = std::exp(-std::abs(gamma.imag()) * (1.0 - x));
  return gamma * (atWall.j0 - decay * inside) / (gamma * atWall.j0 - 2.0 * atWall.j1);
}

// Scaled J0, J1 along z = beta i^{3/2}, beta >= 0, with their beta-derivatives,
// for cubic Hermite interpolation. Along the ray the scaled functions
// oscillate with frequency 1/sqrt 2 and magnitude <= 1, so the interpolation
// error is about h^4/384 * 1/4 ~ 1e-11 at h = 1/64.
class RayTable
{
public:
  static constexpr double kStep = 1.0 / 64.0;
  static constexpr double kEnd = 64.0;

  RayTable()
  {
    const int n = static_cast<int>(kEnd / kStep) + 1;
    const double s = 1.0 / std::sqrt(2.0); // |Im z| / beta
    nodes_.resize(n);
    for (int k = 0; k < n; ++k) {
      const double beta = k * kStep;
      Node& node = nodes_[k];
      const BesselJ01 j = besselJ01Scaled(beta * kRay);
      node.f0 = j.j0;
      node.f1 = j.j1;
      // J0' = -J1 and J1' = J0 - J1/z, plus the derivative of the scaling.
      node.d0 = -kRay * j.j1 - s * j.j0;
      node.d1 = k == 0 ? 0.5 * kRay : kRay * j.j0 - j.j1 / beta - s * j.j1;
    }
  }

  BesselJ01 at(double beta) const
  {
    if (beta >= kEnd) {
      return besselJ01Scaled(beta * kRay);
    }
    const double u = beta / kStep;
    const std::size_t k = static_cast<std::size_t>(u);
    const double t = u - k;
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + t) * kStep;
    const double h01 = -2 * t3 + 3 * t2, h11 = (t3 - t2) * kStep;
    const Node& a = nodes_[k];
    const Node& b = nodes_[k + 1];
    return { h00 * a.f0 + h10 * a.d0 + h01 * b.f0 + h11 * b.d0,
             h00 * a.f1 + h10 * a.d1 + h01 * b.f1 + h11 * b.d1 };
  }

private:
  struct Node
  {
    std::complex<double> f0, f1, d0, d1;
  };
  std::vector<Node> nodes_;
};

const RayTable& rayTable()
{
  static const RayTable table; // thread-safe one-time construction
  return table;
}

double womersleyVelocity(const FlowFourierSeries& series,
                         double radius,
                         double nu,
                         double rho,
                         double time_s)
{
  requireRadialPosition(rho);
  requireFinite(time_s, "time");
  const double x = rho / radius;
  if (x >= 1.0) {
    return 0.0;
  }
  const double area = kPi * radius * radius;
  const double b0 = series.coefficients_m3_per_s[0].real();
  double u = 2.0 * b0 * (1.0 - x * x) / area;
  const double alpha1 = radius * std::sqrt(std::abs(series.angularFrequency_rad_per_s) / nu);
  const std::complex<double> step = std::polar(1.0, series.angularFrequency_rad_per_s * time_s);
  std::complex<double> phase = step;
  for (std::size_t n = 1; n < series.coefficients_m3_per_s.size(); ++n) {
    const double alpha = alpha1 * std::sqrt(double(n));
    u += (series.coefficients_m3_per_s[n] * WomersleyProfile::rayShapeFunction(alpha, x) * phase)
           .real() /
         area;
    phase *= step;
  }
  return u;
}

} // namespace

double plugVelocity_m_per_s(double flowRate_m3_per_s, double tubeRadius_m)
{
  requireFinite(flowRate_m3_per_s, "flow rate");
  requirePositive(tubeRadius_m, "tube radius");
  return flowRate_m3_per_s / (kPi * tubeRadius_m * tubeRadius_m);
}

double poiseuilleVelocity_m_per_s(double flowRate_m3_per_s,
                                  double tubeRadius_m,
                                  double radialPosition_m)
{
  requireRadialPosition(radialPosition_m);
  const double mean = plugVelocity_m_per_s(flowRate_m3_per_s, tubeRadius_m);
  const double x = radialPosition_m / tubeRadius_m;
  return x >= 1.0 ? 0.0 : 2.0 * mean * (1.0 - x * x);
}

std::complex<double> WomersleyProfile::shapeFunction(std::complex<double> gamma, double x)
{
  if (std::abs(gamma) <= kSeriesLimit) {
    return shapeSeries(gamma, x);
  }
  return shapeFromBessel(gamma, besselJ01Scaled(gamma), besselJ0Scaled(gamma * x), x);
}

std::complex<double> WomersleyProfile::rayShapeFunction(double alpha, double x)
{
  if (alpha <= kSeriesLimit) {
    return shapeSeries(alpha * kRay, x);
  }
  const RayTable& table = rayTable();
  return shapeFromBessel(alpha * kRay, table.at(alpha), table.at(alpha * x).j0, x);
}

WomersleyProfile::WomersleyProfile(FlowFourierSeries series,
                                   double tubeRadius_m,
                                   double bloodDensity_kg_per_m3,
                                   double bloodViscosity_Pa_s)
  : series_(std::move(series)), radius_m_(tubeRadius_m)
{
  requirePositive(tubeRadius_m, "tube radius");
  requirePositive(bloodDensity_kg_per_m3, "blood density");
  requirePositive(bloodViscosity_Pa_s, "blood viscosity");
  requireFinite(series_.angularFrequency_rad_per_s, "angular frequency");
  if (series_.coefficients_m3_per_s.empty()) {
    throw std::invalid_argument("WomersleyProfile: the Fourier series has no coefficients");
  }
  kinematicViscosity_m2_per_s_ = bloodViscosity_Pa_s / bloodDensity_kg_per_m3;
}

double WomersleyProfile::womersleyNumber(int harmonic) const
{
  return radius_m_ * std::sqrt(harmonic * std::abs(series_.angularFrequency_rad_per_s) /
                               kinematicViscosity_m2_per_s_);
}

double WomersleyProfile::axialVelocity_m_per_s(double radialPosition_m, double time_s) const
{
  return womersleyVelocity(
    series_, radius_m_, kinematicViscosity_m2_per_s_, radialPosition_m, time_s);
}

RadialVelocityProfile::RadialVelocityProfile(RadialProfileKind kind,
                                             FlowWaveform waveform,
                                             double bloodDensity_kg_per_m3,
                                             double bloodViscosity_Pa_s,
                                             int harmonics)
  : kind_(kind), waveform_(std::move(waveform)), series_(waveform_.fourierSeries(harmonics)),
    density_kg_per_m3_(bloodDensity_kg_per_m3), viscosity_Pa_s_(bloodViscosity_Pa_s)
{
  requirePositive(bloodDensity_kg_per_m3, "blood density");
  requirePositive(bloodViscosity_Pa_s, "blood viscosity");
}

double RadialVelocityProfile::flowRate_m3_per_s(double time_s) const
{
  return kind_ == RadialProfileKind::Womersley ? series_.flowRate_m3_per_s(time_s)
                                               : waveform_.flowRate_m3_per_s(time_s);
}

double RadialVelocityProfile::axialVelocity_m_per_s(double radialPosition_m,
                                                    double tubeRadius_m,
                                                    double time_s) const
{
  switch (kind_) {
    case RadialProfileKind::Plug: {
      requireRadialPosition(radialPosition_m);
      const double mean = plugVelocity_m_per_s(waveform_.flowRate_m3_per_s(time_s), tubeRadius_m);
      // Plug flow slips at the wall by definition; outside the lumen blood is at rest.
      return radialPosition_m >= tubeRadius_m ? 0.0 : mean;
    }
    case RadialProfileKind::Poiseuille:
      return poiseuilleVelocity_m_per_s(
        waveform_.flowRate_m3_per_s(time_s), tubeRadius_m, radialPosition_m);
    case RadialProfileKind::Womersley:
      requirePositive(tubeRadius_m, "tube radius");
      return womersleyVelocity(
        series_, tubeRadius_m, viscosity_Pa_s_ / density_kg_per_m3_, radialPosition_m, time_s);
  }
  throw std::invalid_argument("RadialVelocityProfile: unknown profile kind");
}

} // namespace mrnav
