// What routes through a vessel network ask of the sphere and the scanner
// (loop/RouteAssessment.h), on networks built here: a loop whose shorter way
// is too narrow for the sphere, a loop whose shorter way runs against the
// flow, and a bifurcation whose small daughter the scanner cannot steer
// into. The junction's lateral demand is checked by hand on a symmetric Y.
#include "Drag.h"
#include "NetworkFlow.h"
#include "PhysicalConstants.h"
#include "RouteAssessment.h"
#include "VesselNetworkBuilder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace mrnav;

namespace {

// Polylines through corner points (mm), sampled every millimetre, one lumen
// radius each (mm); their ends at one place are one junction.
struct NetworkSketch
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::size_t>> cells;
  std::vector<double> radii;

  void add(std::vector<Eigen::Vector3d> corners, double radius_mm)
  {
    std::vector<std::size_t> cell;
    for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
      const Eigen::Vector3d a = corners[c] * 1e-3, b = corners[c + 1] * 1e-3;
      const int steps = std::max(1, static_cast<int>(std::round((b - a).norm() / 1e-3)));
      for (int i = c == 0 ? 0 : 1; i <= steps; ++i) {
        cell.push_back(points.size());
        points.push_back(a + (b - a) * (double(i) / steps));
        radii.push_back(radius_mm * 1e-3);
      }
    }
    cells.push_back(cell);
  }
  VesselNetwork build() const { return buildVesselNetwork(points, cells, radii, 0.1e-3); }
};

int nodeAt(const VesselNetwork& network, const Eigen::Vector3d& at_mm)
{
  for (std::size_t n = 0; n < network.nodePositions.size(); ++n)
    if ((network.nodePositions[n] - at_mm * 1e-3).norm() < 1e-6)
      return static_cast<int>(n);
  ADD_FAILURE() << "no node at " << at_mm.transpose() << " mm";
  return -1;
}

RouteAssessmentOptions withGmax(double gmax_mT_per_m)
{
  RouteAssessmentOptions options;
  options.parameters.scanner.maxGradient_T_per_m = gmax_mT_per_m * 1e-3;
  return options;
}

NetworkFlowOptions poiseuille()
{
  NetworkFlowOptions options;
  options.rule = FlowSplitRule::Poiseuille;
  return options;
}

const Eigen::Vector3d kS(0, 0, 0), kA(20, 0, 0);

} // namespace

TEST(RouteAssessment, TheOnlyPassableWayThroughALoopIsTakenWhereTheShorterIsTooNarrow)
{
  // S → A, then A → B straight (40 mm) but 0.35 mm in radius, under the
  // 0.3 mm sphere and its 0.1 mm margin; or round by a 2.5 mm detour (50 mm);
  // then B → T.
  const Eigen::Vector3d b(60, 0, 0), t(80, 0, 0);
  NetworkSketch sketch;
  sketch.add({ kS, kA }, 3.0);
  sketch.add({ kA, b }, 0.35);
  sketch.add({ kA, Eigen::Vector3d(40, 0, 15), b }, 2.5);
  sketch.add({ b, t }, 2.5);
  // And a twig narrower than the sphere itself (a traced vessel the image
  // barely resolves): impassable, its demand finite.
  sketch.add({ kA, Eigen::Vector3d(20, 0, -10) }, 0.1);
  const VesselNetwork network = sketch.build();
  const int source = nodeAt(network, kS), target = nodeAt(network, t);
  ASSERT_EQ(network.graph.loopsFrom(source), 1);
  const NetworkFlow flow = splitNetworkFlow(network.graph, source, 2e-6, poiseuille());
  const std::vector<RouteAssessment> routes =
    rankedRoutes(network, flow.branchFlow_m3_per_s, source, target, 3, withGmax(100));
  ASSERT_EQ(routes.size(), 1u);
  EXPECT_NEAR(routes[0].length_m, 20e-3 + 50e-3 + 20e-3, 1e-6);
  EXPECT_NEAR(routes[0].minClearance_m, 2.5e-3 - 0.3e-3 - 0.1e-3, 1e-9);
  // The narrow branch on its own: no room, an infinite cost.
  for (std::size_t n = 0; n < network.graph.branches.size(); ++n) {
    if (network.graph.branches[n].radius_m < 1e-3) {
      const BranchDemand narrow = assessBranch(
        network, static_cast<int>(n), true, flow.branchFlow_m3_per_s[n], withGmax(100));
      EXPECT_FALSE(narrow.passable());
      EXPECT_TRUE(std::isfinite(narrow.requiredGradient_T_per_m));
      EXPECT_TRUE(std::isinf(branchCost_m(narrow, network.graph.branches[n].radius_m, 0.1)));
    }
  }
}

