#pragma once

/// @file
/// Probability mass of a Gaussian N(mean, cov) in a guard region, with three estimators:
///  (a) kExact: closed form / near-exact. Boxes: coordinates with both bounds infinite are
///  marginalized
///      out exactly; then 1 coordinate -> Phi difference; diagonal covariance -> product of Phi
///      differences; 2 coordinates -> bivariate normal CDF (Genz's BVN, ~1e-15); more than 2
///      correlated coordinates -> Genz's separation-of-variables (SOV) integral on a fixed
///      deterministic Richtmyer lattice of `lattice_points` points (absolute error ~1e-4 or better
///      at 4096 points in 3-D; see the tests). A single half-space a'x <= beta is exact: Phi((beta
///      - a'mu)/sqrt(a' Sigma a)). A polytope with r rows is the box {A x <= b} of the r-variate
///      Gaussian A x (exact for r <= 2, SOV above). Predicates have no exact form: the fixed-sample
///      average (b) is used.
///  (b) kFixedSamples: deterministic, with FIXED base samples (common random numbers) drawn once at
///      construction from std::mt19937_64(base_seed). Boxes (and polytopes via A x): Genz's SOV
///      with fixed uniforms, each coordinate's conditional probability integrated analytically, so
///      the result is a smooth function of mean and covariance. Predicates: average of the
///      indicator over mean + L xi_s (L the semidefinite Cholesky factor, xi_s fixed normals):
///      piecewise constant in the mean and covariance (derivative zero almost everywhere).
///  (c) kMonteCarlo: the paper's estimator, num_samples fresh samples from a caller-supplied seeded
///      std::mt19937_64, indicator average (double only).
///
/// Positive SEMI-definite covariances are handled throughout: a coordinate with zero variance gives
/// Phi(+-inf) (an indicator of the mean being inside), and the Cholesky factor used by SOV and the
/// samplers is a semidefinite one that sets a column to zero when its pivot is <= 1e-14 times the
/// largest diagonal entry (degenerate coordinates are then deterministic given the previous ones).
/// No NaN is produced for finite input.
///
/// Model/workspace split: GaussianRegionMass is immutable (options + fixed samples); a
/// RegionMassWorkspace<Scalar> made once holds every buffer, so Mass() does not allocate.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/framework/math/autodiff.h"
#include "hpomdp/systems/hybrid/guard_set.h"

namespace hpomdp {

/// Which estimator computes Gaussian region masses (and hence the transition matrix, eq. (4)).
enum class MassEstimator {
  kExact,         ///< (a) closed form / deterministic near-exact, smooth
  kFixedSamples,  ///< (b) deterministic, fixed base samples (common random numbers), smooth for
                  ///< boxes
  kMonteCarlo,    ///< (c) plain Monte Carlo with a caller-supplied seeded generator
};

/// Options of the region-mass estimators.
struct RegionMassOptions {
  MassEstimator estimator = MassEstimator::kExact;
  /// Number of samples of (b) and (c).
  int num_samples = 100;
  /// Seed of the fixed base samples of (b).
  std::uint64_t base_seed = 20180101;
  /// Number of lattice points of (a) for correlated boxes with more than 2 coordinates.
  int lattice_points = 4096;
};

class GaussianRegionMass;

/// Buffers of GaussianRegionMass for one scalar type, all private to it (the masses are return
/// values; there are no diagnostics); made by GaussianRegionMass::MakeWorkspace and sized there, a
/// copyable value.
template <class Scalar>
class RegionMassWorkspace {
 private:
  friend class GaussianRegionMass;
  RegionMassWorkspace(int n, int capacity);

  MatrixX<Scalar> cov_;        // capacity x capacity: sub-covariance of the active coordinates
  MatrixX<Scalar> chol_;       // its semidefinite Cholesky factor
  VectorX<Scalar> mean_;       // capacity
  Eigen::VectorXd lo_, hi_;    // capacity: limits (infinite allowed)
  VectorX<Scalar> y_;          // capacity: SOV conditional samples
  VectorX<Scalar> tmp_;        // capacity
  VectorX<Scalar> full_mean_;  // n: input mean with coherent derivative sizes
  MatrixX<Scalar> full_cov_;   // n x n: input covariance with coherent derivative sizes
  Eigen::VectorXd x_double_;   // n: a sample point for predicates
  Eigen::VectorXi index_;      // capacity
  int capacity_ = 0;
};

/// Gaussian mass of guard regions (see the file comment for the estimators).
class GaussianRegionMass {
 public:
  /// num_states n; max_rows = the largest number of polytope rows to support (0 if none).
  /// Throws std::invalid_argument for n < 1, num_samples < 1, lattice_points < 1.
  explicit GaussianRegionMass(int num_states, RegionMassOptions options = {}, int max_rows = 0);

