// Bessel functions of the first kind, orders 0 and 1, of complex argument.
// Womersley flow needs them at z = i^{3/2} alpha rho/R with alpha up to a few
// tens, where they grow like exp(|Im z|); the scaled forms keep that factor
// out so that ratios can be formed at any alpha without overflow.
//
// Method (relative accuracy about 1e-14 against SciPy/AMOS, tested to 1e-10):
//   |z| <= 4        power series (no significant cancellation there);
//   4 < |z| < 17    Miller's backward recurrence, normalised with
//                   exp(+-iz) = J0 + 2 sum (+-i)^n Jn, the sign chosen so that
//                   the normalising sum has the size of the terms;
//   |z| >= 17       Hankel's asymptotic expansion, truncated at its smallest
//                   term (error below exp(-2|z|) ~ 1e-15).
#pragma once

#include <complex>

namespace mrnav {

std::complex<double> besselJ0(std::complex<double> z);
std::complex<double> besselJ1(std::complex<double> z);

// J_n(z) exp(-|Im z|), as SciPy's jve: bounded by about 1/sqrt(|z|) for large
// |z| in every direction.
std::complex<double> besselJ0Scaled(std::complex<double> z);
std::complex<double> besselJ1Scaled(std::complex<double> z);

// Both orders at once (they share all the work); scaled as above.
struct BesselJ01
{
  std::complex<double> j0;
  std::complex<double> j1;
};
BesselJ01 besselJ01Scaled(std::complex<double> z);

} // namespace mrnav
