// The inlet's flow split over a vessel network (physics/NetworkFlow.h)
// against hand-computed cases, svOneDSolver's analytic bifurcation, and the
// invariant that flow is conserved at every node.
#include "NetworkFlow.h"
#include "VesselGraph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

using namespace mrnav;

namespace {

constexpr double kMu = 3.5e-3;

NetworkFlowOptions poiseuille(double viscosity = kMu)
{
  NetworkFlowOptions options;
  options.rule = FlowSplitRule::Poiseuille;
  options.viscosity_Pa_s = viscosity;
  return options;
}

// Inlet 0 -> junction 1 -> outlets 2 (A) and 3 (B).
VesselGraph asymmetricBifurcation()
{
  VesselGraph graph;
  graph.nodes = 4;
  graph.branches = { { 0, 1, 0.05, 2e-3 }, { 1, 2, 0.04, 1.5e-3 }, { 1, 3, 0.02, 1e-3 } };
  return graph;
}

std::string thrown(const VesselGraph& graph, int inlet, const NetworkFlowOptions& options)
{
  try {
    splitNetworkFlow(graph, inlet, 1e-6, options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

} // namespace

TEST(NetworkFlow, PoiseuilleResistanceIsEightMuLOverPiRToTheFourth)
{
  // 8 · 3.5e-3 · 0.05 / (π · (2e-3)⁴) = 1.4e-3 / 5.02655e-11 Pa·s/m³.
  EXPECT_NEAR(poiseuilleResistance(0.05, 2e-3, kMu), 2.7852115e7, 1.0);
}

TEST(NetworkFlow, AsymmetricDaughtersAtACommonPressureShareByConductance)
{
  // By hand: R_A = 8μ·0.04/(π·1.5e-3⁴) = 7.042115e7, R_B = 8μ·0.02/(π·1e-3⁴)
  // = 1.782535e8 Pa·s/m³; Q_A/Q_B = R_B/R_A = (0.02·1.5⁴)/(0.04·1⁴) =
  // 2.53125, so of 5 ml/s Q_A = 5 · 2.53125/3.53125 = 3.584071 ml/s. The
  // junction is at Q_A R_A = 252.3944 Pa, the inlet 5e-6 · 2.785212e7 more.
  const NetworkFlow flow = splitNetworkFlow(asymmetricBifurcation(), 0, 5e-6, poiseuille());
  EXPECT_NEAR(flow.branchFlow_m3_per_s[0], 5e-6, 1e-15);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[1], 3.584070796e-6, 1e-14);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[2], 1.415929204e-6, 1e-14);
  EXPECT_NEAR(flow.nodePressure_Pa[1], 252.394388, 1e-5);
  EXPECT_NEAR(flow.nodePressure_Pa[0], 391.654963, 1e-5);
  EXPECT_EQ(flow.nodePressure_Pa[2], 0.0);
  EXPECT_EQ(flow.nodePressure_Pa[3], 0.0);
}

TEST(NetworkFlow, OutletResistancesTurnTheSplit)
{
  // By hand, with 2e9 behind A and 1e9 behind B: Q_A = Q (R_B + 1e9) /
  // (R_A + 2e9 + R_B + 1e9) = 5e-6 · 1.1782535e9 / 3.2486747e9 =
  // 1.813437 ml/s: the resistances, not the branches, now decide. The
  // junction is at Q_A (R_A + 2e9) = 3754.5788 Pa.
  NetworkFlowOptions options = poiseuille();
  options.outletResistance_Pa_s_per_m3 = { { 2, 2e9 }, { 3, 1e9 } };
  const NetworkFlow flow = splitNetworkFlow(asymmetricBifurcation(), 0, 5e-6, options);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[1], 1.813437248e-6, 1e-14);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[2], 3.186562752e-6, 1e-14);
  EXPECT_NEAR(flow.nodePressure_Pa[1], 3754.578832, 1e-4);
  EXPECT_NEAR(flow.nodePressure_Pa[2], 1.813437248e-6 * 2e9, 1e-4);
}

