#include "RecursiveGaussian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace mrnav {

namespace {

/// Deriche's fourth-order filter: a causal and an anticausal recursion of
/// four terms each whose sum, times `scale`, is the Gaussian.
struct Coefficients
{
  std::array<double, 4> n{}; ///< causal input weights, x[i] .. x[i-3]
  std::array<double, 4> m{}; ///< anticausal input weights, x[i+1] .. x[i+4]
  std::array<double, 4> d{}; ///< feedback weights (both directions), y[i-1] .. y[i-4]
  double scale = 1.0;        ///< makes the response sum to 1
  double causalSteady = 0.0; ///< causal output per unit of a constant input
  double anticausalSteady = 0.0;
};

Coefficients Deriche(double sigma)
{
  // Deriche's fit of the Gaussian by two damped cosines (INRIA RR-1893).
  const double a0 = 1.680, a1 = 3.735, b0 = 1.783, b1 = 1.723;
  const double c0 = -0.6803, c1 = -0.2598, w0 = 0.6318, w1 = 1.9970;
  const double e0 = std::exp(-b0 / sigma), e1 = std::exp(-b1 / sigma);
  const double cos0 = std::cos(w0 / sigma), sin0 = std::sin(w0 / sigma);
  const double cos1 = std::cos(w1 / sigma), sin1 = std::sin(w1 / sigma);
  Coefficients c;
  c.n[0] = a0 + c0;
  c.n[1] = e1 * (c1 * sin1 - (c0 + 2.0 * a0) * cos1) + e0 * (a1 * sin0 - (2.0 * c0 + a0) * cos0);
  c.n[2] = 2.0 * e0 * e1 * ((a0 + c0) * cos1 * cos0 - a1 * cos1 * sin0 - c1 * cos0 * sin1) +
           c0 * e0 * e0 + a0 * e1 * e1;
  c.n[3] = e1 * e0 * e0 * (c1 * sin1 - c0 * cos1) + e0 * e1 * e1 * (a1 * sin0 - a0 * cos0);
  c.d[0] = -2.0 * e1 * cos1 - 2.0 * e0 * cos0;
  c.d[1] = 4.0 * cos1 * cos0 * e0 * e1 + e1 * e1 + e0 * e0;
  c.d[2] = -2.0 * cos0 * e0 * e1 * e1 - 2.0 * cos1 * e1 * e0 * e0;
  c.d[3] = e0 * e0 * e1 * e1;
  for (int k = 0; k < 3; ++k) {
    c.m[k] = c.n[k + 1] - c.d[k] * c.n[0];
  }
  c.m[3] = -c.d[3] * c.n[0];
  const double feedback = 1.0 + c.d[0] + c.d[1] + c.d[2] + c.d[3];
  c.causalSteady = (c.n[0] + c.n[1] + c.n[2] + c.n[3]) / feedback;
  c.anticausalSteady = (c.m[0] + c.m[1] + c.m[2] + c.m[3]) / feedback;
  c.scale = 1.0 / (c.causalSteady + c.anticausalSteady);
  return c;
}

/// `width` neighbouring lines (contiguous in memory, 1 apart) of `count`
/// samples `stride` apart, in place, side by side so that the inner loops
/// run over contiguous memory. `causal` and `anticausal` are scratch: four
/// rows of history (the border value continued) then one row per sample.
void SmoothLines(float* data,
                 std::int64_t count,
                 std::int64_t stride,
                 std::int64_t width,
                 const Coefficients& c,
                 std::vector<double>& causal,
                 std::vector<double>& anticausal)
{
  const auto rows = static_cast<std::size_t>((count + 4) * width);
  causal.resize(rows);
  anticausal.resize(rows);
  // The input row n, the border row continued beyond the line.
  const auto row = [&](std::int64_t n) {
    return data + std::clamp<std::int64_t>(n, 0, count - 1) * stride;
  };
  for (std::int64_t h = 0; h < 4; ++h) {
    for (std::int64_t x = 0; x < width; ++x) {
      causal[h * width + x] = c.causalSteady * data[x];
      anticausal[h * width + x] = c.anticausalSteady * data[(count - 1) * stride + x];
    }
  }
  // Causal, forward: row 4 + n holds y+[n].
  for (std::int64_t n = 0; n < count; ++n) {
    const float *x0 = row(n), *x1 = row(n - 1), *x2 = row(n - 2), *x3 = row(n - 3);
    double* y = &causal[(n + 4) * width];
    for (std::int64_t x = 0; x < width; ++x) {
      y[x] = c.n[0] * x0[x] + c.n[1] * x1[x] + c.n[2] * x2[x] + c.n[3] * x3[x] -
             c.d[0] * y[x - width] - c.d[1] * y[x - 2 * width] - c.d[2] * y[x - 3 * width] -
             c.d[3] * y[x - 4 * width];
    }
  }
  // Anticausal, backward: row 4 + (count - 1 - n) holds y-[n].
  for (std::int64_t n = count - 1; n >= 0; --n) {
    const float *x1 = row(n + 1), *x2 = row(n + 2), *x3 = row(n + 3), *x4 = row(n + 4);
    double* y = &anticausal[(count - 1 - n + 4) * width];
    for (std::int64_t x = 0; x < width; ++x) {
      y[x] = c.m[0] * x1[x] + c.m[1] * x2[x] + c.m[2] * x3[x] + c.m[3] * x4[x] -
             c.d[0] * y[x - width] - c.d[1] * y[x - 2 * width] - c.d[2] * y[x - 3 * width] -
             c.d[3] * y[x - 4 * width];
    }
  }
  for (std::int64_t n = 0; n < count; ++n) {
    const double* forward = &causal[(n + 4) * width];
    const double* backward = &anticausal[(count - 1 - n + 4) * width];
    float* out = data + n * stride;
    for (std::int64_t x = 0; x < width; ++x) {
      out[x] = static_cast<float>(c.scale * (forward[x] + backward[x]));
    }
  }
}

} // namespace

