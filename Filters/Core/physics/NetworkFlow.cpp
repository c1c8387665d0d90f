#include "NetworkFlow.h"

#include <Eigen/Sparse>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mrnav {

double poiseuilleResistance(double length_m, double radius_m, double viscosity_Pa_s)
{
  return 8.0 * viscosity_Pa_s * length_m / (M_PI * std::pow(radius_m, 4));
}

namespace {

void checkInlet(const VesselGraph& graph, int inlet, double inletFlow)
{
  checkVesselGraph(graph);
  if (inlet < 0 || inlet >= graph.nodes)
    throw std::invalid_argument("the inlet node " + std::to_string(inlet) +
                                " is not in the network");
  if (graph.incidence()[static_cast<std::size_t>(inlet)].size() != 1)
    throw std::invalid_argument("the inlet node " + std::to_string(inlet) +
                                " is not an end of the network");
  if (!std::isfinite(inletFlow) || inletFlow < 0.0)
    throw std::invalid_argument("the inlet flow must be finite and not negative");
  const std::vector<bool> reached = graph.reachedFrom(inlet);
  for (std::size_t b = 0; b < graph.branches.size(); ++b) {
    if (!reached[static_cast<std::size_t>(graph.branches[b].from)])
      throw std::invalid_argument("branch " + std::to_string(b) + " is not connected to the inlet");
  }
  if (graph.ends().size() < 2)
    throw std::invalid_argument("the network has no outlet besides its inlet");
}

NetworkFlow murraySplit(const VesselGraph& graph, int inlet, double inletFlow)
{
  const int loops = graph.loopsFrom(inlet);
  if (loops > 0) {
    throw std::invalid_argument("Murray's law splits the flow at the junctions of a tree; this "
                                "network has " +
                                std::to_string(loops) + (loops == 1 ? " loop" : " loops") +
                                ": split it as a Poiseuille network");
  }
  const std::vector<std::vector<int>> at = graph.incidence();
  NetworkFlow flow;
  flow.branchFlow_m3_per_s.assign(graph.branches.size(), 0.0);
  // From the inlet outwards: each node's arriving flow over its daughters.
  struct Arrival
  {
    int node, through;
    double flow;
  };
  std::vector<Arrival> open{ { inlet, -1, inletFlow } };
  while (!open.empty()) {
    const Arrival here = open.back();
    open.pop_back();
    double cubes = 0.0;
    for (const int b : at[static_cast<std::size_t>(here.node)]) {
      if (b != here.through)
        cubes += std::pow(graph.branches[static_cast<std::size_t>(b)].radius_m, 3);
    }
    for (const int b : at[static_cast<std::size_t>(here.node)]) {
      if (b == here.through)
        continue;
      const VesselBranch& branch = graph.branches[static_cast<std::size_t>(b)];
      const double share = here.flow * std::pow(branch.radius_m, 3) / cubes;
      const bool along = branch.from == here.node;
      flow.branchFlow_m3_per_s[static_cast<std::size_t>(b)] = along ? share : -share;
      open.push_back({ along ? branch.to : branch.from, b, share });
    }
  }
  return flow;
}

NetworkFlow poiseuilleSplit(const VesselGraph& graph,
                            int inlet,
                            double inletFlow,
                            const NetworkFlowOptions& options)
{
  if (!(std::isfinite(options.viscosity_Pa_s) && options.viscosity_Pa_s > 0.0))
    throw std::invalid_argument("the blood viscosity must be positive");
  const std::vector<std::vector<int>> at = graph.incidence();
  std::vector<bool> outlet(static_cast<std::size_t>(graph.nodes), false);
  for (const int end : graph.ends())
    outlet[static_cast<std::size_t>(end)] = end != inlet;
  for (const auto& [node, resistance] : options.outletResistance_Pa_s_per_m3) {
    if (node < 0 || node >= graph.nodes || !outlet[static_cast<std::size_t>(node)])
      throw std::invalid_argument("an outlet resistance is given for node " + std::to_string(node) +
                                  ", which is no outlet");
    if (!(std::isfinite(resistance) && resistance > 0.0))
      throw std::invalid_argument("the outlet resistance of node " + std::to_string(node) +
                                  " must be positive");
  }
  // Unknown pressures: every node but the outlets held at the common
  // pressure (0), which drop out.
  std::vector<int> unknown(static_cast<std::size_t>(graph.nodes), -1);
  int count = 0;
  for (int n = 0; n < graph.nodes; ++n) {
    const bool held =
      outlet[static_cast<std::size_t>(n)] && !options.outletResistance_Pa_s_per_m3.count(n);
    if (!held)
      unknown[static_cast<std::size_t>(n)] = count++;
  }
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> conductance(graph.branches.size());
  for (std::size_t b = 0; b < graph.branches.size(); ++b) {
    const VesselBranch& branch = graph.branches[b];
    conductance[b] =
      1.0 / poiseuilleResistance(branch.length_m, branch.radius_m, options.viscosity_Pa_s);
    const int i = unknown[static_cast<std::size_t>(branch.from)];
    const int j = unknown[static_cast<std::size_t>(branch.to)];
    if (i >= 0)
      entries.emplace_back(i, i, conductance[b]);
    if (j >= 0)
      entries.emplace_back(j, j, conductance[b]);
    if (i >= 0 && j >= 0) {
      entries.emplace_back(i, j, -conductance[b]);
      entries.emplace_back(j, i, -conductance[b]);
    }
  }
  for (const auto& [node, resistance] : options.outletResistance_Pa_s_per_m3)
    entries.emplace_back(unknown[static_cast<std::size_t>(node)],
                         unknown[static_cast<std::size_t>(node)],
                         1.0 / resistance);
  Eigen::SparseMatrix<double> system(count, count);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::VectorXd inflow = Eigen::VectorXd::Zero(count);
  inflow[unknown[static_cast<std::size_t>(inlet)]] = inletFlow;
  // Symmetric positive definite: every node reaches an outlet, whose
  // pressure is held or tied to it through a resistance.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success)
    throw std::invalid_argument("the network's pressures cannot be solved");
  const Eigen::VectorXd pressure = solver.solve(inflow);
  NetworkFlow flow;
  flow.nodePressure_Pa.assign(static_cast<std::size_t>(graph.nodes), 0.0);
  for (int n = 0; n < graph.nodes; ++n) {
    if (unknown[static_cast<std::size_t>(n)] >= 0)
      flow.nodePressure_Pa[static_cast<std::size_t>(n)] =
        pressure[unknown[static_cast<std::size_t>(n)]];
  }
  flow.branchFlow_m3_per_s.resize(graph.branches.size());
  for (std::size_t b = 0; b < graph.branches.size(); ++b) {
    flow.branchFlow_m3_per_s[b] =
      conductance[b] * (flow.nodePressure_Pa[static_cast<std::size_t>(graph.branches[b].from)] -
                        flow.nodePressure_Pa[static_cast<std::size_t>(graph.branches[b].to)]);
  }
  return flow;
}

} // namespace

NetworkFlow splitNetworkFlow(const VesselGraph& graph,
                             int inlet,
                             double inletFlow_m3_per_s,
                             const NetworkFlowOptions& options)
{
  checkInlet(graph, inlet, inletFlow_m3_per_s);
  return options.rule == FlowSplitRule::Murray
           ? murraySplit(graph, inlet, inletFlow_m3_per_s)
           : poiseuilleSplit(graph, inlet, inletFlow_m3_per_s, options);
}

} // namespace mrnav