TEST(NetworkFlow, SvOneDSolverAnalyticBifurcation)
{
  // svOneDSolver's bifurcation_R case, in CGS: parent 8.6 cm of radius
  // 0.86 cm, daughters 8.5 cm of 0.6 cm, μ 0.04 P, 991.36 dyn·s/cm⁵ behind
  // each outlet, 7.985 ml/s in: 3.9925 ml/s per daughter and pressures
  // 3997.464 -> 3984.677 -> 3958.005 dyn/cm² (inlet, junction, outlets).
  // 1 dyn·s/cm⁵ = 1e5 Pa·s/m³; 1 dyn/cm² = 0.1 Pa; 1 P = 0.1 Pa·s.
  VesselGraph graph;
  graph.nodes = 4;
  graph.branches = { { 0, 1, 0.086, 0.0086 }, { 1, 2, 0.085, 0.006 }, { 1, 3, 0.085, 0.006 } };
  NetworkFlowOptions options = poiseuille(0.004);
  options.outletResistance_Pa_s_per_m3 = { { 2, 991.36e5 }, { 3, 991.36e5 } };
  const NetworkFlow flow = splitNetworkFlow(graph, 0, 7.985e-6, options);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[1] * 1e6, 3.9925, 1e-9);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[2] * 1e6, 3.9925, 1e-9);
  EXPECT_NEAR(flow.nodePressure_Pa[0] * 10.0, 3997.464, 2e-3);
  EXPECT_NEAR(flow.nodePressure_Pa[1] * 10.0, 3984.677, 2e-3);
  EXPECT_NEAR(flow.nodePressure_Pa[2] * 10.0, 3958.005, 2e-3);
  EXPECT_NEAR(flow.nodePressure_Pa[3] * 10.0, 3958.005, 2e-3);
}

TEST(NetworkFlow, ALoopIsSolvedAsItIs)
{
  // Inlet 0 -> 1, two vessels from 1 to 2 (a collateral: the same two
  // nodes), 2 -> outlet 3. The loop's vessels share the flow by conductance,
  // r⁴/L: (1e-3⁴/0.01) / (0.5e-3⁴/0.005) = 8, so 8/9 and 1/9 of it.
  VesselGraph graph;
  graph.nodes = 4;
  graph.branches = {
    { 0, 1, 0.02, 1.5e-3 }, { 1, 2, 0.01, 1e-3 }, { 2, 1, 0.005, 0.5e-3 }, { 2, 3, 0.02, 1.5e-3 }
  };
  EXPECT_EQ(graph.loopsFrom(0), 1);
  const NetworkFlow flow = splitNetworkFlow(graph, 0, 9e-6, poiseuille());
  EXPECT_NEAR(flow.branchFlow_m3_per_s[1], 8e-6, 1e-13);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[2], -1e-6, 1e-13); // runs 2 -> 1: flow 1 -> 2
  EXPECT_NEAR(flow.branchFlow_m3_per_s[3], 9e-6, 1e-13);
  // Murray's law has no parent and daughters in a loop: refused, naming it.
  EXPECT_NE(thrown(graph, 0, {}).find("1 loop: split it as a Poiseuille network"),
            std::string::npos);
}

TEST(NetworkFlow, MurraySplitsByRadiusCubedDownATree)
{
  // Inlet 0 -> 1; 1 -> 2 (r 2 mm) and 1 -> 3 (r 1 mm): 8/9 and 1/9. Under
  // 2, two equal daughters take 4/9 each; one of them is stored pointing
  // to the inlet, so its flow along it is negative. No pressures.
  VesselGraph graph;
  graph.nodes = 6;
  graph.branches = {
    { 0, 1, 0.05, 3e-3 }, { 1, 2, 0.05, 2e-3 }, { 1, 3, 0.05, 1e-3 },
    { 2, 4, 0.02, 1e-3 }, { 5, 2, 0.03, 1e-3 },
  };
  const NetworkFlow flow = splitNetworkFlow(graph, 0, 9e-6, {});
  EXPECT_NEAR(flow.branchFlow_m3_per_s[1], 8e-6, 1e-15);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[2], 1e-6, 1e-15);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[3], 4e-6, 1e-15);
  EXPECT_NEAR(flow.branchFlow_m3_per_s[4], -4e-6, 1e-15);
  EXPECT_TRUE(flow.nodePressure_Pa.empty());
}

