#include "hpomdp/estimators/mlo_belief_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace hpomdp {
namespace {

// Model constants carry zero derivatives of the current size (their values never change).
inline void DropAndResize(double*, int) {}
inline void DropAndResize(AutoDiff* x, int D) { x->derivatives().setZero(D); }
// SecondOrderAutoDiff constants stay without directions (they combine with any size).
inline void DropAndResize(SecondOrderAutoDiff*, int) {}

TransitionOptions CheckedTransitionOptions(const MloOptions& options) {
  if (options.transition.mass.estimator == MassEstimator::kMonteCarlo) {
    throw std::invalid_argument(
        "MloBeliefStep: the Monte-Carlo estimator is not deterministic; "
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
MloWorkspace<Scalar>::MloWorkspace(const HybridModel& model, RegionMassWorkspace<Scalar> mass_ws)
    : next_mean(VectorX<Scalar>::Zero(model.num_states())),
      next_covariance(MatrixX<Scalar>::Zero(model.num_states(), model.num_states())),
      mode_weights(VectorX<Scalar>::Zero(model.num_modes())),
      mode_prior(VectorX<Scalar>::Zero(model.num_modes())),
      mode_posterior(VectorX<Scalar>::Zero(model.num_modes())),
      expected_observation(VectorX<Scalar>::Zero(model.num_outputs())),
      transition_matrix(MatrixX<Scalar>::Zero(model.num_modes(), model.num_modes())),
      prior_mean(VectorX<Scalar>::Zero(model.num_states())),
      prior_covariance(MatrixX<Scalar>::Zero(model.num_states(), model.num_states())),
      in_mean_(VectorX<Scalar>::Zero(model.num_states())),
      in_u_(VectorX<Scalar>::Zero(model.num_inputs())),
      in_cov_(MatrixX<Scalar>::Zero(model.num_states(), model.num_states())),
      mass_ws_(std::move(mass_ws)),
      filter_(model.num_states(), model.num_outputs()),
      prior_masses_(VectorX<Scalar>::Zero(model.num_modes())),
      log_lik_(VectorX<Scalar>::Zero(model.num_modes())),
      z_q_(VectorX<Scalar>::Zero(model.num_outputs())),
      mean_q_(model.num_modes(), VectorX<Scalar>::Zero(model.num_states())),
      cov_q_(model.num_modes(), MatrixX<Scalar>::Zero(model.num_states(), model.num_states())) {
  for (int q = 0; q < model.num_modes(); ++q) {
    const AffineDynamics& dyn = model.affine_dynamics(q);
    const AffineObservation& obs = model.affine_observation(q);
    A_.push_back(dyn.A.cast<Scalar>());
    B_.push_back(dyn.B.cast<Scalar>());
    c_.push_back(dyn.c.cast<Scalar>());
    C_.push_back(obs.C.cast<Scalar>());
    d_.push_back(obs.d.cast<Scalar>());
    V_.push_back(model.mode(q).V.cast<Scalar>());
    W_.push_back(model.mode(q).W.cast<Scalar>());
  }
}

template <class Scalar>
MloWorkspace<Scalar> MloBeliefStep::MakeWorkspace() const {
  return MloWorkspace<Scalar>(model_, transition_.MakeWorkspace<Scalar>());
}

template <class Scalar>
void MloBeliefStep::Calc(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                         const VectorX<Scalar>& u, MloWorkspace<Scalar>* ws) const {
  if (mean.size() != n_ || cov.rows() != n_ || cov.cols() != n_ || u.size() != m_) {
    throw std::invalid_argument("MloBeliefStep::Calc: mean has " + std::to_string(mean.size()) +
                                " entries, covariance is " + std::to_string(cov.rows()) + "x" +
                                std::to_string(cov.cols()) + ", u has " + std::to_string(u.size()) +
                                "; expected n = " + std::to_string(n_) +
                                ", m = " + std::to_string(m_));
  }
  if (static_cast<int>(ws->A_.size()) != num_modes_) {
    throw std::logic_error("MloBeliefStep::Calc: workspace not made by MakeWorkspace");
  }
  MakeCoherent(mean, cov, u, ws);
  // Mode weights of the current Gaussian: its mass in each region.
  transition_.CalcModeMasses(ws->in_mean_, ws->in_cov_, &ws->mass_ws_, &ws->mode_weights);
  CalcPrior(ws);                            // eq. (5)
  CalcModePrior(ws);                        // eq. (4), b_q_hat
  const double max_ll = CalcPosterior(ws);  // eq. (6)
  CalcModePosterior(max_ll, ws);            // eq. (7)
}

template <class Scalar>
void MloBeliefStep::MakeCoherent(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                                 const VectorX<Scalar>& u, MloWorkspace<Scalar>* ws) const {
  // Eigen's AutoDiff needs every operand of a compound expression to carry the same number of
  // derivative directions: copy the inputs and give constants (model data) zero derivatives of that
  // size.
  const int D = std::max({MaxDerivativeSize(mean), MaxDerivativeSize(cov), MaxDerivativeSize(u)});
  ws->in_mean_ = mean;
  ws->in_cov_ = cov;
  ws->in_u_ = u;
  if (D > 0) {
    MakeCoherentAll(&ws->in_mean_, D);
    MakeCoherentAll(&ws->in_cov_, D);
    MakeCoherentAll(&ws->in_u_, D);
  }
  if (ws->derivative_size_ == D) return;
  for (int q = 0; q < num_modes_; ++q) {
    for (auto* M : {&ws->A_[q], &ws->B_[q], &ws->C_[q], &ws->V_[q], &ws->W_[q]}) {
      for (Eigen::Index i = 0; i < M->size(); ++i) DropAndResize(&M->data()[i], D);
    }
    for (auto* v : {&ws->c_[q], &ws->d_[q]}) {
      for (Eigen::Index i = 0; i < v->size(); ++i) DropAndResize(&v->data()[i], D);
    }
  }
  ws->derivative_size_ = D;
}

template <class Scalar>
void MloBeliefStep::CalcPrior(MloWorkspace<Scalar>* ws) const {
  // eq. (5): predict through every mode, moment-match with weights b_q.
  const VectorX<Scalar>& bq = ws->mode_weights;
  for (int q = 0; q < num_modes_; ++q) {
    if (SkipsWeight(ZeroWeightRule::kSkipExactlyZero, bq(q))) continue;
    PredictAffineMean(ws->A_[q], ws->B_[q], ws->c_[q], ws->in_mean_, ws->in_u_, &ws->mean_q_[q]);
    PredictCovariance(ws->A_[q], ws->in_cov_, ws->V_[q], &ws->filter_, &ws->cov_q_[q]);
  }
  MomentMatch(ZeroWeightRule::kSkipExactlyZero, bq, ws->mean_q_, ws->cov_q_, &ws->filter_,
              &ws->prior_mean, &ws->prior_covariance);
}

template <class Scalar>
void MloBeliefStep::CalcModePrior(MloWorkspace<Scalar>* ws) const {
  // eq. (4) on the prior, then b_q_hat = Pi' b_q.
  transition_.CalcModeMasses(ws->prior_mean, ws->prior_covariance, &ws->mass_ws_,
                             &ws->prior_masses_);
  transition_.CalcTransitionMatrix(ws->prior_masses_, &ws->transition_matrix);
  const VectorX<Scalar>& bq = ws->mode_weights;
  Scalar total(0.0);
  for (int j = 0; j < num_modes_; ++j) {
    Scalar v(0.0);
    for (int i = 0; i < num_modes_; ++i) v += ws->transition_matrix(i, j) * bq(i);
    ws->mode_prior(j) = v;
    total += v;
  }
  ws->mode_prior /= total;
}

template <class Scalar>
double MloBeliefStep::CalcPosterior(MloWorkspace<Scalar>* ws) const {
  const VectorX<Scalar>& bq_hat = ws->mode_prior;
  // Maximum-likely observation z = sum_q b_q_hat[q] (C_q mu_hat + d_q).
  ws->expected_observation.setZero();
  for (int q = 0; q < num_modes_; ++q) {
    ws->z_q_.noalias() = ws->C_[q].lazyProduct(ws->prior_mean);
    ws->z_q_ += ws->d_[q];
    ws->expected_observation += bq_hat(q) * ws->z_q_;
  }
  // eq. (6): EKF bank (Joseph form), combined with weights b_q_hat; eq. (7) likelihoods. The
  // precision check's tolerance: 1e-6 of the prior's scale (its largest entry's value).
  double scale = 0.0;
  for (Eigen::Index i = 0; i < ws->prior_covariance.size(); ++i) {
    scale = std::max(scale, std::abs(ValueOf(ws->prior_covariance.data()[i])));
  }
  const double tol = 1e-6 * scale;
  double max_ll = -std::numeric_limits<double>::infinity();
  for (int q = 0; q < num_modes_; ++q) {
    if (!FactorInnovationCovariance(ws->C_[q], ws->prior_covariance, ws->W_[q], &ws->filter_)) {
      throw std::runtime_error("MloBeliefStep: innovation covariance of mode '" +
                               model_.mode_name(q) + "' is not positive definite");
    }
    ws->filter_.innov = ws->expected_observation - ws->d_[q];
    ws->filter_.innov.noalias() -= ws->C_[q].lazyProduct(ws->prior_mean);
    // log N(z; C mu + d, S) up to the common constant.
    const Scalar ll = GaussianLogLikelihood(LogLikelihoodForm::kWithoutConstant, &ws->filter_);
    ws->log_lik_(q) = ll;
    if (ValueOf(bq_hat(q)) > 0.0 && ValueOf(ll) > max_ll) max_ll = ValueOf(ll);
    if (SkipsWeight(ZeroWeightRule::kSkipExactlyZero, bq_hat(q))) continue;
    JosephUpdate(ws->prior_mean, ws->prior_covariance, ws->C_[q], ws->W_[q], &ws->filter_,
                 &ws->mean_q_[q], &ws->cov_q_[q]);
    CheckModePosterior(q, tol, *ws);
  }
  MomentMatch(ZeroWeightRule::kSkipExactlyZero, bq_hat, ws->mean_q_, ws->cov_q_, &ws->filter_,
              &ws->next_mean, &ws->next_covariance);
  return max_ll;
}

template <class Scalar>
void MloBeliefStep::CheckModePosterior(int q, double tol, const MloWorkspace<Scalar>& ws) const {
  // A measurement only shrinks: each posterior variance lies in [0, prior variance]. Round-off on
  // a covariance whose condition number is near 1e16 or beyond, or whose entries overflow (tol
  // then not finite), breaks that or the mean's finiteness; checked on the values.
  bool ok = std::isfinite(tol) && VariancesWithinPrior(ws.cov_q_[q], ws.prior_covariance, tol);
  for (Eigen::Index i = 0; i < ws.mean_q_[q].size() && ok; ++i) {
    ok = std::isfinite(ValueOf(ws.mean_q_[q](i)));
  }
  if (!ok) {
    throw std::runtime_error("MloBeliefStep: the update of mode '" + model_.mode_name(q) +
                             "' lost all precision (covariance too ill-conditioned or too large)");
  }
}

template <class Scalar>
void MloBeliefStep::CalcModePosterior(double max_ll, MloWorkspace<Scalar>* ws) const {
  using std::exp;
  const VectorX<Scalar>& bq_hat = ws->mode_prior;
  Scalar norm(0.0);
  for (int q = 0; q < num_modes_; ++q) {
    ws->mode_posterior(q) = bq_hat(q) * exp(Scalar(ws->log_lik_(q) - max_ll));
    norm += ws->mode_posterior(q);
  }
  ws->mode_posterior /= norm;
}

template class MloWorkspace<double>;
template class MloWorkspace<AutoDiff>;
template class MloWorkspace<SecondOrderAutoDiff>;
template MloWorkspace<double> MloBeliefStep::MakeWorkspace<double>() const;
template MloWorkspace<AutoDiff> MloBeliefStep::MakeWorkspace<AutoDiff>() const;
template MloWorkspace<SecondOrderAutoDiff> MloBeliefStep::MakeWorkspace<SecondOrderAutoDiff>()
    const;
template void MloBeliefStep::Calc<double>(const VectorX<double>&, const MatrixX<double>&,
                                          const VectorX<double>&, MloWorkspace<double>*) const;
template void MloBeliefStep::Calc<AutoDiff>(const VectorX<AutoDiff>&, const MatrixX<AutoDiff>&,
                                            const VectorX<AutoDiff>&,
                                            MloWorkspace<AutoDiff>*) const;

template void MloBeliefStep::Calc<SecondOrderAutoDiff>(const VectorX<SecondOrderAutoDiff>&,
                                                       const MatrixX<SecondOrderAutoDiff>&,
                                                       const VectorX<SecondOrderAutoDiff>&,
                                                       MloWorkspace<SecondOrderAutoDiff>*) const;

}  // namespace hpomdp
