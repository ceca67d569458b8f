#pragma once

// ParticleFilter: a seeded bootstrap particle filter with the true plant's semantics, the reference
// for hybrid models with process noise (where ExactPosterior does not apply).
//
// Each particle moves as HybridPlant steps: q = ActiveMode(x_t), x_{t+1} = clamp(F_q(x_t, u_t) +
// F_V xi) with F_V F_V' = V_q (CovarianceFactor, as the plant), xi from DrawStandardNormals; it is
// weighed by N(z_{t+1}; H_q'(x_{t+1}), W_q'), q' = ActiveMode(x_{t+1}), as NoisySensor reads.
// Systematic resampling when the effective sample size falls below `resample_below` N.
//
// Draws, all from the caller's generator, in this order: the N starts from the prior restricted to
// the domain (each attempt n normals, x = mean + L xi, L the prior's Cholesky factor, kept if
// inside the domain), then at every step n normals per particle in particle order (drawn for V_q =
// 0 too), then one DrawUniform53 if the step resamples. The same seed gives the same results.

#include <random>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/systems/hybrid/hybrid_model.h"
#include "tests/estimators/reference_belief.h"

namespace hpomdp::testing {

struct ParticleFilterOptions {
  int num_particles = 2000;
  /// Resample when the effective sample size is below this fraction of the particles.
  double resample_below = 0.5;
};

/// The filter at one step t (t = 0: the drawn starts).
struct ParticleFilterStep {
  /// The weighted particles' mean, covariance and mode probabilities (before resampling).
  ReferenceBelief belief;
  /// 1 / sum w^2 of the normalized weights after the measurement, before resampling.
  double effective_sample_size = 0.0;
  bool resampled = false;
};

/// Immutable; Run holds the particles.
class ParticleFilter {
 public:
  /// `domain_lower`, `domain_upper`: the plant's walls (size n, infinite sides allowed, or both
  /// empty). Throws std::invalid_argument for sizes that disagree, a prior covariance that is not
  /// positive definite, fewer than 2 particles or resample_below outside [0, 1].
  ParticleFilter(HybridModel model, Eigen::VectorXd domain_lower, Eigen::VectorXd domain_upper,
                 Eigen::VectorXd prior_mean, Eigen::MatrixXd prior_covariance,
                 ParticleFilterOptions options = {});

  const HybridModel& model() const { return model_; }
  const ParticleFilterOptions& options() const { return options_; }

  /// Steps 0..T given u_0..u_{T-1} and z_1..z_T. Throws std::invalid_argument on sizes that
  /// differ, std::runtime_error if the prior's draws keep falling outside the domain (fewer than 1
  /// in 1000 inside) or every particle has likelihood 0 at a step (naming it).
  std::vector<ParticleFilterStep> Run(const std::vector<Eigen::VectorXd>& controls,
                                      const std::vector<Eigen::VectorXd>& measurements,
                                      std::mt19937_64* rng) const;

 private:
  bool InDomain(const Eigen::VectorXd& x) const;
  std::vector<Eigen::VectorXd> DrawStarts(std::mt19937_64* rng) const;

  HybridModel model_;
  Eigen::VectorXd domain_lower_, domain_upper_;
  Eigen::VectorXd prior_mean_;
  Eigen::MatrixXd prior_factor_;
  ParticleFilterOptions options_;
  std::vector<Eigen::MatrixXd> noise_factors_;  // V_q = F F'
  std::vector<Eigen::MatrixXd> observation_precisions_;
  std::vector<double> observation_log_norms_;  // -log det(2 pi W_q) / 2
};

}  // namespace hpomdp::testing
