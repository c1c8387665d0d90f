#include "VesselNetworkBuilder.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace mrnav {

namespace {

struct Polyline
{
  std::vector<std::size_t> ids; ///< consecutive points distinct
};

int findRoot(std::vector<int>& parent, int i)
{
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
      parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

/// Points bucketed by cells of the tolerance's size: neighbours within it
/// lie in the 27 buckets around a point's.
class PointBuckets
{
public:
  explicit PointBuckets(double size) : size_(size) {}

  void add(const Eigen::Vector3d& p, std::size_t value) { buckets_[key(p)].push_back(value); }

  template<typename Visit>
  void near(const Eigen::Vector3d& p, Visit visit) const
  {
    const auto [x, y, z] = key(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto found = buckets_.find({ x + dx, y + dy, z + dz });
          if (found != buckets_.end())
            for (const std::size_t value : found->second)
              visit(value);
        }
  }

private:
  using Key = std::tuple<long, long, long>;
  Key key(const Eigen::Vector3d& p) const
  {
    return { std::lround(std::floor(p.x() / size_)),
             std::lround(std::floor(p.y() / size_)),
             std::lround(std::floor(p.z() / size_)) };
  }
  double size_;
  std::map<Key, std::vector<std::size_t>> buckets_;
};

struct Piece
{
  int from = -1, to = -1; ///< nodes
  std::vector<std::size_t> ids;
};

} // namespace

VesselNetwork buildVesselNetwork(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<std::vector<std::size_t>>& cells,
                                 const std::vector<double>& radii,
                                 double mergeTolerance)
{
  if (!(std::isfinite(mergeTolerance) && mergeTolerance > 0.0))
    throw std::invalid_argument("the junction merge tolerance must be positive");
  if (radii.size() != points.size())
    throw std::invalid_argument("the network needs one radius per point");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw std::invalid_argument("point " + std::to_string(i) + " is not finite");
    if (!(std::isfinite(radii[i]) && radii[i] > 0.0))
      throw std::invalid_argument("the radius at point " + std::to_string(i) + " is not positive");
  }
  std::vector<Polyline> lines;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    Polyline line;
    for (const std::size_t id : cells[c]) {
      if (id >= points.size())
        throw std::invalid_argument("cell " + std::to_string(c) + " names point " +
                                    std::to_string(id) + " of " + std::to_string(points.size()));
      if (line.ids.empty() || (points[id] - points[line.ids.back()]).norm() > 0.0)
        line.ids.push_back(id);
    }
    if (line.ids.size() >= 2)
      lines.push_back(std::move(line));
  }
  if (lines.empty())
    throw std::invalid_argument("the network has no polyline of two distinct points");

  // Junctions: the polylines' ends, merged within the tolerance.
  const std::size_t endCount = 2 * lines.size();
  auto endPoint = [&](std::size_t e) -> const Eigen::Vector3d& {
    const Polyline& line = lines[e / 2];
    return points[e % 2 == 0 ? line.ids.front() : line.ids.back()];
  };
  std::vector<int> parent(endCount);
  std::iota(parent.begin(), parent.end(), 0);
  PointBuckets ends(mergeTolerance);
  for (std::size_t e = 0; e < endCount; ++e) {
    ends.near(endPoint(e), [&](std::size_t other) {
      if ((endPoint(other) - endPoint(e)).norm() <= mergeTolerance)
        parent[static_cast<std::size_t>(findRoot(parent, static_cast<int>(e)))] =
          findRoot(parent, static_cast<int>(other));
    });
    ends.add(endPoint(e), e);
  }
  std::map<int, int> nodeOfRoot;
  std::vector<int> endNode(endCount);
  VesselNetwork network;
  std::vector<int> members;
  for (std::size_t e = 0; e < endCount; ++e) {
    const int root = findRoot(parent, static_cast<int>(e));
    auto [at, added] = nodeOfRoot.try_emplace(root, static_cast<int>(network.nodePositions.size()));
    if (added) {
      network.nodePositions.emplace_back(Eigen::Vector3d::Zero());
      members.push_back(0);
    }
    endNode[e] = at->second;
    network.nodePositions[static_cast<std::size_t>(at->second)] += endPoint(e);
    ++members[static_cast<std::size_t>(at->second)];
  }
  for (std::size_t n = 0; n < network.nodePositions.size(); ++n)
    network.nodePositions[n] /= members[n];

  // A junction on another polyline's interior splits it at its nearest point.
  PointBuckets interior(mergeTolerance);
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t i = 1; i + 1 < lines[l].ids.size(); ++i)
      interior.add(points[lines[l].ids[i]], l * (points.size() + 1) + i);
  std::vector<std::map<std::size_t, int>> splits(lines.size()); // index -> node
  for (std::size_t n = 0; n < network.nodePositions.size(); ++n) {
    std::map<std::size_t, std::pair<double, std::size_t>> nearest; // line -> (distance, index)
    interior.near(network.nodePositions[n], [&](std::size_t value) {
      const std::size_t l = value / (points.size() + 1), i = value % (points.size() + 1);
      // A polyline's own ends do not split it (its points near them are
      // its own, closer than the tolerance where it is finely sampled).
      if (endNode[2 * l] == static_cast<int>(n) || endNode[2 * l + 1] == static_cast<int>(n))
        return;
      const double d = (points[lines[l].ids[i]] - network.nodePositions[n]).norm();
      if (d > mergeTolerance)
        return;
      auto found = nearest.find(l);
      if (found == nearest.end() || d < found->second.first)
        nearest[l] = { d, i };
    });
    for (const auto& [l, hit] : nearest)
      splits[l][hit.second] = static_cast<int>(n);
  }

  std::vector<Piece> pieces;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    Piece piece;
    piece.from = endNode[2 * l];
    piece.ids.push_back(lines[l].ids.front());
    for (std::size_t i = 1; i < lines[l].ids.size(); ++i) {
      piece.ids.push_back(lines[l].ids[i]);
      const auto split = splits[l].find(i);
      const bool last = i + 1 == lines[l].ids.size();
      if (split == splits[l].end() && !last)
        continue;
      piece.to = last ? endNode[2 * l + 1] : split->second;
      if (piece.from != piece.to || piece.ids.size() > 2)
        pieces.push_back(piece);
      piece = Piece{};
      piece.from = last ? -1 : split->second;
      piece.ids = { lines[l].ids[i] };
    }
  }

  // Join the pieces through nodes where exactly two meet.
  const int nodeCount = static_cast<int>(network.nodePositions.size());
  std::vector<std::vector<std::size_t>> at(static_cast<std::size_t>(nodeCount));
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    at[static_cast<std::size_t>(pieces[p].from)].push_back(p);
    at[static_cast<std::size_t>(pieces[p].to)].push_back(p);
  }
  auto through = [&](int node) { return at[static_cast<std::size_t>(node)].size() == 2; };
  std::vector<bool> used(pieces.size(), false);
  std::vector<int> kept(static_cast<std::size_t>(nodeCount), -1);
  auto nodeId = [&](int node) {
    int& id = kept[static_cast<std::size_t>(node)];
    if (id < 0) {
      id = network.graph.nodes++;
    }
    return id;
  };
  std::vector<Eigen::Vector3d> keptPositions;
  std::function<void(int, int, std::vector<Eigen::Vector3d>, std::vector<double>)> emit =
    [&](int from, int to, std::vector<Eigen::Vector3d> chain, std::vector<double> r) {
      if (from == to) {
        // A branch from a node back to itself (a ring, or a loop on one
        // junction) is no branch between two nodes: cut it at its farthest
        // point into two.
        std::size_t far = 1;
        for (std::size_t i = 1; i + 1 < chain.size(); ++i)
          if ((chain[i] - chain[0]).norm() > (chain[far] - chain[0]).norm())
            far = i;
        const int cut = static_cast<int>(network.nodePositions.size());
        network.nodePositions.push_back(chain[far]);
        kept.push_back(-1);
        emit(from,
             cut,
             { chain.begin(), chain.begin() + static_cast<long>(far) + 1 },
             { r.begin(), r.begin() + static_cast<long>(far) + 1 });
        emit(cut,
             to,
             { chain.begin() + static_cast<long>(far), chain.end() },
             { r.begin() + static_cast<long>(far), r.end() });
        return;
      }
      const int a = nodeId(from), b = nodeId(to);
      keptPositions.resize(static_cast<std::size_t>(network.graph.nodes));
      keptPositions[static_cast<std::size_t>(a)] =
        network.nodePositions[static_cast<std::size_t>(from)];
      keptPositions[static_cast<std::size_t>(b)] =
        network.nodePositions[static_cast<std::size_t>(to)];
      chain.front() = network.nodePositions[static_cast<std::size_t>(from)];
      chain.back() = network.nodePositions[static_cast<std::size_t>(to)];
      double weighted = 0.0, length = 0.0;
      for (std::size_t i = 1; i < chain.size(); ++i) {
        const double step = (chain[i] - chain[i - 1]).norm();
        weighted += 0.5 * (r[i] + r[i - 1]) * step;
        length += step;
      }
      network.graph.branches.push_back(
        { a, b, length, length > 0.0 ? weighted / length : r.front() });
      network.branchPoints.push_back(std::move(chain));
      network.branchRadii.push_back(std::move(r));
    };
  // Walks from `node` along piece `p` through two-branch nodes; appends to
  // the chain and returns the node where it stops.
  auto walk =
    [&](int node, std::size_t p, std::vector<Eigen::Vector3d>& chain, std::vector<double>& r) {
      for (;;) {
        used[p] = true;
        const Piece& piece = pieces[p];
        std::vector<std::size_t> ids = piece.ids;
        int next = piece.to;
        if (piece.from != node) {
          std::reverse(ids.begin(), ids.end());
          next = piece.from;
        }
        for (std::size_t i = chain.empty() ? 0 : 1; i < ids.size(); ++i) {
          chain.push_back(points[ids[i]]);
          r.push_back(radii[ids[i]]);
        }
        if (!through(next))
          return next;
        const std::vector<std::size_t>& pair = at[static_cast<std::size_t>(next)];
        const std::size_t other = pair[0] == p ? pair[1] : pair[0];
        if (used[other])
          return next; // a ring closed on itself
        node = next;
        p = other;
      }
    };
  for (int node = 0; node < nodeCount; ++node) {
    if (through(node))
      continue;
    for (const std::size_t p : at[static_cast<std::size_t>(node)]) {
      if (used[p])
        continue;
      std::vector<Eigen::Vector3d> chain;
      std::vector<double> r;
      const int end = walk(node, p, chain, r);
      emit(node, end, std::move(chain), std::move(r));
    }
  }
  // Rings of two-branch nodes only (a loop with no junction).
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (used[p])
      continue;
    const int start = pieces[p].from;
    std::vector<Eigen::Vector3d> chain;
    std::vector<double> r;
    const int end = walk(start, p, chain, r);
    emit(start, end, std::move(chain), std::move(r));
  }
  network.nodePositions = std::move(keptPositions);
  network.nodePositions.resize(static_cast<std::size_t>(network.graph.nodes));
  checkVesselGraph(network.graph);
  return network;
}

} // namespace mrnav

