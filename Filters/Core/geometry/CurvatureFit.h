// Curvature, torsion and the Frenet frame of a path from a smooth (C2 and
// better) fit of its nodes over arc length, not from the pchip interpolant:
// pchip is only C1, so its r'' jumps at every node and its curvature is noise
// (PHYSICS.md, "Path geometry"). Positions and the setpoint path stay pchip.
//
// Method: local polynomial regression. At an abscissa c the nodes (s_i, p_i)
// with |s_i - c| <= 5 w are fitted, by weighted least squares with Gaussian
// weights exp(-(s_i - c)^2 / 2w^2), by a polynomial of degree 5 in
// (s - c) / w; its coefficients give r, r', r'', r''' (and r'''') at c.
// Why this one:
// - Irregular spacing needs nothing special (the weights sit on the nodes'
//   own abscissas), and at the ends the window just becomes one-sided: no
//   reflection, which would force r'' = 0 (natural smoothing spline) or bend
//   the end (a reflected Gaussian).
// - Degree 5 reproduces polynomials up to degree 5 exactly, so the smoothing
//   bias is of fourth order: on a circle of radius rho the curvature is
//   scaled by (1 + x) exp(-x), x = (w / rho)^2 / 2 (about 1 - (w/rho)^4 / 8),
//   and so is r''' (torsion). A plain Gaussian average of the points would
//   lose (w / rho)^2 / 2, and pull bends inwards. A bend that is short as
//   well as tight loses more: the phantom S-curve's (radius 4.9 mm over about
//   6 mm of arc) keeps 80 % at w = 3.6 mm, 95 % at 2 mm, 99 % at 1 mm.
// - For r'' degree 5 has the noise of degree 4 (with symmetric weights the
//   odd terms decouple) and the bias of the third derivative falls from
//   second to fourth order. The price of the high degree: the response to a
//   step in curvature overshoots once, weakly (about 5 % of the step, a width
//   past it), and the noise in K falls only as w^-2.5.
// Two passes. The nodes' abscissas are the arc length of pchip through the
// noisy points, which jitter lengthens chord by chord: a speed noise of
// several per cent that r' and r'' would weigh with different kernels (their
// ratio, the curvature, then errs by 3 to 5 % at 0.1 mm jitter every 0.5 mm).
// Pass 1 fits over those abscissas; pass 2 refits over the arc length of the
// pass-1 curve, each node at its foot on that curve (parameter correction),
// so that the fit is one smooth curve of speed 1 to the second order of the
// jitter, whose curvature does not depend on how the nodes were spaced.
// Ends: within 3 widths of an end the width grows smoothly to 2 widths at
// the end, since a one-sided window of degree 5 has many times the noise of
// a centred one (on a noisy circle the worst curvature error at the ends
// falls from 160 % to 35 %; on an exact one the bias there grows to 1 %).
// Exact nodes (kExactResidualShare) keep their width to the ends: the
// irregular helix then has K within 0.24 % and torsion within 1.9 % up to
// them. Noise still costs more at the ends than inside: on a straight path
// with 0.05 mm jitter every 0.5 mm (width 2.25 mm) K reaches 0.15 /mm
// within 3 widths of an end, 0.02 /mm inside. A lower degree or a wider
// window at the ends would lower that, but costs a noisy bend there far
// more bias than it saves noise (R = 10 mm, 0.1 mm jitter: the RMS error of
// K at the ends 4 % with this rule, 16 % with degree 3 over 3 widths).
// Table: the fit is evaluated at build time on abscissas spaced at most
// w / 8 (at most 64 per path node and kMaxTableNodes in all), and each of
// r, r', r'', r''' is interpolated between them by a cubic Hermite with the
// next derivative as its slope. So every returned derivative, the
// curvature, the torsion and the frame are continuous in s (the curvature
// C1), a query costs a few tens of flops (under a microsecond for all four
// queries), allocates nothing, and the result is deterministic. The table
// changes K by under 1e-3 (relative, against one 8 times finer), and the
// torsion by under 1e-3 on exact data, 1 % on noisy data: below the fit's
// own bias and noise.
//
// Degenerate windows: where fewer nodes than the degree needs carry weight
// (a width below the node spacing, a gap, a path of 2 or 3 nodes), the
// degree is lowered until the weighted design is well conditioned (a degree
// whose power is explained by the lower ones to within 1e-7 of its norm is
// dropped); with one node only the window is straight along the chord
// through it. Straight data give curvature 0, torsion 0 and a carried normal.
#pragma once

