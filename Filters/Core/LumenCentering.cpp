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
                const std::vector<float>& image,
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
                               const std::vector<float>& image,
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

void SmoothAlongPath(CenteredPath& path, double sigma)
{
  const std::size_t n = path.points.size();
  if (!(sigma > 0.0) || n < 3) {
    return;
  }
  std::vector<double> arc(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    arc[k] = arc[k - 1] + (path.points[k] - path.points[k - 1]).norm();
  }
  std::vector<Eigen::Vector3d> points(n);
  std::vector<double> radius(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double half = std::min({ 3.0 * sigma, arc[k], arc.back() - arc[k] });
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double radiusSum = 0.0, weights = 0.0;
    for (std::size_t m = k; m-- > 0 && arc[k] - arc[m] <= half;) {
      const double w = std::exp(-0.5 * std::pow((arc[k] - arc[m]) / sigma, 2));
      sum += w * path.points[m];
      radiusSum += w * path.radius[m];
      weights += w;
    }
    for (std::size_t m = k; m < n && arc[m] - arc[k] <= half; ++m) {
      const double w = std::exp(-0.5 * std::pow((arc[m] - arc[k]) / sigma, 2));
      sum += w * path.points[m];
      radiusSum += w * path.radius[m];
      weights += w;
    }
    points[k] = sum / weights;
    radius[k] = radiusSum / weights;
  }
  path.points = std::move(points);
  path.radius = std::move(radius);
}

} // namespace mrnav
