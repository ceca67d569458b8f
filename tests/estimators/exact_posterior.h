#pragma once

// ExactPosterior: the Bayes filter of a hybrid model without process noise, computed exactly up to
// quadrature, as the reference the hybrid belief estimators are judged against.
//
// Scope (the constructor throws std::invalid_argument naming what is outside it):
// - 1 or 2 states, 1 to 4 outputs;
// - V_q = 0 in every mode (deterministic dynamics);
// - every mode's dynamics x+ = x + B_q u + c_q (affine with A = I exactly);
// - every mode's observation affine, z = C_q x + d_q + w, w ~ N(0, W_q) (any C_q, W_q PD);
// - every mode region a box (infinite sides allowed), ActiveMode's first-region rule;
// - a box domain the plant clamps to after every step (infinite sides allowed);
// - a Gaussian prior of x_0 (any covariance), restricted to the domain (the truth starts inside).
//
// Then x_t(x_0) is the start's own clamped path and the posterior is
//   p(x_0 | z_1..t) ∝ p_0(x_0) 1[x_0 in domain] prod_s N(z_s; C_q x_s + d_q, W_q), q = q(x_s).
// With A = I and a coordinate-wise clamp, coordinate i of x_t is x_0i + o_i or a constant (a wall),
// and the regions are boxes, so the x_0 box splits into rectangular cells, each with a fixed mode
// sequence, x_t affine in x_0 and the likelihood a Gaussian in x_0. The cells are made exactly (cut
// where a path reaches a wall or a region bound); the integrals of the posterior and its first two
// moments over each cell are tensor Gauss-Legendre rules on pieces of the cell a fixed number of
// the cell Gaussian's conditional standard deviations wide.
//
// What is left out, and bounded: starts beyond `prior_radius` marginal standard deviations of the
// prior mean (prior mass below 1e-32 at the default 12); the part of each cell outside an ellipse
// of its Gaussian whose radius is chosen so that the left-out mass is at most `mass_tolerance` of
// the total (ExactPosteriorStep::left_out_mass says how much at most); cells whose mass is
// provably below `drop_below` of the total at some step, dropped for good (dropped_mass sums their
// bounds). A dropped cell could matter later only if the measurements favoured it by the factor
// drop_below / mass_tolerance (1e28) over the rest: when the truth is drawn from the prior, the
// posterior probability of a set of starts is a martingale, so that happens with probability at
// most 1e-28 (Ville's inequality). The quadrature error is not bounded by the code:
// exact_posterior_test shows that doubling the order, halving the pieces, widening the windows or
// keeping every cell changes the results by less than 2e-10.

#include <vector>

#include <Eigen/Core>

#include "hpomdp/systems/hybrid/hybrid_model.h"
#include "tests/estimators/reference_belief.h"

namespace hpomdp::testing {

/// How ExactPosterior integrates.
struct ExactPosteriorOptions {
  /// Gauss-Legendre nodes per piece and axis.
  int quadrature_order = 8;
  /// Width of a piece, in conditional standard deviations of the cell's Gaussian.
  double piece_width = 2.0;
  /// Mahalanobis radius of the first pass's integration window around each cell's Gaussian.
  double window_radius = 8.0;
  /// Bound on the mass left outside the windows, relative to the total.
  double mass_tolerance = 1e-12;
  /// Starts farther than this many prior marginal standard deviations from the prior mean are
  /// not considered.
  double prior_radius = 12.0;
  /// Cells whose mass is provably below this fraction of the total are dropped for good (0: none
  /// is dropped).
  double drop_below = 1e-40;
};

/// The exact posterior at one step t (t = 0: the prior restricted to the domain).
struct ExactPosteriorStep {
  /// Mean and covariance of x_t, P(q_t = j | z_1..t).
  ReferenceBelief belief;
  /// log p(z_1..t), the measurements' log likelihood under the model (0 at t = 0).
  double log_evidence = 0.0;
  /// Number of cells (distinct mode sequences and wall contacts) and a bound on the mass left
  /// out of the windows, relative to the total.
  int num_cells = 0;
  double left_out_mass = 0.0;
  /// The mass bounds of the cells dropped up to t, each relative to the total of its step.
  double dropped_mass = 0.0;
};

/// The exact Bayes filter of a model in the scope above. Immutable.
class ExactPosterior {
 public:
  /// `domain_lower`, `domain_upper`: the plant's walls (size n, infinite sides allowed, or both
  /// empty: no walls). Throws std::invalid_argument naming the mode and field outside the scope,
  /// or a prior or domain of the wrong size, a prior not positive definite, bad options.
  ExactPosterior(HybridModel model, Eigen::VectorXd domain_lower, Eigen::VectorXd domain_upper,
                 Eigen::VectorXd prior_mean, Eigen::MatrixXd prior_covariance,
                 ExactPosteriorOptions options = {});

  const HybridModel& model() const { return model_; }
  const ExactPosteriorOptions& options() const { return options_; }

  /// The posterior at t = 0..T given u_0..u_{T-1} and z_1..z_T (z_t read after u_{t-1} moved
  /// the state to x_t); T + 1 entries. Throws std::invalid_argument on sizes that differ from the
  /// model's, and std::runtime_error when the measurements have likelihood 0 under every start
  /// (naming the step).
  std::vector<ExactPosteriorStep> Run(const std::vector<Eigen::VectorXd>& controls,
                                      const std::vector<Eigen::VectorXd>& measurements) const;

 private:
  void CheckScope() const;

  HybridModel model_;
  Eigen::VectorXd domain_lower_, domain_upper_;
  Eigen::VectorXd prior_mean_;
  Eigen::MatrixXd prior_covariance_;
  ExactPosteriorOptions options_;
};

}  // namespace hpomdp::testing