#include "CurveGeometry.h"
#include "PathInterpolant.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace mrnav {

/// Default smoothing width w of the fit, m.
/// With a lumen radius: w = 1.5 R_med (R_med the median radius over the
/// nodes), at least 2 h_med (h_med the median node spacing). The centre of a
/// tube is defined only to a fraction of its radius, so detail finer than R
/// is noise (voxel jitter, centering error); a tube cannot bend tighter than
/// K R = 1, and a circular bend with K R <= 1/2 keeps at least 96.7 % of its
/// curvature at w = 1.5 R, while the jitter in K falls as w^-2.5 (0.1 mm
/// jitter every 0.5 mm: 6 % of K = 0.1 /mm at worst at w = 6 mm, 15 % at
/// 4.5 mm). Short tight bends lose more (see above): give a narrower width
/// where the path is clean and its bends are tight for its radius.
/// Without a radius: w = 4 h_med (noise unknown; about ten nodes carry
/// weight, and a bend of radius 10 h_med keeps 99.7 %).
/// Throws std::invalid_argument if the spacing underflows to 0.
double defaultCurvatureWidth_m(const PathInterpolant& path);

class CurvatureFit
{
public:
  static constexpr int kDegree = 5;
  /// Fitting window, in widths either side (the Gaussian weight there is
  /// 3.7e-6).
  static constexpr double kWindowWidths = 5.0;
  static constexpr std::size_t kMaxTableNodes = 1u << 15;
  /// Within kEndWidths widths of an end the width grows, smoothly, to
  /// (1 + kEndWidening) widths at the end: a one-sided window of degree 5 has
  /// many times the noise of a centred one.
  static constexpr double kEndWidths = 3.0;
  static constexpr double kEndWidening = 1.0;
  /// Nodes whose RMS distance from the fit is at most this share of the
  /// width are exact (an analytic curve, a resampled smooth one): their
  /// width does not grow at the ends, where it would only add bias (the
  /// irregular helix's torsion within one window of its ends: 24 % off with
  /// the widening, 1.9 % without).
  static constexpr double kExactResidualShare = 1e-3;
  /// Curvatures below this over the width are reported as 0 (a straight
  /// stretch: no osculating plane, torsion 0). Round-off on collinear nodes
  /// stays some orders of magnitude below it.
  static constexpr double kStraightCurvatureTimesWidth = 1e-8;
  /// Nodes whose RMS distance from the fit is at most this share of the
  /// width are smooth (exact or well-centred): in a bend of radius ρ their
  /// width is then at most 0.4 ρ, never below a third of the width. A short
  /// bend (K varying over a few mm) loses more than a circle's (1 + x)e^−x:
  /// the width 1.5 R took 18 % off the exact phantom S-curve's bends
  /// (ρ = 4.9 mm, R ≈ 2.4 mm), the capped width 8.5 %, 1 mm only 1.3 %.
  /// (0.3 ρ took the extracted helix from 3 % to 6 %: its jitter grows as
  /// w^-2.5.)
  static constexpr double kSmoothResidualShare = 0.01;
  static constexpr double kBendWidthTimesCurvature = 0.4;
  static constexpr double kMinBendWidthShare = 1.0 / 3.0;
  static constexpr int kBendRounds = 2;

  /// The path's own nodes (PathInterpolant::nodeAbscissas_m() and position()
  /// at them) fitted with width_m (> 0 and finite; std::invalid_argument
  /// otherwise; use defaultCurvatureWidth_m for the automatic one).
  CurvatureFit(const PathInterpolant& path, double width_m);

  double width_m() const { return width_; }
  double length_m() const { return length_; }
  /// Spacing of the table the fit is evaluated on, m.
  double tableSpacing_m() const { return step_; }
  /// RMS distance of the nodes from the fit at the given width, m: what
  /// decides whether bends may narrow it (kSmoothResidualShare).
  double nodeResidual_m() const { return residual_; }

