// The k cheapest routes through a vessel network (geometry/VesselRoutes.h)
// against hand-listed routes of small networks.
#include "VesselRoutes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace mrnav;

namespace {

BranchCost byLength(const VesselGraph& graph)
{
  return [&graph](int b, bool) { return graph.branches[static_cast<std::size_t>(b)].length_m; };
}

// Yen's own example (Wikipedia's C-D-E-F-G-H as 0..5), as undirected
// branches: the three cheapest routes from 0 to 5 cost 5, 7 and 8.
VesselGraph yenExample()
{
  VesselGraph graph;
  graph.nodes = 6;
  graph.branches = { { 0, 1, 3, 1 }, { 0, 2, 2, 1 }, { 1, 3, 4, 1 }, { 2, 1, 1, 1 }, { 2, 3, 2, 1 },
                     { 2, 4, 3, 1 }, { 3, 4, 2, 1 }, { 3, 5, 1, 1 }, { 4, 5, 2, 1 } };
  return graph;
}

} // namespace

TEST(VesselRoutes, TheCheapestRoutesComeInOrderAndNoneTwice)
{
  const VesselGraph graph = yenExample();
  const std::vector<VesselRoute> routes = cheapestRoutes(graph, 0, 5, 4, byLength(graph));
  ASSERT_EQ(routes.size(), 4u);
  // By hand: 0-2-3-5 costs 2 + 2 + 1 = 5; then two of 7 (0-1-2-3-5 and
  // 0-2-4-5), then 0-1-3-5 of 8.
  EXPECT_DOUBLE_EQ(routes[0].cost, 5.0);
  EXPECT_EQ(routes[0].nodes, (std::vector<int>{ 0, 2, 3, 5 }));
  EXPECT_DOUBLE_EQ(routes[1].cost, 7.0);
  EXPECT_DOUBLE_EQ(routes[2].cost, 7.0);
  EXPECT_NE(routes[1].nodes, routes[2].nodes);
  EXPECT_DOUBLE_EQ(routes[3].cost, 8.0);
  for (const VesselRoute& route : routes) {
    ASSERT_EQ(route.nodes.size(), route.branches.size() + 1);
    for (std::size_t i = 0; i < route.branches.size(); ++i) {
      const VesselBranch& b = graph.branches[static_cast<std::size_t>(route.branches[i])];
      EXPECT_TRUE((b.from == route.nodes[i] && b.to == route.nodes[i + 1]) ||
                  (b.to == route.nodes[i] && b.from == route.nodes[i + 1]));
    }
  }
}

namespace {

/// Every loopless route by depth-first search: the reference.
void everyRoute(const VesselGraph& graph,
                int node,
                int target,
                std::vector<int>& nodes,
                double cost,
                std::vector<std::pair<double, std::vector<int>>>& found)
{
  if (node == target) {
    found.emplace_back(cost, nodes);
    return;
  }
  for (const VesselBranch& b : graph.branches) {
    const int next = b.from == node ? b.to : b.to == node ? b.from : -1;
    if (next < 0 || std::find(nodes.begin(), nodes.end(), next) != nodes.end())
      continue;
    nodes.push_back(next);
    everyRoute(graph, next, target, nodes, cost + b.length_m, found);
    nodes.pop_back();
  }
}

} // namespace

TEST(VesselRoutes, AllRoutesOfASmallNetworkAndThenNoMore)
{
  // Asked for more than there are, every loopless route comes once, in
  // the order of cost, as a brute-force search lists them.
  const VesselGraph graph = yenExample();
  const std::vector<VesselRoute> routes = cheapestRoutes(graph, 0, 5, 100, byLength(graph));
  std::vector<std::pair<double, std::vector<int>>> reference;
  std::vector<int> start{ 0 };
  everyRoute(graph, 0, 5, start, 0.0, reference);
  ASSERT_EQ(routes.size(), reference.size()); // 13
  std::sort(reference.begin(), reference.end());
  std::vector<std::pair<double, std::vector<int>>> mine;
  for (const VesselRoute& route : routes)
    mine.emplace_back(route.cost, route.nodes);
  for (std::size_t i = 1; i < mine.size(); ++i)
    EXPECT_LE(mine[i - 1].first, mine[i].first);
  std::sort(mine.begin(), mine.end());
  EXPECT_EQ(mine, reference);
}

