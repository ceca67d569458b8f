#include "hpomdp/planners/rbf_interpolant.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace hpomdp {

RbfInterpolant::RbfInterpolant(Eigen::MatrixXd centers, const Eigen::VectorXd& values, double shape,
                               double smoothing)
    : centers_(std::move(centers)), shape_(shape) {
  const Eigen::Index N = centers_.cols();
  if (N < 1 || centers_.rows() < 1) {
    throw std::invalid_argument("RbfInterpolant: needs at least one center of dimension >= 1");
  }
  if (values.size() != N) {
    throw std::invalid_argument("RbfInterpolant: " + std::to_string(values.size()) +
                                " values for " + std::to_string(N) + " centers");
  }
  if (!(shape > 0) || !std::isfinite(shape) || !(smoothing >= 0)) {
    throw std::invalid_argument("RbfInterpolant: shape must be > 0 and smoothing >= 0");
  }
  if (!values.allFinite() || !centers_.allFinite()) {
    throw std::invalid_argument("RbfInterpolant: centers and values must be finite");
  }
  // The saddle-point system [K + smoothing I, 1; 1', 0] [w; a] = [f; 0].
  Eigen::MatrixXd system(N + 1, N + 1);
  for (Eigen::Index j = 0; j < N; ++j) {
    for (Eigen::Index i = 0; i < N; ++i) {
      const double r = shape_ * (centers_.col(i) - centers_.col(j)).norm();
      system(i, j) = std::exp(-r * r) + (i == j ? smoothing : 0.0);
    }
  }
  system.row(N).setOnes();
  system.col(N).setOnes();
  system(N, N) = 0.0;
  Eigen::VectorXd rhs(N + 1);
  rhs << values, 0.0;
  const Eigen::VectorXd solution = system.partialPivLu().solve(rhs);
  weights_ = solution.head(N);
  offset_ = solution(N);
}

double RbfInterpolant::Value(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != centers_.rows()) {
    throw std::invalid_argument("RbfInterpolant::Value: x has " + std::to_string(x.size()) +
                                " entries, expected " + std::to_string(centers_.rows()));
  }
  double s = offset_;
  for (Eigen::Index i = 0; i < centers_.cols(); ++i) {
    const double r2 = (centers_.col(i) - x).squaredNorm() * shape_ * shape_;
    s += weights_(i) * std::exp(-r2);
  }
  return s;
}

}  // namespace hpomdp
