#pragma once

#include <Eigen/Core>

namespace hpomdp {

/// Mean and variance of the standard normal truncated to [a, b] (a < b, either may be infinite),
/// accurate in the far tails: an interval 40 standard deviations out gives the asymptotic moments
/// (mean a + 1/a, variance 1/a^2 to leading order) to about 1e-9 relative, where the textbook
/// formula cancels to nonsense. The variance returned is > 0 and < 1 whenever b - a > 0.
struct TruncatedNormalMoments {
  double mean = 0.0;
  double variance = 1.0;
  /// log P(a <= X <= b) of the untruncated standard normal (-inf only for an empty interval).
  double log_mass = 0.0;
};
TruncatedNormalMoments StandardTruncatedNormalMoments(double a, double b);

/// Conditions a Gaussian N(mean, cov) on the state lying in the box [lower, upper] (hard limits
/// such as walls) in place, without allocating.
///
/// Each coordinate whose marginal puts more than 1e-12 of its mass outside its interval is replaced
/// by its truncated-normal mean and variance, and the rest of the Gaussian follows through the
/// correlations, as if the truncation were a measurement of that coordinate (the
/// interval-constraint method of Simon & Simon, "Constrained Kalman filtering via density function
/// truncation", 2010). With one coordinate truncated this is the exact conditional mean and
/// covariance, in any dimension and for any correlation; with several it is exact for a diagonal
/// covariance and an approximation otherwise. Coordinates are taken most-violated first (largest
/// marginal mass outside), so that a far-off coordinate's correction moves the others before they
/// are truncated; a coordinate whose mean a later correction pushed out of its interval is
/// truncated again, up to n passes. The result has its mean inside the box and every variance
/// positive and no larger than before. A coordinate known to double precision (standard deviation
/// at most 1e-12 max(1, |mean|), zero included) is a point: left alone inside the box, projected
/// onto it outside (its row and column of the covariance set to 0), never divided by its variance.
/// Returns the number of truncations and projections applied. Throws std::invalid_argument if sizes
/// disagree or lower > upper, std::runtime_error if the covariance has a non-finite entry.
int TruncateGaussianToBox(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                          Eigen::VectorXd* mean, Eigen::MatrixXd* cov);

/// Conditions N(mean, cov) on coordinate i lying in [lower, upper] (lower < upper, either may be
/// infinite) in place, exactly: coordinate i's truncated-normal mean and variance, the others
/// following through the correlations (one step of TruncateGaussianToBox). A coordinate of
/// variance 0 is left as it is. Throws std::invalid_argument for a bad index or interval.
void TruncateGaussianCoordinate(int i, double lower, double upper, Eigen::VectorXd* mean,
                                Eigen::MatrixXd* cov);

/// Conditions N(mean, cov) on the half-space a'x <= beta in place, exactly (a one-dimensional
/// truncation of a'x, the rest following through the correlations), without allocating. Returns
/// log P(a'x <= beta) of the Gaussian before conditioning; when that is -inf (a degenerate
/// Gaussian entirely outside) the Gaussian is left unchanged. Throws std::invalid_argument if the
/// sizes differ.
double TruncateGaussianToHalfSpace(const Eigen::VectorXd& a, double beta, Eigen::VectorXd* mean,
                                   Eigen::MatrixXd* cov, Eigen::VectorXd* scratch);

}  // namespace hpomdp
