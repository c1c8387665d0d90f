// What a route through a vessel network asks of the sphere and the scanner
// (route planning), before any simulation: the room it leaves, how sharply
// it bends, how far it runs against the flow, the gradient it needs to hold
// the sphere at speed against the flow and gravity, and at each junction the
// lateral gradient that steers the sphere into the chosen daughter against
// the flow turning away (PHYSICS.md, "Flow in a vascular tree"). These rank
// the candidate routes; the existing plan chain then simulates and judges
// each one.
//
// The junction's steering demand is an estimate, stated so that it can be
// checked: the blood divides along a plane across the parent's lumen that
// leaves the chosen daughter's share of the flow on its side (plug flow);
// the sphere on the axis must cross it by its own radius within the
// distance before the carina, taken as one parent diameter, at the travel
// speed, while the blood turning away carries it the other way at the mean
// speed times the turning share times the sine of the turn. That lateral
// slip is pushed while the sphere is still held at V0 against the parent's
// centre-line flow and against gravity: the gradient needed there is the
// drag at the whole slip (axial and lateral, wall factor of the parent)
// less the weight, over M·V, per axis, and its margin is G_max less that.
#pragma once

#include "ModelParameters.h"
#include "VesselNetworkBuilder.h"
#include "VesselRoutes.h"

#include <Eigen/Core>

#include <vector>

namespace mrnav {

struct RouteAssessmentOptions
{
  /// The sphere, its drag and gravity (the preset's), the scanner's G_max
  /// and the travel speed V0.
  ModelParameters parameters = makeModelParameters(Preset::Physical);
  double safetyMargin_m = 0.1e-3; ///< kept from the wall beyond the sphere (the corridor's)
};

/// One branch travelled in one direction.
struct BranchDemand
{
  double length_m = 0.0;
  double minClearance_m = 0.0; ///< lumen radius − sphere radius − margin, least
  double maxCurvature_per_m = 0.0;
  double flowAlong_m3_per_s = 0.0; ///< the branch's mean flow along travel (< 0: against)
  /// The largest per-axis gradient that holds the sphere at V0 against the
  /// drag of the centre-line flow and against gravity [T/m].
  double requiredGradient_T_per_m = 0.0;
  bool passable() const { return minClearance_m > 0.0; }
};

/// One junction of a route: from the branch arrived by into the one left by.
struct JunctionDemand
{
  int node = -1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double angle_rad = 0.0; ///< the turn from the arriving to the leaving branch
  double awayShare =
    0.0; ///< of the blood reaching the junction, the share not into the chosen branch
  /// The lateral push alone: the drag at the lateral slip over M·V [T/m].
  double lateralGradient_T_per_m = 0.0;
  /// The largest per-axis gradient at the junction: the push, the hold
  /// against the parent's flow and gravity together [T/m].
  double requiredGradient_T_per_m = 0.0;
  double margin_T_per_m = 0.0; ///< G_max − requiredGradient (< 0: cannot steer)
  bool steerable() const { return margin_T_per_m >= 0.0; }
};

struct RouteAssessment
{
  VesselRoute route;
  std::vector<BranchDemand> branches; ///< along route.branches
  std::vector<JunctionDemand> junctions;
  double length_m = 0.0;
  double minClearance_m = 0.0;
  double maxCurvature_per_m = 0.0;
  double againstFlow_m = 0.0; ///< length travelled against the branch's mean flow
  double maxRequiredGradient_T_per_m = 0.0;
  double worstJunctionMargin_T_per_m = 0.0; ///< G_max where the route has no junction
  /// The route's cost: length, weighted by what each branch asks of G_max,
  /// doubled against the flow, plus each junction's steering demand
  /// (routeCost). Infinite when a branch has no room.
  double cost_m = 0.0;
};

/// `branch` travelled along its points (`along`) or against them; `flow`
/// is its mean flow from its `from` node to its `to` node.
BranchDemand assessBranch(const VesselNetwork& network,
                          int branch,
                          bool along,
                          double flow_m3_per_s,
                          const RouteAssessmentOptions& options);

/// The cost of travelling a branch, for the route search: infinite when it
/// has no room, else L (1 + G_required/G_max + κ_max·R̄), doubled against the
/// flow.
double branchCost_m(const BranchDemand& demand, double meanRadius_m, double maxGradient_T_per_m);

/// Every measure of `route`, over `flow` (one mean flow per branch along
/// its points, NetworkFlow). Throws std::invalid_argument when the flow has
/// the wrong count or the route's branches do not join its nodes.
RouteAssessment assessRoute(const VesselNetwork& network,
                            const std::vector<double>& flow_m3_per_s,
                            const VesselRoute& route,
                            const RouteAssessmentOptions& options);

/// Up to `count` routes from node `source` to node `target`, searched by
/// branch cost (cheapestRoutes) among twice as many and ranked by the whole
/// cost, junctions included; routes through a branch without room are
/// never taken. Empty when none leads there.
std::vector<RouteAssessment> rankedRoutes(const VesselNetwork& network,
                                          const std::vector<double>& flow_m3_per_s,
                                          int source,
                                          int target,
                                          int count,
                                          const RouteAssessmentOptions& options);

/// The same to whichever of `targets` each route reaches: the `count`
/// cheapest over them all (each target's own best are searched, so none of
/// the overall best is missed). Ties keep the targets' order.
std::vector<RouteAssessment> rankedRoutes(const VesselNetwork& network,
                                          const std::vector<double>& flow_m3_per_s,
                                          int source,
                                          const std::vector<int>& targets,
                                          int count,
                                          const RouteAssessmentOptions& options);

/// The network's ends (nodes with one branch) within `radius_m` of
/// `point_m`, nearest first, `excluded` (the source) left out.
std::vector<int> endsWithin(const VesselNetwork& network,
                            const Eigen::Vector3d& point_m,
                            double radius_m,
                            int excluded);

/// The route as one path from source to target: its points (junctions
/// once), radii, and the flow share at each point (the branch's flow along
/// travel over `inletFlow`; at a junction the leaving branch's).
struct RoutePath
{
  std::vector<Eigen::Vector3d> points_m;
  std::vector<double> radii_m;
  std::vector<double> flowShares;
};
RoutePath routePath(const VesselNetwork& network,
                    const std::vector<double>& flow_m3_per_s,
                    const VesselRoute& route,
                    double inletFlow_m3_per_s);

} // namespace mrnav
