// The recursive Gaussian against the Gaussian itself: its impulse response
// has the Gaussian's mass, variance and shape (to 0.1 % of the peak); constants and ramps pass
// through; axes left at 0 are untouched; and a noisy field smoothed by it
// matches the direct convolution with the sampled kernel.
#include "RecursiveGaussian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

namespace {

using mrnav::VoxelGrid;

VoxelGrid Line(int n)
{
  VoxelGrid grid;
  grid.dimensions = { n, 1, 1 };
  return grid;
}

class ImpulseResponse : public ::testing::TestWithParam<double>
{};

TEST_P(ImpulseResponse, IsTheGaussianOfThatSigma)
{
  const double sigma = GetParam();
  const int n = 801, centre = 400;
  std::vector<float> values(n, 0.0f);
  values[centre] = 1.0f;
  mrnav::RecursiveGaussian(Line(n), values, { sigma, 0.0, 0.0 });
  double mass = 0.0, variance = 0.0, worst = 0.0;
  const double peak = 1.0 / (std::sqrt(2.0 * M_PI) * sigma);
  for (int i = 0; i < n; ++i) {
    const double x = i - centre;
    mass += values[i];
    variance += x * x * values[i];
    worst = std::max(worst, std::abs(values[i] - peak * std::exp(-0.5 * x * x / (sigma * sigma))));
  }
  EXPECT_NEAR(mass, 1.0, 1e-4);
  EXPECT_NEAR(std::sqrt(variance), sigma, 0.005 * sigma);
  EXPECT_LT(worst, 1e-3 * peak) << "largest difference from the Gaussian, sigma " << sigma;
}

INSTANTIATE_TEST_SUITE_P(Sigmas,
                         ImpulseResponse,
                         ::testing::Values(1.0, 2.0, 4.0, 6.5, 12.0, 30.0));

TEST(RecursiveGaussian, ConstantsAndRampsPassThrough)
{
  VoxelGrid grid;
  grid.dimensions = { 60, 50, 40 };
  std::vector<float> constant(grid.VoxelCount(), 7.5f);
  mrnav::RecursiveGaussian(grid, constant, { 5.0, 6.0, 4.0 });
  for (float v : constant) {
    ASSERT_NEAR(v, 7.5f, 1e-4f);
  }
  // A ramp along x stays the ramp far from the ends (a Gaussian keeps linear
  // functions; near the ends the continued border value bends it).
  std::vector<float> ramp(grid.VoxelCount());
  for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
    ramp[v] = static_cast<float>(grid.Ijk(v)[0]);
  }
  mrnav::RecursiveGaussian(grid, ramp, { 4.0, 4.0, 4.0 });
  for (int i = 25; i < 35; ++i) {
    EXPECT_NEAR(ramp[grid.Index(i, 25, 20)], i, 0.01) << "x = " << i;
  }
}

TEST(RecursiveGaussian, AnAxisAtZeroIsLeftAlone)
{
  VoxelGrid grid;
  grid.dimensions = { 31, 31, 9 };
  std::vector<float> values(grid.VoxelCount(), 0.0f);
  values[grid.Index(15, 15, 4)] = 1.0f;
  mrnav::RecursiveGaussian(grid, values, { 4.0, 5.0, 0.0 });
  double other = 0.0, own = 0.0;
  for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
    (grid.Ijk(v)[2] == 4 ? own : other) += values[v];
  }
  EXPECT_EQ(other, 0.0);
  EXPECT_NEAR(own, 1.0, 5e-3); // a few thousandths leave the 31-voxel plane
  // Separable: the plane is the product of the two lines' responses.
  std::vector<float> x(31, 0.0f), y(31, 0.0f);
  x[15] = y[15] = 1.0f;
  mrnav::RecursiveGaussian(Line(31), x, { 4.0, 0.0, 0.0 });
  mrnav::RecursiveGaussian(Line(31), y, { 5.0, 0.0, 0.0 });
  for (int j = 0; j < 31; j += 5) {
    for (int i = 0; i < 31; i += 5) {
      EXPECT_NEAR(values[grid.Index(i, j, 4)], x[i] * y[j], 1e-6);
    }
  }
}

TEST(RecursiveGaussian, MatchesTheDirectConvolutionOnANoisyField)
{
  VoxelGrid grid;
  grid.dimensions = { 64, 48, 32 };
  std::mt19937 random(5);
  std::normal_distribution<float> noise(100.0f, 20.0f);
  std::vector<float> values(grid.VoxelCount());
  for (float& v : values) {
    v = noise(random);
  }
  // A bright tube, as in an angiogram.
  for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
    const auto ijk = grid.Ijk(v);
    if (std::hypot(ijk[0] - 32.0, ijk[1] - 24.0) < 6.0) {
      values[v] += 800.0f;
    }
  }
  const std::array<double, 3> sigma = { 5.0, 4.0, 4.5 };
  std::vector<float> recursive = values;
  mrnav::RecursiveGaussian(grid, recursive, sigma);
  // The sampled kernel to 5 sigma, the border value continued.
  std::vector<float> direct = values;
  for (int axis = 0; axis < 3; ++axis) {
    const int radius = static_cast<int>(std::ceil(5.0 * sigma[axis]));
    std::vector<double> kernel(2 * radius + 1);
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k) {
      sum += kernel[k + radius] = std::exp(-0.5 * k * k / (sigma[axis] * sigma[axis]));
    }
    const std::vector<float> source = direct;
    for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
      auto ijk = grid.Ijk(v);
      const int at = ijk[axis];
      double out = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        ijk[axis] = std::clamp(at + k, 0, grid.dimensions[axis] - 1);
        out += kernel[k + radius] * source[grid.Index(ijk[0], ijk[1], ijk[2])];
      }
      direct[v] = static_cast<float>(out / sum);
    }
  }
  double worst = 0.0;
  for (std::int64_t v = 0; v < grid.VoxelCount(); ++v) {
    worst = std::max(worst, static_cast<double>(std::abs(recursive[v] - direct[v])));
  }
  EXPECT_LT(worst, 0.01 * 800.0) << "largest difference, against a contrast of 800";
}

TEST(RecursiveGaussian, ThreadsGiveTheSerialAnswer)
{
  VoxelGrid grid;
  grid.dimensions = { 40, 30, 20 };
  std::mt19937 random(9);
  std::uniform_real_distribution<float> uniform(0.0f, 1000.0f);
  std::vector<float> serial(grid.VoxelCount());
  for (float& v : serial) {
    v = uniform(random);
  }
  std::vector<float> threaded = serial;
  mrnav::RecursiveGaussian(grid, serial, { 3.0, 4.0, 5.0 });
  mrnav::RecursiveGaussian(
    grid,
    threaded,
    { 3.0, 4.0, 5.0 },
    [](std::int64_t count, const std::function<void(std::int64_t, std::int64_t)>& body) {
      std::thread first(body, 0, count / 3);
      std::thread second(body, count / 3, count);
      first.join();
      second.join();
    });
  EXPECT_EQ(serial, threaded);
}

TEST(RecursiveGaussian, RefusesWhatItCannotDo)
{
  std::vector<float> values(10, 1.0f);
  EXPECT_THROW(mrnav::RecursiveGaussian(Line(11), values, { 4.0, 0.0, 0.0 }),
               std::invalid_argument);
  EXPECT_THROW(mrnav::RecursiveGaussian(Line(10), values, { 0.2, 0.0, 0.0 }),
               std::invalid_argument);
  EXPECT_THROW(mrnav::RecursiveGaussian(Line(10), values, { NAN, 0.0, 0.0 }),
               std::invalid_argument);
}

} // namespace
