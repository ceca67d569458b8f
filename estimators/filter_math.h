#pragma once

/// @file
/// The Gaussian filter math shared by the estimator's update (HybridBeliefUpdate) and the planner's
/// maximum-likely-observation step (MloBeliefStep), written once for double and AutoDiff: per-mode
/// EKF prediction, moment matching of a per-mode bank, innovation covariance and its Cholesky
/// factor, the Gaussian log-likelihood through that factor, and the Joseph-form update. No
/// allocation: every buffer lives in a FilterWorkspace sized once.
///
/// Products are coefficient-based (lazyProduct): for the small dense matrices of these models that
/// avoids the dispatch cost of Eigen's GEMV/GEMM kernels (measured in bench/estimators), in double
/// and in AutoDiff. For SecondOrderAutoDiff the same products accumulate each coefficient in place
/// (LazyProductInto, framework/math/lazy_product.h) with Eigen's operations in Eigen's order, so
/// the planner's exact Hessian pass builds no temporary jets and its results are bit-identical.

#include <vector>

#include <Eigen/Core>

#include "hpomdp/framework/math/autodiff.h"

namespace hpomdp {

/// Scratch of the functions below for one scalar type, sized by its constructor for n states and k
/// outputs. Held privately by the workspaces of the estimator and the MLO step; its members are
/// written by one call and read by the next (innovation -> log-likelihood -> update).
template <class Scalar>
struct FilterWorkspace {
  FilterWorkspace(int n, int k);

  VectorX<Scalar> innov;   ///< k: innovation z - z_hat, set by the caller before the update
  VectorX<Scalar> y;       ///< k: whitened innovation L^{-1} innov
  MatrixX<Scalar> HP;      ///< k x n: H Sigma, then (after the update) the transposed gain K'
  MatrixX<Scalar> S;       ///< k x k: innovation covariance H Sigma H' + W
  MatrixX<Scalar> S_chol;  ///< k x k: its Cholesky factor L
  MatrixX<Scalar> W_chol;  ///< k x k: Cholesky factor of W (only when S is badly conditioned)
  MatrixX<Scalar> K;       ///< n x k: gain Sigma H' S^{-1}
  MatrixX<Scalar> IKH;     ///< n x n: I - K H
  MatrixX<Scalar> nn;      ///< n x n: product scratch
  MatrixX<Scalar> nk;      ///< n x k: product scratch
  VectorX<Scalar> dev;     ///< n: deviation of a mode mean from the mixture mean
  VectorX<Scalar> wdev;    ///< n: the deviation times its weight
};

/// Which mixture weights the sums below skip. The estimator skips w <= 0 (and NaN); the planner's
/// MLO step skips only weights that are exactly zero in value and in every derivative (a weight
/// whose value is 0 but whose derivative is not still moves the Jacobian).
enum class ZeroWeightRule { kSkipNonPositive, kSkipExactlyZero };

/// True when rule skips weight w.
template <class Scalar>
bool SkipsWeight(ZeroWeightRule rule, const Scalar& w) {
  return rule == ZeroWeightRule::kSkipNonPositive ? !(ValueOf(w) > 0.0) : IsExactlyZero(w);
}

/// Mean of an affine mode: *x = A mu + B u + c (in this order of additions).
template <class Scalar>
void PredictAffineMean(const MatrixX<Scalar>& A, const MatrixX<Scalar>& B, const VectorX<Scalar>& c,
                       const VectorX<Scalar>& mu, const VectorX<Scalar>& u, VectorX<Scalar>* x);

/// EKF covariance prediction, eq. (5) per mode: *P = F Sigma F' + V.
template <class Scalar>
void PredictCovariance(const MatrixX<Scalar>& F, const MatrixX<Scalar>& Sigma,
                       const MatrixX<Scalar>& V, FilterWorkspace<Scalar>* fw, MatrixX<Scalar>* P);

/// Moment matching of a Gaussian bank: *mean = sum_q w_q mu_q and *cov = sum_q w_q (P_q + (mu_q -
/// mean)(mu_q - mean)'), symmetrized, over the q that rule does not skip. The weights are used as
/// given (not renormalized).
template <class Scalar>
void MomentMatch(ZeroWeightRule rule, const VectorX<Scalar>& w,
                 const std::vector<VectorX<Scalar>>& means,
                 const std::vector<MatrixX<Scalar>>& covs, FilterWorkspace<Scalar>* fw,
                 VectorX<Scalar>* mean, MatrixX<Scalar>* cov);

/// The diagonal part of the precision checks of an update (the estimator's and the MLO step's): a
/// measurement only shrinks, so every posterior variance P(i, i) lies in [-tol, prior(i, i) + tol].
/// Compared on the values; false for a NaN.
template <class Scalar>
bool VariancesWithinPrior(const MatrixX<Scalar>& P, const MatrixX<Scalar>& prior, double tol);

/// Innovation covariance fw->S = H Sigma H' + W (symmetrized), fw->HP = H Sigma and the Cholesky
/// factor fw->S_chol. S is positive definite because W is, and every pivot of its factor is at
/// least the same pivot of W's (Schur complements are monotone in the Loewner order): when
/// Sigma is so large in one direction that round-off takes a pivot below that bound (condition
/// number of S beyond about 1e14), the factor is recomputed with each pivot floored at W's.
/// Returns false only when W itself has a pivot that is not positive; the caller names the mode.
template <class Scalar>
bool FactorInnovationCovariance(const MatrixX<Scalar>& H, const MatrixX<Scalar>& Sigma,
                                const MatrixX<Scalar>& W, FilterWorkspace<Scalar>* fw);

/// Which form of log N(innov; 0, S) GaussianLogLikelihood returns. The two differ in rounding, and
/// each caller keeps its own (the golden outputs depend on both).
enum class LogLikelihoodForm {
  /// -0.5 (|y|^2 + log det S + k log 2 pi): the estimator's table of eq. (7).
  kNormalized,
  /// -0.5 |y|^2 - sum_i log L_ii: the MLO step's, where the constant cancels.
  kWithoutConstant,
};

/// Whitens fw->innov into fw->y (forward substitution L y = innov) and returns the log-likelihood
/// of the innovation under N(0, S) through fw->S_chol (set by FactorInnovationCovariance).
template <class Scalar>
Scalar GaussianLogLikelihood(LogLikelihoodForm form, FilterWorkspace<Scalar>* fw);

/// EKF update in Joseph form, eq. (6) per mode, after FactorInnovationCovariance and with fw->innov
/// set: K = Sigma H' S^{-1}, *mean = mu + K innov, *cov = (I - K H) Sigma (I - K H)' + K W K'
/// (symmetric up to round-off, PSD by construction). Overwrites fw->HP with K'.
template <class Scalar>
void JosephUpdate(const VectorX<Scalar>& mu, const MatrixX<Scalar>& Sigma, const MatrixX<Scalar>& H,
                  const MatrixX<Scalar>& W, FilterWorkspace<Scalar>* fw, VectorX<Scalar>* mean,
                  MatrixX<Scalar>* cov);

}  // namespace hpomdp
