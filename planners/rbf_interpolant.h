#pragma once

/// @file
/// Scattered-data interpolation with Gaussian radial basis functions (the cost maps of the
/// hierarchical planner's Algorithm 1).

#include <Eigen/Core>

namespace hpomdp {

/// s(x) = a + sum_i w_i exp(-(shape |x - x_i|)^2), fitted to values f_i at centers x_i with
/// s(x_i) + smoothing w_i = f_i and sum_i w_i = 0 (so constants are reproduced exactly). A value
/// type: fitted once, then evaluated anywhere.
class RbfInterpolant {
 public:
  /// centers: n x N (one center per column), values: N. shape > 0 (1 / length); smoothing >= 0
  /// (0 interpolates exactly; a small positive value regularizes a badly conditioned fit).
  /// Throws std::invalid_argument on mismatched sizes, N < 1, a non-finite value or a bad shape.
  RbfInterpolant(Eigen::MatrixXd centers, const Eigen::VectorXd& values, double shape,
                 double smoothing = 0.0);

  /// s(x); x has n entries.
  double Value(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  int dimension() const { return static_cast<int>(centers_.rows()); }
  int num_centers() const { return static_cast<int>(centers_.cols()); }

 private:
  Eigen::MatrixXd centers_;
  Eigen::VectorXd weights_;
  double offset_ = 0.0;
  double shape_;
};

}  // namespace hpomdp
