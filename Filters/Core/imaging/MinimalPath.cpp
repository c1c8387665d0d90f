#include "MinimalPath.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

namespace mrnav {

MinimalPathResult FindMinimalPaths(const VoxelGrid& grid,
                                   const std::vector<float>& costPerLength,
                                   std::int64_t source,
                                   const std::vector<std::int64_t>& targets)
{
  const std::int64_t count = grid.VoxelCount();
  if (static_cast<std::int64_t>(costPerLength.size()) != count) {
    throw std::invalid_argument("minimal path: the cost array does not match the grid");
  }
  auto blocked = [&](std::int64_t v) {
    const float c = costPerLength[v];
    return !(c >= 0.0f) || !std::isfinite(c);
  };
  if (source < 0 || source >= count || blocked(source)) {
    throw std::invalid_argument("minimal path: the source voxel is outside the passable region");
  }

  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(count, infinity);
  // The step each voxel was last reached by (an index into `steps`), one
  // byte rather than the voxel's eight: paths are walked back by the steps.
  std::vector<unsigned char> reachedBy(count, 0);
  std::vector<bool> settled(count, false);
  using Entry = std::pair<double, std::int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;

  std::vector<std::int64_t> pending;
  for (std::int64_t t : targets) {
    if (t >= 0 && t < count && !blocked(t)) {
      pending.push_back(t);
    }
  }
  std::sort(pending.begin(), pending.end());
  pending.erase(std::unique(pending.begin(), pending.end()), pending.end());

  struct Step
  {
    int di, dj, dk;
    double length;
  };
  std::vector<Step> steps;
  for (int dk = -1; dk <= 1; ++dk) {
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (di || dj || dk) {
          steps.push_back(
            { di, dj, dk, Eigen::Vector3d(di, dj, dk).cwiseProduct(grid.spacing).norm() });
        }
      }
    }
  }

  distance[source] = 0.0;
  queue.push({ 0.0, source });
  std::size_t remaining = pending.size();
  while (!queue.empty() && remaining > 0) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (settled[v]) {
      continue;
    }
    settled[v] = true;
    if (std::binary_search(pending.begin(), pending.end(), v)) {
      --remaining;
    }
    const auto ijk = grid.Ijk(v);
    for (const Step& step : steps) {
      const int i = ijk[0] + step.di, j = ijk[1] + step.dj, k = ijk[2] + step.dk;
      if (!grid.Contains(i, j, k)) {
        continue;
      }
      const std::int64_t w = grid.Index(i, j, k);
      if (blocked(w)) {
        continue;
      }
      const double candidate = d + step.length * 0.5 * (costPerLength[v] + costPerLength[w]);
      if (candidate < distance[w]) {
        distance[w] = candidate;
        reachedBy[w] = static_cast<unsigned char>(&step - steps.data());
        queue.push({ candidate, w });
      }
    }
  }

  MinimalPathResult result;
  for (std::int64_t t : targets) {
    std::vector<std::int64_t> path;
    const bool reached = t >= 0 && t < count && settled[t];
    if (reached) {
      for (std::int64_t v = t; v != source;) {
        path.push_back(v);
        const Step& step = steps[reachedBy[v]];
        const auto ijk = grid.Ijk(v);
        v = grid.Index(ijk[0] - step.di, ijk[1] - step.dj, ijk[2] - step.dk);
      }
      path.push_back(source);
      std::reverse(path.begin(), path.end());
    }
    result.paths.push_back(std::move(path));
    result.costs.push_back(reached ? distance[t] : infinity);
  }
  return result;
}

} // namespace mrnav
