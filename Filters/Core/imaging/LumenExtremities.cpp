#include "LumenExtremities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

namespace mrnav {

namespace {

struct Step
{
  int di, dj, dk;
  double length;
};

std::vector<Step> neighbourSteps(const VoxelGrid& grid)
{
  std::vector<Step> steps;
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (di || dj || dk)
          steps.push_back(
            { di, dj, dk, Eigen::Vector3d(di, dj, dk).cwiseProduct(grid.spacing).norm() });
  return steps;
}

} // namespace

bool StraightLumenRun(const VoxelGrid& grid,
                      const std::vector<unsigned char>& component,
                      std::int64_t from,
                      std::int64_t to,
                      std::vector<std::int64_t>& run)
{
  run.clear();
  // Half-voxel steps: consecutive nearest voxels are 26-neighbours.
  const Eigen::Vector3d a = grid.Position(from), b = grid.Position(to);
  const int samples = static_cast<int>(std::ceil((b - a).norm() / (0.5 * grid.spacing.minCoeff())));
  for (int n = 1; n < samples; ++n) {
    const std::int64_t w = grid.NearestVoxel(a + (b - a) * (double(n) / samples));
    if (!component[static_cast<std::size_t>(w)]) {
      run.clear();
      return false;
    }
    if (w != from && w != to && (run.empty() || run.back() != w))
      run.push_back(w);
  }
  return true;
}

LumenExtremities FindLumenExtremities(const VoxelGrid& grid,
                                      const std::vector<unsigned char>& component,
                                      const std::vector<double>& wallDistance,
                                      std::int64_t source,
                                      const LumenExtremityOptions& options)
{
  const std::int64_t count = grid.VoxelCount();
  if (static_cast<std::int64_t>(component.size()) != count ||
      static_cast<std::int64_t>(wallDistance.size()) != count) {
    throw std::invalid_argument("lumen ends: the arrays do not match the grid");
  }
  if (source < 0 || source >= count || !component[static_cast<std::size_t>(source)]) {
    throw std::invalid_argument("lumen ends: the source is not in the lumen");
  }
  if (!(options.tubeFactor > 0.0 && options.spurFactor >= 0.0 && options.minimumLength >= 0.0 &&
        options.minimumDepthVoxels >= 0.0 && options.maximumEnds > 0)) {
    throw std::invalid_argument("lumen ends: the factors must be positive");
  }

  // Dijkstra from the source on the 26-neighbourhood of the lumen, each
  // step its length times costOf(voxels): the distance along the lumen, or
  // (`from` filled) the way back through the lumen's middle.
  const double infinity = std::numeric_limits<double>::infinity();
  const std::vector<Step> steps = neighbourSteps(grid);
  std::vector<std::int64_t> reached;
  const auto dijkstra = [&](const std::function<double(std::int64_t)>& costOf,
                            std::vector<double>& distance,
                            std::vector<std::int64_t>* from) {
    distance.assign(static_cast<std::size_t>(count), infinity);
    if (from)
      from->assign(static_cast<std::size_t>(count), -1);
    using Entry = std::pair<double, std::int64_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    distance[static_cast<std::size_t>(source)] = 0.0;
    queue.push({ 0.0, source });
    reached.clear();
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > distance[static_cast<std::size_t>(v)])
        continue;
      reached.push_back(v);
      const auto ijk = grid.Ijk(v);
      const double here = costOf(v);
      for (const Step& s : steps) {
        const int i = ijk[0] + s.di, j = ijk[1] + s.dj, k = ijk[2] + s.dk;
        if (!grid.Contains(i, j, k))
          continue;
        const std::int64_t u = grid.Index(i, j, k);
        if (!component[static_cast<std::size_t>(u)])
          continue;
        const double next = d + s.length * 0.5 * (here + costOf(u));
        if (next < distance[static_cast<std::size_t>(u)]) {
          distance[static_cast<std::size_t>(u)] = next;
          if (from)
            (*from)[static_cast<std::size_t>(u)] = v;
          queue.push({ next, u });
        }
      }
    }
  };
  std::vector<double> along, penalised;
  dijkstra([](std::int64_t) { return 1.0; }, along, nullptr);
  // The ways back run where the lumen is deepest (the centerline's own cost,
  // CenterlineExtraction.h), so that the tubes claimed around them span the
  // vessel; the shortest ways would cut the bends along the wall.
  const double deepest = *std::max_element(wallDistance.begin(), wallDistance.end());
  std::vector<std::int64_t> from;
  dijkstra(
    [&](std::int64_t v) {
      const double depth = wallDistance[static_cast<std::size_t>(v)] / deepest;
      return 1.0 / (1e-2 + depth * depth);
    },
    penalised,
    &from);

  // The lumen radius of the way whose tube claimed each voxel (0: none): a
  // branch leaving a tube is measured against the vessel it leaves, not
  // against the depth of the voxel where it crosses the tube's surface.
  std::vector<float> claimed(static_cast<std::size_t>(count), 0.0f);
  const double smallest = grid.spacing.minCoeff();
  const auto tubeRadius = [&](std::int64_t v) {
    return options.tubeFactor * std::max(wallDistance[static_cast<std::size_t>(v)], smallest);
  };
  // Every voxel within `radius` of v's centre, for a way of lumen radius
  // `lumen`.
  const auto claimBall = [&](std::int64_t v, double radius, double lumen) {
    const auto c = grid.Ijk(v);
    std::array<int, 3> reach;
    for (int a = 0; a < 3; ++a)
      reach[static_cast<std::size_t>(a)] = static_cast<int>(std::ceil(radius / grid.spacing[a]));
    const double r2 = radius * radius;
    for (int k = std::max(0, c[2] - reach[2]);
         k <= std::min(grid.dimensions[2] - 1, c[2] + reach[2]);
         ++k)
      for (int j = std::max(0, c[1] - reach[1]);
           j <= std::min(grid.dimensions[1] - 1, c[1] + reach[1]);
           ++j)
        for (int i = std::max(0, c[0] - reach[0]);
             i <= std::min(grid.dimensions[0] - 1, c[0] + reach[0]);
             ++i) {
          const Eigen::Vector3d d =
            Eigen::Vector3d(i - c[0], j - c[1], k - c[2]).cwiseProduct(grid.spacing);
          float& by = claimed[static_cast<std::size_t>(grid.Index(i, j, k))];
          if (d.squaredNorm() <= r2)
            by = std::max(by, static_cast<float>(lumen));
        }
  };
  // A tube along a way: balls no farther apart than half their radius.
  const auto claimWay = [&](const std::vector<std::int64_t>& way) {
    Eigen::Vector3d last = Eigen::Vector3d::Constant(infinity);
    for (std::size_t n = 0; n < way.size(); ++n) {
      const double radius = tubeRadius(way[n]);
      const Eigen::Vector3d at = grid.Position(way[n]);
      if (n + 1 == way.size() || n == 0 || (at - last).norm() >= 0.5 * radius) {
        claimBall(way[n], radius, radius / options.tubeFactor);
        last = at;
      }
    }
  };

  // The deepest lumen voxel within `radius` of v: an end found at the wall
  // (the farthest voxel of a way often is) sees the depth of its vessel.
  const auto deepestWithin = [&](std::int64_t v, double radius) {
    const auto c = grid.Ijk(v);
    std::array<int, 3> reach;
    for (int a = 0; a < 3; ++a)
      reach[static_cast<std::size_t>(a)] = static_cast<int>(std::ceil(radius / grid.spacing[a]));
    double found = 0.0;
    for (int k = c[2] - reach[2]; k <= c[2] + reach[2]; ++k)
      for (int j = c[1] - reach[1]; j <= c[1] + reach[1]; ++j)
        for (int i = c[0] - reach[0]; i <= c[0] + reach[0]; ++i) {
          if (!grid.Contains(i, j, k) ||
              Eigen::Vector3d(i - c[0], j - c[1], k - c[2]).cwiseProduct(grid.spacing).norm() >
                radius)
            continue;
          const auto u = static_cast<std::size_t>(grid.Index(i, j, k));
          if (component[u])
            found = std::max(found, wallDistance[u]);
        }
    return found;
  };
  // Whether the end `v` closes a loop: it lies against a tube claimed
  // before (a lumen voxel beside it is claimed), and the lumen within the
  // radius of the vessel whose tube it meets is at least half as deep as
  // that vessel. Then the voxel of the earlier ends' ways it joins, nearest
  // it (that way's own end when within its tube), with the voxels between
  // in `run` (a straight run through the lumen; none there, no closure):
  // else -1.
  const auto closureOf = [&](std::int64_t v,
                             const std::vector<std::vector<std::int64_t>>& ways,
                             std::vector<std::int64_t>& run) -> std::int64_t {
    run.clear();
    const auto ijk = grid.Ijk(v);
    double met = 0.0;
    for (const Step& s : steps) {
      const int i = ijk[0] + s.di, j = ijk[1] + s.dj, k = ijk[2] + s.dk;
      if (!grid.Contains(i, j, k))
        continue;
      const auto u = static_cast<std::size_t>(grid.Index(i, j, k));
      if (component[u])
        met = std::max(met, static_cast<double>(claimed[u]));
    }
    if (ways.empty() || !(met > 0.0) || deepestWithin(v, met) < 0.5 * met)
      return -1;
    const Eigen::Vector3d at = grid.Position(v);
    std::int64_t nearestTip = -1, nearest = -1;
    double bestTip = infinity, best = infinity;
    for (const std::vector<std::int64_t>& way : ways) {
      const std::int64_t tip = way.front();
      const double toTip = (grid.Position(tip) - at).norm();
      if (toTip <= tubeRadius(tip) + 2.0 * smallest && toTip < bestTip) {
        bestTip = toTip;
        nearestTip = tip;
      }
      for (const std::int64_t w : way) {
        const double d = (grid.Position(w) - at).norm();
        if (d < best) {
          best = d;
          nearest = w;
        }
      }
    }
    // Two ways that meet at their ends are one vessel: no stub between.
    if (nearestTip >= 0)
      nearest = nearestTip;
    if (nearest < 0)
      return -1;
    return StraightLumenRun(grid, component, v, nearest, run) ? nearest : -1;
  };

  LumenExtremities result;
  // The seed may lie off the vessel's middle: its lumen radius is the
  // deepest point within its own depth of it, grown until it holds.
  double sourceRadius = std::max(wallDistance[static_cast<std::size_t>(source)], smallest);
  for (int pass = 0; pass < 4; ++pass) {
    double deepest = sourceRadius;
    for (const std::int64_t v : reached) {
      if ((grid.Position(v) - grid.Position(source)).norm() <= sourceRadius + smallest)
        deepest = std::max(deepest, wallDistance[static_cast<std::size_t>(v)]);
    }
    if (deepest <= sourceRadius)
      break;
    sourceRadius = deepest;
  }
  claimBall(source, options.tubeFactor * sourceRadius, sourceRadius);
  std::vector<std::int64_t> order = reached;
  std::stable_sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    return along[static_cast<std::size_t>(a)] > along[static_cast<std::size_t>(b)];
  });
  // The ways of the ends found so far (end first), which a later end that
  // closes a loop joins.
  std::vector<std::vector<std::int64_t>> endWays;
  for (const std::int64_t v : order) {
    if (claimed[static_cast<std::size_t>(v)] > 0.0f)
      continue;
    std::vector<std::int64_t> way;
    std::int64_t u = v;
    while (u >= 0 && !(claimed[static_cast<std::size_t>(u)] > 0.0f)) {
      way.push_back(u);
      u = from[static_cast<std::size_t>(u)];
    }
    const std::int64_t join = u >= 0 ? u : source;
    const double beyond =
      along[static_cast<std::size_t>(v)] - along[static_cast<std::size_t>(join)];
    const double radius =
      u >= 0 ? static_cast<double>(claimed[static_cast<std::size_t>(join)]) : smallest;
    double depth = 0.0;
    for (const std::int64_t w : way)
      depth = std::max(depth, wallDistance[static_cast<std::size_t>(w)]);
    if (beyond > std::max(options.spurFactor * radius, options.minimumLength) &&
        depth >= options.minimumDepthVoxels * smallest) {
      if (static_cast<int>(result.ends.size()) == options.maximumEnds) {
        result.truncated = true;
        break;
      }
      result.ends.push_back(v);
      result.lengths.push_back(along[static_cast<std::size_t>(v)]);
      std::vector<std::int64_t> run;
      const std::int64_t closure = options.closeLoops ? closureOf(v, endWays, run) : -1;
      result.closures.push_back(closure);
      result.closureRuns.push_back(std::move(run));
      endWays.push_back(way);
    }
    claimWay(way);
  }
  if (options.aheadOnly && result.ends.size() > 1) {
    // Where each end's way leaves the source's ball, seen from the source.
    const double ball = options.tubeFactor * sourceRadius;
    const Eigen::Vector3d at = grid.Position(source);
    const auto leaving = [&](std::int64_t end) -> Eigen::Vector3d {
      Eigen::Vector3d exit = grid.Position(end);
      for (std::int64_t u = end; u >= 0; u = from[static_cast<std::size_t>(u)]) {
        const Eigen::Vector3d p = grid.Position(u);
        if ((p - at).norm() < ball)
          break;
        exit = p;
      }
      const Eigen::Vector3d d = exit - at;
      return d.norm() > 0.0 ? Eigen::Vector3d(d / d.norm()) : Eigen::Vector3d::Zero();
    };
    const Eigen::Vector3d ahead = leaving(result.ends.front());
    LumenExtremities kept;
    kept.truncated = result.truncated;
    for (std::size_t n = 0; n < result.ends.size(); ++n) {
      if (leaving(result.ends[n]).dot(ahead) >= 0.0) {
        kept.ends.push_back(result.ends[n]);
        kept.lengths.push_back(result.lengths[n]);
        kept.closures.push_back(result.closures[n]);
        kept.closureRuns.push_back(result.closureRuns[n]);
      } else {
        ++kept.behind;
      }
    }
    return kept;
  }
  return result;
}

} // namespace mrnav
