#include "hpomdp/estimators/hybrid_belief_update.h"

#include "hpomdp/estimators/gaussian_truncation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace hpomdp {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

double SafeLog(double p) { return p > 0.0 ? std::log(p) : kNegInf; }

}  // namespace

HybridBeliefUpdate::HybridBeliefUpdate(HybridModel model, BeliefUpdateOptions options)
    : model_(std::move(model)), options_(options), transition_(model_, options.transition) {
  const int n = model_.num_states();
  const Eigen::Index lo = options_.domain_lower.size(), hi = options_.domain_upper.size();
  if ((lo != 0 || hi != 0) && (lo != n || hi != n)) {
    throw std::invalid_argument("HybridBeliefUpdate: options domain_lower and domain_upper have " +
                                std::to_string(lo) + " and " + std::to_string(hi) +
                                " entries; both must have " + std::to_string(n) +
                                " (the number of states) or both be empty");
  }
  if (lo != 0 && (options_.domain_lower.array() > options_.domain_upper.array()).any()) {
    throw std::invalid_argument("HybridBeliefUpdate: options domain_lower exceeds domain_upper");
  }
  for (int q = 0; q < model_.num_modes(); ++q) {
    const ModeSpec& spec = model_.mode(q);
    ModeData data;
    if (const auto* dyn = std::get_if<AffineDynamics>(&spec.dynamics)) {
      data.affine_dynamics = true;
      data.A = dyn->A;
      data.B = dyn->B;
      data.c = dyn->c;
    }
    if (const auto* obs = std::get_if<AffineObservation>(&spec.observation)) {
      data.affine_observation = true;
      data.C = obs->C;
      data.d = obs->d;
    }
    data.V = spec.V;
    data.W = spec.W;
    modes_.push_back(std::move(data));
  }
}

BeliefUpdateWorkspace::BeliefUpdateWorkspace(int n, int m, int k, int Q, int L,
                                             RegionMassWorkspace<double> mass_ws)
    : prior(L, n, Q),
      mode_masses(Eigen::VectorXd::Zero(Q)),
      transition_matrix(Eigen::MatrixXd::Zero(Q, Q)),
      log_likelihoods(Eigen::MatrixXd::Zero(L, Q)),
      mass_ws_(std::move(mass_ws)),
      filter_(n, k),
      masses_l_(Eigen::VectorXd::Zero(Q)),
      mode_weights_(Eigen::VectorXd::Zero(Q)),
      z_hat_(Eigen::VectorXd::Zero(k)),
      F_x_(Eigen::MatrixXd::Zero(n, n)),
      F_u_(Eigen::MatrixXd::Zero(n, m)),
      H_(Eigen::MatrixXd::Zero(k, n)),
      sigma_llt_(n),
      sigma_eig_(n),
      sigma_root_(Eigen::MatrixXd::Zero(n, n)),
      root_map_(Eigen::MatrixXd::Zero(n, n)),
      posterior_llt_(n),
      shifted_(Eigen::MatrixXd::Zero(n, n)),
      h_post_(Eigen::MatrixXd::Zero(k, n)),
      mode_means_(Q, Eigen::VectorXd::Zero(n)),
      mode_covs_(Q, Eigen::MatrixXd::Zero(n, n)),
      mean_(Eigen::VectorXd::Zero(n)),
      cov_(Eigen::MatrixXd::Zero(n, n)),
      joint_(Eigen::MatrixXd::Zero(L, Q)) {
  // Eigen's decompositions constructed with a size leave their status unset, and copying the
  // workspace (a cache entry's model value is copied per context) would read it: decompose the
  // identity once so that every member is initialized.
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  sigma_llt_.compute(identity);
  sigma_eig_.compute(identity);
  posterior_llt_.compute(identity);
}

BeliefUpdateWorkspace HybridBeliefUpdate::MakeWorkspace(int num_components) const {
  if (num_components < 1) {
    throw std::invalid_argument("HybridBeliefUpdate::MakeWorkspace: num_components must be >= 1");
  }
  return BeliefUpdateWorkspace(model_.num_states(), model_.num_inputs(), model_.num_outputs(),
                               model_.num_modes(), num_components,
                               transition_.MakeWorkspace<double>());
}

