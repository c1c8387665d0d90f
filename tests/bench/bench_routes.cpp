// Route planning over a vessel network (route planning): the search that is
// run again whenever the target moves. A lattice of 1000 branches (a 20 by
// 26 grid of junctions and a stub at two corners, each branch 10 mm of
// vessel sampled every mm, radii
// from 0.6 to 3 mm, the flow of a Poiseuille network from one corner), and
// the k cheapest routes to the far corner, each assessed (RouteAssessment.h).
#include "NetworkFlow.h"
#include "RouteAssessment.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

struct Lattice
{
  mrnav::VesselNetwork network;
  std::vector<double> flow;
  int source = 0, target = 0;
};

const Lattice& lattice()
{
  static const Lattice made = [] {
    Lattice l;
    constexpr int columns = 20, rows = 26;
    const auto node = [](int i, int j) { return i + columns * j; };
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i)
        l.network.nodePositions.emplace_back(0.01 * i, 0.0, 0.01 * j);
    const auto add = [&](int a, int b, int seed) {
      const Eigen::Vector3d p = l.network.nodePositions[static_cast<std::size_t>(a)];
      const Eigen::Vector3d q = l.network.nodePositions[static_cast<std::size_t>(b)];
      const double radius = 0.6e-3 + 2.4e-3 * (0.5 + 0.5 * std::sin(1.7 * seed));
      std::vector<Eigen::Vector3d> points;
      for (int k = 0; k <= 10; ++k)
        points.push_back(p + (q - p) * (k / 10.0) +
                         Eigen::Vector3d(0.0, 0.5e-3 * std::sin(0.3 * k * seed), 0.0) *
                           (k > 0 && k < 10));
      l.network.graph.branches.push_back({ a, b, 0.01, radius });
      l.network.branchPoints.push_back(points);
      l.network.branchRadii.push_back(std::vector<double>(points.size(), radius));
    };
    int seed = 0;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        if (i + 1 < columns)
          add(node(i, j), node(i + 1, j), ++seed);
        if (j + 1 < rows)
          add(node(i, j), node(i, j + 1), ++seed);
      }
    // The inlet and the outlet stubs at two corners: the network's ends.
    l.network.nodePositions.emplace_back(-0.01, 0.0, 0.0);
    l.source = static_cast<int>(l.network.nodePositions.size()) - 1;
    add(l.source, node(0, 0), ++seed);
    l.network.nodePositions.emplace_back(0.01 * columns, 0.0, 0.01 * (rows - 1));
    l.target = static_cast<int>(l.network.nodePositions.size()) - 1;
    add(node(columns - 1, rows - 1), l.target, ++seed);
    l.network.graph.nodes = static_cast<int>(l.network.nodePositions.size());
    mrnav::NetworkFlowOptions options;
    options.rule = mrnav::FlowSplitRule::Poiseuille;
    l.flow = mrnav::splitNetworkFlow(l.network.graph, l.source, 5e-6, options).branchFlow_m3_per_s;
    return l;
  }();
  return made;
}

void BM_RouteSearch(benchmark::State& state)
{
  const Lattice& l = lattice();
  const mrnav::RouteAssessmentOptions options;
  for (auto _ : state) {
    const auto routes = mrnav::rankedRoutes(
      l.network, l.flow, l.source, l.target, static_cast<int>(state.range(0)), options);
    benchmark::DoNotOptimize(routes.data());
  }
  state.counters["branches"] = static_cast<double>(l.network.graph.branches.size());
}
BENCHMARK(BM_RouteSearch)->Arg(1)->Arg(5)->Unit(benchmark::kMillisecond);

} // namespace
