#include "hpomdp/planners/hybrid_belief_dynamics.h"

#include <stdexcept>

#include "hpomdp/framework/math/autodiff.h"

namespace hpomdp {

namespace {

int CheckedStateSize(const HybridModel& model) {
  const int n = model.num_states(), m = model.num_inputs();
  if (BeliefVectorSize(n) + m > kMaxAutoDiffDirections) {
    throw std::invalid_argument("HybridBeliefDynamics: belief size " +
                                std::to_string(BeliefVectorSize(n)) + " plus control size " +
                                std::to_string(m) + " exceeds the " +
                                std::to_string(kMaxAutoDiffDirections) + " AutoDiff directions");
  }
  return n;
}

}  // namespace

// The model's buffers in its workspaces: the MLO step's workspaces (double for values, AutoDiff
// for Jacobians, SecondOrderAutoDiff for Hessians) and its unpacked inputs, sized by the
// constructor.
struct HybridBeliefDynamics::Buffers {
  Buffers(const MloBeliefStep& step, int nd)
      : mlo(step.MakeWorkspace<double>()),
        mlo_ad(step.MakeWorkspace<AutoDiff>()),
        mean(step.num_states()),
        u(step.num_inputs()),
        cov(step.num_states(), step.num_states()),
        mean_ad(VectorX<AutoDiff>::Constant(step.num_states(), Zero(nd))),
        u_ad(VectorX<AutoDiff>::Constant(step.num_inputs(), Zero(nd))),
        cov_ad(MatrixX<AutoDiff>::Constant(step.num_states(), step.num_states(), Zero(nd))),
        mlo_so(step.MakeWorkspace<SecondOrderAutoDiff>()),
        mean_so(step.num_states()),
        u_so(step.num_inputs()),
        cov_so(step.num_states(), step.num_states()) {}
  static AutoDiff Zero(int nd) { return AutoDiff(0.0, AutoDiffDerivatives::Zero(nd)); }

  MloWorkspace<double> mlo;
  MloWorkspace<AutoDiff> mlo_ad;
  VectorX<double> mean, u;
  MatrixX<double> cov;
  VectorX<AutoDiff> mean_ad, u_ad;
  MatrixX<AutoDiff> cov_ad;
  MloWorkspace<SecondOrderAutoDiff> mlo_so;
  VectorX<SecondOrderAutoDiff> mean_so, u_so;
  MatrixX<SecondOrderAutoDiff> cov_so;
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

std::any HybridBeliefDynamics::DoMakeBuffers() const {
  return Buffers(step_, belief_size() + control_size());
}

void HybridBeliefDynamics::DoCalc(const Eigen::Ref<const Eigen::VectorXd>& b,
                                  const Eigen::Ref<const Eigen::VectorXd>& u,
                                  BeliefDynamicsWorkspace* ws) const {
  Buffers& buf = buffers<Buffers>(ws);
  const int n = state_size();
  UnpackBelief<double>(b, n, &buf.mean, &buf.cov);
  buf.u = u;
  step_.Calc(buf.mean, buf.cov, buf.u, &buf.mlo);
  PackBelief<double>(buf.mlo.next_mean, buf.mlo.next_covariance, ws->next);
  ws->mode_weights = buf.mlo.mode_posterior;
}

void HybridBeliefDynamics::DoCalcDiff(const Eigen::Ref<const Eigen::VectorXd>& b,
                                      const Eigen::Ref<const Eigen::VectorXd>& u,
                                      BeliefDynamicsWorkspace* ws) const {
  Buffers& buf = buffers<Buffers>(ws);
  const int n = state_size(), m = control_size(), nb = belief_size();
  // Seed direction k with input k of [b; u]: a covariance entry seeds both
  // (i, j) and (j, i), as the belief vector holds it once.
  for (int i = 0; i < n; ++i) {
    buf.mean_ad(i).value() = b(i);
    buf.mean_ad(i).derivatives().setUnit(nb + m, i);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      const int k = n + CovarianceEntryIndex(n, i, j);
      buf.cov_ad(i, j).value() = b(k);
      buf.cov_ad(i, j).derivatives().setUnit(nb + m, k);
      buf.cov_ad(j, i) = buf.cov_ad(i, j);
    }
  }
  for (int j = 0; j < m; ++j) {
    buf.u_ad(j).value() = u(j);
    buf.u_ad(j).derivatives().setUnit(nb + m, nb + j);
  }
  step_.Calc(buf.mean_ad, buf.cov_ad, buf.u_ad, &buf.mlo_ad);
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
  for (int i = 0; i < n; ++i) put(i, buf.mlo_ad.next_mean(i));
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      put(n + CovarianceEntryIndex(n, i, j), buf.mlo_ad.next_covariance(i, j));
    }
  }
  for (int q = 0; q < num_modes(); ++q) ws->mode_weights(q) = buf.mlo_ad.mode_posterior(q).value();
}

