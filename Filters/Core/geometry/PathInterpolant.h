// A vessel centre line as a smooth curve: pchip of each coordinate (and of
// the lumen radius) over cumulative chord length, as the paper interpolates
// its path, then reparameterised so that the abscissa s is the true arc
// length of that interpolant ("pathDistance").
//
// Accuracy of the reparameterisation: the length of each chord interval is
// integrated with 8-point Gauss–Legendre, halving the interval until the two
// estimates agree to 1e-13; s -> chord parameter is inverted by safeguarded
// Newton on the same quadrature. Abscissas are therefore the interpolant's
// arc length to about 1e-13 relative, and |dr/ds| = 1 to about 1e-13.
//
// What the interpolant is not: pchip is only C1 and picks zero slopes at
// every local extremum of a coordinate, so r'' jumps at the nodes and r'''
// is piecewise constant. Curvature from it carries an error of order the
// node spacing over the radius of curvature (larger next to coordinate
// extrema), and torsion is not convergent. Positions converge as h^3 and
// lengths as h^3 (measured in test_path_interpolant).
#pragma once

#include "Pchip.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <vector>

namespace mrnav {

// Derivatives of the curve with respect to the parameter named by the call.
struct CurveDerivatives
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); // m
  Eigen::Vector3d first = Eigen::Vector3d::Zero();    // dr/ds (unit along arc length)
  Eigen::Vector3d second = Eigen::Vector3d::Zero();   // d2r/ds2, 1/m
  Eigen::Vector3d third = Eigen::Vector3d::Zero();    // d3r/ds3, 1/m^2
};

struct ClosestPathPoint
{
  double abscissa_m = 0.0; // arc length of the nearest point on the curve
  double distance_m = 0.0; // from the query point to it
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
};

struct PathSamples
{
  std::vector<double> abscissa_m;
  std::vector<Eigen::Vector3d> position_m;
  std::vector<double> radius_m; // empty when the path has no radius
};

class PathInterpolant
{
public:
  // points_m: N x 3, N >= 2, finite, consecutive points distinct. radii_m:
  // empty, or N finite positive values. Throws std::invalid_argument otherwise.
  explicit PathInterpolant(const Eigen::MatrixX3d& points_m,
                           const std::vector<double>& radii_m = {});
  explicit PathInterpolant(const std::vector<Eigen::Vector3d>& points_m,
                           const std::vector<double>& radii_m = {});

  double length_m() const { return nodeAbscissa_.back(); }
  std::size_t pointCount() const { return chord_.size(); }
  bool hasRadius() const { return hasRadius_; }
  // Arc length of each input point along the interpolant.
  const std::vector<double>& nodeAbscissas_m() const { return nodeAbscissa_; }

  // Abscissas outside [0, length] are clamped to the ends; NaN throws.
  Eigen::Vector3d position(double abscissa_m) const;
  CurveDerivatives derivatives(double abscissa_m) const;
  double radius_m(double abscissa_m) const;    // throws if the path has no radius
  double radiusSlope(double abscissa_m) const; // dR/ds, dimensionless

  // A second radius for the flow (the lumen's area-equivalent radius), one
  // per input point, where the wall's radius (radius_m: the clearance to the
  // nearest wall) is smaller than the lumen is wide: bifurcations, aneurysm
  // necks, branch origins. Without it the flow radius is radius_m. Throws
  // like the constructor on a wrong count or a non-positive value.
  void setFlowRadii(const std::vector<double>& flowRadii_m);
  bool hasFlowRadius() const { return hasFlowRadius_; }
  double flowRadius_m(double abscissa_m) const;
  double flowRadiusSlope(double abscissa_m) const; // dR_flow/ds

  // The share of the run's flow that passes each input point, signed along
  // the path's direction (negative: the blood runs from the target towards
  // the injection site there): a route through a vessel network crosses
  // branches of different flow (route planning). Without it every point
  // carries the whole flow, share 1. Throws on a wrong count or a value
  // that is not finite.
  void setFlowShares(const std::vector<double>& shares);
  bool hasFlowShare() const { return hasFlowShare_; }
  double flowShare(double abscissa_m) const;
  double flowShareSlope(double abscissa_m) const; // d(share)/ds [1/m]

  // The chord-length parameterisation the splines are built on (the paper's).
  double chordParameter(double abscissa_m) const;
  double abscissaAtChordParameter(double chord_m) const;
  CurveDerivatives chordDerivatives(double chord_m) const; // derivatives w.r.t. chord
  const std::vector<double>& chordKnots_m() const { return chord_; }

  // Samples at s = 0, spacing, 2 spacing, ... and always at the end, so the
  // last interval may be shorter than spacing (never below 1e-6 spacing).
  PathSamples resample(double spacing_m) const;

  // Nearest point of the whole curve (branch and bound over the segments'
  // Bezier hulls: exact up to the per-segment Newton solve).
  ClosestPathPoint closestPoint(const Eigen::Vector3d& point_m) const;
  // Tracking query: the local minimum of distance reached by descending along
  // the curve from hintAbscissa_m (safeguarded Newton), so the answer follows
  // the curve through hairpins instead of jumping to the other limb. If the
  // descent does not settle in 64 steps, or ends farther than
  // fallbackDistance_m, the global search answers instead. With a hint near
  // the answer (the previous step's abscissa) this costs a few evaluations.
  ClosestPathPoint closestPoint(const Eigen::Vector3d& point_m,
                                double hintAbscissa_m,
                                double fallbackDistance_m = 0.01) const;

private:
  struct Segment
  {
    double u0 = 0.0, h = 0.0;
    std::array<Eigen::Vector3d, 4> a; // r(u0 + t) = a0 + a1 t + a2 t^2 + a3 t^3
    Eigen::AlignedBox3d hull;         // box around the Bezier control points
  };

  // A point of the curve as segment index and local chord offset.
  struct Location
  {
    std::size_t segment = 0;
    double t = 0.0;
  };
  struct Candidate
  {
    Location at;
    double squaredDistance = 0.0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };

  void build(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& radii);
  void addPieces(std::size_t k, double t0, double t1, int depth);
  Location locateChord(double u) const;
  Location locateAbscissa(double s) const;
  double abscissaAt(const Location& at) const;
  CurveDerivatives chordDerivativesAt(const Location& at) const;
  Candidate nearestOnSegment(std::size_t k, const Eigen::Vector3d& p) const;
  Candidate globalNearest(const Eigen::Vector3d& p, Candidate best) const;
  Candidate descend(Location start, const Eigen::Vector3d& p, bool& converged) const;
  ClosestPathPoint toResult(const Candidate& c) const;

  std::vector<double> chord_;
  std::vector<Segment> segments_;
  Pchip radius_{ { 0.0, 1.0 }, { 1.0, 1.0 } };
  bool hasRadius_ = false;
  Pchip flowRadius_{ { 0.0, 1.0 }, { 1.0, 1.0 } };
  bool hasFlowRadius_ = false;
  Pchip flowShare_{ { 0.0, 1.0 }, { 1.0, 1.0 } };
  bool hasFlowShare_ = false;
  // Arc length: pieces of segments on which one Gauss rule is accurate.
  std::vector<double> pieceT0_;           // start, local to its segment
  std::vector<double> pieceAbscissa_;     // arc length at piece start
  std::vector<std::size_t> pieceSegment_; // segment holding the piece
  std::vector<std::size_t> firstPiece_;   // per segment, plus one past the end
  std::vector<double> nodeAbscissa_;
};

} // namespace mrnav