TEST(RouteAssessment, AWayAgainstTheFlowRanksBelowALongerOneWithIt)
{
  // S → A, then to C either along a gentle arc through (40, 0, 8) (44.2 mm,
  // with the flow), or by B (40, 0, −6) and a bridge B–C (41.8 mm in all).
  // B drains by a wide outlet, C by a narrow one, so the bridge's blood runs
  // from C to B: the shorter way ends against the flow.
  const Eigen::Vector3d b(40, 0, -6), c(60, 0, 0);
  std::vector<Eigen::Vector3d> arc{ kA };
  const double bend = 29.0, centreZ = 8.0 - 29.0, half = std::asin(20.0 / 29.0);
  for (int i = 1; i < 44; ++i) {
    const double angle = -half + 2.0 * half * i / 44.0;
    arc.emplace_back(40.0 + bend * std::sin(angle), 0.0, centreZ + bend * std::cos(angle));
  }
  arc.push_back(c);
  NetworkSketch sketch;
  sketch.add({ kS, kA }, 3.0);
  sketch.add(arc, 2.0);
  sketch.add({ kA, b }, 2.0);
  sketch.add({ b, c }, 2.0);
  sketch.add({ b, Eigen::Vector3d(40, 0, -26) }, 2.5);
  sketch.add({ c, Eigen::Vector3d(80, 0, 0) }, 0.8);
  const VesselNetwork network = sketch.build();
  const int source = nodeAt(network, kS), target = nodeAt(network, c);
  const NetworkFlow flow = splitNetworkFlow(network.graph, source, 3e-6, poiseuille());
  const RouteAssessmentOptions options = withGmax(100);
  const std::vector<RouteAssessment> routes =
    rankedRoutes(network, flow.branchFlow_m3_per_s, source, target, 2, options);
  ASSERT_EQ(routes.size(), 2u);
  // The first is the longer, all of it with the flow; the second the
  // shorter, its bridge (20.9 mm) against it.
  EXPECT_GT(routes[0].length_m, routes[1].length_m);
  EXPECT_DOUBLE_EQ(routes[0].againstFlow_m, 0.0);
  EXPECT_NEAR(routes[1].againstFlow_m, std::hypot(20.0, 6.0) * 1e-3, 1e-6);
  EXPECT_LT(routes[0].cost_m, routes[1].cost_m);
  // The same way with the bridge's blood the other way round costs less:
  // the direction of the flow, not the geometry, is what it pays for.
  std::vector<double> reversed = flow.branchFlow_m3_per_s;
  const int bridge = routes[1].route.branches.back();
  reversed[static_cast<std::size_t>(bridge)] = -reversed[static_cast<std::size_t>(bridge)];
  const RouteAssessment withIt = assessRoute(network, reversed, routes[1].route, options);
  EXPECT_DOUBLE_EQ(withIt.againstFlow_m, 0.0);
  EXPECT_LT(withIt.cost_m, routes[1].cost_m);
}

