#include "hpomdp/planners/hybrid_belief_dynamics.h"

#include <stdexcept>

#include "hpomdp/framework/math/autodiff.h"

namespace hpomdp {

namespace {

int CheckedStateSize(const HybridModel& model) {
  const int n = model.num_states(), m = model.num_inputs();
  if (BeliefVectorSize(n) + m > kMaxAutoDiffDirections) {
    throw std::invalid_argument(
        "HybridBeliefDynamics: belief size " + std::to_string(BeliefVectorSize(n)) +
        " plus control size " + std::to_string(m) + " exceeds the " +
        std::to_string(kMaxAutoDiffDirections) + " AutoDiff directions");
  }
  return n;
}

}  // namespace

struct HybridBeliefDynamics::Workspace final : BeliefDynamicsWorkspace {
  MloWorkspace<double> mlo;
  MloWorkspace<AutoDiff> mlo_ad;
  VectorX<double> mean, u;
  MatrixX<double> cov;
  VectorX<AutoDiff> mean_ad, u_ad;
  MatrixX<AutoDiff> cov_ad;
};

HybridBeliefDynamics::HybridBeliefDynamics(const HybridModel& model, MloOptions options)
    : BeliefDynamics(CheckedStateSize(model), model.num_inputs(), model.num_modes()),
      step_(model, std::move(options)) {
  for (int q = 0; q < model.num_modes(); ++q) mode_names_.push_back(model.mode_name(q));
}

std::string HybridBeliefDynamics::mode_name(int q) const {
  if (q < 0 || q >= num_modes()) return BeliefDynamics::mode_name(q);  // throws
  return mode_names_[q];
}

std::unique_ptr<BeliefDynamicsWorkspace> HybridBeliefDynamics::DoMakeWorkspace() const {
  const int n = state_size(), m = control_size();
  const int nd = belief_size() + m;
  auto ws = std::make_unique<Workspace>();
  ws->mlo = step_.MakeWorkspace<double>();
  ws->mlo_ad = step_.MakeWorkspace<AutoDiff>();
  ws->mean.resize(n);
  ws->u.resize(m);
  ws->cov.resize(n, n);
  const AutoDiff zero(0.0, AutoDiffDerivatives::Zero(nd));
  ws->mean_ad = VectorX<AutoDiff>::Constant(n, zero);
  ws->u_ad = VectorX<AutoDiff>::Constant(m, zero);
  ws->cov_ad = MatrixX<AutoDiff>::Constant(n, n, zero);
  return ws;
}

void HybridBeliefDynamics::DoCalc(const Eigen::Ref<const Eigen::VectorXd>& b,
                                  const Eigen::Ref<const Eigen::VectorXd>& u,
                                  BeliefDynamicsWorkspace* ws_base) const {
  auto* ws = static_cast<Workspace*>(ws_base);
  const int n = state_size();
  UnpackBelief<double>(b, n, &ws->mean, &ws->cov);
  ws->u = u;
  step_.Calc(ws->mean, ws->cov, ws->u, &ws->mlo);
  PackBelief<double>(ws->mlo.next_mean, ws->mlo.next_covariance, ws->next);
  ws->mode_weights = ws->mlo.mode_posterior;
}

void HybridBeliefDynamics::DoCalcDiff(const Eigen::Ref<const Eigen::VectorXd>& b,
                                      const Eigen::Ref<const Eigen::VectorXd>& u,
                                      BeliefDynamicsWorkspace* ws_base) const {
  auto* ws = static_cast<Workspace*>(ws_base);
  const int n = state_size(), m = control_size(), nb = belief_size();
  // Seed direction k with input k of [b; u]: a covariance entry seeds both
  // (i, j) and (j, i), as the belief vector holds it once.
  for (int i = 0; i < n; ++i) {
    ws->mean_ad(i).value() = b(i);
    ws->mean_ad(i).derivatives().setUnit(nb + m, i);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      const int k = n + CovarianceEntryIndex(n, i, j);
      ws->cov_ad(i, j).value() = b(k);
      ws->cov_ad(i, j).derivatives().setUnit(nb + m, k);
      ws->cov_ad(j, i) = ws->cov_ad(i, j);
    }
  }
  for (int j = 0; j < m; ++j) {
    ws->u_ad(j).value() = u(j);
    ws->u_ad(j).derivatives().setUnit(nb + m, nb + j);
  }
  step_.Calc(ws->mean_ad, ws->cov_ad, ws->u_ad, &ws->mlo_ad);
  auto put = [&](int row, const AutoDiff& y) {
    ws->next(row) = y.value();
    if (y.derivatives().size() == 0) {
      ws->Fb.row(row).setZero();
      ws->Fu.row(row).setZero();
    } else {
      ws->Fb.row(row) = y.derivatives().head(nb).transpose();
      ws->Fu.row(row) = y.derivatives().segment(nb, m).transpose();
    }
  };
  for (int i = 0; i < n; ++i) put(i, ws->mlo_ad.next_mean(i));
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      put(n + CovarianceEntryIndex(n, i, j), ws->mlo_ad.next_covariance(i, j));
    }
  }
  for (int q = 0; q < num_modes(); ++q) ws->mode_weights(q) = ws->mlo_ad.mode_posterior(q).value();
}

void HybridBeliefDynamics::DoCalcModeWeights(const Eigen::Ref<const Eigen::VectorXd>& b,
                                             Eigen::VectorXd* w) const {
  VectorX<double> mean;
  MatrixX<double> cov;
  UnpackBelief<double>(b, state_size(), &mean, &cov);
  RegionMassWorkspace<double> mass_ws = step_.transition().MakeWorkspace<double>();
  VectorX<double> masses(num_modes());
  step_.transition().CalcModeMasses(mean, cov, &mass_ws, &masses);
  *w = masses;
}

}  // namespace hpomdp
