#include "BoundaryLoops.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace mrnav {

namespace {

struct Edge
{
  std::int64_t low, high;
  std::int64_t polygon;
  bool lowToHigh; // the polygon's direction along the edge
};

} // namespace

std::vector<BoundaryLoop> FindBoundaryLoops(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<std::vector<std::int64_t>>& polygons)
{
  // Every polygon edge once per use; after sorting, an edge that appears
  // once lies on the boundary.
  std::vector<Edge> edges;
  for (std::size_t c = 0; c < polygons.size(); ++c) {
    const std::vector<std::int64_t>& ids = polygons[c];
    for (std::size_t n = 0; n < ids.size(); ++n) {
      const std::int64_t a = ids[n], b = ids[(n + 1) % ids.size()];
      if (a != b) {
        edges.push_back({ std::min(a, b), std::max(a, b), static_cast<std::int64_t>(c), a < b });
      }
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.low != y.low ? x.low < y.low : x.high < y.high;
  });
  std::vector<Edge> boundary;
  for (std::size_t n = 0; n < edges.size();) {
    std::size_t end = n + 1;
    while (end < edges.size() && edges[end].low == edges[n].low &&
           edges[end].high == edges[n].high) {
      ++end;
    }
    if (end == n + 1) {
      boundary.push_back(edges[n]);
    }
    n = end;
  }

  std::unordered_map<std::int64_t, std::vector<std::size_t>> atPoint;
  for (std::size_t e = 0; e < boundary.size(); ++e) {
    atPoint[boundary[e].low].push_back(e);
    atPoint[boundary[e].high].push_back(e);
  }
  std::vector<bool> used(boundary.size(), false);
  auto centreOf = [&](std::int64_t polygon) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::int64_t id : polygons[polygon]) {
      sum += points[id];
    }
    return Eigen::Vector3d(sum / static_cast<double>(polygons[polygon].size()));
  };

  std::vector<BoundaryLoop> loops;
  for (std::size_t first = 0; first < boundary.size(); ++first) {
    if (used[first]) {
      continue;
    }
    used[first] = true;
    const std::int64_t start = boundary[first].low;
    std::int64_t current = boundary[first].high;
    std::vector<std::int64_t> ids{ start };
    std::vector<std::size_t> walked{ first };
    int agreeing = boundary[first].lowToHigh ? 1 : -1; // walking low to high here
    bool closed = false;
    // A walk that reaches a point with several unused boundary edges (two
    // openings touching at a point) takes any of them; the loop still closes.
    while (true) {
      if (current == start) {
        closed = true;
        break;
      }
      ids.push_back(current);
      std::size_t next = boundary.size();
      for (std::size_t e : atPoint[current]) {
        if (!used[e]) {
          next = e;
          break;
        }
      }
      if (next == boundary.size()) {
        break; // an open chain: the mesh is damaged here
      }
      used[next] = true;
      walked.push_back(next);
      agreeing += (boundary[next].lowToHigh == (boundary[next].low == current)) ? 1 : -1;
      current = boundary[next].low == current ? boundary[next].high : boundary[next].low;
    }
    if (!closed || ids.size() < 3) {
      continue;
    }
    Eigen::Vector3d inside = Eigen::Vector3d::Zero();
    for (std::size_t e : walked) {
      inside += centreOf(boundary[e].polygon);
    }
    inside /= static_cast<double>(walked.size());
    loops.push_back(MeasureLoop(points, std::move(ids), inside));
    loops.back().followsSurface = agreeing > 0;
  }
  return loops;
}

BoundaryLoop MeasureLoop(const std::vector<Eigen::Vector3d>& points,
                         std::vector<std::int64_t> ids,
                         const Eigen::Vector3d& inside)
{
  BoundaryLoop loop;
  loop.points = std::move(ids);
  const std::size_t count = loop.points.size();
  if (count == 0) {
    return loop;
  }
  auto at = [&](std::size_t n) -> const Eigen::Vector3d& { return points[loop.points[n % count]]; };

  double perimeter = 0.0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero(), plain = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < count; ++n) {
    const double length = (at(n + 1) - at(n)).norm();
    perimeter += length;
    weighted += length * 0.5 * (at(n) + at(n + 1));
    plain += at(n);
  }
  loop.centroid = perimeter > 0.0 ? Eigen::Vector3d(weighted / perimeter)
                                  : Eigen::Vector3d(plain / static_cast<double>(count));

  // Newell's normal: twice the loop's vector area, exact for a planar
  // polygon and the best-fitting direction for a slightly warped one.
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < count; ++n) {
    area += (at(n) - loop.centroid).cross(at(n + 1) - loop.centroid);
  }
  if (area.norm() > 0.0) {
    loop.normal = area.normalized();
  } else {
    loop.normal = (loop.centroid - inside).norm() > 0.0
                    ? Eigen::Vector3d((loop.centroid - inside).normalized())
                    : Eigen::Vector3d::UnitZ();
  }
  if ((loop.centroid - inside).dot(loop.normal) < 0.0) {
    loop.normal = -loop.normal;
  }

  // Mean radius along the rim (Simpson's rule on each edge), extremes at the
  // points.
  double radiusIntegral = 0.0;
  loop.minimumRadius = std::numeric_limits<double>::infinity();
  loop.maximumRadius = 0.0;
  for (std::size_t n = 0; n < count; ++n) {
    const double length = (at(n + 1) - at(n)).norm();
    const double a = (at(n) - loop.centroid).norm();
    const double b = (at(n + 1) - loop.centroid).norm();
    const double m = (0.5 * (at(n) + at(n + 1)) - loop.centroid).norm();
    radiusIntegral += length * (a + 4.0 * m + b) / 6.0;
    loop.minimumRadius = std::min(loop.minimumRadius, a);
    loop.maximumRadius = std::max(loop.maximumRadius, a);
    loop.planeDeviation =
      std::max(loop.planeDeviation, std::abs((at(n) - loop.centroid).dot(loop.normal)));
  }
  loop.meanRadius = perimeter > 0.0 ? radiusIntegral / perimeter : 0.0;
  return loop;
}

double DistanceToCap(const BoundaryLoop& loop, const Eigen::Vector3d& point)
{
  const Eigen::Vector3d offset = point - loop.centroid;
  const double axial = offset.dot(loop.normal);
  const double radial = (offset - axial * loop.normal).norm();
  const double beyondRim = std::max(0.0, radial - loop.maximumRadius);
  return std::hypot(beyondRim, axial);
}

int NearestOpening(const std::vector<BoundaryLoop>& loops,
                   const Eigen::Vector3d& point,
                   double reach)
{
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < loops.size(); ++n) {
    const double distance = DistanceToCap(loops[n], point);
    if (distance <= std::max(reach, loops[n].meanRadius) && distance < bestDistance) {
      best = static_cast<int>(n);
      bestDistance = distance;
    }
  }
  return best;
}

} // namespace mrnav
