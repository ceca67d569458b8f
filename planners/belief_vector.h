#pragma once

#include <Eigen/Dense>
#include <stdexcept>
#include <string>

namespace hpomdp {

// The planner's belief vector b for an n-dimensional Gaussian belief N(mu, Sigma):
//   b = [ mu (n) ; lower triangle of Sigma, column by column (n(n+1)/2) ; extra ]
// The lower triangle holds Sigma's independent entries exactly once, so the
// transcription has no redundant variables or constraints, and the entries stay
// well defined (and differentiable) when Sigma is only positive semi-definite,
// which a wall contact with zero process noise produces (a Cholesky factor's
// derivative blows up there). "extra" is empty for the models in planners/.

/// Number of independent covariance entries of an n x n covariance: n(n+1)/2.
constexpr int CovarianceEntryCount(int n) { return n * (n + 1) / 2; }

/// Size of the belief vector of an n-dimensional Gaussian: n + n(n+1)/2.
constexpr int BeliefVectorSize(int n) { return n + CovarianceEntryCount(n); }

/// Index inside the covariance part of the belief vector of entry (i, j), i >= j
/// (lower triangle, column-major: (0,0), (1,0), ..., (n-1,0), (1,1), ...).
constexpr int CovarianceEntryIndex(int n, int i, int j) {
  return j * n - j * (j - 1) / 2 + (i - j);
}

/// Writes [mean; lower triangle of cov] into b (b must have size >= n + n(n+1)/2).
template <class Scalar, class MeanT, class CovT, class OutT>
void PackBelief(const Eigen::MatrixBase<MeanT>& mean, const Eigen::MatrixBase<CovT>& cov,
                Eigen::MatrixBase<OutT> const& b_out) {
  auto& b = const_cast<Eigen::MatrixBase<OutT>&>(b_out);
  const int n = static_cast<int>(mean.size());
  b.head(n) = mean.template cast<Scalar>();
  int k = n;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) b(k++) = Scalar(cov(i, j));
  }
}

/// Reads mean and the symmetric covariance (both triangles filled) out of b.
/// mean and cov are resized to n and n x n (no allocation when already sized).
template <class Scalar, class InT>
void UnpackBelief(const Eigen::MatrixBase<InT>& b, int n,
                  Eigen::Matrix<Scalar, Eigen::Dynamic, 1>* mean,
                  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>* cov) {
  mean->resize(n);
  cov->resize(n, n);
  *mean = b.head(n);
  int k = n;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      (*cov)(i, j) = b(k);
      (*cov)(j, i) = b(k);
      ++k;
    }
  }
}

/// Packs a double belief into a new vector; throws std::invalid_argument when
/// the covariance is not n x n for the mean's n.
inline Eigen::VectorXd MakeBeliefVector(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov) {
  const int n = static_cast<int>(mean.size());
  if (cov.rows() != n || cov.cols() != n) {
    throw std::invalid_argument("MakeBeliefVector: covariance is " + std::to_string(cov.rows()) +
                                "x" + std::to_string(cov.cols()) + " but the mean has size " +
                                std::to_string(n));
  }
  Eigen::VectorXd b(BeliefVectorSize(n));
  PackBelief<double>(mean, cov, b);
  return b;
}

}  // namespace hpomdp