namespace mrnav {

std::vector<std::vector<std::size_t>> sharedPathsAsBranches(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::vector<std::size_t>>& paths,
  const std::vector<double>& radii,
  double mergeTolerance)
{
  std::vector<std::vector<std::size_t>> branches;
  std::vector<std::size_t> laid; // the points of the branches so far
  for (const std::vector<std::size_t>& path : paths) {
    if (path.size() < 2)
      continue;
    if (branches.empty()) {
      branches.push_back(path);
      laid = path;
      continue;
    }
    // Each point's nearest laid point, and whether it lies on that way.
    std::vector<std::size_t> nearest(path.size());
    std::vector<bool> on(path.size());
    std::vector<double> apart(path.size()), allowed(path.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (const std::size_t id : laid) {
        const double d = (points[id] - points[path[i]]).norm();
        if (d < best) {
          best = d;
          nearest[i] = id;
        }
      }
      apart[i] = best;
      allowed[i] = std::max(mergeTolerance, 0.5 * radii[path[i]]);
      on[i] = best <= allowed[i];
    }
    // An excursion that comes back within a few times the distance that
    // counts as one way is the two ways' centring differing (MRNav's paths
    // traced from one seed are each centred on their own), not a loop: a
    // vessel of its own lies a lumen diameter away.
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (on[i] || !on[i - 1])
        continue;
      std::size_t back = i;
      double widest = 0.0, limit = 0.0;
      while (back < path.size() && !on[back]) {
        widest = std::max(widest, apart[back]);
        limit = std::max(limit, allowed[back]);
        ++back;
      }
      if (back < path.size() && widest < 3.0 * limit)
        std::fill(on.begin() + static_cast<long>(i), on.begin() + static_cast<long>(back), true);
      i = back;
    }
    // It parts after its first run along the way laid, and may join it
    // again (a loop): the branch runs between.
    std::size_t parting = 0;
    while (parting + 1 < path.size() && on[parting + 1])
      ++parting;
    if (!on[0] || parting + 1 >= path.size()) {
      if (!on[0]) { // not from the same source: a network of its own
        branches.push_back(path);
        laid.insert(laid.end(), path.begin(), path.end());
      }
      continue; // else wholly on the paths before it
    }
    std::size_t rejoin = parting + 1;
    while (rejoin < path.size() && !on[rejoin])
      ++rejoin;
    // Two ways that part drift apart over a stretch; the junction is where
    // they are still within half the distance that counts as one way.
    while (parting > 0 && apart[parting] > 0.5 * allowed[parting])
      --parting;
    std::vector<std::size_t> branch{ nearest[parting] };
    branch.insert(branch.end(),
                  path.begin() + static_cast<long>(parting) + 1,
                  path.begin() + static_cast<long>(rejoin));
    if (rejoin < path.size())
      branch.push_back(nearest[rejoin]);
    laid.insert(laid.end(), branch.begin() + 1, branch.end());
    branches.push_back(std::move(branch));
  }
  return branches;
}

} // namespace mrnav
