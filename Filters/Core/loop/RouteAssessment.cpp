#include "RouteAssessment.h"

#include "Drag.h"
#include "Forces.h"
#include "PhysicalConstants.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrnav {

namespace {

constexpr double kPi = constants::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The curvature of three points (Menger: 4·area over the product of the
// sides), taken across a window of about one lumen diameter either side so
// that the voxel steps of an extracted centerline do not read as bends.
double windowedMaxCurvature(const std::vector<Eigen::Vector3d>& points,
                            const std::vector<double>& radii)
{
  std::vector<double> along(points.size(), 0.0);
  for (std::size_t k = 1; k < points.size(); ++k)
    along[k] = along[k - 1] + (points[k] - points[k - 1]).norm();
  double worst = 0.0;
  std::size_t before = 0, after = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double window = std::max(2.0 * radii[k], 1e-3);
    while (before + 1 < k && along[k] - along[before + 1] >= window)
      ++before;
    after = std::max(after, k);
    while (after + 1 < points.size() && along[after] - along[k] < window)
      ++after;
    if (along[k] - along[before] < window || along[after] - along[k] < window)
      continue; // the window reaches past the branch's ends
    const Eigen::Vector3d a = points[before] - points[k];
    const Eigen::Vector3d b = points[after] - points[k];
    const double sides = a.norm() * b.norm() * (b - a).norm();
    if (sides > 0.0)
      worst = std::max(worst, 2.0 * a.cross(b).norm() / sides);
  }
  return worst;
}

// The unit direction of travel over the first `reach` of `points` (from
// points[0] onwards).
Eigen::Vector3d directionOver(const std::vector<Eigen::Vector3d>& points, double reach)
{
  double along = 0.0;
  std::size_t k = 1;
  for (; k + 1 < points.size(); ++k) {
    along += (points[k] - points[k - 1]).norm();
    if (along >= reach)
      break;
  }
  const Eigen::Vector3d d = points[std::min(k, points.size() - 1)] - points[0];
  return d.norm() > 0.0 ? Eigen::Vector3d(d / d.norm()) : Eigen::Vector3d::UnitX();
}

// A branch's points in the direction of travel.
std::vector<Eigen::Vector3d> travelled(const VesselNetwork& network, int branch, bool along)
{
  std::vector<Eigen::Vector3d> points = network.branchPoints[static_cast<std::size_t>(branch)];
  if (!along)
    std::reverse(points.begin(), points.end());
  return points;
}

// The height h from the wall of the circular segment that holds the share
// c of a circle of radius R (bisection on the segment's area, monotone in h).
double segmentHeight(double share, double radius)
{
  const auto area = [radius](double h) {
    const double d = radius - h;
    return (radius * radius * std::acos(std::clamp(d / radius, -1.0, 1.0)) -
            d * std::sqrt(std::max(2.0 * radius * h - h * h, 0.0))) /
           (kPi * radius * radius);
  };
  double low = 0.0, high = 2.0 * radius;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (area(mid) < share ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

// The wall the drag law sees: the lumen, but never so close that the
// sphere would not fit (a branch without room is impassable anyway; its
// demand stays finite, as the gain design's operating point keeps it).
double dragWall(double lumenRadius_m, const ModelParameters& p)
{
  return std::max(lumenRadius_m, p.sphere.radius_m / 0.9);
}

bool joins(const VesselBranch& branch, int a, int b)
{
  return (branch.from == a && branch.to == b) || (branch.from == b && branch.to == a);
}

JunctionDemand assessJunction(const VesselNetwork& network,
                              const std::vector<double>& flow,
                              const std::vector<std::vector<int>>& incidence,
                              int node,
                              int arriving,
                              int leaving,
                              const RouteAssessmentOptions& options)
{
  const ModelParameters& p = options.parameters;
  const VesselGraph& graph = network.graph;
  const auto& parent = graph.branches[static_cast<std::size_t>(arriving)];
  const double parentRadius = parent.radius_m;
  const double reach = 2.0 * parentRadius;
  JunctionDemand j;
  j.node = node;
  j.position_m = network.nodePositions[static_cast<std::size_t>(node)];
  // Arriving: the branch's points towards the node, read back from it.
  const Eigen::Vector3d in =
    -directionOver(travelled(network, arriving, parent.from == node), reach);
  const auto leave = [&](int b) {
    return directionOver(
      travelled(network, b, graph.branches[static_cast<std::size_t>(b)].from == node), reach);
  };
  const Eigen::Vector3d out = leave(leaving);
  j.angle_rad = std::acos(std::clamp(in.dot(out), -1.0, 1.0));

  // The blood at the node: what each branch takes out of it (signed).
  double reaching = 0.0, away = 0.0, strongestAway = 0.0;
  Eigen::Vector3d awayDirection = out;
  for (int b : incidence[static_cast<std::size_t>(node)]) {
    const auto& e = graph.branches[static_cast<std::size_t>(b)];
    const double outflow =
      e.from == node ? flow[static_cast<std::size_t>(b)] : -flow[static_cast<std::size_t>(b)];
    if (outflow < 0.0)
      reaching -= outflow;
    else if (b != leaving) {
      away += outflow;
      if (outflow > strongestAway) {
        strongestAway = outflow;
        awayDirection = leave(b);
      }
    }
  }
  const bool upstream = [&] {
    const auto& e = graph.branches[static_cast<std::size_t>(leaving)];
    const double outflow = e.from == node ? flow[static_cast<std::size_t>(leaving)]
                                          : -flow[static_cast<std::size_t>(leaving)];
    return outflow < 0.0;
  }();
  // Into a branch that brings blood to the node there is no division to
  // cross: the way up it is the branch's own demand (against the flow).
  j.awayShare = reaching > 0.0 && !upstream ? std::min(away / reaching, 1.0) : 0.0;

  const double sphere = p.sphere.radius_m;
  const double height = segmentHeight(1.0 - j.awayShare, parentRadius);
  // From the axis to a sphere's radius inside the chosen stream, and no
  // nearer the wall than touching it.
  const double shift =
    std::clamp(parentRadius - height + sphere, 0.0, std::max(parentRadius - sphere, 0.0));
  const double speed = p.setpoint.baseSpeed_m_per_s;
  const double meanSpeed = reaching / (kPi * parentRadius * parentRadius);
  const double lateral =
    shift * speed / reach + meanSpeed * j.awayShare * in.cross(awayDirection).norm();
  // Across the parent towards the chosen branch (away from the blood
  // turning off when the chosen branch runs straight on).
  Eigen::Vector3d across = out - out.dot(in) * in;
  if (across.norm() < 1e-6)
    across = -(awayDirection - awayDirection.dot(in) * in);
  if (across.norm() < 1e-6)
    across = in.unitOrthogonal();
  across.normalize();
  const DragModel drag = DragModel::fromParameters(p);
  const double moment = p.sphere.moment_A_m2();
  const double wall = dragWall(parentRadius, p);
  j.lateralGradient_T_per_m = dragForceMagnitude_N(drag, lateral, wall) / moment;
  // Still held at V0 against the parent's own centre-line flow (with
  // travel where its blood runs into the junction) and the weight.
  const double parentInflow = parent.to == node ? flow[static_cast<std::size_t>(arriving)]
                                                : -flow[static_cast<std::size_t>(arriving)];
  const double centre = 2.0 * parentInflow / (kPi * parentRadius * parentRadius);
  const double axial = speed - flowLagFactor(drag, wall) * centre;
  const Eigen::Vector3d force =
    forceToHoldRelativeVelocity_N(drag, axial * in + lateral * across, wall) - netGravityForce_N(p);
  j.requiredGradient_T_per_m = (force / moment).cwiseAbs().maxCoeff();
  j.margin_T_per_m = p.scanner.maxGradient_T_per_m - j.requiredGradient_T_per_m;
  return j;
}

} // namespace

BranchDemand assessBranch(const VesselNetwork& network,
                          int branch,
                          bool along,
                          double flow_m3_per_s,
                          const RouteAssessmentOptions& options)
{
  const ModelParameters& p = options.parameters;
  const std::vector<Eigen::Vector3d> points = travelled(network, branch, along);
  std::vector<double> radii = network.branchRadii[static_cast<std::size_t>(branch)];
  if (!along)
    std::reverse(radii.begin(), radii.end());
  BranchDemand d;
  d.flowAlong_m3_per_s = along ? flow_m3_per_s : -flow_m3_per_s;
  d.length_m = network.graph.branches[static_cast<std::size_t>(branch)].length_m;
  d.minClearance_m =
    *std::min_element(radii.begin(), radii.end()) - p.sphere.radius_m - options.safetyMargin_m;
  d.maxCurvature_per_m = windowedMaxCurvature(points, radii);

  // Held at V0 along the tangent against the centre-line flow (Poiseuille,
  // the sphere's lag included) and against its weight less buoyancy.
  const DragModel drag = DragModel::fromParameters(p);
  const Eigen::Vector3d weight = netGravityForce_N(p);
  const double moment = p.sphere.moment_A_m2();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::size_t a = k > 0 ? k - 1 : k, b = std::min(k + 1, points.size() - 1);
    const Eigen::Vector3d chord = points[b] - points[a];
    if (!(chord.norm() > 0.0))
      continue;
    const Eigen::Vector3d tangent = chord / chord.norm();
    const double r = radii[k];
    const double centre = 2.0 * d.flowAlong_m3_per_s / (kPi * r * r);
    const double wall = dragWall(r, p);
    const double slip = p.setpoint.baseSpeed_m_per_s - flowLagFactor(drag, wall) * centre;
    const Eigen::Vector3d force =
      forceToHoldRelativeVelocity_N(drag, slip * tangent, wall) - weight;
    d.requiredGradient_T_per_m =
      std::max(d.requiredGradient_T_per_m, (force / moment).cwiseAbs().maxCoeff());
  }
  return d;
}

double branchCost_m(const BranchDemand& demand, double meanRadius_m, double maxGradient_T_per_m)
{
  if (!demand.passable())
    return kInfinity;
  const double cost =
    demand.length_m * (1.0 + demand.requiredGradient_T_per_m / maxGradient_T_per_m +
                       demand.maxCurvature_per_m * meanRadius_m);
  return demand.flowAlong_m3_per_s < 0.0 ? 2.0 * cost : cost;
}

RouteAssessment assessRoute(const VesselNetwork& network,
                            const std::vector<double>& flow_m3_per_s,
                            const VesselRoute& route,
                            const RouteAssessmentOptions& options)
{
  const VesselGraph& graph = network.graph;
  if (flow_m3_per_s.size() != graph.branches.size()) {
    throw std::invalid_argument("route assessment: " + std::to_string(flow_m3_per_s.size()) +
                                " branch flows for " + std::to_string(graph.branches.size()) +
                                " branches");
  }
  if (route.nodes.size() != route.branches.size() + 1 || route.branches.empty()) {
    throw std::invalid_argument("route assessment: a route needs one more node than branches, "
                                "and a branch at least");
  }
  const double gmax = options.parameters.scanner.maxGradient_T_per_m;
  RouteAssessment r;
  r.route = route;
  r.minClearance_m = kInfinity;
  r.worstJunctionMargin_T_per_m = gmax;
  for (std::size_t i = 0; i < route.branches.size(); ++i) {
    const int b = route.branches[i];
    if (b < 0 || static_cast<std::size_t>(b) >= graph.branches.size() ||
        !joins(graph.branches[static_cast<std::size_t>(b)], route.nodes[i], route.nodes[i + 1])) {
      throw std::invalid_argument(
        "route assessment: branch " + std::to_string(b) + " does not join the route's nodes " +
        std::to_string(route.nodes[i]) + " and " + std::to_string(route.nodes[i + 1]));
    }
    const bool along = graph.branches[static_cast<std::size_t>(b)].from == route.nodes[i];
    const BranchDemand d =
      assessBranch(network, b, along, flow_m3_per_s[static_cast<std::size_t>(b)], options);
    r.branches.push_back(d);
    r.length_m += d.length_m;
    r.minClearance_m = std::min(r.minClearance_m, d.minClearance_m);
    r.maxCurvature_per_m = std::max(r.maxCurvature_per_m, d.maxCurvature_per_m);
    r.againstFlow_m += d.flowAlong_m3_per_s < 0.0 ? d.length_m : 0.0;
    r.maxRequiredGradient_T_per_m =
      std::max(r.maxRequiredGradient_T_per_m, d.requiredGradient_T_per_m);
    r.cost_m += branchCost_m(d, graph.branches[static_cast<std::size_t>(b)].radius_m, gmax);
  }
  const std::vector<std::vector<int>> incidence = graph.incidence();
  for (std::size_t i = 1; i + 1 < route.nodes.size(); ++i) {
    const int node = route.nodes[i];
    if (incidence[static_cast<std::size_t>(node)].size() < 3)
      continue; // a bend, not a junction
    const JunctionDemand j = assessJunction(
      network, flow_m3_per_s, incidence, node, route.branches[i - 1], route.branches[i], options);
    r.junctions.push_back(j);
    r.worstJunctionMargin_T_per_m = std::min(r.worstJunctionMargin_T_per_m, j.margin_T_per_m);
    // The carina's distance, weighted as a branch is by what it asks.
    const double reach =
      2.0 * graph.branches[static_cast<std::size_t>(route.branches[i - 1])].radius_m;
    r.cost_m += reach * (1.0 + j.requiredGradient_T_per_m / gmax);
  }
  return r;
}

std::vector<RouteAssessment> rankedRoutes(const VesselNetwork& network,
                                          const std::vector<double>& flow_m3_per_s,
                                          int source,
                                          int target,
                                          int count,
                                          const RouteAssessmentOptions& options)
{
  return rankedRoutes(network, flow_m3_per_s, source, std::vector<int>{ target }, count, options);
}

std::vector<RouteAssessment> rankedRoutes(const VesselNetwork& network,
                                          const std::vector<double>& flow_m3_per_s,
                                          int source,
                                          const std::vector<int>& targets,
                                          int count,
                                          const RouteAssessmentOptions& options)
{
  const VesselGraph& graph = network.graph;
  if (flow_m3_per_s.size() != graph.branches.size()) {
    throw std::invalid_argument("route search: " + std::to_string(flow_m3_per_s.size()) +
                                " branch flows for " + std::to_string(graph.branches.size()) +
                                " branches");
  }
  const double gmax = options.parameters.scanner.maxGradient_T_per_m;
  // Each branch's cost both ways, once for every target.
  std::vector<double> costAlong(graph.branches.size()), costAgainst(graph.branches.size());
  for (std::size_t b = 0; b < graph.branches.size(); ++b) {
    const int id = static_cast<int>(b);
    costAlong[b] = branchCost_m(
      assessBranch(network, id, true, flow_m3_per_s[b], options), graph.branches[b].radius_m, gmax);
    costAgainst[b] = branchCost_m(assessBranch(network, id, false, flow_m3_per_s[b], options),
                                  graph.branches[b].radius_m,
                                  gmax);
  }
  const BranchCost cost = [&](int b, bool along) {
    return along ? costAlong[static_cast<std::size_t>(b)]
                 : costAgainst[static_cast<std::size_t>(b)];
  };
  std::vector<RouteAssessment> ranked;
  for (const int target : targets) {
    for (const VesselRoute& route : cheapestRoutes(graph, source, target, 2 * count, cost))
      ranked.push_back(assessRoute(network, flow_m3_per_s, route, options));
  }
  std::stable_sort(
    ranked.begin(), ranked.end(), [](const RouteAssessment& a, const RouteAssessment& b) {
      return a.cost_m < b.cost_m;
    });
  if (ranked.size() > static_cast<std::size_t>(std::max(count, 0)))
    ranked.resize(static_cast<std::size_t>(std::max(count, 0)));
  return ranked;
}

std::vector<int> endsWithin(const VesselNetwork& network,
                            const Eigen::Vector3d& point_m,
                            double radius_m,
                            int excluded)
{
  std::vector<int> degree(static_cast<std::size_t>(network.graph.nodes), 0);
  for (const VesselBranch& branch : network.graph.branches) {
    ++degree[static_cast<std::size_t>(branch.from)];
    ++degree[static_cast<std::size_t>(branch.to)];
  }
  std::vector<std::pair<double, int>> found;
  for (int n = 0; n < network.graph.nodes; ++n) {
    const double distance = (network.nodePositions[static_cast<std::size_t>(n)] - point_m).norm();
    if (n != excluded && degree[static_cast<std::size_t>(n)] == 1 && distance <= radius_m)
      found.emplace_back(distance, n);
  }
  std::sort(found.begin(), found.end());
  std::vector<int> ends;
  for (const auto& end : found)
    ends.push_back(end.second);
  return ends;
}

RoutePath routePath(const VesselNetwork& network,
                    const std::vector<double>& flow_m3_per_s,
                    const VesselRoute& route,
                    double inletFlow_m3_per_s)
{
  RoutePath path;
  for (std::size_t i = 0; i < route.branches.size(); ++i) {
    const int b = route.branches[i];
    const bool along = network.graph.branches[static_cast<std::size_t>(b)].from == route.nodes[i];
    std::vector<Eigen::Vector3d> points = travelled(network, b, along);
    std::vector<double> radii = network.branchRadii[static_cast<std::size_t>(b)];
    if (!along)
      std::reverse(radii.begin(), radii.end());
    const double flow = (along ? 1.0 : -1.0) * flow_m3_per_s[static_cast<std::size_t>(b)];
    const double share = inletFlow_m3_per_s != 0.0 ? flow / inletFlow_m3_per_s : 1.0;
    // The junction once: it keeps the arriving branch's share, so that the
    // share steps over the leaving branch's first segment.
    for (std::size_t k = i == 0 ? 0 : 1; k < points.size(); ++k) {
      path.points_m.push_back(points[k]);
      path.radii_m.push_back(radii[k]);
      path.flowShares.push_back(share);
    }
  }
  return path;
}

} // namespace mrnav
