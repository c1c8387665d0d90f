#include "BesselComplex.h"

#include "PhysicalConstants.h"

#include <cmath>
#include <stdexcept>

namespace mrnav {

namespace {

using Complex = std::complex<double>;

constexpr double kPi = constants::pi;
constexpr double kSeriesLimit = 4.0;
constexpr double kAsymptoticLimit = 17.0;

// Ascending series; at |z| <= 4 the largest term is below 2.5 times the sum's
// scale, so rounding stays near machine precision.
BesselJ01 powerSeries(Complex z)
{
  const Complex q = -0.25 * z * z;
  Complex term0 = 1.0;     // (q^k)/(k!)^2
  Complex term1 = 0.5 * z; // (z/2) q^k/(k!(k+1)!)
  Complex sum0 = term0, sum1 = term1;
  for (int k = 1; k < 100; ++k) {
    term0 *= q / double(k * k);
    term1 *= q / double(k * (k + 1));
    sum0 += term0;
    sum1 += term1;
    // Squared magnitudes: std::abs goes through hypot, which would dominate.
    if (std::norm(term0) <= 1e-34 * std::norm(sum0) &&
        std::norm(term1) <= 1e-34 * std::norm(sum1)) {
      break;
    }
  }
  return { sum0, sum1 };
}

// Miller's algorithm: J_n is the minimal solution of the three-term recurrence
// for n > |z|, so recurring downwards from a high start converges on it up to a
// constant factor, fixed by a generating-function identity.
BesselJ01 backwardRecurrenceScaled(Complex z)
{
  const double r = std::abs(z);
  // Start index checked against AMOS to 1e-14 over 4 < |z| < 17
  // (test_bessel_complex); r + 8 + sqrt(10 r) was too low.
  int start = static_cast<int>(r + 12.0 + std::sqrt(40.0 * r));
  start += start % 2;
  // exp(i s z) = J0 + 2 sum (i s)^n Jn; pick s so that |exp(i s z)| =
  // exp(|Im z|), the size of the J_n, which avoids cancellation in the sum.
  const double s = z.imag() < 0.0 ? 1.0 : -1.0;
  const Complex unit(0.0, s);
  Complex next = 0.0, current = 1e-30, previous;
  Complex sum = 0.0;
  Complex j1 = 0.0;
  // (i s)^n by cycling through the four powers.
  const Complex powers[4] = { 1.0, unit, -1.0, -unit };
  const Complex twoOverZ = 2.0 / z;
  for (int n = start; n >= 1; --n) {
    previous = double(n) * twoOverZ * current - next;
    next = current;
    current = previous;
    if (n - 1 >= 1) {
      sum += 2.0 * powers[(n - 1) % 4] * current;
    }
    if (n - 1 == 1) {
      j1 = current;
    }
    if (std::norm(current) > 1e250) {
      current *= 1e-250;
      next *= 1e-250;
      sum *= 1e-250;
      j1 *= 1e-250;
    }
  }
  sum += current; // n = 0 term
  // exp(i s z) exp(-|Im z|) = exp(i s Re z) by the choice of s.
  const Complex normalisedExp = std::exp(Complex(0.0, s * z.real()));
  const Complex factor = normalisedExp / sum;
  return { current * factor, j1 * factor };
}

// Hankel's expansion for Re z >= 0, scaled by exp(-|Im z|).
Complex asymptoticScaled(int order, Complex z)
{
  const double mu = 4.0 * order * order;
  const Complex inverseZ = 1.0 / z;
  Complex p = 1.0, q = 0.0, term = 1.0;
  double previousMagnitude = 1.0; // squared magnitudes throughout
  for (int k = 1; k < 200; ++k) {
    term *= (mu - double((2 * k - 1) * (2 * k - 1))) / (8.0 * k) * inverseZ;
    const double magnitude = std::norm(term);
    if (magnitude >= previousMagnitude) {
      break; // past the smallest term: the series only diverges from here
    }
    // a_k/z^k goes to Q (odd k) or P (even k) with alternating signs.
    const double sign = ((k / 2) % 2 == 0) ? 1.0 : -1.0;
    if (k % 2 == 1) {
      q += sign * term;
    } else {
      p += sign * term;
    }
    if (magnitude < 1e-34) {
      break;
    }
    previousMagnitude = magnitude;
  }
  const Complex chi = z - (0.5 * order + 0.25) * kPi;
  // cos and sin of chi times exp(-|Im z|), each exponential bounded by 1.
  const double absIm = std::abs(z.imag());
  const Complex ePlus = std::exp(Complex(-chi.imag() - absIm, chi.real()));  // e^{i chi}
  const Complex eMinus = std::exp(Complex(chi.imag() - absIm, -chi.real())); // e^{-i chi}
  const Complex cosChi = 0.5 * (ePlus + eMinus);
  const Complex sinChi = (ePlus - eMinus) / Complex(0.0, 2.0);
  return std::sqrt(2.0 / (kPi * z)) * (p * cosChi - q * sinChi);
}

void requireFinite(Complex z)
{
  if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) {
    throw std::invalid_argument("Bessel J0/J1: argument is not finite (NaN or infinity)");
  }
}

} // namespace

BesselJ01 besselJ01Scaled(Complex z)
{
  requireFinite(z);
  const double r = std::abs(z);
  if (r <= kSeriesLimit) {
    BesselJ01 j = powerSeries(z);
    const double scale = std::exp(-std::abs(z.imag()));
    return { j.j0 * scale, j.j1 * scale };
  }
  if (r < kAsymptoticLimit) {
    return backwardRecurrenceScaled(z);
  }
  // J0 is even and J1 odd, so the left half-plane maps onto the right one.
  if (z.real() < 0.0) {
    return { asymptoticScaled(0, -z), -asymptoticScaled(1, -z) };
  }
  return { asymptoticScaled(0, z), asymptoticScaled(1, z) };
}

Complex besselJ0Scaled(Complex z)
{
  return besselJ01Scaled(z).j0;
}

Complex besselJ1Scaled(Complex z)
{
  return besselJ01Scaled(z).j1;
}

Complex besselJ0(Complex z)
{
  return besselJ0Scaled(z) * std::exp(std::abs(z.imag()));
}

Complex besselJ1(Complex z)
{
  return besselJ1Scaled(z) * std::exp(std::abs(z.imag()));
}

} // namespace mrnav
