#include "LumenCentering.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrnav {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct CircleFit
{
  Eigen::Vector2d centre;
  double radius = 0.0;
  bool ok = false;
};

// Kasa's algebraic fit: x^2 + y^2 + D x + E y + F = 0 in least squares.
CircleFit FitCircle(const std::vector<Eigen::Vector2d>& points)
{
  CircleFit fit;
  if (points.size() < 5) {
    return fit;
  }
  Eigen::MatrixXd A(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t n = 0; n < points.size(); ++n) {
    A(n, 0) = points[n].x();
    A(n, 1) = points[n].y();
    A(n, 2) = 1.0;
    b(n) = -points[n].squaredNorm();
  }
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
  fit.centre = Eigen::Vector2d(-0.5 * x[0], -0.5 * x[1]);
  const double r2 = fit.centre.squaredNorm() - x[2];
  fit.ok = r2 > 0.0 && std::isfinite(r2);
  fit.radius = fit.ok ? std::sqrt(r2) : 0.0;
  return fit;
}

// Distance along `ray` from `centre` to the first fall below the threshold;
// negative when the wall is not found within `maxLength`.
double FindWall(const VoxelGrid& grid,
                VoxelValues image,
                double threshold,
                const Eigen::Vector3d& centre,
                const Eigen::Vector3d& ray,
                double step,
                double maxLength)
{
  double previous = SampleTrilinear(grid, image, centre);
  if (previous < threshold) {
    return -1.0;
  }
  for (double r = step; r <= maxLength; r += step) {
    const double value = SampleTrilinear(grid, image, centre + r * ray);
    if (value < threshold) {
      return r - step * (threshold - value) / (previous - value);
    }
    previous = value;
  }
  return -1.0;
}

std::vector<Eigen::Vector3d> Tangents(const std::vector<Eigen::Vector3d>& points)
{
  std::vector<Eigen::Vector3d> tangents(points.size(), Eigen::Vector3d::UnitZ());
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    // A wide stencil follows the vessel rather than voxel-scale zigzags.
    const std::size_t a = i >= 3 ? i - 3 : 0;
    const std::size_t b = std::min(n - 1, i + 3);
    const Eigen::Vector3d d = points[b] - points[a];
    if (d.norm() > 0.0) {
      tangents[i] = d.normalized();
    } else if (i > 0) {
      tangents[i] = tangents[i - 1];
    }
  }
  return tangents;
}

} // namespace

CenteredPath CenterPathInLumen(const VoxelGrid& grid,
                               VoxelValues image,
                               double threshold,
                               const std::vector<Eigen::Vector3d>& path,
                               const std::vector<double>& radiusGuess,
                               const LumenCenteringParameters& p)
{
  if (path.size() != radiusGuess.size()) {
    throw std::invalid_argument("lumen centering: one radius guess per point is needed");
  }
  if (static_cast<std::int64_t>(image.size()) != grid.VoxelCount()) {
    throw std::invalid_argument("lumen centering: the image does not match the grid");
  }
  CenteredPath result{ path, radiusGuess, std::vector<bool>(path.size(), false) };
  const double step = 0.1 * grid.spacing.minCoeff();
  const double floorRadius = 0.5 * grid.spacing.minCoeff();

  for (int iteration = 0; iteration < p.iterations; ++iteration) {
    const std::vector<Eigen::Vector3d> tangents = Tangents(result.points);
    for (std::size_t n = 0; n < result.points.size(); ++n) {
      const Eigen::Vector3d u = tangents[n].unitOrthogonal();
      const Eigen::Vector3d v = tangents[n].cross(u);
      const Eigen::Vector3d centre = result.points[n];
      const double maxLength = p.maxRadiusFactor * std::max(result.radius[n], 2.0 * floorRadius);
      std::vector<Eigen::Vector2d> wall;
      for (int r = 0; r < p.rays; ++r) {
        const double angle = 2.0 * kPi * r / p.rays;
        const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
        const double distance = FindWall(
          grid, image, threshold, centre, direction.x() * u + direction.y() * v, step, maxLength);
        if (distance > 0.0) {
          wall.push_back(distance * direction);
        }
      }
      CircleFit fit = FitCircle(wall);
      if (fit.ok) {
        std::vector<Eigen::Vector2d> inliers;
        for (const Eigen::Vector2d& w : wall) {
          if (std::abs((w - fit.centre).norm() - fit.radius) <= p.outlierFraction * fit.radius) {
            inliers.push_back(w);
          }
        }
        fit = FitCircle(inliers);
        fit.ok = fit.ok && inliers.size() >= static_cast<std::size_t>(p.rays / 2);
      }
      // A fit whose centre leaves the old circle is a branch or a neighbour.
      if (fit.ok && fit.centre.norm() < std::max(result.radius[n], floorRadius)) {
        result.points[n] = centre + fit.centre.x() * u + fit.centre.y() * v;
        result.radius[n] = std::max(fit.radius, floorRadius);
        result.fitted[n] = true;
      }
    }
    if (p.smoothing > 0.0 && result.points.size() > 2) {
      std::vector<Eigen::Vector3d> smoothed = result.points;
      for (std::size_t n = 1; n + 1 < result.points.size(); ++n) {
        smoothed[n] = (1.0 - 2.0 * p.smoothing) * result.points[n] +
                      p.smoothing * (result.points[n - 1] + result.points[n + 1]);
      }
      result.points = std::move(smoothed);
    }
  }
  return result;
}

