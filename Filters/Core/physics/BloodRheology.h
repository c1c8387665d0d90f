#pragma once

// Shear-thinning blood (PHYSICS.md, "Terms still missing"): the
// Carreau–Yasuda law with Cho & Kensey's (1991) parameters, and the shear
// rate a sphere in the lumen sees, from which the plant takes the viscosity
// of its drag.

namespace mrnav {

/// μ(γ̇) = μ∞ + (μ0 − μ∞) (1 + (λ γ̇)^a)^((n − 1)/a).
struct CarreauYasuda
{
  double zeroShear_Pa_s = 56e-3;       ///< μ0
  double infiniteShear_Pa_s = 3.45e-3; ///< μ∞
  double relaxation_s = 3.313;         ///< λ
  double powerIndex = 0.3568;          ///< n
  double transition = 2.0;             ///< a
};

/// The viscosity at a shear rate [Pa·s]: 6.0 mPa·s at 33 s⁻¹, 4.0 at 333 s⁻¹.
double carreauYasudaViscosity_Pa_s(double shearRate_per_s, const CarreauYasuda& law = {});

/// The shear rate around a sphere of radius a at a distance ρ from the axis
/// of Poiseuille flow (mean speed ū, lumen radius R), slipping through the
/// blood at |w| [1/s]: the profile's |du/dρ| = 4ū ρ'/R² averaged over the
/// sphere's diameter (ρ' from ρ − a to ρ + a), and the slip's own shear,
/// 3|w|/(2a) (the largest on a sphere in Stokes flow), added in quadrature.
double sphereShearRate_per_s(double meanSpeed_m_per_s,
                             double rho_m,
                             double lumenRadius_m,
                             double sphereRadius_m,
                             double slipSpeed_m_per_s);

} // namespace mrnav
