#pragma once

#include <Eigen/Dense>

namespace hpomdp {

/// Conditions a Gaussian N(mean, cov) on the state lying in the box
/// [lower, upper] (hard limits such as walls), one coordinate at a time:
/// the marginal of coordinate i is replaced by its truncated-normal mean and
/// variance, and the rest of the Gaussian follows through the correlations,
/// as if the truncation were a measurement of x_i (the interval-constraint
/// method of Simon & Simon, "Constrained Kalman filtering via density
/// function truncation", 2010). Exact for a diagonal covariance; for a
/// correlated one each step is exact for its coordinate's marginal.
/// Coordinates whose marginal mass outside the box is below 1e-12, or whose
/// variance is zero, are left alone. Returns the number of coordinates changed.
/// Throws std::invalid_argument if sizes disagree or lower > upper.
int TruncateGaussianToBox(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                          Eigen::VectorXd* mean, Eigen::MatrixXd* cov);

}  // namespace hpomdp
