// Complex J0/J1 against SciPy (AMOS) reference values written by
// make_bessel_reference.py, against tabulated Kelvin functions, and against
// identities that hold exactly.
#include "BesselComplex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Complex = std::complex<double>;
const Complex kWomersleyDirection = std::polar(1.0, 0.75 * 3.14159265358979323846);

struct Reference
{
  std::vector<std::array<double, 6>> bessel;
  std::vector<std::array<double, 3>> kelvin;
};

Reference readReference()
{
  const std::string path = std::string(MRNAV_TEST_DIR) + "/data/bessel_reference.txt";
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot open " + path);
  }
  Reference ref;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream words(line);
    if (line.rfind("kelvin", 0) == 0) {
      std::string tag;
      std::array<double, 3> k{};
      words >> tag >> k[0] >> k[1] >> k[2];
      ref.kelvin.push_back(k);
    } else {
      std::array<double, 6> b{};
      for (double& v : b) {
        words >> v;
      }
      ref.bessel.push_back(b);
    }
  }
  return ref;
}

TEST(BesselComplex, MatchesScipyScaledValuesEverywhere)
{
  const Reference ref = readReference();
  ASSERT_EQ(ref.bessel.size(), 395u);
  double worst = 0.0;
  for (const auto& row : ref.bessel) {
    const Complex z(row[0], row[1]);
    const Complex j0(row[2], row[3]), j1(row[4], row[5]);
    const mrnav::BesselJ01 got = mrnav::besselJ01Scaled(z);
    // Relative to the function's envelope (|J| exp(-|Im z|) ~ 1/sqrt|z|):
    // on the real axis the zeros make a pure relative error meaningless.
    const double envelope = std::min(1.0, 1.0 / std::sqrt(std::abs(z)));
    const double e0 = std::abs(got.j0 - j0) / std::max(std::abs(j0), envelope);
    const double e1 = std::abs(got.j1 - j1) / std::max(std::abs(j1), envelope);
    worst = std::max({ worst, e0, e1 });
    EXPECT_LT(e0, 1e-10) << "J0 at z = " << z;
    EXPECT_LT(e1, 1e-10) << "J1 at z = " << z;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(BesselComplex, WomersleyRayIsRelativelyAccurate)
{
  // Off the real axis there are no zeros, so hold every point to a plain
  // relative error, unscaled values included.
  const Reference ref = readReference();
  int checked = 0;
  for (const auto& row : ref.bessel) {
    const Complex z(row[0], row[1]);
    if (std::abs(std::arg(z) - 0.75 * 3.14159265358979323846) > 1e-12) {
      continue;
    }
    const double grow = std::exp(std::abs(z.imag()));
    const Complex j0 = Complex(row[2], row[3]) * grow, j1 = Complex(row[4], row[5]) * grow;
    EXPECT_LT(std::abs(mrnav::besselJ0(z) - j0), 1e-10 * std::abs(j0)) << z;
    EXPECT_LT(std::abs(mrnav::besselJ1(z) - j1), 1e-10 * std::abs(j1)) << z;
    ++checked;
  }
  EXPECT_EQ(checked, 120);
}

TEST(BesselComplex, KelvinFunctions)
{
  // Tabulated values (Abramowitz & Stegun table 9.12, 8 digits).
  const Complex j1 = mrnav::besselJ0(1.0 * kWomersleyDirection);
  EXPECT_NEAR(j1.real(), 0.98438178, 5e-9);
  EXPECT_NEAR(j1.imag(), 0.24956604, 5e-9);
  const Complex j5 = mrnav::besselJ0(5.0 * kWomersleyDirection);
  EXPECT_NEAR(j5.real(), -6.23008248, 5e-9);
  EXPECT_NEAR(j5.imag(), 0.11603438, 5e-9);

  const Reference ref = readReference();
  ASSERT_EQ(ref.kelvin.size(), 81u);
  for (const auto& k : ref.kelvin) {
    const Complex j = mrnav::besselJ0(k[0] * kWomersleyDirection);
    const double scale = std::hypot(k[1], k[2]);
    EXPECT_NEAR(j.real(), k[1], 1e-10 * scale) << "ber(" << k[0] << ")";
    EXPECT_NEAR(j.imag(), k[2], 1e-10 * scale) << "bei(" << k[0] << ")";
  }
}

TEST(BesselComplex, SymmetriesAndSmallArguments)
{
  EXPECT_EQ(mrnav::besselJ0(0.0), Complex(1.0, 0.0));
  EXPECT_EQ(mrnav::besselJ1(0.0), Complex(0.0, 0.0));
  // J1(z) ~ z/2 - z^3/16 as z -> 0.
  const Complex tiny(1e-6, 2e-6);
  EXPECT_LT(std::abs(mrnav::besselJ1(tiny) - (0.5 * tiny - tiny * tiny * tiny / 16.0)), 1e-22);
  for (const Complex z : { Complex(3.0, 1.0), Complex(8.0, -5.0), Complex(25.0, 12.0) }) {
    // J0 even, J1 odd, both real on the real axis: J(conj z) = conj J(z).
    EXPECT_LT(std::abs(mrnav::besselJ0(-z) - mrnav::besselJ0(z)),
              1e-13 * std::abs(mrnav::besselJ0(z)));
    EXPECT_LT(std::abs(mrnav::besselJ1(-z) + mrnav::besselJ1(z)),
              1e-13 * std::abs(mrnav::besselJ1(z)));
    EXPECT_LT(std::abs(mrnav::besselJ0(std::conj(z)) - std::conj(mrnav::besselJ0(z))),
              1e-13 * std::abs(mrnav::besselJ0(z)));
  }
}

TEST(BesselComplex, WronskianLikeIdentityAcrossMethodSwitches)
{
  // d/dz [z J1(z)] = z J0(z): check by central differences on both sides of
  // |z| = 4 and |z| = 17, where the method changes, so a seam would show.
  for (double r : { 3.9, 4.1, 16.9, 17.1, 30.0 }) {
    const Complex z = r * kWomersleyDirection;
    const double h = 1e-4;
    const Complex zp = z + h, zm = z - h;
    const Complex derivative = (zp * mrnav::besselJ1(zp) - zm * mrnav::besselJ1(zm)) / (2.0 * h);
    const Complex expected = z * mrnav::besselJ0(z);
    EXPECT_LT(std::abs(derivative - expected), 1e-7 * std::abs(expected)) << "|z| = " << r;
  }
}

TEST(BesselComplex, LargeArgumentsStayFiniteWhenScaled)
{
  const Complex z = 2000.0 * kWomersleyDirection; // exp(|Im z|) overflows
  const mrnav::BesselJ01 j = mrnav::besselJ01Scaled(z);
  EXPECT_TRUE(std::isfinite(std::abs(j.j0)));
  // Leading asymptotics along this ray: |J0| exp(-|Im z|) -> 1/sqrt(2 pi |z|).
  EXPECT_NEAR(std::abs(j.j0), 1.0 / std::sqrt(2.0 * 3.14159265358979323846 * 2000.0), 1e-5);
  EXPECT_THROW(mrnav::besselJ0(Complex(std::numeric_limits<double>::quiet_NaN(), 0.0)),
               std::invalid_argument);
}

} // namespace