void HybridBeliefUpdate::CheckBelief(const HybridBelief& belief, const char* what) const {
  if (belief.num_components() < 1 || belief.num_states() != model_.num_states() ||
      belief.num_modes() != model_.num_modes()) {
    throw std::invalid_argument(std::string("HybridBeliefUpdate: ") + what + " has " +
                                std::to_string(belief.num_components()) + " components, " +
                                std::to_string(belief.num_states()) + " states and " +
                                std::to_string(belief.num_modes()) + " modes; the model has " +
                                std::to_string(model_.num_states()) + " states and " +
                                std::to_string(model_.num_modes()) + " modes");
  }
  if (const std::string bad = NonFiniteField(belief); !bad.empty()) {
    throw std::invalid_argument(std::string("HybridBeliefUpdate: ") + what + " has a non-finite " +
                                bad);
  }
}

std::string HybridBeliefUpdate::NonFiniteField(const HybridBelief& belief) {
  if (!belief.weights().allFinite()) return "mixture weight";
  if (!belief.mode_probabilities().allFinite()) return "mode probability";
  for (int l = 0; l < belief.num_components(); ++l) {
    if (!belief.mean(l).allFinite()) return "mean (component " + std::to_string(l) + ")";
    if (!belief.covariance(l).allFinite()) {
      return "covariance (component " + std::to_string(l) + ")";
    }
  }
  return {};
}

void HybridBeliefUpdate::CheckResult(const HybridBelief& result, const char* what) {
  // Finite inputs can still overflow (a covariance near 1e300 squared by F Sigma F'): the result is
  // then reported, never handed on.
  if (const std::string bad = NonFiniteField(result); !bad.empty()) {
    throw std::runtime_error(std::string("HybridBeliefUpdate: the ") + what + " has a non-finite " +
                             bad + " (overflow or 0/0 in the update; the input belief was finite)");
  }
}

void HybridBeliefUpdate::EnsureShape(const HybridBelief& like, HybridBelief* out) {
  if (out == &like) return;
  if (out->num_components() != like.num_components() || out->num_states() != like.num_states() ||
      out->num_modes() != like.num_modes()) {
    *out = like;  // allocates only when the shape changes
  }
}

void HybridBeliefUpdate::CalcPrior(const HybridBelief& belief, const Eigen::VectorXd& u,
                                   BeliefUpdateWorkspace* ws, HybridBelief* prior) const {
  CheckBelief(belief, "belief");
  if (u.size() != model_.num_inputs()) {
    throw std::invalid_argument("HybridBeliefUpdate: control u has " + std::to_string(u.size()) +
                                " entries, expected " + std::to_string(model_.num_inputs()));
  }
  if (!u.allFinite()) throw std::invalid_argument("HybridBeliefUpdate: control u is not finite");
  EnsureShape(belief, prior);
  const Eigen::VectorXd& bq = belief.mode_probabilities();
  for (int l = 0; l < belief.num_components(); ++l) {
    PredictComponent(belief.mean(l), belief.covariance(l), u, bq, ws);
    prior->mutable_mean(l) = ws->mean_;
    prior->mutable_covariance(l) = ws->cov_;
  }
  prior->mutable_weights() = belief.weights();
  prior->mutable_mode_probabilities() = bq;
}