TEST(NetworkFlow, FlowIsConservedAtEveryNodeOfALargeNetworkWithLoops)
{
  // A random tree of 1000 branches and 20 collaterals: what enters each
  // junction leaves it; what enters at the inlet leaves at the outlets.
  std::mt19937 random(7);
  VesselGraph graph;
  graph.nodes = 1001;
  std::uniform_real_distribution<double> length(0.005, 0.05), radius(0.3e-3, 3e-3);
  graph.branches.push_back({ 0, 1, 0.05, 4e-3 });
  for (int node = 2; node < graph.nodes; ++node) {
    const int parent = std::uniform_int_distribution<int>(1, node - 1)(random);
    graph.branches.push_back({ parent, node, length(random), radius(random) });
  }
  for (int extra = 0; extra < 20; ++extra) {
    const int a = std::uniform_int_distribution<int>(1, graph.nodes - 1)(random);
    int b = std::uniform_int_distribution<int>(1, graph.nodes - 1)(random);
    if (b == a)
      b = a == 1 ? 2 : 1;
    graph.branches.push_back({ a, b, length(random), radius(random) });
  }
  const double in = 5e-6;
  const NetworkFlow flow = splitNetworkFlow(graph, 0, in, poiseuille());
  std::vector<double> net(static_cast<std::size_t>(graph.nodes), 0.0);
  for (std::size_t b = 0; b < graph.branches.size(); ++b) {
    net[static_cast<std::size_t>(graph.branches[b].from)] -= flow.branchFlow_m3_per_s[b];
    net[static_cast<std::size_t>(graph.branches[b].to)] += flow.branchFlow_m3_per_s[b];
  }
  const std::vector<std::vector<int>> at = graph.incidence();
  double out = 0.0;
  for (int n = 1; n < graph.nodes; ++n) {
    if (at[static_cast<std::size_t>(n)].size() == 1) {
      EXPECT_GE(net[static_cast<std::size_t>(n)], -1e-18) << "outlet " << n;
      out += net[static_cast<std::size_t>(n)];
    } else {
      EXPECT_NEAR(net[static_cast<std::size_t>(n)], 0.0, 1e-12 * in) << "junction " << n;
    }
  }
  EXPECT_NEAR(net[0], -in, 1e-12 * in);
  EXPECT_NEAR(out, in, 1e-10 * in);
  // Flow runs down the pressure, never up it.
  for (std::size_t b = 0; b < graph.branches.size(); ++b) {
    const double drop = flow.nodePressure_Pa[static_cast<std::size_t>(graph.branches[b].from)] -
                        flow.nodePressure_Pa[static_cast<std::size_t>(graph.branches[b].to)];
    EXPECT_GE(drop * flow.branchFlow_m3_per_s[b], 0.0) << "branch " << b;
  }
}

TEST(NetworkFlow, BadNetworksAreRefusedNamingTheProblem)
{
  VesselGraph graph = asymmetricBifurcation();
  EXPECT_NE(thrown(graph, 1, {}).find("the inlet node 1 is not an end"), std::string::npos);
  EXPECT_NE(thrown(graph, 7, {}).find("the inlet node 7 is not in the network"), std::string::npos);
  NetworkFlowOptions options = poiseuille();
  options.outletResistance_Pa_s_per_m3 = { { 1, 1e9 } };
  EXPECT_NE(thrown(graph, 0, options).find("node 1, which is no outlet"), std::string::npos);
  options.outletResistance_Pa_s_per_m3 = { { 2, -1.0 } };
  EXPECT_NE(thrown(graph, 0, options).find("of node 2 must be positive"), std::string::npos);

  VesselGraph apart = graph;
  apart.nodes = 6;
  apart.branches.push_back({ 4, 5, 0.01, 1e-3 });
  EXPECT_NE(thrown(apart, 0, {}).find("branch 3 is not connected to the inlet"), std::string::npos);

  VesselGraph bad = graph;
  bad.branches[2].radius_m = 0.0;
  EXPECT_NE(thrown(bad, 0, {}).find("branch 2 has no positive radius"), std::string::npos);
  bad = graph;
  bad.branches[1].to = 9;
  EXPECT_NE(thrown(bad, 0, {}).find("branch 1 joins nodes 1 and 9"), std::string::npos);

  // A vessel closing on itself past the inlet: no outlet.
  VesselGraph closed;
  closed.nodes = 3;
  closed.branches = { { 0, 1, 0.01, 1e-3 }, { 1, 2, 0.01, 1e-3 }, { 2, 1, 0.01, 1e-3 } };
  EXPECT_NE(thrown(closed, 0, poiseuille()).find("no outlet besides its inlet"), std::string::npos);
}

TEST(VesselGraph, DistancesFollowTheShortestWayRoundALoop)
{
  // The collateral loop: node 2 is 0.02 + 0.005 away through the short
  // vessel (branch 2), not 0.02 + 0.01 through the long one.
  VesselGraph graph;
  graph.nodes = 4;
  graph.branches = {
    { 0, 1, 0.02, 1.5e-3 }, { 1, 2, 0.01, 1e-3 }, { 2, 1, 0.005, 0.5e-3 }, { 2, 3, 0.02, 1.5e-3 }
  };
  std::vector<int> arriving;
  const std::vector<double> distance = graph.distancesFrom(0, &arriving);
  EXPECT_DOUBLE_EQ(distance[2], 0.025);
  EXPECT_DOUBLE_EQ(distance[3], 0.045);
  EXPECT_EQ(arriving[0], -1);
  EXPECT_EQ(arriving[2], 2);
  EXPECT_EQ(arriving[3], 3);
}
