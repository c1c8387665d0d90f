// Routes through a vessel network (route planning): the k cheapest loopless
// routes from a source node to a target node by a cost per branch and
// direction, cheapest first (Yen 1971: each next route is the cheapest
// deviation from the ones found, at each node of the last). A branch whose
// cost is infinite in a direction (no room for the sphere, say) is never
// taken that way. Costs are not negative.
#pragma once

#include "VesselGraph.h"

#include <functional>
#include <vector>

namespace mrnav {

struct VesselRoute
{
  std::vector<int> nodes;    ///< source first, target last
  std::vector<int> branches; ///< branches[i] joins nodes[i] and nodes[i + 1]
  double cost = 0.0;
};

/// The cost of travelling `branch` along it (from `from` to `to`) or
/// against it.
using BranchCost = std::function<double(int branch, bool along)>;

/// Up to `count` routes from `source` to `target`, cheapest first, none
/// twice. Empty when no finite route exists. Throws std::invalid_argument
/// for a node outside the graph or a negative cost.
std::vector<VesselRoute> cheapestRoutes(const VesselGraph& graph,
                                        int source,
                                        int target,
                                        int count,
                                        const BranchCost& cost);

} // namespace mrnav
