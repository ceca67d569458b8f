#include "hpomdp/estimators/hybrid_belief_update.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hpomdp/framework/math/cholesky.h"

namespace hpomdp {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// Products use lazyProduct (coefficient-based): for the small dense matrices of these models it
// avoids the dispatch cost of Eigen's GEMV/GEMM kernels (measured in bench/estimators).
double SafeLog(double p) { return p > 0.0 ? std::log(p) : kNegInf; }

}  // namespace

HybridBeliefUpdate::HybridBeliefUpdate(HybridModel model, BeliefUpdateOptions options)
    : model_(std::move(model)), options_(options), transition_(model_, options.transition) {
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

BeliefUpdateWorkspace HybridBeliefUpdate::MakeWorkspace(int num_components) const {
  if (num_components < 1) {
    throw std::invalid_argument("HybridBeliefUpdate::MakeWorkspace: num_components must be >= 1");
  }
  const int n = model_.num_states(), m = model_.num_inputs(), k = model_.num_outputs();
  const int Q = model_.num_modes(), L = num_components;
  BeliefUpdateWorkspace ws;
  ws.prior = HybridBelief(L, n, Q);
  ws.mode_masses = Eigen::VectorXd::Zero(Q);
  ws.transition_matrix = Eigen::MatrixXd::Zero(Q, Q);
  ws.log_likelihoods = Eigen::MatrixXd::Zero(L, Q);
  ws.mass_ws = transition_.MakeWorkspace<double>();
  ws.masses_l = Eigen::VectorXd::Zero(Q);
  ws.x_q = Eigen::VectorXd::Zero(n);
  ws.mean_acc = Eigen::VectorXd::Zero(n);
  ws.z_hat = Eigen::VectorXd::Zero(k);
  ws.innov = Eigen::VectorXd::Zero(k);
  ws.tmp_n = Eigen::VectorXd::Zero(n);
  ws.tmp_k = Eigen::VectorXd::Zero(k);
  ws.log_joint = Eigen::VectorXd::Zero(Q);
  ws.F_x = Eigen::MatrixXd::Zero(n, n);
  ws.F_u = Eigen::MatrixXd::Zero(n, m);
  ws.H = Eigen::MatrixXd::Zero(k, n);
  ws.P_q = Eigen::MatrixXd::Zero(n, n);
  ws.cov_acc = Eigen::MatrixXd::Zero(n, n);
  ws.S = Eigen::MatrixXd::Zero(k, k);
  ws.K = Eigen::MatrixXd::Zero(n, k);
  ws.IKH = Eigen::MatrixXd::Zero(n, n);
  ws.tmp_nn = Eigen::MatrixXd::Zero(n, n);
  ws.tmp_kn = Eigen::MatrixXd::Zero(k, n);
  ws.tmp_nk = Eigen::MatrixXd::Zero(n, k);
  ws.post_means.assign(Q, Eigen::VectorXd::Zero(n));
  ws.post_covs.assign(Q, Eigen::MatrixXd::Zero(n, n));
  ws.S_chol = Eigen::MatrixXd::Zero(k, k);
  ws.tmp_q = Eigen::VectorXd::Zero(Q);
  ws.joint = Eigen::MatrixXd::Zero(L, Q);
  return ws;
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
  EnsureShape(belief, prior);
  const int Q = model_.num_modes();
  const Eigen::VectorXd& bq = belief.mode_probabilities();
  for (int l = 0; l < belief.num_components(); ++l) {
    const Eigen::VectorXd& mu = belief.mean(l);
    const Eigen::MatrixXd& Sigma = belief.covariance(l);
    // eq. (5): EKF prediction through every mode with non-zero weight ...
    for (int q = 0; q < Q; ++q) {
      if (!(bq(q) > 0.0)) continue;
      Eigen::VectorXd& xq = ws->post_means[q];
      Eigen::MatrixXd& Pq = ws->post_covs[q];
      const Eigen::MatrixXd* Fx;
      const ModeData& md = modes_[q];
      if (md.affine_dynamics) {
        xq.noalias() = md.A.lazyProduct(mu);
        xq.noalias() += md.B.lazyProduct(u);
        xq += md.c;
        Fx = &md.A;
      } else {
        model_.CalcDynamics(q, mu, u, &xq);
        model_.CalcDynamicsJacobians(q, mu, u, &ws->F_x, &ws->F_u);
        Fx = &ws->F_x;
      }
      ws->tmp_nn.noalias() = (*Fx).lazyProduct(Sigma);
      Pq.noalias() = ws->tmp_nn.lazyProduct(Fx->transpose());
      Pq += md.V;
    }
    // ... weighted by b_q and moment-matched into one Gaussian (L stays L).
    ws->mean_acc.setZero();
    for (int q = 0; q < Q; ++q) {
      if (bq(q) > 0.0) ws->mean_acc += bq(q) * ws->post_means[q];
    }
    ws->cov_acc.setZero();
    for (int q = 0; q < Q; ++q) {
      if (!(bq(q) > 0.0)) continue;
      ws->tmp_n = ws->post_means[q] - ws->mean_acc;
      ws->cov_acc += bq(q) * ws->post_covs[q];
      ws->cov_acc.noalias() += bq(q) * ws->tmp_n * ws->tmp_n.transpose();
    }
    SymmetrizeInPlace(&ws->cov_acc);
    prior->mutable_mean(l) = ws->mean_acc;
    prior->mutable_covariance(l) = ws->cov_acc;
  }
  prior->mutable_weights() = belief.weights();
  prior->mutable_mode_probabilities() = bq;
}

void HybridBeliefUpdate::CalcTransitionMatrix(const HybridBelief& prior, BeliefUpdateWorkspace* ws,
                                              std::mt19937_64* rng) const {
  CheckBelief(prior, "prior");
  const bool monte_carlo = options_.transition.mass.estimator == MassEstimator::kMonteCarlo;
  if (monte_carlo && rng == nullptr) {
    throw std::invalid_argument("HybridBeliefUpdate: the Monte-Carlo transition estimator needs a "
                                "seeded std::mt19937_64 (rng is null)");
  }
  ws->mode_masses.setZero();
  for (int l = 0; l < prior.num_components(); ++l) {
    if (monte_carlo) {
      transition_.CalcModeMassesMonteCarlo(prior.mean(l), prior.covariance(l), rng, &ws->mass_ws,
                                           &ws->masses_l);
    } else {
      transition_.CalcModeMasses(prior.mean(l), prior.covariance(l), &ws->mass_ws, &ws->masses_l);
    }
    ws->mode_masses += prior.weight(l) * ws->masses_l;
  }
  ws->transition_fallback_rows =
      transition_.CalcTransitionMatrix(ws->mode_masses, &ws->transition_matrix);  // eq. (4)
}

void HybridBeliefUpdate::CalcPosterior(const HybridBelief& prior, const Eigen::VectorXd& z,
                                       BeliefUpdateWorkspace* ws, HybridBelief* posterior) const {
  CheckBelief(prior, "prior");
  const int k = model_.num_outputs(), Q = model_.num_modes(), L = prior.num_components();
  if (z.size() != k) {
    throw std::invalid_argument("HybridBeliefUpdate: observation z has " +
                                std::to_string(z.size()) + " entries, expected " +
                                std::to_string(k));
  }
  if (!z.allFinite()) throw std::invalid_argument("HybridBeliefUpdate: observation z is not finite");
  if (ws->log_likelihoods.rows() != L) {
    throw std::invalid_argument("HybridBeliefUpdate: workspace made for " +
                                std::to_string(ws->log_likelihoods.rows()) +
                                " components, belief has " + std::to_string(L));
  }
  EnsureShape(prior, posterior);
  const Eigen::VectorXd& bq_hat = prior.mode_probabilities();
  const double log2pi = std::log(2.0 * std::numbers::pi);
  for (int l = 0; l < L; ++l) {
    const Eigen::VectorXd& mu = prior.mean(l);
    const Eigen::MatrixXd& Sigma = prior.covariance(l);
    for (int q = 0; q < Q; ++q) {
      const Eigen::MatrixXd* H;
      const ModeData& md = modes_[q];
      if (md.affine_observation) {
        ws->z_hat.noalias() = md.C.lazyProduct(mu);
        ws->z_hat += md.d;
        H = &md.C;
      } else {
        model_.CalcObservation(q, mu, &ws->z_hat);
        model_.CalcObservationJacobian(q, mu, &ws->H);
        H = &ws->H;
      }
      // Innovation covariance S = H Sigma H' + W (PD since W is PD), its Cholesky factor.
      ws->tmp_kn.noalias() = (*H).lazyProduct(Sigma);
      ws->S.noalias() = ws->tmp_kn.lazyProduct(H->transpose());
      ws->S += md.W;
      SymmetrizeInPlace(&ws->S);
      SemidefiniteCholesky(ws->S, k, &ws->S_chol);
      double log_det = 0.0;
      for (int i = 0; i < k; ++i) {
        if (!(ws->S_chol(i, i) > 0.0)) {
          throw std::runtime_error("HybridBeliefUpdate: innovation covariance of mode '" +
                                   model_.mode_name(q) + "' is not positive definite");
        }
        log_det += 2.0 * std::log(ws->S_chol(i, i));
      }
      ws->innov = z - ws->z_hat;
      // Mahalanobis norm through the forward substitution L y = innov.
      double maha = 0.0;
      for (int i = 0; i < k; ++i) {
        double v = ws->innov(i);
        for (int j = 0; j < i; ++j) v -= ws->S_chol(i, j) * ws->tmp_k(j);
        ws->tmp_k(i) = v / ws->S_chol(i, i);
        maha += ws->tmp_k(i) * ws->tmp_k(i);
      }
      ws->log_likelihoods(l, q) = -0.5 * (maha + log_det + k * log2pi);
      if (!(bq_hat(q) > 0.0)) continue;
      // EKF update of mode q: K = Sigma H' S^{-1} (K' = S^{-1} H Sigma).
      CholeskySolveInPlace(ws->S_chol, k, &ws->tmp_kn);
      ws->K = ws->tmp_kn.transpose();
      ws->post_means[q] = mu;
      ws->post_means[q].noalias() += ws->K.lazyProduct(ws->innov);
      // Joseph form (I - K H) Sigma (I - K H)' + K W K'.
      ws->IKH.setIdentity();
      ws->IKH.noalias() -= ws->K * *H;
      ws->tmp_nn.noalias() = ws->IKH.lazyProduct(Sigma);
      ws->post_covs[q].noalias() = ws->tmp_nn.lazyProduct(ws->IKH.transpose());
      ws->tmp_nk.noalias() = ws->K.lazyProduct(md.W);
      ws->post_covs[q].noalias() += ws->tmp_nk.lazyProduct(ws->K.transpose());
    }
    // Weights of the per-mode posteriors: eq. (6) uses b_q_hat; by default the
    // posterior p(q | z) ∝ b_q_hat[q] N_lq (computed in log space), which
    // makes mean and covariance the exact moments of the mixture posterior.
    ws->tmp_q = bq_hat;
    if (options_.combine == BeliefUpdateOptions::Combine::kPosteriorModeWeights) {
      double best = kNegInf;
      for (int q = 0; q < Q; ++q) {
        if (bq_hat(q) > 0.0) best = std::max(best, ws->log_likelihoods(l, q));
      }
      double total = 0.0;
      for (int q = 0; q < Q; ++q) {
        ws->tmp_q(q) = bq_hat(q) > 0.0 ? bq_hat(q) * std::exp(ws->log_likelihoods(l, q) - best) : 0.0;
        total += ws->tmp_q(q);
      }
      ws->tmp_q /= total;
    }
    const Eigen::VectorXd& w = ws->tmp_q;
    ws->mean_acc.setZero();
    for (int q = 0; q < Q; ++q) {
      if (w(q) > 0.0) ws->mean_acc += w(q) * ws->post_means[q];
    }
    ws->cov_acc.setZero();
    for (int q = 0; q < Q; ++q) {
      if (!(w(q) > 0.0)) continue;
      ws->tmp_n = ws->post_means[q] - ws->mean_acc;
      ws->cov_acc += w(q) * ws->post_covs[q];
      ws->cov_acc.noalias() += w(q) * ws->tmp_n * ws->tmp_n.transpose();
    }
    SymmetrizeInPlace(&ws->cov_acc);
    // Reads of prior component l are finished: write it (posterior may alias prior).
    posterior->mutable_mean(l) = ws->mean_acc;
    posterior->mutable_covariance(l) = ws->cov_acc;
  }
  // eq. (7) and the mixture weights, in log space: joint(l, q) ∝ alpha_l b_q_hat[q] N_lq.
  double max_log = kNegInf;
  for (int l = 0; l < L; ++l) {
    const double la = SafeLog(prior.weight(l));
    for (int q = 0; q < Q; ++q) {
      const double v = la + SafeLog(bq_hat(q)) + ws->log_likelihoods(l, q);
      ws->joint(l, q) = v;
      if (v > max_log) max_log = v;
    }
  }
  if (!std::isfinite(max_log)) {
    throw std::runtime_error("HybridBeliefUpdate: the observation has zero likelihood under every "
                             "mode and component (log-likelihood -inf); the belief is inconsistent "
                             "with the observation");
  }
  double total = 0.0;
  for (int l = 0; l < L; ++l) {
    for (int q = 0; q < Q; ++q) {
      ws->joint(l, q) = std::exp(ws->joint(l, q) - max_log);
      total += ws->joint(l, q);
    }
  }
  ws->joint /= total;
  for (int q = 0; q < Q; ++q) posterior->mutable_mode_probabilities()(q) = ws->joint.col(q).sum();
  for (int l = 0; l < L; ++l) posterior->mutable_weights()(l) = ws->joint.row(l).sum();
}

void HybridBeliefUpdate::Update(const HybridBelief& belief, const Eigen::VectorXd& u,
                                const Eigen::VectorXd& z, BeliefUpdateWorkspace* ws,
                                HybridBelief* next, std::mt19937_64* rng) const {
  CalcPrior(belief, u, ws, &ws->prior);                  // eq. (5)
  CalcTransitionMatrix(ws->prior, ws, rng);              // eq. (4)
  ws->tmp_q.noalias() = ws->transition_matrix.transpose().lazyProduct(belief.mode_probabilities());
  ws->tmp_q /= ws->tmp_q.sum();                          // rows are stochastic; remove round-off
  ws->prior.mutable_mode_probabilities() = ws->tmp_q;    // b_q_hat = Pi' b_q
  CalcPosterior(ws->prior, z, ws, next);                 // eqs. (6), (7)
}

}  // namespace hpomdp
