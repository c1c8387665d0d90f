#include "BloodRheology.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrnav {

double carreauYasudaViscosity_Pa_s(double shearRate_per_s, const CarreauYasuda& law)
{
  if (!(shearRate_per_s >= 0.0)) {
    throw std::invalid_argument("the shear rate must be non-negative");
  }
  const double x = std::pow(law.relaxation_s * shearRate_per_s, law.transition);
  return law.infiniteShear_Pa_s + (law.zeroShear_Pa_s - law.infiniteShear_Pa_s) *
                                    std::pow(1.0 + x, (law.powerIndex - 1.0) / law.transition);
}

double sphereShearRate_per_s(double meanSpeed_m_per_s,
                             double rho_m,
                             double lumenRadius_m,
                             double sphereRadius_m,
                             double slipSpeed_m_per_s)
{
  const double a = sphereRadius_m;
  const double rho = std::abs(rho_m);
  const double slope = 4.0 * std::abs(meanSpeed_m_per_s) / (lumenRadius_m * lumenRadius_m);
  // The mean of |ρ'| over [ρ − a, ρ + a]: ρ where the sphere clears the
  // axis, (a² + ρ²)/(2a) where it straddles it.
  const double meanRho = rho >= a ? rho : (a * a + rho * rho) / (2.0 * a);
  const double profile = slope * meanRho;
  const double slip = 1.5 * std::abs(slipSpeed_m_per_s) / a;
  return std::hypot(profile, slip);
}

} // namespace mrnav
