#include "VesselGraph.h"

#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrnav {

std::vector<std::vector<int>> VesselGraph::incidence() const
{
  std::vector<std::vector<int>> at(static_cast<std::size_t>(nodes));
  for (std::size_t b = 0; b < branches.size(); ++b) {
    at[static_cast<std::size_t>(branches[b].from)].push_back(static_cast<int>(b));
    at[static_cast<std::size_t>(branches[b].to)].push_back(static_cast<int>(b));
  }
  return at;
}

std::vector<int> VesselGraph::ends() const
{
  std::vector<int> found;
  const std::vector<std::vector<int>> at = incidence();
  for (int n = 0; n < nodes; ++n) {
    if (at[static_cast<std::size_t>(n)].size() == 1)
      found.push_back(n);
  }
  return found;
}

std::vector<bool> VesselGraph::reachedFrom(int start) const
{
  std::vector<bool> reached(static_cast<std::size_t>(nodes), false);
  if (start < 0 || start >= nodes)
    return reached;
  const std::vector<std::vector<int>> at = incidence();
  std::vector<int> open{ start };
  reached[static_cast<std::size_t>(start)] = true;
  while (!open.empty()) {
    const int node = open.back();
    open.pop_back();
    for (const int b : at[static_cast<std::size_t>(node)]) {
      const VesselBranch& branch = branches[static_cast<std::size_t>(b)];
      const int other = branch.from == node ? branch.to : branch.from;
      if (!reached[static_cast<std::size_t>(other)]) {
        reached[static_cast<std::size_t>(other)] = true;
        open.push_back(other);
      }
    }
  }
  return reached;
}

int VesselGraph::loopsFrom(int start) const
{
  const std::vector<bool> reached = reachedFrom(start);
  int nodesReached = 0, branchesReached = 0;
  for (const bool r : reached)
    nodesReached += r ? 1 : 0;
  for (const VesselBranch& branch : branches)
    branchesReached += reached[static_cast<std::size_t>(branch.from)] ? 1 : 0;
  return nodesReached == 0 ? 0 : branchesReached - nodesReached + 1;
}

std::vector<double> VesselGraph::distancesFrom(int start, std::vector<int>* arrivingBranch) const
{
  std::vector<double> distance(static_cast<std::size_t>(nodes),
                               std::numeric_limits<double>::infinity());
  std::vector<int> arriving(static_cast<std::size_t>(nodes), -1);
  if (start >= 0 && start < nodes) {
    const std::vector<std::vector<int>> at = incidence();
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    distance[static_cast<std::size_t>(start)] = 0.0;
    open.push({ 0.0, start });
    while (!open.empty()) {
      const auto [d, node] = open.top();
      open.pop();
      if (d > distance[static_cast<std::size_t>(node)])
        continue;
      for (const int b : at[static_cast<std::size_t>(node)]) {
        const VesselBranch& branch = branches[static_cast<std::size_t>(b)];
        const int other = branch.from == node ? branch.to : branch.from;
        const double through = d + branch.length_m;
        if (through < distance[static_cast<std::size_t>(other)]) {
          distance[static_cast<std::size_t>(other)] = through;
          arriving[static_cast<std::size_t>(other)] = b;
          open.push({ through, other });
        }
      }
    }
  }
  if (arrivingBranch)
    *arrivingBranch = std::move(arriving);
  return distance;
}

void checkVesselGraph(const VesselGraph& graph)
{
  if (graph.nodes <= 0)
    throw std::invalid_argument("the vessel network has no nodes");
  for (std::size_t b = 0; b < graph.branches.size(); ++b) {
    const VesselBranch& branch = graph.branches[b];
    const std::string name = "branch " + std::to_string(b);
    if (branch.from < 0 || branch.from >= graph.nodes || branch.to < 0 ||
        branch.to >= graph.nodes) {
      throw std::invalid_argument(name + " joins nodes " + std::to_string(branch.from) + " and " +
                                  std::to_string(branch.to) + ", outside the network's " +
                                  std::to_string(graph.nodes));
    }
    if (branch.from == branch.to)
      throw std::invalid_argument(name + " starts and ends at node " + std::to_string(branch.to));
    if (!(std::isfinite(branch.length_m) && branch.length_m > 0.0))
      throw std::invalid_argument(name + " has no positive length");
    if (!(std::isfinite(branch.radius_m) && branch.radius_m > 0.0))
      throw std::invalid_argument(name + " has no positive radius");
  }
}

} // namespace mrnav