TEST(RouteAssessment, ASmallDaughterTakingLittleOfTheFlowAsksMoreThanTheLargeOne)
{
  // A 3 mm parent carrying 2 ml/s forks at ±30° into a 1.2 mm daughter
  // (Murray: 1.2³/(1.2³ + 3³) = 6 % of the flow) and a 3 mm one. Into the
  // small one the sphere must cross most of the parent against 94 % of the
  // blood turning away; a G_max between the two demands steers into the
  // large daughter and not into the small.
  const Eigen::Vector3d j(30, 0, 0);
  const Eigen::Vector3d small = j + 30.0 * Eigen::Vector3d(std::cos(0.5236), 0, std::sin(0.5236));
  const Eigen::Vector3d large = j + 30.0 * Eigen::Vector3d(std::cos(0.5236), 0, -std::sin(0.5236));
  NetworkSketch sketch;
  sketch.add({ kS, j }, 3.0);
  sketch.add({ j, small }, 1.2);
  sketch.add({ j, large }, 3.0);
  const VesselNetwork network = sketch.build();
  const int source = nodeAt(network, kS);
  const NetworkFlow flow = splitNetworkFlow(network.graph, source, 2e-6);
  // Without gravity: its 35.5 mT/m on the vertical axis would be the
  // largest per-axis demand of both junctions (the push is horizontal).
  const auto into = [&](const Eigen::Vector3d& end, double gmax) {
    RouteAssessmentOptions options = withGmax(gmax);
    options.parameters.gravity.enabled = false;
    const auto routes =
      rankedRoutes(network, flow.branchFlow_m3_per_s, source, nodeAt(network, end), 1, options);
    EXPECT_EQ(routes.size(), 1u);
    EXPECT_EQ(routes.front().junctions.size(), 1u);
    return routes.front().junctions.front();
  };
  const JunctionDemand toSmall = into(small, 400), toLarge = into(large, 400);
  EXPECT_NEAR(toSmall.angle_rad, 0.5236, 0.01);
  EXPECT_NEAR(toSmall.awayShare, 27.0 / (27.0 + 1.728), 1e-6);
  EXPECT_NEAR(toLarge.awayShare, 1.728 / (27.0 + 1.728), 1e-6);
  EXPECT_GT(toSmall.lateralGradient_T_per_m, 5.0 * toLarge.lateralGradient_T_per_m);
  EXPECT_GT(toSmall.requiredGradient_T_per_m, toLarge.requiredGradient_T_per_m);
  EXPECT_TRUE(toSmall.steerable());
  const double between_mT =
    0.5e3 * (toSmall.requiredGradient_T_per_m + toLarge.requiredGradient_T_per_m);
  const JunctionDemand small2 = into(small, between_mT), large2 = into(large, between_mT);
  EXPECT_TRUE(large2.steerable());
  EXPECT_FALSE(small2.steerable());
  EXPECT_NEAR(small2.margin_T_per_m, between_mT * 1e-3 - small2.requiredGradient_T_per_m, 1e-15);
  // The demand does not depend on G_max; the margin is against it.
  EXPECT_DOUBLE_EQ(small2.requiredGradient_T_per_m, toSmall.requiredGradient_T_per_m);
}

TEST(RouteAssessment, ASymmetricSplitAsksTheDragOfCrossingTheAxisByTheSpheresRadius)
{
  // Equal daughters at ±30° (no gravity: the paper preset): half the flow
  // turns away, the dividing plane is on the axis; the sphere shifts by its
  // radius r_s within one parent diameter at V0 while half the blood's mean
  // speed turns by 30°, and it is held at V0 against the centre-line flow.
  const Eigen::Vector3d j(30, 0, 0);
  const Eigen::Vector3d up = j + 30.0 * Eigen::Vector3d(std::cos(0.5236), 0, std::sin(0.5236));
  const Eigen::Vector3d down = j + 30.0 * Eigen::Vector3d(std::cos(0.5236), 0, -std::sin(0.5236));
  NetworkSketch sketch;
  sketch.add({ kS, j }, 3.0);
  sketch.add({ j, up }, 2.4);
  sketch.add({ j, down }, 2.4);
  const VesselNetwork network = sketch.build();
  const int source = nodeAt(network, kS);
  const double inlet = 1e-6;
  const NetworkFlow flow = splitNetworkFlow(network.graph, source, inlet);
  RouteAssessmentOptions options;
  options.parameters = makeModelParameters(Preset::Paper);
  const auto routes =
    rankedRoutes(network, flow.branchFlow_m3_per_s, source, nodeAt(network, up), 1, options);
  ASSERT_EQ(routes.size(), 1u);
  ASSERT_EQ(routes[0].junctions.size(), 1u);
  const JunctionDemand& demand = routes[0].junctions[0];
  EXPECT_NEAR(demand.awayShare, 0.5, 1e-12);
  const ModelParameters& p = options.parameters;
  const DragModel drag = DragModel::fromParameters(p);
  const double radius = 3e-3, v0 = p.setpoint.baseSpeed_m_per_s;
  const double mean = inlet / (constants::pi * radius * radius);
  const double lateral = p.sphere.radius_m * v0 / (2.0 * radius) + mean * 0.5 * std::sin(0.5236);
  EXPECT_NEAR(demand.lateralGradient_T_per_m,
              dragForceMagnitude_N(drag, lateral, radius) / p.sphere.moment_A_m2(),
              1e-3 * demand.lateralGradient_T_per_m);
  // Along +x, across towards +z (the chosen daughter's side).
  const Eigen::Vector3d slip(v0 - flowLagFactor(drag, radius) * 2.0 * mean, 0.0, lateral);
  const Eigen::Vector3d hold =
    forceToHoldRelativeVelocity_N(drag, slip, radius) / p.sphere.moment_A_m2();
  EXPECT_NEAR(demand.requiredGradient_T_per_m,
              hold.cwiseAbs().maxCoeff(),
              2e-3 * demand.requiredGradient_T_per_m);
}

