// Axial blood velocity u(rho, t) across a rigid straight tube of radius R:
// plug, Poiseuille, or Womersley's oscillatory solution driven by the
// flow-rate Fourier series (PHYSICS.md, "Blood"). Positive u points along the
// flow, the same sign as Q.
#pragma once

#include "FlowWaveform.h"
#include "NamedValues.h"

#include <complex>
#include <vector>

namespace mrnav {

enum class RadialProfileKind
{
  Plug,       // u = Q/(pi R^2) across the lumen
  Poiseuille, // quasi-steady parabola of the instantaneous Q(t)
  Womersley   // oscillatory flow, exact for a rigid tube
};

inline constexpr NamedValue<RadialProfileKind> kRadialProfileNames[] = {
  { RadialProfileKind::Plug, "plug", "plug" },
  { RadialProfileKind::Poiseuille, "poiseuille", "Poiseuille" },
  { RadialProfileKind::Womersley, "womersley", "Womersley" },
};

// Radial positions are distances from the tube axis; at and beyond the wall
// (rho >= R) the blood is at rest (no slip; plug flow slips by definition and
// drops to 0 only there). Negative or non-finite rho and non-positive R throw
// std::invalid_argument.
double plugVelocity_m_per_s(double flowRate_m3_per_s, double tubeRadius_m);
double poiseuilleVelocity_m_per_s(double flowRate_m3_per_s,
                                  double tubeRadius_m,
                                  double radialPosition_m);

// Womersley profile for one tube radius:
//   u = 2 B0 (R^2 - rho^2)/(pi R^4)
//     + Re sum_n B_n/(pi R^2) F(Gamma_n, rho/R) e^{i n w t},
//   F(G, x) = G [J0(G) - J0(G x)] / [G J0(G) - 2 J1(G)],
//   Gamma_n = i^{3/2} alpha_n, alpha_n = R sqrt(n w rho_b / mu).
// F -> 2(1 - x^2) (Poiseuille) as alpha -> 0. For |Gamma| <= 4 F is summed
// from its own power series, which avoids the cancellation of order
// 1/alpha^2 that the Bessel form has there; above, exponentially scaled
// Bessel functions keep any alpha finite.
class WomersleyProfile
{
public:
  WomersleyProfile(FlowFourierSeries series,
                   double tubeRadius_m,
                   double bloodDensity_kg_per_m3,
                   double bloodViscosity_Pa_s);

  double axialVelocity_m_per_s(double radialPosition_m, double time_s) const;
  // The flow rate this profile carries: the Fourier series of Q at time t.
  double flowRate_m3_per_s(double time_s) const { return series_.flowRate_m3_per_s(time_s); }
  // alpha_n; harmonic 1 is the usual Womersley number.
  double womersleyNumber(int harmonic = 1) const;
  double tubeRadius_m() const { return radius_m_; }

  // F(Gamma, x) for any complex Gamma, straight from BesselComplex.
  static std::complex<double> shapeFunction(std::complex<double> gamma, double x);
  // F(i^{3/2} alpha, x), what the velocities use: J0 and J1 along that ray
  // come from a cubic Hermite table (step 1/64 up to alpha = 64, built once,
  // about 0.3 MB; error below 1e-10 of |J| exp(-|Im z|)), exact beyond it.
  // About 40 ns per harmonic instead of about 1 us.
  static std::complex<double> rayShapeFunction(double alpha, double x);

private:
  FlowFourierSeries series_;
  double radius_m_;
  double kinematicViscosity_m2_per_s_;
};

// Choice of profile for a whole run: the waveform, blood properties and the
// number of harmonics kept for Womersley. The radius is an argument because
// it changes along the vessel; Womersley costs about 40 ns per harmonic per
// call (tabulated Bessel functions), plug and Poiseuille one waveform lookup.
class RadialVelocityProfile
{
public:
  // 64 harmonics follow the template waveform to about 0.25 % of its mean at
  // its sharpest corner (32: about 1.3 %); cost grows linearly.
  static constexpr int kDefaultHarmonics = 64;

  RadialVelocityProfile(RadialProfileKind kind,
                        FlowWaveform waveform,
                        double bloodDensity_kg_per_m3,
                        double bloodViscosity_Pa_s,
                        int harmonics = kDefaultHarmonics);

  double axialVelocity_m_per_s(double radialPosition_m, double tubeRadius_m, double time_s) const;
  // Q(t) behind the profile: the waveform for plug and Poiseuille, its
  // truncated Fourier series for Womersley.
  double flowRate_m3_per_s(double time_s) const;

  RadialProfileKind kind() const { return kind_; }
  const FlowWaveform& waveform() const { return waveform_; }
  const FlowFourierSeries& fourierSeries() const { return series_; }

private:
  RadialProfileKind kind_;
  FlowWaveform waveform_;
  FlowFourierSeries series_;
  double density_kg_per_m3_;
  double viscosity_Pa_s_;
};

} // namespace mrnav
