#include "InertialMotion.h"

#include <algorithm>
#include <cmath>

namespace mrnav {

namespace {

/// ∫₀ʰ e^(−r/τ) dr = τ (1 − e^(−h/τ)) (τ > 0), without the cancellation of 1 − e for h ≪ τ.
double decayIntegralOf(double tau_s, double h_s)
{
  return -tau_s * std::expm1(-h_s / tau_s);
}

/// P∥ = ŵŵᵀ and P⊥ = I − P∥ (P∥ zero when the slip has no direction).
void projectors(const VelocityRelaxation& r, Eigen::Matrix3d& along, Eigen::Matrix3d& across)
{
  const double norm = r.slipDirection.norm();
  along.setZero();
  if (norm > 0.0 && r.along_s > 0.0) {
    const Eigen::Vector3d w = r.slipDirection / norm;
    along = w * w.transpose();
  }
  across = Eigen::Matrix3d::Identity() - along;
}

/// The projectors and whether the slip has a direction (!along.isZero()):
/// the same for every interval of one relaxation, so made once per noise
/// integral rather than twice per node.
struct Projectors
{
  Eigen::Matrix3d along, across;
  bool anisotropic = false;
  explicit Projectors(const VelocityRelaxation& r)
  {
    projectors(r, along, across);
    anisotropic = !along.isZero();
  }
};

Eigen::Matrix3d decayOf(const VelocityRelaxation& r, const Projectors& p, double h_s)
{
  Eigen::Matrix3d e = std::exp(-h_s / r.across_s) * p.across;
  if (p.anisotropic)
    e += std::exp(-h_s / r.along_s) * p.along;
  return e;
}

Eigen::Matrix3d decayIntegralOf(const VelocityRelaxation& r, const Projectors& p, double h_s)
{
  Eigen::Matrix3d phi = decayIntegralOf(r.across_s, h_s) * p.across;
  if (p.anisotropic)
    phi += decayIntegralOf(r.along_s, h_s) * p.along;
  return phi;
}

InertialMatrix transitionOf(const VelocityRelaxation& r,
                            const Projectors& p,
                            const Eigen::Matrix3d& velocityGradient_per_s,
                            double h_s)
{
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d e = decayOf(r, p, h_s);
  const Eigen::Matrix3d phi = decayIntegralOf(r, p, h_s);
  InertialMatrix f = InertialMatrix::Zero();
  f.block<3, 3>(0, 0) = identity + h_s * velocityGradient_per_s;
  f.block<3, 3>(0, 3) = phi;
  f.block<3, 3>(0, 6) = h_s * identity - phi;
  f.block<3, 3>(3, 3) = e;
  f.block<3, 3>(3, 6) = identity - e;
  f.block<3, 3>(6, 6) = identity;
  return f;
}

// The products of the transition's sandwich with its zero blocks left out.
// F is block upper triangular (3 × 3 blocks; zero below the diagonal), Q_c
// block diagonal. Each entry is the sum over k in ascending order from 0.0,
// as Eigen's product of 9 × 9 matrices forms it, less only terms whose
// factor is an exact zero of that structure: adding such a product (±0)
// changes no sum, so the result is the full product's, bit for bit (for
// finite entries), at a third to a half of the multiplications and without
// the general product's packing. The sums are formed a column at a time
// (k outer, the rows that have a term k inner: contiguous, so vectorised).
constexpr int blockOf(int index)
{
  return index / 3;
}

using Vector9 = Eigen::Matrix<double, 9, 1>;

/// The terms k0, k0 + 1, k0 + 2 of a column: sum.head(Rows) += a.col(k) b(k)
/// (a column in registers, not a sum through memory per term).
template<int Rows>
inline void addTerms(Vector9& sum, const InertialMatrix& a, int k0, const double* b)
{
  for (int k = k0; k < k0 + 3; ++k)
    sum.template head<Rows>() += a.col(k).template head<Rows>() * b[k];
}

/// F X for a block upper triangular F and any X: term k of row i needs
/// block(i) ≤ block(k).
InertialMatrix upperTimes(const InertialMatrix& f, const InertialMatrix& x)
{
  InertialMatrix product;
  for (int j = 0; j < 9; ++j) {
    Vector9 sum = Vector9::Zero();
    const double* b = x.col(j).data(); // b[k] = x(k, j)
    addTerms<3>(sum, f, 0, b);
    addTerms<6>(sum, f, 3, b);
    addTerms<9>(sum, f, 6, b);
    product.col(j) = sum;
  }
  return product;
}

/// X Fᵀ for a block upper triangular F and an X of the same structure
/// (Upper) or any X: term k of entry (i, j) needs block(j) ≤ block(k) and,
/// for an upper X, block(i) ≤ block(k).
template<bool Upper>
InertialMatrix timesUpperTransposed(const InertialMatrix& x, const InertialMatrix& f)
{
  const InertialMatrix ft = f.transpose(); // ft(k, j) = f(j, k)
  InertialMatrix product;
  for (int j = 0; j < 9; ++j) {
    Vector9 sum = Vector9::Zero();
    const double* b = ft.col(j).data();
    const int first = blockOf(j);
    if (first == 0)
      addTerms<Upper ? 3 : 9>(sum, x, 0, b);
    if (first <= 1)
      addTerms<Upper ? 6 : 9>(sum, x, 3, b);
    addTerms<9>(sum, x, 6, b);
    product.col(j) = sum;
  }
  return product;
}

} // namespace

Eigen::Matrix3d VelocityRelaxation::decay(double h_s) const
{
  return decayOf(*this, Projectors(*this), h_s);
}

Eigen::Matrix3d VelocityRelaxation::decayIntegral(double h_s) const
{
  return decayIntegralOf(*this, Projectors(*this), h_s);
}

InertialMatrix inertialTransition(const VelocityRelaxation& relaxation,
                                  const Eigen::Matrix3d& velocityGradient_per_s,
                                  double h_s)
{
  return transitionOf(relaxation, Projectors(relaxation), velocityGradient_per_s, h_s);
}

InertialMatrix propagateCovariance(const InertialMatrix& f, const InertialMatrix& covariance)
{
  return timesUpperTransposed<false>(upperTimes(f, covariance), f);
}

InertialMatrix inertialProcessNoise(const VelocityRelaxation& relaxation,
                                    const InertialNoiseDensities& densities,
                                    double h_s)
{
  InertialMatrix qc = InertialMatrix::Zero();
  qc.block<3, 3>(0, 0) = densities.position;
  qc.block<3, 3>(3, 3) = densities.acceleration;
  qc.block<3, 3>(6, 6) = densities.biasDrive;
  // Simpson's rule: the integrand is smooth (exponentials and polynomials
  // in r); 16 intervals, more where h is long against the shorter
  // relaxation time (a dropped sample's longer interval).
  double shortest = relaxation.across_s;
  if (relaxation.along_s > 0.0 && relaxation.slipDirection.norm() > 0.0)
    shortest = std::min(shortest, relaxation.along_s);
  const int intervals =
    2 * static_cast<int>(std::min(512.0, std::max(8.0, std::ceil(32.0 * h_s / shortest))));
  const double step = h_s / intervals;
  const Projectors projectors(relaxation);
  InertialMatrix q = InertialMatrix::Zero();
  for (int i = 0; i <= intervals; ++i) {
    const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const InertialMatrix f =
      transitionOf(relaxation, projectors, Eigen::Matrix3d::Zero(), i * step);
    // F Q_c: Q_c is block diagonal, so entry (i, j) has only the terms of
    // j's block, and none below F's diagonal blocks.
    InertialMatrix fq;
    for (int j = 0; j < 9; ++j) {
      Vector9 sum = Vector9::Zero();
      const double* b = qc.col(j).data();
      switch (blockOf(j)) {
        case 0:
          addTerms<3>(sum, f, 0, b);
          break;
        case 1:
          addTerms<6>(sum, f, 3, b);
          break;
        default:
          addTerms<9>(sum, f, 6, b);
      }
      fq.col(j) = sum;
    }
    // (F Q_c) Fᵀ: F Q_c is block upper triangular too.
    q += weight * timesUpperTransposed<true>(fq, f);
  }
  q *= step / 3.0;
  return 0.5 * (q + q.transpose());
}

} // namespace mrnav
