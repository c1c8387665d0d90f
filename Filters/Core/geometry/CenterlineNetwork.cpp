#include "CenterlineNetwork.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>

namespace mrnav {
namespace {

/// Node of each point: points within `tolerance` of an earlier point share
/// its node (a grid of cells of the tolerance's size, searched with their
/// neighbours, so that a pair across a cell border is still found).
std::vector<std::size_t> MergeCoincident(const std::vector<Eigen::Vector3d>& points,
                                         double tolerance,
                                         std::vector<std::size_t>& representative)
{
  using Cell = std::array<long long, 3>;
  std::map<Cell, std::vector<std::size_t>> grid;
  std::vector<std::size_t> node(points.size());
  representative.clear();
  const double size = tolerance > 0.0 ? tolerance : 1.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Cell cell = { static_cast<long long>(std::floor(points[i].x() / size)),
                        static_cast<long long>(std::floor(points[i].y() / size)),
                        static_cast<long long>(std::floor(points[i].z() / size)) };
    std::size_t found = representative.size();
    for (long long dx = -1; dx <= 1 && found == representative.size(); ++dx) {
      for (long long dy = -1; dy <= 1 && found == representative.size(); ++dy) {
        for (long long dz = -1; dz <= 1 && found == representative.size(); ++dz) {
          auto it = grid.find({ cell[0] + dx, cell[1] + dy, cell[2] + dz });
          if (it == grid.end()) {
            continue;
          }
          for (std::size_t other : it->second) {
            if ((points[other] - points[i]).norm() <= tolerance) {
              found = node[other];
              break;
            }
          }
        }
      }
    }
    if (found == representative.size()) {
      representative.push_back(i);
    }
    node[i] = found;
    grid[cell].push_back(i);
  }
  return node;
}

/// The cell's points without consecutive repeats (of the same node).
std::vector<std::size_t> DistinctRun(const std::vector<std::size_t>& cell,
                                     const std::vector<std::size_t>& node)
{
  std::vector<std::size_t> run;
  for (std::size_t id : cell) {
    if (run.empty() || node[run.back()] != node[id]) {
      run.push_back(id);
    }
  }
  return run;
}

} // namespace

CenterlinePaths findCenterlinePaths(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::vector<std::size_t>>& cells,
                                    const std::vector<double>& inletHint,
                                    const std::vector<double>& radii,
                                    double mergeTolerance)
{
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("point " + std::to_string(i) +
                                  " of the centerline is not finite");
    }
  }
  for (const auto& cell : cells) {
    for (std::size_t id : cell) {
      if (id >= points.size()) {
        throw std::invalid_argument("a polyline refers to point " + std::to_string(id) + " of " +
                                    std::to_string(points.size()));
      }
    }
  }
  if (!(mergeTolerance >= 0.0) || !std::isfinite(mergeTolerance)) {
    throw std::invalid_argument("the merge tolerance must be finite and not negative");
  }
  std::vector<std::size_t> representative;
  const std::vector<std::size_t> node = MergeCoincident(points, mergeTolerance, representative);
  std::vector<std::vector<std::size_t>> runs;
  for (const auto& cell : cells) {
    std::vector<std::size_t> run = DistinctRun(cell, node);
    if (run.size() >= 2) {
      runs.push_back(std::move(run));
    }
  }
  if (runs.empty()) {
    throw std::invalid_argument("the centerline has no polyline of two distinct points");
  }

  CenterlinePaths found;
  if (runs.size() == 1) {
    found.layout = "one polyline";
    found.paths = runs;
    return found;
  }
  const auto sameNode = [&](auto pick) {
    return std::all_of(runs.begin(), runs.end(), [&](const std::vector<std::size_t>& run) {
      return node[pick(run)] == node[pick(runs.front())];
    });
  };
  // Full paths from one source (vmtkcenterlines): the cells themselves; a
  // file written target-first is turned round.
  if (sameNode([](const auto& run) { return run.front(); })) {
    found.layout = "paths sharing their start";
    found.paths = runs;
    return found;
  }
  if (sameNode([](const auto& run) { return run.back(); })) {
    found.layout = "paths sharing their start";
    for (auto run : runs) {
      std::reverse(run.begin(), run.end());
      found.paths.push_back(run);
    }
    return found;
  }

  // A tree of segments: its graph over the nodes.
  found.layout = "tree of segments";
  const std::size_t nodes = representative.size();
  std::vector<std::vector<std::size_t>> neighbours(nodes);
  std::vector<std::size_t> leafOrder; // nodes in order of first appearance
  std::vector<bool> seen(nodes, false);
  for (const auto& run : runs) {
    for (std::size_t k = 0; k < run.size(); ++k) {
      const std::size_t a = node[run[k]];
      if (!seen[a]) {
        seen[a] = true;
        leafOrder.push_back(a);
      }
      if (k > 0) {
        const std::size_t b = node[run[k - 1]];
        if (std::find(neighbours[a].begin(), neighbours[a].end(), b) == neighbours[a].end()) {
          neighbours[a].push_back(b);
          neighbours[b].push_back(a);
        }
      }
    }
  }
  std::vector<std::size_t> leaves;
  for (std::size_t n : leafOrder) {
    if (neighbours[n].size() == 1) {
      leaves.push_back(n);
    }
  }
  if (leaves.size() < 2) {
    throw std::invalid_argument(
      "the centerline's segments form no tree with ends (a closed loop?)");
  }
  // The inlet: the smallest arc length, else the widest end.
  std::size_t inlet = leaves.front();
  const auto valueAt = [&](const std::vector<double>& values, std::size_t n) {
    return values[representative[n]];
  };
  if (inletHint.size() == points.size()) {
    for (std::size_t n : leaves) {
      if (valueAt(inletHint, n) < valueAt(inletHint, inlet)) {
        inlet = n;
      }
    }
  } else if (radii.size() == points.size()) {
    for (std::size_t n : leaves) {
      if (valueAt(radii, n) > valueAt(radii, inlet)) {
        inlet = n;
      }
    }
  }
  // Breadth first from the inlet: each node's way back.
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> parent(nodes, none);
  parent[inlet] = inlet;
  std::queue<std::size_t> queue;
  queue.push(inlet);
  while (!queue.empty()) {
    const std::size_t n = queue.front();
    queue.pop();
    for (std::size_t m : neighbours[n]) {
      if (parent[m] == none) {
        parent[m] = n;
        queue.push(m);
      }
    }
  }
  for (std::size_t leaf : leaves) {
    if (leaf == inlet || parent[leaf] == none) {
      continue; // the inlet itself, or a piece not connected to it
    }
    std::vector<std::size_t> path;
    for (std::size_t n = leaf; n != inlet; n = parent[n]) {
      path.push_back(representative[n]);
    }
    path.push_back(representative[inlet]);
    std::reverse(path.begin(), path.end());
    found.paths.push_back(std::move(path));
  }
  return found;
}

double pathLength(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& path)
{
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    length += (points[path[k]] - points[path[k - 1]]).norm();
  }
  return length;
}

std::size_t pathEndingNearest(const std::vector<Eigen::Vector3d>& points,
                              const CenterlinePaths& found,
                              const Eigen::Vector3d& target)
{
  std::size_t best = 0;
  for (std::size_t p = 1; p < found.paths.size(); ++p) {
    if ((points[found.paths[p].back()] - target).norm() <
        (points[found.paths[best].back()] - target).norm()) {
      best = p;
    }
  }
  return best;
}

} // namespace mrnav
