// The vascular network as a graph (route planning): its junctions and ends
// are nodes, each branch between two of them an edge with the length and
// mean lumen radius of its stretch of vessel. Loops are allowed (collaterals,
// the circle of Willis): nothing here assumes a tree.
#pragma once

#include <limits>
#include <vector>

namespace mrnav {

struct VesselBranch
{
  int from = -1; ///< node ids; the branch's points run from `from` to `to`
  int to = -1;
  double length_m = 0.0;
  double radius_m = 0.0; ///< mean lumen radius
};

struct VesselGraph
{
  int nodes = 0;
  std::vector<VesselBranch> branches;

  /// The branches at each node (a branch that closes on itself twice).
  std::vector<std::vector<int>> incidence() const;
  /// The nodes of one branch: the network's ends (inlets and outlets).
  std::vector<int> ends() const;
  /// Whether each node is reached from `start` along the branches.
  std::vector<bool> reachedFrom(int start) const;
  /// Independent loops of the graph reached from `start` (branches − nodes
  /// + 1 over that part): 0 for a tree.
  int loopsFrom(int start) const;
  /// The distance along the branches from `start` to each node (infinite
  /// where none leads), and the branch each node is reached through on its
  /// shortest way (-1 for `start` and the unreached): a tree of the graph.
  std::vector<double> distancesFrom(int start, std::vector<int>* arrivingBranch = nullptr) const;
};

/// Throws std::invalid_argument naming the first branch with a node out of
/// range, both ends on one node, or a length or radius not finite and
/// positive, and for a graph without nodes.
void checkVesselGraph(const VesselGraph& graph);

} // namespace mrnav