namespace {

// R with R R' = Sigma into ws->sigma_root_: the Cholesky factor, or for a singular Sigma (a
// coordinate pinned at a wall, V = 0) or one slightly indefinite by round-off
// (HybridBelief::Validate accepts eigenvalues down to -1e-9 of the scale) U sqrt(max(D, 0)) from
// Sigma = U D U'.
void PsdSquareRoot(const Eigen::MatrixXd& Sigma, Eigen::LLT<Eigen::MatrixXd>* llt,
                   Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>* eig, Eigen::MatrixXd* root) {
  llt->compute(Sigma);
  if (llt->info() == Eigen::Success) {
    *root = llt->matrixL();
    return;
  }
  eig->compute(Sigma);
  root->noalias() = eig->eigenvectors() * eig->eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

// P = (F R)(F R)' + V: PSD by construction. The product F Sigma F' of a Sigma with a round-off
// negative eigenvalue is not: a congruence keeps the eigenvalue's sign, not its smallness (an F
// with entries near 1e300 turns -1e-13 into -1e305).
void PredictFactoredCovariance(const Eigen::MatrixXd& F, const Eigen::MatrixXd& R,
                               const Eigen::MatrixXd& V, Eigen::MatrixXd* FR, Eigen::MatrixXd* P) {
  FR->noalias() = F.lazyProduct(R);
  P->noalias() = FR->lazyProduct(FR->transpose());
  *P += V;
}

}  // namespace

void HybridBeliefUpdate::PredictComponent(const Eigen::VectorXd& mu, const Eigen::MatrixXd& Sigma,
                                          const Eigen::VectorXd& u, const Eigen::VectorXd& bq,
                                          BeliefUpdateWorkspace* ws) const {
  // eq. (5): EKF prediction through every mode with non-zero weight, in square-root form ...
  PsdSquareRoot(Sigma, &ws->sigma_llt_, &ws->sigma_eig_, &ws->sigma_root_);
  for (int q = 0; q < model_.num_modes(); ++q) {
    if (SkipsWeight(ZeroWeightRule::kSkipNonPositive, bq(q))) continue;
    const ModeData& md = modes_[q];
    if (md.affine_dynamics) {
      PredictAffineMean(md.A, md.B, md.c, mu, u, &ws->mode_means_[q]);
      PredictFactoredCovariance(md.A, ws->sigma_root_, md.V, &ws->root_map_, &ws->mode_covs_[q]);
    } else {
      model_.CalcDynamics(q, mu, u, &ws->mode_means_[q]);
      model_.CalcDynamicsJacobians(q, mu, u, &ws->F_x_, &ws->F_u_);
      PredictFactoredCovariance(ws->F_x_, ws->sigma_root_, md.V, &ws->root_map_,
                                &ws->mode_covs_[q]);
    }
  }
  // ... weighted by b_q and moment-matched into one Gaussian (L stays L).
  MomentMatch(ZeroWeightRule::kSkipNonPositive, bq, ws->mode_means_, ws->mode_covs_, &ws->filter_,
              &ws->mean_, &ws->cov_);
}

void HybridBeliefUpdate::CalcTransitionMatrix(const HybridBelief& prior, BeliefUpdateWorkspace* ws,
                                              std::mt19937_64* rng) const {
  CheckBelief(prior, "prior");
  const bool monte_carlo = options_.transition.mass.estimator == MassEstimator::kMonteCarlo;
  if (monte_carlo && rng == nullptr) {
    throw std::invalid_argument(
        "HybridBeliefUpdate: the Monte-Carlo transition estimator needs a "
        "seeded std::mt19937_64 (rng is null)");
  }
  ws->mode_masses.setZero();
  for (int l = 0; l < prior.num_components(); ++l) {
    const Eigen::VectorXd* mu = &prior.mean(l);
    const Eigen::MatrixXd* Sigma = &prior.covariance(l);
    if (options_.domain_lower.size() != 0) {
      // The part of the Gaussian beyond a wall is not contact with the wall: the masses are those
      // of the prior conditioned on the domain (a copy; the prior itself is not truncated).
      ws->mean_ = *mu;
      ws->cov_ = *Sigma;
      if (TruncateInDomain(&ws->mean_, &ws->cov_)) {
        mu = &ws->mean_;
        Sigma = &ws->cov_;
      }
    }
    if (monte_carlo) {
      transition_.CalcModeMassesMonteCarlo(*mu, *Sigma, rng, &ws->mass_ws_, &ws->masses_l_);
    } else {
      transition_.CalcModeMasses(*mu, *Sigma, &ws->mass_ws_, &ws->masses_l_);
    }
    ws->mode_masses += prior.weight(l) * ws->masses_l_;
  }
  ws->transition_fallback_rows =
      transition_.CalcTransitionMatrix(ws->mode_masses, &ws->transition_matrix);  // eq. (4)
}

bool HybridBeliefUpdate::TruncateInDomain(Eigen::VectorXd* mean, Eigen::MatrixXd* cov) const {
  try {
    TruncateGaussianToBox(options_.domain_lower, options_.domain_upper, mean, cov);
    return true;
  } catch (const std::runtime_error&) {
    // A (near-)degenerate component with no mass inside the domain (e.g. a rank-one covariance
    // along a line that misses the box): conditioning on the domain is undefined, and the masses
    // are taken of the component as it is, as without a domain.
    return false;
  }
}

void HybridBeliefUpdate::CalcPosterior(const HybridBelief& prior, const Eigen::VectorXd& z,
                                       BeliefUpdateWorkspace* ws, HybridBelief* posterior) const {
  CheckBelief(prior, "prior");
  const int k = model_.num_outputs(), L = prior.num_components();
  if (z.size() != k) {
    throw std::invalid_argument("HybridBeliefUpdate: observation z has " +
                                std::to_string(z.size()) + " entries, expected " +
                                std::to_string(k));
  }
  if (!z.allFinite())
    throw std::invalid_argument("HybridBeliefUpdate: observation z is not finite");
  if (ws->num_components() != L) {
    throw std::invalid_argument("HybridBeliefUpdate: workspace made for " +
                                std::to_string(ws->num_components()) + " components, belief has " +
                                std::to_string(L));
  }
  EnsureShape(prior, posterior);
  const Eigen::VectorXd& bq_hat = prior.mode_probabilities();
  for (int l = 0; l < L; ++l) {
    UpdateComponent(l, prior.mean(l), prior.covariance(l), z, bq_hat, ws);
    // Reads of prior component l are finished: write it (posterior may alias prior).
    posterior->mutable_mean(l) = ws->mean_;
    posterior->mutable_covariance(l) = ws->cov_;
  }
  CalcModePosterior(prior, ws, posterior);
  CheckResult(*posterior, "posterior");
}

void HybridBeliefUpdate::UpdateComponent(int l, const Eigen::VectorXd& mu,
                                         const Eigen::MatrixXd& Sigma, const Eigen::VectorXd& z,
                                         const Eigen::VectorXd& bq_hat,
                                         BeliefUpdateWorkspace* ws) const {
  for (int q = 0; q < model_.num_modes(); ++q) {
    const bool update = !SkipsWeight(ZeroWeightRule::kSkipNonPositive, bq_hat(q));
    ws->log_likelihoods(l, q) = UpdateMode(q, mu, Sigma, z, update, ws);
  }
  CalcCombineWeights(l, bq_hat, ws);
  MomentMatch(ZeroWeightRule::kSkipNonPositive, ws->mode_weights_, ws->mode_means_, ws->mode_covs_,
              &ws->filter_, &ws->mean_, &ws->cov_);
}

double HybridBeliefUpdate::UpdateMode(int q, const Eigen::VectorXd& mu,
                                      const Eigen::MatrixXd& Sigma, const Eigen::VectorXd& z,
                                      bool update, BeliefUpdateWorkspace* ws) const {
  const ModeData& md = modes_[q];
  const Eigen::MatrixXd* H = &md.C;
  if (md.affine_observation) {
    ws->z_hat_.noalias() = md.C.lazyProduct(mu);
    ws->z_hat_ += md.d;
  } else {
    model_.CalcObservation(q, mu, &ws->z_hat_);
    model_.CalcObservationJacobian(q, mu, &ws->H_);
    H = &ws->H_;
  }
  // Innovation covariance S = H Sigma H' + W (PD since W is PD) and its Cholesky factor.
  if (!FactorInnovationCovariance(*H, Sigma, md.W, &ws->filter_)) {
    throw std::runtime_error("HybridBeliefUpdate: innovation covariance of mode '" +
                             model_.mode_name(q) + "' is not positive definite");
  }
  ws->filter_.innov = z - ws->z_hat_;
  const double log_likelihood = GaussianLogLikelihood(LogLikelihoodForm::kNormalized, &ws->filter_);
  if (update) {
    JosephUpdate(mu, Sigma, *H, md.W, &ws->filter_, &ws->mode_means_[q], &ws->mode_covs_[q]);
    CheckModePosterior(q, Sigma, *H, ws);
  }
  return log_likelihood;
}

void HybridBeliefUpdate::CheckModePosterior(int q, const Eigen::MatrixXd& Sigma,
                                            const Eigen::MatrixXd& H,
                                            BeliefUpdateWorkspace* ws) const {
  // What a measurement can give: a posterior P that is PSD, no larger than the prior Sigma, and
  // whose observed part H P H' = W - W S^-1 W is no larger than the noise W. A covariance too
  // ill-conditioned for double precision (condition number near 1e16 and beyond: the innovation
  // factor is then round-off) can break any of these; that is reported, not handed on. Checked to
  // 1e-6 of the prior's scale (P, Sigma) and of the innovation covariance S's (H P H').
  const Eigen::MatrixXd& P = ws->mode_covs_[q];
  const Eigen::MatrixXd& W = modes_[q].W;
  const double tol = 1e-6 * Sigma.cwiseAbs().maxCoeff();
  bool ok = VariancesWithinPrior(P, Sigma, tol);
  const double tol_s = 1e-6 * ws->filter_.S.cwiseAbs().maxCoeff();
  ws->h_post_.noalias() = H.lazyProduct(P);
  for (Eigen::Index j = 0; j < H.rows() && ok; ++j) {
    ok = ws->h_post_.row(j).dot(H.row(j)) <= W(j, j) + tol_s;
  }
  if (ok) {
    ws->shifted_ = P;
    ws->shifted_.diagonal().array() += std::max(tol, std::numeric_limits<double>::min());
    ws->posterior_llt_.compute(ws->shifted_);
    ok = ws->posterior_llt_.info() == Eigen::Success;
  }
  if (!ok) {
    throw std::runtime_error("HybridBeliefUpdate: the update of mode '" + model_.mode_name(q) +
                             "' lost all precision (covariance too ill-conditioned)");
  }
}

void HybridBeliefUpdate::CalcCombineWeights(int l, const Eigen::VectorXd& bq_hat,
                                            BeliefUpdateWorkspace* ws) const {
  // Weights of the per-mode posteriors: eq. (6) uses b_q_hat; by default the
  // posterior p(q | z) ∝ b_q_hat[q] N_lq (computed in log space), which
  // makes mean and covariance the exact moments of the mixture posterior.
  ws->mode_weights_ = bq_hat;
  if (options_.combine != BeliefUpdateOptions::Combine::kPosteriorModeWeights) return;
  const int Q = model_.num_modes();
  double best = kNegInf;
  for (int q = 0; q < Q; ++q) {
    if (bq_hat(q) > 0.0) best = std::max(best, ws->log_likelihoods(l, q));
  }
  // Every mode's likelihood underflowed to 0 (log -inf): the observation does not tell the modes
  // apart here, so the prior weights stay (exp(-inf - -inf) would be NaN). The component's own
  // weight then goes to 0 in CalcModePosterior, or the whole update fails there.
  if (!(best > kNegInf)) return;
  double total = 0.0;
  for (int q = 0; q < Q; ++q) {
    ws->mode_weights_(q) =
        bq_hat(q) > 0.0 ? bq_hat(q) * std::exp(ws->log_likelihoods(l, q) - best) : 0.0;
    total += ws->mode_weights_(q);
  }
  ws->mode_weights_ /= total;
}

void HybridBeliefUpdate::CalcModePosterior(const HybridBelief& prior, BeliefUpdateWorkspace* ws,
                                           HybridBelief* posterior) const {
  // eq. (7) and the mixture weights, in log space: joint(l, q) ∝ alpha_l b_q_hat[q] N_lq.
  const int Q = model_.num_modes(), L = prior.num_components();
  const Eigen::VectorXd& bq_hat = prior.mode_probabilities();
  double max_log = kNegInf;
  for (int l = 0; l < L; ++l) {
    const double la = SafeLog(prior.weight(l));
    for (int q = 0; q < Q; ++q) {
      const double v = la + SafeLog(bq_hat(q)) + ws->log_likelihoods(l, q);
      ws->joint_(l, q) = v;
      if (v > max_log) max_log = v;
    }
  }
  if (!std::isfinite(max_log)) {
    throw std::runtime_error(
        "HybridBeliefUpdate: the observation has zero likelihood under every "
        "mode and component (log-likelihood -inf); the belief is inconsistent "
        "with the observation");
  }
  double total = 0.0;
  for (int l = 0; l < L; ++l) {
    for (int q = 0; q < Q; ++q) {
      ws->joint_(l, q) = std::exp(ws->joint_(l, q) - max_log);
      total += ws->joint_(l, q);
    }
  }
  ws->joint_ /= total;
  for (int q = 0; q < Q; ++q) posterior->mutable_mode_probabilities()(q) = ws->joint_.col(q).sum();
  for (int l = 0; l < L; ++l) posterior->mutable_weights()(l) = ws->joint_.row(l).sum();
}

void HybridBeliefUpdate::CalcModePrior(const HybridBelief& belief, const Eigen::VectorXd& u,
                                       BeliefUpdateWorkspace* ws, std::mt19937_64* rng) const {
  CalcPrior(belief, u, ws, &ws->prior);      // eq. (5)
  CalcTransitionMatrix(ws->prior, ws, rng);  // eq. (4)
  Eigen::VectorXd& bq_hat = ws->mode_weights_;
  bq_hat.noalias() = ws->transition_matrix.transpose().lazyProduct(belief.mode_probabilities());
  bq_hat /= bq_hat.sum();                           // rows are stochastic; remove round-off
  ws->prior.mutable_mode_probabilities() = bq_hat;  // b_q_hat = Pi' b_q
}

void HybridBeliefUpdate::Update(const HybridBelief& belief, const Eigen::VectorXd& u,
                                const Eigen::VectorXd& z, BeliefUpdateWorkspace* ws,
                                HybridBelief* next, std::mt19937_64* rng) const {
  CalcModePrior(belief, u, ws, rng);      // eqs. (5), (4), b_q_hat
  CalcPosterior(ws->prior, z, ws, next);  // eqs. (6), (7)
}

void HybridBeliefUpdate::Predict(const HybridBelief& belief, const Eigen::VectorXd& u,
                                 BeliefUpdateWorkspace* ws, HybridBelief* next,
                                 std::mt19937_64* rng) const {
  CalcModePrior(belief, u, ws, rng);
  CheckResult(ws->prior, "prediction");
  EnsureShape(ws->prior, next);
  *next = ws->prior;  // same shape: copies without allocating
}

}  // namespace hpomdp