bool HybridBeliefDynamics::has_exact_hessian() const {
  return belief_size() + control_size() <= kMaxSecondOrderDirections;
}

void HybridBeliefDynamics::DoCalcSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                                             const Eigen::Ref<const Eigen::VectorXd>& u,
                                             BeliefDynamicsWorkspace* ws) const {
  if (!has_exact_hessian()) {
    BeliefDynamics::DoCalcSecondOrder(b, u, ws);  // forward differences
    return;
  }
  Buffers& buf = buffers<Buffers>(ws);
  const int n = state_size(), m = control_size(), nb = belief_size(), nz = nb + m;
  // One second-order pass seeded as in DoCalcDiff: every output carries its value, its gradient
  // (a row of [Fb, Fu]) and its exact Hessian.
  using Jet = SecondOrderAutoDiff;
  for (int i = 0; i < n; ++i) buf.mean_so(i) = Jet::Variable(b(i), nz, i);
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      const int k = n + CovarianceEntryIndex(n, i, j);
      buf.cov_so(i, j) = Jet::Variable(b(k), nz, k);
      buf.cov_so(j, i) = buf.cov_so(i, j);
    }
  }
  for (int j = 0; j < m; ++j) buf.u_so(j) = Jet::Variable(u(j), nz, nb + j);
  step_.Calc(buf.mean_so, buf.cov_so, buf.u_so, &buf.mlo_so);
  auto put = [&](int row, const Jet& y) {
    ws->next(row) = y.value();
    Eigen::MatrixXd& H = ws->output_hessians[row];
    if (y.size() == 0) {
      ws->Fb.row(row).setZero();
      ws->Fu.row(row).setZero();
      H.setZero();
      return;
    }
    for (int c = 0; c < nb; ++c) ws->Fb(row, c) = y.gradient(c);
    for (int c = 0; c < m; ++c) ws->Fu(row, c) = y.gradient(nb + c);
    for (int c = 0; c < nz; ++c)
      for (int r = c; r < nz; ++r) H(r, c) = H(c, r) = y.hessian(r, c);
  };
  for (int i = 0; i < n; ++i) put(i, buf.mlo_so.next_mean(i));
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      put(n + CovarianceEntryIndex(n, i, j), buf.mlo_so.next_covariance(i, j));
    }
  }
  for (int q = 0; q < num_modes(); ++q) ws->mode_weights(q) = buf.mlo_so.mode_posterior(q).value();
}

void HybridBeliefDynamics::DoCalcWeightedHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                                                 const Eigen::Ref<const Eigen::VectorXd>& u,
                                                 const Eigen::Ref<const Eigen::VectorXd>& w,
                                                 BeliefDynamicsWorkspace* ws) const {
  if (!has_exact_hessian()) {
    BeliefDynamics::DoCalcWeightedHessian(b, u, w, ws);  // forward differences
    return;
  }
  DoCalcSecondOrder(b, u, ws);
  ws->hessian.setZero();
  for (int r = 0; r < belief_size(); ++r) {
    if (w(r) != 0.0) ws->hessian += w(r) * ws->output_hessians[r];
  }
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