TEST(RouteAssessment, TheRoutesPathCarriesEachBranchsShareOfTheFlow)
{
  const Eigen::Vector3d j(30, 0, 0), up(60, 0, 20), down(60, 0, -20);
  NetworkSketch sketch;
  sketch.add({ kS, j }, 3.0);
  sketch.add({ j, up }, 2.0);
  sketch.add({ j, down }, 3.0);
  const VesselNetwork network = sketch.build();
  const int source = nodeAt(network, kS);
  const NetworkFlow flow = splitNetworkFlow(network.graph, source, 4e-6);
  const auto routes =
    rankedRoutes(network, flow.branchFlow_m3_per_s, source, nodeAt(network, up), 1, withGmax(40));
  ASSERT_EQ(routes.size(), 1u);
  const RoutePath path = routePath(network, flow.branchFlow_m3_per_s, routes[0].route, 4e-6);
  ASSERT_EQ(path.points_m.size(), path.flowShares.size());
  EXPECT_NEAR((path.points_m.front() - kS * 1e-3).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.points_m.back() - up * 1e-3).norm(), 0.0, 1e-12);
  const double daughter = 8.0 / (8.0 + 27.0); // Murray: r³
  for (std::size_t k = 0; k < path.points_m.size(); ++k) {
    EXPECT_NEAR(path.flowShares[k], path.points_m[k].x() <= 30e-3 + 1e-9 ? 1.0 : daughter, 1e-12)
      << k;
    if (k > 0)
      EXPECT_GT((path.points_m[k] - path.points_m[k - 1]).norm(), 0.5e-3); // the junction once
  }
  // Back the same way: the daughter's blood runs against travel.
  VesselRoute back = routes[0].route;
  std::reverse(back.nodes.begin(), back.nodes.end());
  std::reverse(back.branches.begin(), back.branches.end());
  const RoutePath reverse = routePath(network, flow.branchFlow_m3_per_s, back, 4e-6);
  EXPECT_NEAR(reverse.flowShares.front(), -daughter, 1e-12);
  EXPECT_DOUBLE_EQ(reverse.flowShares.back(), -1.0);
}

TEST(RouteAssessment, RoutesToSeveralEndsAreTheCheapestOverThemAll)
{
  // A parent forks into a large and a small daughter whose ends lie 5 and
  // 7 mm from a target point between them, and a third daughter ends 40 mm
  // away. The ends within 10 mm are the two daughters', nearest first; the
  // routes to either are the union of each end's own, cheapest first, and
  // the single-target search agrees with it end by end.
  const Eigen::Vector3d j(30, 0, 0), near(60, 5, 0), nearer(60, -3, 0), far(30, 40, 0);
  NetworkSketch sketch;
  sketch.add({ kS, j }, 3.0);
  sketch.add({ j, near }, 1.5);
  sketch.add({ j, nearer }, 2.5);
  sketch.add({ j, far }, 2.5);
  const VesselNetwork network = sketch.build();
  const int source = nodeAt(network, kS);
  const NetworkFlow flow = splitNetworkFlow(network.graph, source, 2e-6);
  const Eigen::Vector3d target_mm(60, 0, 0);
  const std::vector<int> ends = endsWithin(network, target_mm * 1e-3, 10e-3, source);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0], nodeAt(network, nearer));
  EXPECT_EQ(ends[1], nodeAt(network, near));
  // The source is an end too, but never a target.
  EXPECT_TRUE(endsWithin(network, kS * 1e-3, 1e-3, source).empty());
  EXPECT_EQ(endsWithin(network, kS * 1e-3, 1e-3, -1).size(), 1u);

  const RouteAssessmentOptions options = withGmax(400);
  const auto both = rankedRoutes(network, flow.branchFlow_m3_per_s, source, ends, 3, options);
  ASSERT_EQ(both.size(), 2u); // a tree: one route to each end
  EXPECT_LE(both[0].cost_m, both[1].cost_m);
  for (const RouteAssessment& route : both) {
    const auto alone =
      rankedRoutes(network, flow.branchFlow_m3_per_s, source, route.route.nodes.back(), 1, options);
    ASSERT_EQ(alone.size(), 1u);
    EXPECT_EQ(alone.front().route.branches, route.route.branches);
    EXPECT_DOUBLE_EQ(alone.front().cost_m, route.cost_m);
  }
  EXPECT_NE(both[0].route.nodes.back(), both[1].route.nodes.back());
  // --k 1 keeps the cheapest of them all.
  const auto best = rankedRoutes(network, flow.branchFlow_m3_per_s, source, ends, 1, options);
  ASSERT_EQ(best.size(), 1u);
  EXPECT_EQ(best.front().route.nodes.back(), both[0].route.nodes.back());
}