TEST(VesselRoutes, ABranchWithoutRoomIsNeverTaken)
{
  // Through a loop: the short arm is too narrow (infinite cost), so the
  // only route takes the long one; with it closed too there is none.
  VesselGraph graph;
  graph.nodes = 4;
  graph.branches = { { 0, 1, 10, 2 }, { 1, 2, 5, 0.2 }, { 1, 2, 9, 1.5 }, { 2, 3, 10, 2 } };
  const double infinity = std::numeric_limits<double>::infinity();
  const BranchCost roomy = [&](int b, bool) {
    const VesselBranch& branch = graph.branches[static_cast<std::size_t>(b)];
    return branch.radius_m < 0.5 ? infinity : branch.length_m;
  };
  const std::vector<VesselRoute> routes = cheapestRoutes(graph, 0, 3, 3, roomy);
  ASSERT_EQ(routes.size(), 1u);
  EXPECT_EQ(routes[0].branches, (std::vector<int>{ 0, 2, 3 }));
  EXPECT_DOUBLE_EQ(routes[0].cost, 29.0);
  const BranchCost closed = [&](int b, bool along) { return b == 2 ? infinity : roomy(b, along); };
  EXPECT_TRUE(cheapestRoutes(graph, 0, 3, 3, closed).empty());
}

TEST(VesselRoutes, TheCostCanDependOnTheDirection)
{
  // Two arms of equal length: against its flow an arm costs double, so the
  // arm whose flow runs with the travel ranks first.
  VesselGraph graph;
  graph.nodes = 4;
  graph.branches = { { 0, 1, 10, 2 }, { 1, 2, 8, 1 }, { 2, 1, 8, 1 }, { 2, 3, 10, 2 } };
  const BranchCost withFlow = [&](int b, bool along) {
    return graph.branches[static_cast<std::size_t>(b)].length_m * (along ? 1.0 : 2.0);
  };
  const std::vector<VesselRoute> routes = cheapestRoutes(graph, 0, 3, 2, withFlow);
  ASSERT_EQ(routes.size(), 2u);
  EXPECT_EQ(routes[0].branches[1], 1);
  EXPECT_DOUBLE_EQ(routes[0].cost, 28.0);
  EXPECT_EQ(routes[1].branches[1], 2);
  EXPECT_DOUBLE_EQ(routes[1].cost, 36.0);
}

TEST(VesselRoutes, BadNodesAndCostsAreRefused)
{
  const VesselGraph graph = yenExample();
  EXPECT_THROW(cheapestRoutes(graph, 0, 9, 1, byLength(graph)), std::invalid_argument);
  EXPECT_THROW(cheapestRoutes(graph, 0, 5, 1, [](int, bool) { return -1.0; }),
               std::invalid_argument);
  EXPECT_TRUE(cheapestRoutes(graph, 0, 5, 0, byLength(graph)).empty());
}

TEST(VesselRoutes, ALargeNetworksRoutesAreLooplessAndCheapestFirst)
{
  // A random tree of 1000 branches with 50 collaterals: five routes to a
  // far node, each visiting no node twice, in the order of their cost,
  // the first as cheap as the graph's own shortest way. (The time is
  // printed, not judged: bench for that.)
  std::mt19937 random(11);
  VesselGraph graph;
  graph.nodes = 1001;
  std::uniform_real_distribution<double> length(1.0, 5.0);
  for (int node = 1; node < graph.nodes; ++node) {
    const int parent = std::uniform_int_distribution<int>(std::max(0, node - 20), node - 1)(random);
    graph.branches.push_back({ parent, node, length(random), 1.0 });
  }
  for (int extra = 0; extra < 50; ++extra) {
    const int a = std::uniform_int_distribution<int>(0, graph.nodes - 1)(random);
    const int b = std::uniform_int_distribution<int>(0, graph.nodes - 1)(random);
    if (a != b)
      graph.branches.push_back({ a, b, length(random), 1.0 });
  }
  const auto started = std::chrono::steady_clock::now();
  const std::vector<VesselRoute> routes = cheapestRoutes(graph, 0, 1000, 5, byLength(graph));
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(routes.size(), 5u);
  EXPECT_NEAR(routes[0].cost, graph.distancesFrom(0)[1000], 1e-9);
  for (std::size_t r = 0; r < routes.size(); ++r) {
    std::vector<int> nodes = routes[r].nodes;
    std::sort(nodes.begin(), nodes.end());
    EXPECT_EQ(std::adjacent_find(nodes.begin(), nodes.end()), nodes.end()) << "route " << r;
    if (r > 0)
      EXPECT_LE(routes[r - 1].cost, routes[r].cost);
  }
  std::printf("5 routes over %zu branches: %.1f ms\n", graph.branches.size(), ms);
}
