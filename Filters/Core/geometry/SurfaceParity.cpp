#include "SurfaceParity.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace mrnav {

namespace {

/// Twice the signed area of (a, b, p): > 0 when p is left of a -> b.
double Orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p)
{
  return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
}

} // namespace

std::vector<unsigned char> InsideByParity(const std::vector<Eigen::Vector3d>& points,
                                          const std::vector<std::array<int, 3>>& triangles,
                                          const ParityGrid& grid)
{
  const int line = grid.lineAxis;
  if (line < 0 || line > 2 || !(grid.voxelSize > 0.0) || grid.dimensions[0] < 1 ||
      grid.dimensions[1] < 1 || grid.dimensions[2] < 1) {
    throw std::invalid_argument("inside by parity: the grid needs a line axis 0-2, a positive "
                                "voxel size and at least one voxel along each axis");
  }
  const int u = line == 0 ? 1 : 0, w = line == 2 ? 1 : 2;
  const double h = grid.voxelSize;
  // The lines pass a hair beside the voxel centres (irrational fractions of
  // a voxel), so that a vertex exactly on a centre line, as the surface's
  // extreme points are on a grid made from its bounds, is not met exactly.
  const Eigen::Vector2d beside(1e-7 * std::sqrt(2.0), 1e-7 * std::sqrt(3.0)); // in voxels
  const auto project = [&](const Eigen::Vector3d& p) -> Eigen::Vector2d {
    return Eigen::Vector2d(p[u] - grid.origin[u], p[w] - grid.origin[w]) / h;
  };

  // (line, depth) of every crossing.
  std::vector<std::pair<std::int64_t, double>> crossings;
  for (const auto& triangle : triangles) {
    for (int index : triangle) {
      if (index < 0 || static_cast<std::size_t>(index) >= points.size()) {
        throw std::invalid_argument("inside by parity: a triangle's point index is out of range");
      }
    }
    const Eigen::Vector2d q[3] = { project(points[triangle[0]]),
                                   project(points[triangle[1]]),
                                   project(points[triangle[2]]) };
    const double area = Orient(q[0], q[1], q[2]);
    if (area == 0.0 || !std::isfinite(area)) {
      continue; // seen edge-on from the lines: no line crosses it
    }
    const double side = area > 0.0 ? 1.0 : -1.0;
    // The lines the projection's box covers, clamped before the conversion
    // (a far-away triangle's bounds do not fit an int).
    const auto firstLine = [](double low, int count) {
      return static_cast<int>(std::clamp(std::ceil(low - 1e-6), 0.0, static_cast<double>(count)));
    };
    const auto lastLine = [](double high, int count) {
      return static_cast<int>(
        std::clamp(std::floor(high + 1e-6), -1.0, static_cast<double>(count - 1)));
    };
    const int lowA = firstLine(std::min({ q[0].x(), q[1].x(), q[2].x() }), grid.dimensions[u]);
    const int highA = lastLine(std::max({ q[0].x(), q[1].x(), q[2].x() }), grid.dimensions[u]);
    const int lowB = firstLine(std::min({ q[0].y(), q[1].y(), q[2].y() }), grid.dimensions[w]);
    const int highB = lastLine(std::max({ q[0].y(), q[1].y(), q[2].y() }), grid.dimensions[w]);
    for (int b = lowB; b <= highB; ++b) {
      for (int a = lowA; a <= highA; ++a) {
        const Eigen::Vector2d p = Eigen::Vector2d(a, b) + beside;
        double barycentric[3];
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) {
          const int from = k, to = (k + 1) % 3, third = (k + 2) % 3;
          // Each edge is evaluated from its lower point index, so the two
          // triangles that share it compute the very same number.
          const bool forward = triangle[from] < triangle[to];
          const Eigen::Vector2d& first = forward ? q[from] : q[to];
          const Eigen::Vector2d& second = forward ? q[to] : q[from];
          const double canonical = Orient(first, second, p);
          const double directed = forward ? canonical : -canonical;
          if (canonical == 0.0) {
            // On the edge: it belongs to the triangle on its left side.
            inside = Orient(first, second, q[third]) > 0.0;
          } else {
            inside = side * directed > 0.0;
          }
          barycentric[third] = directed / area;
        }
        if (!inside) {
          continue;
        }
        const double depth = barycentric[0] * points[triangle[0]][line] +
                             barycentric[1] * points[triangle[1]][line] +
                             barycentric[2] * points[triangle[2]][line];
        if (std::isfinite(depth)) { // a NaN would break the sort's ordering
          crossings.emplace_back(a + static_cast<std::int64_t>(grid.dimensions[u]) * b, depth);
        }
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());

  const std::int64_t strides[3] = {
    1, grid.dimensions[0], static_cast<std::int64_t>(grid.dimensions[0]) * grid.dimensions[1]
  };
  std::vector<unsigned char> inside(static_cast<std::size_t>(strides[2]) * grid.dimensions[2], 0);
  for (std::size_t first = 0; first < crossings.size();) {
    std::size_t last = first;
    while (last < crossings.size() && crossings[last].first == crossings[first].first) {
      ++last;
    }
    const std::int64_t a = crossings[first].first % grid.dimensions[u];
    const std::int64_t b = crossings[first].first / grid.dimensions[u];
    const std::int64_t start = a * strides[u] + b * strides[w];
    std::size_t passed = first;
    for (int c = 0; c < grid.dimensions[line]; ++c) {
      const double along = grid.origin[line] + c * h;
      while (passed < last && crossings[passed].second < along) {
        ++passed;
      }
      inside[start + c * strides[line]] = (passed - first) % 2;
    }
    first = last;
  }
  return inside;
}

} // namespace mrnav