namespace {

/// Gaussian average of `values` about index k, kernel `sigma` in arc length,
/// over the neighbours within `half` of it.
template<typename T>
T averageAlongPath(const std::vector<T>& values,
                   const std::vector<double>& arc,
                   std::size_t k,
                   double sigma,
                   double half)
{
  T sum = values[k];
  double weights = 1.0;
  for (std::size_t m = k; m-- > 0 && arc[k] - arc[m] <= half;) {
    const double w = std::exp(-0.5 * std::pow((arc[k] - arc[m]) / sigma, 2));
    sum += w * values[m];
    weights += w;
  }
  for (std::size_t m = k + 1; m < values.size() && arc[m] - arc[k] <= half; ++m) {
    const double w = std::exp(-0.5 * std::pow((arc[m] - arc[k]) / sigma, 2));
    sum += w * values[m];
    weights += w;
  }
  return sum / weights;
}

} // namespace

namespace {

/// One pass of the points' smoothing. The points are reflected through each
/// end point, p(-s) = 2 p(0) - p(s): every point gets its whole window, the
/// pairs about an end point average to it (it stays), and the jitter next to
/// the ends is smoothed as well.
std::vector<Eigen::Vector3d> smoothPoints(const std::vector<Eigen::Vector3d>& points,
                                          const std::vector<double>& arc,
                                          const std::vector<double>& sigma)
{
  const std::size_t n = points.size();
  const double reach = 3.0 * *std::max_element(sigma.begin(), sigma.end());
  std::vector<Eigen::Vector3d> extended;
  std::vector<double> extendedArc;
  for (std::size_t m = n - 1; m > 0; --m) {
    if (arc[m] <= reach) {
      extended.push_back(2.0 * points.front() - points[m]);
      extendedArc.push_back(-arc[m]);
    }
  }
  const std::size_t first = extended.size();
  extended.insert(extended.end(), points.begin(), points.end());
  extendedArc.insert(extendedArc.end(), arc.begin(), arc.end());
  for (std::size_t m = n - 1; m-- > 0 && arc.back() - arc[m] <= reach;) {
    extended.push_back(2.0 * points.back() - points[m]);
    extendedArc.push_back(2.0 * arc.back() - arc[m]);
  }
  std::vector<Eigen::Vector3d> smoothed(n);
  for (std::size_t k = 0; k < n; ++k) {
    smoothed[k] = averageAlongPath(extended, extendedArc, first + k, sigma[k], 3.0 * sigma[k]);
  }
  return smoothed;
}

} // namespace

void SmoothAlongPath(CenteredPath& path, double sigma, double radiusFraction)
{
  const std::size_t n = path.points.size();
  if (!(sigma > 0.0) || n < 3) {
    return;
  }
  std::vector<double> arc(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    arc[k] = arc[k - 1] + (path.points[k] - path.points[k - 1]).norm();
  }
  // The kernel must itself vary slowly along the path: a kernel that jumps
  // with a noisy radius would move neighbouring points by different amounts
  // and put kinks into the path. It follows the radius averaged over twice
  // its own length.
  std::vector<double> pointSigma(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double local = std::max(sigma, radiusFraction * path.radius[k]);
    const double half = std::min({ 6.0 * local, arc[k], arc.back() - arc[k] });
    pointSigma[k] =
      std::max(sigma, radiusFraction * averageAlongPath(path.radius, arc, k, 2.0 * local, half));
  }
  // Twicing (Tukey), 2 S(p) - S(S(p)): a Gaussian S alone pulls a bend of
  // curvature k inwards by about k sigma^2 / 2, which wide kernels make
  // larger than the tolerance of the centre line; twicing leaves the bend
  // (its error falls to the square of S's) and removes the jitter as well.
  const std::vector<Eigen::Vector3d> once = smoothPoints(path.points, arc, pointSigma);
  const std::vector<Eigen::Vector3d> twice = smoothPoints(once, arc, pointSigma);
  std::vector<double> radius(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d point = 2.0 * once[k] - twice[k];
    // Radii are not reflected: the window shrinks symmetrically at the ends.
    const double half = std::min({ 3.0 * sigma, arc[k], arc.back() - arc[k] });
    const double shift = (point - path.points[k]).norm();
    radius[k] = std::max(averageAlongPath(path.radius, arc, k, sigma, half) - shift, 0.0);
    path.points[k] = point;
  }
  path.radius = std::move(radius);
}

} // namespace mrnav