  int num_states() const { return n_; }
  const RegionMassOptions& options() const { return options_; }

  template <class Scalar>
  RegionMassWorkspace<Scalar> MakeWorkspace() const;

  /// Mass of N(mean, cov) in region with the configured estimator (kExact or kFixedSamples;
  /// kMonteCarlo throws std::logic_error here: use MonteCarloMasses). cov must be symmetric PSD
  /// (not checked in the hot path). Instantiated for double and AutoDiff.
  template <class Scalar>
  Scalar Mass(const GuardSet& region, const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
              RegionMassWorkspace<Scalar>* ws) const;

  /// Mass with an explicitly chosen deterministic estimator (kExact or kFixedSamples).
  template <class Scalar>
  Scalar Mass(MassEstimator estimator, const GuardSet& region, const VectorX<Scalar>& mean,
              const MatrixX<Scalar>& cov, RegionMassWorkspace<Scalar>* ws) const;

  /// Mass of N(mean, cov) in the box lower <= x <= upper (exact estimator (a)), without allocating.
  /// In double, a bound that cuts off less than 1e-17 of its coordinate's marginal is left out
  /// (the mass changes by less than that), so that only the coordinates that cut enter the
  /// correlated integral, and a box some coordinate of which holds less than `negligible` of its
  /// marginal gets 0. Throws std::invalid_argument if the sizes differ from num_states.
  template <class Scalar>
  Scalar ExactBoxMass(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                      const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                      RegionMassWorkspace<Scalar>* ws, double negligible = 0.0) const;

  /// Monte-Carlo estimator (c): draws num_samples points mean + L xi from *rng once and returns in
  /// (*masses)(i) the fraction inside regions[i] (the same samples for all regions, as in the
  /// paper); an empty optional gets 0. *masses must have regions.size() entries.
  void MonteCarloMasses(const std::vector<std::optional<GuardSet>>& regions,
                        const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                        std::mt19937_64* rng, RegionMassWorkspace<double>* ws,
                        Eigen::VectorXd* masses) const;

  /// The fixed base uniforms of (b): max(n, max_rows) x num_samples, in (0, 1).
  const Eigen::MatrixXd& base_uniforms() const { return base_uniforms_; }
  /// The fixed base standard normals of (b): n x num_samples (Phi^{-1} of base_uniforms).
  const Eigen::MatrixXd& base_normals() const { return base_normals_; }

 private:
  template <class Scalar>
  Scalar CoherentMass(MassEstimator estimator, const GuardSet& region,
                      RegionMassWorkspace<Scalar>* ws) const;
  template <class Scalar>
  Scalar SovMass(int r, const Eigen::MatrixXd& points, RegionMassWorkspace<Scalar>* ws) const;
  template <class Scalar>
  Scalar LimitsMass(MassEstimator estimator, int r, RegionMassWorkspace<Scalar>* ws) const;
  // ExactBoxMass in double, with the coordinates that do not cut left out.
  double RelaxedBoxMass(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                        const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, double negligible,
                        RegionMassWorkspace<double>* ws) const;
  // Mass of the box lower <= x <= upper of the Gaussian in ws->full_mean_, ws->full_cov_.
  template <class Scalar>
  Scalar BoxLimitsMass(MassEstimator estimator, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper, RegionMassWorkspace<Scalar>* ws) const;
  template <class Scalar>
  Scalar FixedSampleIndicatorMass(const GuardSet& region, const VectorX<Scalar>& mean,
                                  const MatrixX<Scalar>& cov,
                                  RegionMassWorkspace<Scalar>* ws) const;

  int n_{0};
  int capacity_{0};
  RegionMassOptions options_;
  Eigen::MatrixXd base_uniforms_;
  Eigen::MatrixXd base_normals_;
  Eigen::MatrixXd lattice_;  // capacity x lattice_points, Richtmyer points in (0, 1)
};

}  // namespace hpomdp
