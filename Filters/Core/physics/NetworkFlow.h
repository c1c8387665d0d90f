// The inlet's mean flow split over every branch of a vessel network
// (PHYSICS.md, "Flow in a vascular tree"), so that each branch of a route is
// planned with its own flow (the inlet's waveform shape, scaled).
//
// Murray's law: at each junction of a tree the flow arriving from the inlet
// divides among the daughters in the ratio of their radii cubed (r³ is what
// minimises the work of pumping and keeping blood, Murray 1926). It needs a
// tree: in a loop no branch is a daughter of one parent.
//
// Poiseuille network: each branch a resistance R = 8 μ L / (π r⁴); flow is
// conserved at every node (Kirchhoff); the inlet takes the flow in; every
// other end is an outlet, at the outlets' common pressure or behind a
// resistance of its own to it. Loops are solved as they are. Pressures are
// relative to the outlets' common pressure. SI throughout.
#pragma once

#include "NamedValues.h"
#include "VesselGraph.h"

#include <map>
#include <vector>

namespace mrnav {

enum class FlowSplitRule
{
  Murray,
  Poiseuille
};

inline constexpr NamedValue<FlowSplitRule> kFlowSplitRuleNames[] = {
  { FlowSplitRule::Murray, "murray", "Murray's law" },
  { FlowSplitRule::Poiseuille, "poiseuille", "Poiseuille network" },
};

struct NetworkFlowOptions
{
  FlowSplitRule rule = FlowSplitRule::Murray;
  double viscosity_Pa_s = 3.5e-3; ///< Poiseuille: the blood's
  /// Poiseuille: resistance from an outlet (an end node) to the common
  /// pressure [Pa·s/m³]; outlets not listed are at that pressure.
  std::map<int, double> outletResistance_Pa_s_per_m3;
};

struct NetworkFlow
{
  /// Mean flow along each branch, from its `from` node to its `to` node
  /// (negative: the other way) [m³/s].
  std::vector<double> branchFlow_m3_per_s;
  /// Poiseuille: each node's pressure over the outlets' common one [Pa];
  /// Murray: empty (the rule says nothing of pressure).
  std::vector<double> nodePressure_Pa;
};

/// R = 8 μ L / (π r⁴) [Pa·s/m³].
double poiseuilleResistance(double length_m, double radius_m, double viscosity_Pa_s);

/// `inletFlow` entering at node `inlet` (an end of the network) split over
/// its branches. Throws std::invalid_argument naming the problem: an
/// invalid graph (checkVesselGraph), an inlet that is no end, a branch not
/// reached from the inlet, no outlet, Murray's law on a network with loops,
/// an outlet resistance on a node that is no outlet or not positive.
NetworkFlow splitNetworkFlow(const VesselGraph& graph,
                             int inlet,
                             double inletFlow_m3_per_s,
                             const NetworkFlowOptions& options = {});

} // namespace mrnav
