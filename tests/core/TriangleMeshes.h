// Closed triangle meshes shared by the surface tests: a box and a UV sphere.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <vector>

namespace mrnav_test {

struct Mesh
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
};

/// The box [lo, hi]^3, two triangles per face.
inline Mesh Box(double lo, double hi)
{
  Mesh box;
  for (int n = 0; n < 8; ++n) {
    box.points.emplace_back(n & 1 ? hi : lo, n & 2 ? hi : lo, n & 4 ? hi : lo);
  }
  const int faces[6][4] = { { 0, 1, 3, 2 }, { 4, 6, 7, 5 }, { 0, 4, 5, 1 },
                            { 2, 3, 7, 6 }, { 0, 2, 6, 4 }, { 1, 5, 7, 3 } };
  for (const auto& f : faces) {
    box.triangles.push_back({ f[0], f[1], f[2] });
    box.triangles.push_back({ f[0], f[2], f[3] });
  }
  return box;
}

/// A UV sphere of `rings` x `segments` (poles included).
inline Mesh Sphere(const Eigen::Vector3d& centre, double radius, int rings, int segments)
{
  Mesh sphere;
  sphere.points.push_back(centre + Eigen::Vector3d(0, 0, radius));
  for (int r = 1; r < rings; ++r) {
    const double polar = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double azimuth = 2.0 * M_PI * s / segments;
      sphere.points.push_back(centre + radius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                                                std::sin(polar) * std::sin(azimuth),
                                                                std::cos(polar)));
    }
  }
  sphere.points.push_back(centre - Eigen::Vector3d(0, 0, radius));
  const int south = static_cast<int>(sphere.points.size()) - 1;
  const auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    sphere.triangles.push_back({ 0, at(1, s), at(1, s + 1) });
    sphere.triangles.push_back({ south, at(rings - 1, s + 1), at(rings - 1, s) });
    for (int r = 1; r + 1 < rings; ++r) {
      sphere.triangles.push_back({ at(r, s), at(r + 1, s), at(r + 1, s + 1) });
      sphere.triangles.push_back({ at(r, s), at(r + 1, s + 1), at(r, s + 1) });
    }
  }
  return sphere;
}

} // namespace mrnav_test
