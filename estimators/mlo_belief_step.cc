#include "hpomdp/estimators/mlo_belief_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hpomdp/framework/math/cholesky.h"

namespace hpomdp {
namespace {

// Products use lazyProduct (coefficient-based): cheaper than Eigen's GEMM/GEMV dispatch for these
// small matrices, in double and in AutoDiff.
// Model constants carry zero derivatives of the current size (their values never change).
inline void DropAndResize(double*, int) {}
inline void DropAndResize(AutoDiff* x, int D) { x->derivatives().setZero(D); }

TransitionOptions CheckedTransitionOptions(const MloOptions& options) {
  if (options.transition.mass.estimator == MassEstimator::kMonteCarlo) {
    throw std::invalid_argument("MloBeliefStep: the Monte-Carlo estimator is not deterministic; "
                                "planning needs kExact or kFixedSamples");
  }
  return options.transition;
}

const HybridModel& CheckedAffine(const HybridModel& model) {
  for (int q = 0; q < model.num_modes(); ++q) {
    if (!model.is_affine(q)) {
      throw std::invalid_argument("MloBeliefStep: planning supports affine modes only: mode '" +
                                  model.mode_name(q) + "' is nonlinear");
    }
  }
  return model;
}

}  // namespace

MloBeliefStep::MloBeliefStep(const HybridModel& model, MloOptions options)
    : model_(CheckedAffine(model)),
      options_(options),
      transition_(model_, CheckedTransitionOptions(options)),
      n_(model.num_states()),
      m_(model.num_inputs()),
      k_(model.num_outputs()),
      num_modes_(model.num_modes()) {}

template <class Scalar>
MloWorkspace<Scalar> MloBeliefStep::MakeWorkspace() const {
  MloWorkspace<Scalar> ws;
  const int n = n_, k = k_, Q = num_modes_;
  ws.next_mean = VectorX<Scalar>::Zero(n);
  ws.next_covariance = MatrixX<Scalar>::Zero(n, n);
  ws.mode_weights = VectorX<Scalar>::Zero(Q);
  ws.mode_prior = VectorX<Scalar>::Zero(Q);
  ws.mode_posterior = VectorX<Scalar>::Zero(Q);
  ws.expected_observation = VectorX<Scalar>::Zero(k);
  ws.transition_matrix = MatrixX<Scalar>::Zero(Q, Q);
  ws.prior_mean = VectorX<Scalar>::Zero(n);
  ws.prior_covariance = MatrixX<Scalar>::Zero(n, n);
  for (int q = 0; q < Q; ++q) {
    const AffineDynamics& d = model_.affine_dynamics(q);
    const AffineObservation& o = model_.affine_observation(q);
    ws.A.push_back(d.A.cast<Scalar>());
    ws.B.push_back(d.B.cast<Scalar>());
    ws.c.push_back(d.c.cast<Scalar>());
    ws.C.push_back(o.C.cast<Scalar>());
    ws.d.push_back(o.d.cast<Scalar>());
    ws.V.push_back(model_.mode(q).V.cast<Scalar>());
    ws.W.push_back(model_.mode(q).W.cast<Scalar>());
    ws.mean_q.push_back(VectorX<Scalar>::Zero(n));
    ws.cov_q.push_back(MatrixX<Scalar>::Zero(n, n));
  }
  ws.in_mean = VectorX<Scalar>::Zero(n);
  ws.in_u = VectorX<Scalar>::Zero(m_);
  ws.in_cov = MatrixX<Scalar>::Zero(n, n);
  ws.mass_ws = transition_.MakeWorkspace<Scalar>();
  ws.prior_masses = VectorX<Scalar>::Zero(Q);
  ws.log_lik = VectorX<Scalar>::Zero(Q);
  ws.tmp_n = VectorX<Scalar>::Zero(n);
  ws.tmp_k = VectorX<Scalar>::Zero(k);
  ws.innov = VectorX<Scalar>::Zero(k);
  ws.tmp_nn = MatrixX<Scalar>::Zero(n, n);
  ws.tmp_kn = MatrixX<Scalar>::Zero(k, n);
  ws.tmp_nk = MatrixX<Scalar>::Zero(n, k);
  ws.S = MatrixX<Scalar>::Zero(k, k);
  ws.S_chol = MatrixX<Scalar>::Zero(k, k);
  ws.K = MatrixX<Scalar>::Zero(n, k);
  ws.IKC = MatrixX<Scalar>::Zero(n, n);
  return ws;
}

template <class Scalar>
void MloBeliefStep::Calc(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                         const VectorX<Scalar>& u, MloWorkspace<Scalar>* ws) const {
  using std::exp;
  using std::log;
  if (mean.size() != n_ || cov.rows() != n_ || cov.cols() != n_ || u.size() != m_) {
    throw std::invalid_argument("MloBeliefStep::Calc: mean has " + std::to_string(mean.size()) +
                                " entries, covariance is " + std::to_string(cov.rows()) + "x" +
                                std::to_string(cov.cols()) + ", u has " +
                                std::to_string(u.size()) + "; expected n = " + std::to_string(n_) +
                                ", m = " + std::to_string(m_));
  }
  if (static_cast<int>(ws->A.size()) != num_modes_) {
    throw std::logic_error("MloBeliefStep::Calc: workspace not made by MakeWorkspace");
  }
  const int Q = num_modes_;
  // Eigen's AutoDiff needs every operand of a compound expression to carry the same number of
  // derivative directions: copy the inputs and give constants (model data) zero derivatives of that size.
  const int D = std::max({MaxDerivativeSize(mean), MaxDerivativeSize(cov), MaxDerivativeSize(u)});
  ws->in_mean = mean;
  ws->in_cov = cov;
  ws->in_u = u;
  if (D > 0) {
    MakeCoherentAll(&ws->in_mean, D);
    MakeCoherentAll(&ws->in_cov, D);
    MakeCoherentAll(&ws->in_u, D);
  }
  if (ws->derivative_size != D) {
    for (int q = 0; q < Q; ++q) {
      for (auto* M : {&ws->A[q], &ws->B[q], &ws->C[q], &ws->V[q], &ws->W[q]}) {
        for (Eigen::Index i = 0; i < M->size(); ++i) DropAndResize(&M->data()[i], D);
      }
      for (auto* v : {&ws->c[q], &ws->d[q]}) {
        for (Eigen::Index i = 0; i < v->size(); ++i) DropAndResize(&v->data()[i], D);
      }
    }
    ws->derivative_size = D;
  }
  // Mode weights of the current Gaussian: its mass in each region.
  transition_.CalcModeMasses(ws->in_mean, ws->in_cov, &ws->mass_ws, &ws->mode_weights);
  const VectorX<Scalar>& bq = ws->mode_weights;

  // eq. (5): predict through every mode, moment-match with weights b_q.
  for (int q = 0; q < Q; ++q) {
    if (IsExactlyZero(bq(q))) continue;
    ws->mean_q[q].noalias() = ws->A[q].lazyProduct(ws->in_mean);
    ws->mean_q[q].noalias() += ws->B[q].lazyProduct(ws->in_u);
    ws->mean_q[q] += ws->c[q];
    ws->tmp_nn.noalias() = ws->A[q].lazyProduct(ws->in_cov);
    ws->cov_q[q].noalias() = ws->tmp_nn.lazyProduct(ws->A[q].transpose());
    ws->cov_q[q] += ws->V[q];
  }
  ws->prior_mean.setZero();
  for (int q = 0; q < Q; ++q) {
    if (!IsExactlyZero(bq(q))) ws->prior_mean += bq(q) * ws->mean_q[q];
  }
  ws->prior_covariance.setZero();
  for (int q = 0; q < Q; ++q) {
    if (IsExactlyZero(bq(q))) continue;
    ws->tmp_n = ws->mean_q[q] - ws->prior_mean;
    ws->prior_covariance += bq(q) * ws->cov_q[q];
    ws->prior_covariance.noalias() += bq(q) * ws->tmp_n * ws->tmp_n.transpose();
  }
  SymmetrizeInPlace(&ws->prior_covariance);

  // eq. (4) on the prior, then b_q_hat = Pi' b_q.
  transition_.CalcModeMasses(ws->prior_mean, ws->prior_covariance, &ws->mass_ws,
                             &ws->prior_masses);
  transition_.CalcTransitionMatrix(ws->prior_masses, &ws->transition_matrix);
  Scalar total(0.0);
  for (int j = 0; j < Q; ++j) {
    Scalar v(0.0);
    for (int i = 0; i < Q; ++i) v += ws->transition_matrix(i, j) * bq(i);
    ws->mode_prior(j) = v;
    total += v;
  }
  ws->mode_prior /= total;
  const VectorX<Scalar>& bq_hat = ws->mode_prior;

  // Maximum-likely observation z = sum_q b_q_hat[q] (C_q mu_hat + d_q).
  ws->expected_observation.setZero();
  for (int q = 0; q < Q; ++q) {
    ws->tmp_k.noalias() = ws->C[q].lazyProduct(ws->prior_mean);
    ws->tmp_k += ws->d[q];
    ws->expected_observation += bq_hat(q) * ws->tmp_k;
  }

  // eq. (6): EKF bank (Joseph form), combined with weights b_q_hat; eq. (7) likelihoods.
  const int k = k_;
  double max_ll = -std::numeric_limits<double>::infinity();
  for (int q = 0; q < Q; ++q) {
    ws->tmp_kn.noalias() = ws->C[q].lazyProduct(ws->prior_covariance);  // C P
    ws->S.noalias() = ws->tmp_kn.lazyProduct(ws->C[q].transpose());
    ws->S += ws->W[q];
    SymmetrizeInPlace(&ws->S);
    SemidefiniteCholesky(ws->S, k, &ws->S_chol);
    for (int i = 0; i < k; ++i) {
      if (!(ValueOf(ws->S_chol(i, i)) > 0.0)) {
        throw std::runtime_error("MloBeliefStep: innovation covariance of mode '" +
                                 model_.mode_name(q) + "' is not positive definite");
      }
    }
    ws->innov = ws->expected_observation - ws->d[q];
    ws->innov.noalias() -= ws->C[q].lazyProduct(ws->prior_mean);
    // log N(z; C mu + d, S) up to the common constant.
    ws->tmp_k = ws->innov;
    for (int i = 0; i < k; ++i) {  // forward solve L y = innov
      Scalar v = ws->tmp_k(i);
      for (int j = 0; j < i; ++j) v -= ws->S_chol(i, j) * ws->tmp_k(j);
      ws->tmp_k(i) = v / ws->S_chol(i, i);
    }
    Scalar ll = -0.5 * ws->tmp_k.squaredNorm();
    for (int i = 0; i < k; ++i) ll -= log(ws->S_chol(i, i));
    ws->log_lik(q) = ll;
    if (ValueOf(bq_hat(q)) > 0.0 && ValueOf(ll) > max_ll) max_ll = ValueOf(ll);
    if (IsExactlyZero(bq_hat(q))) continue;
    // K = P C' S^{-1}: K' = S^{-1} (C P).
    CholeskySolveInPlace(ws->S_chol, k, &ws->tmp_kn);
    ws->K = ws->tmp_kn.transpose();
    ws->mean_q[q] = ws->prior_mean;
    ws->mean_q[q].noalias() += ws->K.lazyProduct(ws->innov);
    ws->IKC.setIdentity();
    ws->IKC.noalias() -= ws->K.lazyProduct(ws->C[q]);
    ws->tmp_nn.noalias() = ws->IKC.lazyProduct(ws->prior_covariance);
    ws->cov_q[q].noalias() = ws->tmp_nn.lazyProduct(ws->IKC.transpose());
    ws->tmp_nk.noalias() = ws->K.lazyProduct(ws->W[q]);
    ws->cov_q[q].noalias() += ws->tmp_nk.lazyProduct(ws->K.transpose());
  }
  ws->next_mean.setZero();
  for (int q = 0; q < Q; ++q) {
    if (!IsExactlyZero(bq_hat(q))) ws->next_mean += bq_hat(q) * ws->mean_q[q];
  }
  ws->next_covariance.setZero();
  for (int q = 0; q < Q; ++q) {
    if (IsExactlyZero(bq_hat(q))) continue;
    ws->tmp_n = ws->mean_q[q] - ws->next_mean;
    ws->next_covariance += bq_hat(q) * ws->cov_q[q];
    ws->next_covariance.noalias() += bq_hat(q) * ws->tmp_n * ws->tmp_n.transpose();
  }
  SymmetrizeInPlace(&ws->next_covariance);

  // eq. (7): b_q ∝ b_q_hat[q] N(z; ...), normalized after subtracting the largest log-likelihood.
  Scalar norm(0.0);
  for (int q = 0; q < Q; ++q) {
    ws->mode_posterior(q) = bq_hat(q) * exp(Scalar(ws->log_lik(q) - max_ll));
    norm += ws->mode_posterior(q);
  }
  ws->mode_posterior /= norm;
}

template MloWorkspace<double> MloBeliefStep::MakeWorkspace<double>() const;
template MloWorkspace<AutoDiff> MloBeliefStep::MakeWorkspace<AutoDiff>() const;
template void MloBeliefStep::Calc<double>(const VectorX<double>&, const MatrixX<double>&,
                                          const VectorX<double>&, MloWorkspace<double>*) const;
template void MloBeliefStep::Calc<AutoDiff>(const VectorX<AutoDiff>&, const MatrixX<AutoDiff>&,
                                            const VectorX<AutoDiff>&,
                                            MloWorkspace<AutoDiff>*) const;

}  // namespace hpomdp