void RecursiveGaussian(
  const VoxelGrid& grid,
  std::vector<float>& values,
  const std::array<double, 3>& sigmaVoxels,
  const std::function<void(std::int64_t, const std::function<void(std::int64_t, std::int64_t)>&)>&
    parallelFor)
{
  if (static_cast<std::int64_t>(values.size()) != grid.VoxelCount()) {
    throw std::invalid_argument("recursive Gaussian: the values do not fill the grid");
  }
  const std::int64_t nx = grid.dimensions[0], ny = grid.dimensions[1], nz = grid.dimensions[2];
  const std::int64_t lengths[3] = { nx, ny, nz };
  const auto forRanges = [&](std::int64_t count,
                             const std::function<void(std::int64_t, std::int64_t)>& body) {
    if (parallelFor) {
      parallelFor(count, body);
    } else {
      body(0, count);
    }
  };
  for (int axis = 0; axis < 3; ++axis) {
    const double sigma = sigmaVoxels[axis];
    if (sigma == 0.0) {
      continue;
    }
    if (!std::isfinite(sigma) || sigma < 0.5) {
      throw std::invalid_argument(
        "recursive Gaussian: sigma must be 0 (no smoothing) or a finite number >= 0.5 voxel");
    }
    if (lengths[axis] < 2) {
      continue;
    }
    const Coefficients c = Deriche(sigma);
    // Independent batches of lines: rows along x; along y one z slice's
    // lines side by side; along z one y row's.
    const std::int64_t batches = axis == 0 ? ny * nz : axis == 1 ? nz : ny;
    forRanges(batches, [&](std::int64_t begin, std::int64_t end) {
      std::vector<double> causal, anticausal;
      for (std::int64_t b = begin; b < end; ++b) {
        if (axis == 0) {
          SmoothLines(&values[b * nx], nx, 1, 1, c, causal, anticausal);
        } else if (axis == 1) {
          SmoothLines(&values[b * nx * ny], ny, nx, nx, c, causal, anticausal);
        } else {
          SmoothLines(&values[b * nx], nz, nx * ny, nx, c, causal, anticausal);
        }
      }
    });
  }
}

} // namespace mrnav