  /// Abscissas are clamped to [0, length]; NaN throws std::invalid_argument.
  double curvature_per_m(double abscissa_m) const;
  /// 0 where straight.
  double torsion_per_m(double abscissa_m) const;
  /// The fit's position and its first to third derivatives with respect to
  /// its own arc length, at the point the path's abscissa maps to (|first|
  /// is 1 to the smoothing's effect on the length: 1e-4 on a clean circle).
  CurveDerivatives derivatives(double abscissa_m) const;
  /// Frenet frame of the fit; on straight stretches the normal carries
  /// previousNormal as mrnav::frenetFrame does.
  FrenetFrame frame(double abscissa_m,
                    const Eigen::Vector3d& previousNormal = Eigen::Vector3d::Zero()) const;
  /// Largest curvature along the whole path (table nodes and quarter points).
  double maxCurvature_per_m() const { return maxCurvature_; }

private:
  struct Interval
  {
    std::size_t node = 0; // table node at its start
    double t = 0.0;       // position in it, [0, 1]
  };
  // Fits nodes (s ascending, p their positions) at each table node's
  // centre (an abscissa on the nodes' scale).
  void tabulate(const PathInterpolant& path,
                const std::vector<double>& s,
                const std::vector<Eigen::Vector3d>& p,
                const std::vector<double>& centre);
  // Width of the fit at a distance from the nearer end.
  double widthAt(double fromEnd) const;
  // Both passes of the fit (see the constructor), with the current caps.
  void fitTwice(const PathInterpolant& path,
                const std::vector<double>& s,
                const std::vector<Eigen::Vector3d>& p,
                const std::vector<double>& centre);
  // Caps the width at kBendWidthTimesCurvature / K of the current fit;
  // true when that narrows it somewhere.
  bool capWidthToBends();
  // Arc length of the tabulated curve over the first t of an interval.
  double arcLength(std::size_t node, double t) const;
  // Abscissa of the foot of point on the tabulated curve, near start.
  double footAbscissa(const Eigen::Vector3d& point, double start) const;
  Interval locate(double abscissa_m) const;
  Eigen::Vector3d field(const Interval& at, int order) const;
  // Curvature of the fit from r' and r'', with the straight threshold.
  double curvatureOf(const Eigen::Vector3d& first, const Eigen::Vector3d& second) const;
  Eigen::Vector3d tangentOf(const Interval& at, const Eigen::Vector3d& first) const;

  double width_ = 0.0;
  double length_ = 0.0;
  double step_ = 0.0;
  // derivative_[k][j]: d^k r / da^k at table node j (s = j step), k = 0..4,
  // a the fit's own arc length; speed_[j] = da/ds there.
  std::vector<Eigen::Vector3d> derivative_[5];
  std::vector<double> speed_;
  // Unit chord of the nodes around table node j: the direction where the
  // fit's own r' vanishes.
  std::vector<Eigen::Vector3d> chordDirection_;
  double maxCurvature_ = 0.0;
  double endWidening_ = kEndWidening; // 0 for exact nodes
  double residual_ = 0.0;             // RMS distance of the nodes from the pilot fit, m
  // Per table node, the largest width a bend there allows (empty: none).
  std::vector<double> widthCap_;
};

struct CurveGeometrySample
{
  double abscissa_m = 0.0;
  double curvature_per_m = 0.0;
  double torsion_per_m = 0.0;
  FrenetFrame frame;
};

// Geometry at the given abscissas from a C2 fit of the path's nodes
// (CurvatureFit.h), not from pchip's derivatives, whose curvature is noise;
// normals on straight stretches carry the previous sample's.
std::vector<CurveGeometrySample> sampleCurveGeometry(const CurvatureFit& fit,
                                                     const std::vector<double>& abscissas_m);
// The same with a fit of the given width (m, > 0; std::invalid_argument
// otherwise), or of defaultCurvatureWidth_m(path).
std::vector<CurveGeometrySample> sampleCurveGeometry(const PathInterpolant& path,
                                                     const std::vector<double>& abscissas_m,
                                                     double width_m);
std::vector<CurveGeometrySample> sampleCurveGeometry(const PathInterpolant& path,
                                                     const std::vector<double>& abscissas_m);

} // namespace mrnav
