#include "VesselRoutes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrnav {

namespace {

struct Blocked
{
  std::vector<bool> nodes, branches;
};

/// The cheapest route from `source` to `target` avoiding `blocked`.
std::optional<VesselRoute> cheapest(const VesselGraph& graph,
                                    const std::vector<std::vector<int>>& at,
                                    int source,
                                    int target,
                                    const BranchCost& cost,
                                    const Blocked& blocked)
{
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> best(static_cast<std::size_t>(graph.nodes), infinity);
  std::vector<int> through(static_cast<std::size_t>(graph.nodes), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  best[static_cast<std::size_t>(source)] = 0.0;
  open.push({ 0.0, source });
  while (!open.empty()) {
    const auto [d, node] = open.top();
    open.pop();
    if (d > best[static_cast<std::size_t>(node)])
      continue;
    if (node == target)
      break;
    for (const int b : at[static_cast<std::size_t>(node)]) {
      if (blocked.branches[static_cast<std::size_t>(b)])
        continue;
      const VesselBranch& branch = graph.branches[static_cast<std::size_t>(b)];
      const bool along = branch.from == node;
      const int next = along ? branch.to : branch.from;
      if (blocked.nodes[static_cast<std::size_t>(next)])
        continue;
      const double step = cost(b, along);
      if (step < 0.0 || std::isnan(step))
        throw std::invalid_argument("the cost of branch " + std::to_string(b) +
                                    " is negative or not a number");
      if (d + step < best[static_cast<std::size_t>(next)]) {
        best[static_cast<std::size_t>(next)] = d + step;
        through[static_cast<std::size_t>(next)] = b;
        open.push({ d + step, next });
      }
    }
  }
  if (!std::isfinite(best[static_cast<std::size_t>(target)]))
    return std::nullopt;
  VesselRoute route;
  route.cost = best[static_cast<std::size_t>(target)];
  for (int node = target; node != source;) {
    const int b = through[static_cast<std::size_t>(node)];
    route.nodes.push_back(node);
    route.branches.push_back(b);
    const VesselBranch& branch = graph.branches[static_cast<std::size_t>(b)];
    node = branch.from == node ? branch.to : branch.from;
  }
  route.nodes.push_back(source);
  std::reverse(route.nodes.begin(), route.nodes.end());
  std::reverse(route.branches.begin(), route.branches.end());
  return route;
}

double costOf(const VesselGraph& graph, const VesselRoute& route, const BranchCost& cost)
{
  double total = 0.0;
  for (std::size_t i = 0; i < route.branches.size(); ++i) {
    const VesselBranch& branch = graph.branches[static_cast<std::size_t>(route.branches[i])];
    total += cost(route.branches[i], branch.from == route.nodes[i]);
  }
  return total;
}

} // namespace

std::vector<VesselRoute> cheapestRoutes(const VesselGraph& graph,
                                        int source,
                                        int target,
                                        int count,
                                        const BranchCost& cost)
{
  for (const int node : { source, target }) {
    if (node < 0 || node >= graph.nodes)
      throw std::invalid_argument("node " + std::to_string(node) + " is not in the network");
  }
  std::vector<VesselRoute> found;
  if (count <= 0)
    return found;
  const std::vector<std::vector<int>> at = graph.incidence();
  Blocked none{ std::vector<bool>(static_cast<std::size_t>(graph.nodes), false),
                std::vector<bool>(graph.branches.size(), false) };
  std::optional<VesselRoute> first = cheapest(graph, at, source, target, cost, none);
  if (!first)
    return found;
  found.push_back(std::move(*first));
  std::vector<VesselRoute> candidates;
  while (static_cast<int>(found.size()) < count) {
    const VesselRoute& last = found.back();
    for (std::size_t i = 0; i + 1 < last.nodes.size(); ++i) {
      // Deviate at node i: the same way there, then anything but the
      // branches the routes found took on from that same way.
      Blocked blocked = none;
      for (const VesselRoute& route : found) {
        if (route.nodes.size() > i + 1 && std::equal(route.nodes.begin(),
                                                     route.nodes.begin() + static_cast<long>(i) + 1,
                                                     last.nodes.begin()))
          blocked.branches[static_cast<std::size_t>(route.branches[i])] = true;
      }
      for (std::size_t j = 0; j < i; ++j)
        blocked.nodes[static_cast<std::size_t>(last.nodes[j])] = true;
      std::optional<VesselRoute> spur = cheapest(graph, at, last.nodes[i], target, cost, blocked);
      if (!spur)
        continue;
      VesselRoute route;
      route.nodes.assign(last.nodes.begin(), last.nodes.begin() + static_cast<long>(i));
      route.branches.assign(last.branches.begin(), last.branches.begin() + static_cast<long>(i));
      route.nodes.insert(route.nodes.end(), spur->nodes.begin(), spur->nodes.end());
      route.branches.insert(route.branches.end(), spur->branches.begin(), spur->branches.end());
      route.cost = costOf(graph, route, cost);
      const auto same = [&](const VesselRoute& other) {
        return other.branches == route.branches && other.nodes == route.nodes;
      };
      if (std::none_of(candidates.begin(), candidates.end(), same) &&
          std::none_of(found.begin(), found.end(), same))
        candidates.push_back(std::move(route));
    }
    if (candidates.empty())
      break;
    const auto next =
      std::min_element(candidates.begin(),
                       candidates.end(),
                       [](const VesselRoute& a, const VesselRoute& b) { return a.cost < b.cost; });
    found.push_back(std::move(*next));
    candidates.erase(next);
  }
  return found;
}

} // namespace mrnav
