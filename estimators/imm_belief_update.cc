#include "hpomdp/estimators/imm_belief_update.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "hpomdp/estimators/gaussian_truncation.h"

namespace hpomdp {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
// Process noise up to this share of a coordinate's parent variance leaves its bounds in place.
constexpr double kNoiseShare = 0.01;

CensoredRegionSplit MakeSplit(const HybridModel& model, const ImmBeliefUpdateOptions& options) {
  if (options.transition.mass.estimator == MassEstimator::kMonteCarlo) {
    throw std::invalid_argument(
        "ImmBeliefUpdate: the Monte-Carlo region-mass estimator is not supported (this filter "
        "computes its transitions; use exact or fixed_samples)");
  }
  const int n = model.num_states();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd lower = options.domain_lower, upper = options.domain_upper;
  if (lower.size() == 0 && upper.size() == 0) {
    lower = Eigen::VectorXd::Constant(n, -inf);
    upper = Eigen::VectorXd::Constant(n, inf);
  }
  if (lower.size() != n || upper.size() != n) {
    throw std::invalid_argument("ImmBeliefUpdate: domain_lower and domain_upper have " +
                                std::to_string(lower.size()) + " and " +
                                std::to_string(upper.size()) + " entries, expected " +
                                std::to_string(n) + " (or both empty)");
  }
  return CensoredRegionSplit(model, lower, upper, options.transition.mass);
}

}  // namespace

ImmWorkspace::ImmWorkspace(int n, int m, int k, int Q, int L, int H, CensoredSplitWorkspace split,
                           RegionMassWorkspace<double> mass_ws)
    : prior(L, H, n),
      transition(Eigen::MatrixXd::Zero(L * H, Q)),
      log_likelihoods(Eigen::VectorXd::Constant(L * H, kNegInf)),
      split_(std::move(split)),
      filter_(n, k),
      mass_ws_(std::move(mass_ws)),
      predicted_mean_(Eigen::VectorXd::Zero(n)),
      predicted_cov_(Eigen::MatrixXd::Zero(n, n)),
      F_x_(Eigen::MatrixXd::Zero(n, n)),
      F_u_(Eigen::MatrixXd::Zero(n, m)),
      H_(Eigen::MatrixXd::Zero(k, n)),
      z_hat_(Eigen::VectorXd::Zero(k)),
      source_mean_(Eigen::VectorXd::Zero(n)),
      source_cov_(Eigen::MatrixXd::Zero(n, n)),
      source_lo_(Eigen::VectorXd::Zero(n)),
      source_hi_(Eigen::VectorXd::Zero(n)),
      keeps_bound_(n, 0),
      row_(Eigen::VectorXd::Zero(Q)),
      entries_(Q + 4 * H * Q, Entry{0, -1, 0, 0, 0, 0.0, Eigen::VectorXd::Zero(n),
                                    Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n),
                                    Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)}),
      order_(Q + 4 * H * Q, 0),
      slot_of_(Q + 4 * H * Q, -1),
      log_joint_(Eigen::VectorXd::Zero(L * H)) {}

ImmBeliefUpdate::ImmBeliefUpdate(HybridModel model, ImmBeliefUpdateOptions options)
    : model_(std::move(model)),
      options_(std::move(options)),
      split_(MakeSplit(model_, options_)),
      mass_(model_.num_states()) {
  const int Q = model_.num_modes(), n = model_.num_states();
  const double eps = options_.transition.epsilon;
  if (!(eps >= 0.0) || !(eps * (Q - 1) < 1.0)) {
    throw std::invalid_argument("ImmBeliefUpdate: epsilon must be in [0, 1 / (Q - 1)), got " +
                                std::to_string(eps));
  }
  if (!(options_.prune_weight >= 0.0 && options_.prune_weight < 1.0)) {
    throw std::invalid_argument("ImmBeliefUpdate: prune_weight must be in [0, 1), got " +
                                std::to_string(options_.prune_weight));
  }
  per_group_ = options_.max_hypotheses == 0 ? 3 * Q : options_.max_hypotheses;
  if (per_group_ < Q) {
    throw std::invalid_argument("ImmBeliefUpdate: max_hypotheses " + std::to_string(per_group_) +
                                " is below the number of modes " + std::to_string(Q));
  }
  edges_.resize(Q, Q);
  non_edges_.assign(Q, 0);
  for (int i = 0; i < Q; ++i) {
    for (int j = 0; j < Q; ++j) {
      edges_(i, j) = model_.HasEdge(i, j) || i == j;
      non_edges_[i] += edges_(i, j) ? 0 : 1;
    }
    const ModeSpec& spec = model_.mode(i);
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
    data.maps_alone.assign(n, false);
    for (int k = 0; data.affine_dynamics && k < n; ++k) {
      const double a = data.A(k, k);
      data.maps_alone[k] = a != 0.0 && data.A.row(k).cwiseAbs().sum() == std::abs(a);
    }
    modes_.push_back(std::move(data));
  }
  other_dynamics_.assign(Q, {});
  for (int i = 0; i < Q; ++i) {
    for (int j = 0; j < Q; ++j) {
      if (j != i && !SameDynamics(modes_[i], modes_[j])) other_dynamics_[i].push_back(j);
    }
  }
}

bool ImmBeliefUpdate::SameDynamics(const ModeData& a, const ModeData& b) {
  return a.affine_dynamics && b.affine_dynamics && a.A == b.A && a.B == b.B && a.c == b.c &&
         a.V == b.V;
}

ImmWorkspace ImmBeliefUpdate::MakeWorkspace(int num_groups) const {
  if (num_groups < 1) {
    throw std::invalid_argument("ImmBeliefUpdate::MakeWorkspace: num_groups must be >= 1");
  }
  return ImmWorkspace(model_.num_states(), model_.num_inputs(), model_.num_outputs(),
                      model_.num_modes(), num_groups, per_group_, split_.MakeWorkspace(),
                      mass_.MakeWorkspace<double>());
}

HypothesisMixture ImmBeliefUpdate::MakeMixture(const HybridBelief& belief) const {
  belief.Validate();
  const int Q = model_.num_modes(), H = per_group_, L = belief.num_components();
  if (belief.num_states() != model_.num_states() || belief.num_modes() != Q) {
    throw std::invalid_argument("ImmBeliefUpdate: the belief has " +
                                std::to_string(belief.num_states()) + " states and " +
                                std::to_string(belief.num_modes()) + " modes; the model has " +
                                std::to_string(model_.num_states()) + " and " + std::to_string(Q));
  }
  HypothesisMixture mixture(L, H, model_.num_states());
  double total = 0.0;
  for (int l = 0; l < L; ++l) {
    for (int q = 0; q < Q; ++q) {
      Hypothesis& h = mixture.mutable_hypothesis(l * H + q);
      h.mode = q;
      h.weight = belief.weight(l) * (belief.is_mode_conditioned()
                                         ? (belief.component_modes()[l] == q ? 1.0 : 0.0)
                                         : belief.mode_probabilities()(q));
      h.mean = belief.mean(l);
      h.covariance = belief.covariance(l);
      h.lower = split_.lower();  // the state starts inside the walls
      h.upper = split_.upper();
      total += h.weight;
    }
  }
  for (int c = 0; c < mixture.size(); ++c) mixture.mutable_hypothesis(c).weight /= total;
  return mixture;
}

void ImmBeliefUpdate::CheckMixture(const HypothesisMixture& mixture, const ImmWorkspace& ws,
                                   const char* what) const {
  if (mixture.num_groups() != ws.num_groups() || mixture.slots_per_group() != per_group_ ||
      mixture.num_states() != model_.num_states()) {
    throw std::invalid_argument(
        std::string("ImmBeliefUpdate: the ") + what + " has " +
        std::to_string(mixture.num_groups()) + " groups of " +
        std::to_string(mixture.slots_per_group()) + " hypotheses of " +
        std::to_string(mixture.num_states()) + " states; the workspace holds " +
        std::to_string(ws.num_groups()) + " groups of " + std::to_string(per_group_) + " of " +
        std::to_string(model_.num_states()) + " (MakeMixture converts a belief)");
  }
  for (int c = 0; c < mixture.size(); ++c) {
    const Hypothesis& h = mixture.hypothesis(c);
    if (h.mode < 0 || h.mode >= model_.num_modes() || !h.mean.allFinite() ||
        !h.covariance.allFinite()) {
      throw std::invalid_argument(std::string("ImmBeliefUpdate: the ") + what + "'s hypothesis " +
                                  std::to_string(c) + " has a bad mode or a non-finite entry");
    }
  }
}

void ImmBeliefUpdate::PredictSource(int q, const Eigen::VectorXd& mu, const Eigen::MatrixXd& Sigma,
                                    const Eigen::VectorXd& u, ImmWorkspace* ws) const {
  const ModeData& md = modes_[q];
  if (md.affine_dynamics) {
    PredictAffineMean(md.A, md.B, md.c, mu, u, &ws->predicted_mean_);
    PredictCovariance(md.A, Sigma, md.V, &ws->filter_, &ws->predicted_cov_);
  } else {
    model_.CalcDynamics(q, mu, u, &ws->predicted_mean_);
    model_.CalcDynamicsJacobians(q, mu, u, &ws->F_x_, &ws->F_u_);
    PredictCovariance(ws->F_x_, Sigma, md.V, &ws->filter_, &ws->predicted_cov_);
  }
}

void ImmBeliefUpdate::KeepOrMatchBounds(int q, const Hypothesis& h, ImmWorkspace* ws) const {
  const ModeData& md = modes_[q];
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ws->source_mean_ = h.mean;
  ws->source_cov_ = h.covariance;
  bool any_dropped = false;
  for (Eigen::Index k = 0; k < h.mean.size(); ++k) {
    // A bound stays a bound when the mode maps the coordinate alone and its noise is small beside
    // the coordinate's spread (the box's edges are then blurred by less than 1 % of the variance);
    // otherwise the coordinate's truncation is folded into the parent first (its moments).
    const bool finite = std::isfinite(h.lower(k)) || std::isfinite(h.upper(k));
    ws->keeps_bound_[k] = md.maps_alone[k] && md.V(k, k) <= kNoiseShare * h.covariance(k, k);
    const bool drop = finite && !ws->keeps_bound_[k];
    ws->source_lo_(k) = drop ? h.lower(k) : -kInf;
    ws->source_hi_(k) = drop ? h.upper(k) : kInf;
    any_dropped = any_dropped || drop;
  }
  if (!any_dropped) return;
  try {
    TruncateGaussianToBox(ws->source_lo_, ws->source_hi_, &ws->source_mean_, &ws->source_cov_);
  } catch (const std::runtime_error&) {
    ws->source_mean_ = ws->source_mean_.cwiseMax(ws->source_lo_).cwiseMin(ws->source_hi_);
  }
}

void ImmBeliefUpdate::MoveBox(int q, const Hypothesis& h, const Eigen::VectorXd& u,
                              ImmWorkspace* ws) const {
  const ModeData& md = modes_[q];
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < ws->source_lo_.size(); ++k) {
    ws->source_lo_(k) = -kInf;
    ws->source_hi_(k) = kInf;
    if (!ws->keeps_bound_[k]) continue;
    // x_k' = a x_k + (B u + c)_k: the bounds move with the state (a < 0 swaps them).
    const double a = md.A(k, k), shift = md.B.row(k).dot(u) + md.c(k);
    const double l = a * h.lower(k) + shift, hi = a * h.upper(k) + shift;
    ws->source_lo_(k) = a > 0 ? l : hi;
    ws->source_hi_(k) = a > 0 ? hi : l;
  }
}

bool ImmBeliefUpdate::TransitionRow(int q, ImmWorkspace* ws) const {
  const int Q = model_.num_modes();
  const double eps = options_.transition.epsilon;
  const Eigen::VectorXd& masses = ws->split_.masses;
  double edge_mass = 0.0;
  for (int j = 0; j < Q; ++j) edge_mass += edges_(q, j) ? masses(j) : 0.0;
  const double along_edges = 1.0 - eps * non_edges_[q];
  const bool fallback = !(edge_mass > 0.0);
  for (int j = 0; j < Q; ++j) {
    double p = eps;  // eq. (4): epsilon without an edge, exactly
    if (edges_(q, j)) {
      p = fallback ? (j == q ? along_edges : 0.0) : along_edges * masses(j) / edge_mass;
    }
    ws->row_(j) = p;
  }
  return fallback;
}

void ImmBeliefUpdate::AddToEntry(const CensoredPart& part, double w, ImmWorkspace* ws) {
  if (!(w > 0.0)) return;
  ImmWorkspace::Entry* e = nullptr;
  for (int i = 0; i < ws->num_entries_ && e == nullptr; ++i) {
    ImmWorkspace::Entry& x = ws->entries_[i];
    if (x.mode == part.mode && x.cell == part.cell && x.low == part.pinned_low &&
        x.high == part.pinned_high && x.fixed == part.fixed) {
      e = &x;
    }
  }
  if (e == nullptr && ws->num_entries_ < static_cast<int>(ws->entries_.size())) {
    e = &ws->entries_[ws->num_entries_++];
    e->mode = part.mode;
    e->cell = part.cell;
    e->low = part.pinned_low;
    e->high = part.pinned_high;
    e->fixed = part.fixed;
    e->a0 = 0.0;
  }
  if (e == nullptr) e = &ws->entries_[part.mode];  // full: fold into the mode's unpinned entry
  const Eigen::VectorXd& m = part.mean;
  if (e->a0 == 0.0) {
    e->reference = m;
    e->a1.setZero();
    e->a2.setZero();
    e->lower = part.lower;
    e->upper = part.upper;
  }
  e->lower = e->lower.cwiseMin(part.lower);
  e->upper = e->upper.cwiseMax(part.upper);
  const Eigen::Index n = m.size();
  e->a0 += w;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double di = m(i) - e->reference(i);
    e->a1(i) += w * di;
    for (Eigen::Index j = 0; j < n; ++j) {
      e->a2(i, j) += w * (part.covariance(i, j) + di * (m(j) - e->reference(j)));
    }
  }
}

bool ImmBeliefUpdate::PredictBy(int d, const Hypothesis& h, double w, const Eigen::VectorXd& u,
                                ImmWorkspace* ws) const {
  KeepOrMatchBounds(d, h, ws);
  PredictSource(d, ws->source_mean_, ws->source_cov_, u, ws);
  MoveBox(d, h, u, ws);
  const CensoredSplitWorkspace& split = ws->split_;
  split_.Split(ws->predicted_mean_, ws->predicted_cov_, ws->source_lo_, ws->source_hi_,
               &ws->split_);
  ws->split_pieces += split.pieces;
  const bool fallback = TransitionRow(h.mode, ws);
  // Every transition carries the prediction's part in its target's region: along an edge with
  // the edge's probability, without one with epsilon; a row that kept its mode but has no part in
  // it hands on only its epsilons.
  for (int p = 0; p < split.num_parts; ++p) {
    const CensoredPart& part = split.parts[p];
    const double mode_mass = split.masses(part.mode);
    if (!(mode_mass > 0.0)) continue;
    AddToEntry(part, w * ws->row_(part.mode) * part.mass / mode_mass, ws);
  }
  return fallback;
}

void ImmBeliefUpdate::PredictHypothesis(int c, const Hypothesis& h, const Eigen::VectorXd& u,
                                        ImmWorkspace* ws) const {
  // Its own mode's motion, and with epsilon each the motion of every mode whose dynamics differ.
  const std::vector<int>& others = other_dynamics_[h.mode];
  const double eps = options_.transition.epsilon;
  const double own = h.weight * (1.0 - eps * static_cast<double>(others.size()));
  if (PredictBy(h.mode, h, own, u, ws)) ++ws->fallback_rows;
  ws->transition.row(c) = ws->row_.transpose();
  for (int d : others) PredictBy(d, h, h.weight * eps, u, ws);
}

void ImmBeliefUpdate::AssignSlots(int l, ImmWorkspace* ws) const {
  const int H = per_group_, E = ws->num_entries_;
  int used = 0;
  for (int i = 0; i < E; ++i) {
    ws->slot_of_[i] = -1;
    if (ws->entries_[i].a0 > 0.0) ws->order_[used++] = i;
  }
  // By decreasing weight, ties in the order the entries were made (an insertion sort: stable and,
  // unlike std::stable_sort, without a buffer to allocate).
  for (int r = 1; r < used; ++r) {
    const int i = ws->order_[r];
    int t = r;
    for (; t > 0 && ws->entries_[ws->order_[t - 1]].a0 < ws->entries_[i].a0; --t) {
      ws->order_[t] = ws->order_[t - 1];
    }
    ws->order_[t] = i;
  }
  // Every mode's heaviest hypothesis gets a slot, then the heaviest others while slots remain.
  int slots = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (int r = 0; r < used && slots < H; ++r) {
      const int i = ws->order_[r];
      if (ws->slot_of_[i] >= 0) continue;
      bool mode_has_slot = false;
      for (int t = 0; t < r && !mode_has_slot; ++t) {
        const int j = ws->order_[t];
        mode_has_slot = ws->slot_of_[j] >= 0 && ws->entries_[j].mode == ws->entries_[i].mode;
      }
      if (pass == 0 && mode_has_slot) continue;
      ws->slot_of_[i] = slots++;
    }
  }
  // The rest merge into their mode's heaviest slot (which the first pass made).
  for (int r = 0; r < used; ++r) {
    const int i = ws->order_[r];
    if (ws->slot_of_[i] >= 0) continue;
    ImmWorkspace::Entry& e = ws->entries_[i];
    for (int t = 0; t < r; ++t) {
      const int j = ws->order_[t];
      ImmWorkspace::Entry& into = ws->entries_[j];
      if (ws->slot_of_[j] < 0 || into.mode != e.mode) continue;
      // e's raw moments about into's reference: shifted by e.reference - into.reference.
      const Eigen::Index n = e.a1.size();
      for (Eigen::Index a = 0; a < n; ++a) {
        const double da = e.reference(a) - into.reference(a);
        for (Eigen::Index b = 0; b < n; ++b) {
          const double db = e.reference(b) - into.reference(b);
          into.a2(a, b) += e.a2(a, b) + e.a1(a) * db + da * e.a1(b) + e.a0 * da * db;
        }
      }
      for (Eigen::Index a = 0; a < n; ++a) {
        into.a1(a) += e.a1(a) + e.a0 * (e.reference(a) - into.reference(a));
      }
      into.a0 += e.a0;
      into.low &= e.low;
      into.fixed &= e.fixed;
      into.high &= e.high;
      into.lower = into.lower.cwiseMin(e.lower);
      into.upper = into.upper.cwiseMax(e.upper);
      ++ws->merged_hypotheses;
      break;
    }
  }
  for (int s = 0; s < H; ++s) ws->prior.mutable_hypothesis(l * H + s).weight = 0.0;
  for (int i = 0; i < E; ++i) {
    if (ws->slot_of_[i] < 0) continue;
    const ImmWorkspace::Entry& e = ws->entries_[i];
    Hypothesis& h = ws->prior.mutable_hypothesis(l * H + ws->slot_of_[i]);
    const Eigen::Index n = h.mean.size();
    for (Eigen::Index a = 0; a < n; ++a) h.mean(a) = e.reference(a) + e.a1(a) / e.a0;
    for (Eigen::Index a = 0; a < n; ++a) {
      for (Eigen::Index b = 0; b <= a; ++b) {
        const double v =
            0.5 * (e.a2(a, b) + e.a2(b, a)) / e.a0 - (e.a1(a) / e.a0) * (e.a1(b) / e.a0);
        h.covariance(a, b) = v;
        h.covariance(b, a) = v;
      }
    }
    for (Eigen::Index k = 0; k < n; ++k) {  // a hypothesis on a wall sits exactly on it
      if (!(e.fixed >> k & 1u)) continue;
      h.covariance.row(k).setZero();
      h.covariance.col(k).setZero();
    }
    h.mode = e.mode;
    h.pinned_low = e.low;
    h.pinned_high = e.high;
    h.fixed = e.fixed;
    h.weight = e.a0;
    h.lower = e.lower;
    h.upper = e.upper;
  }
}

void ImmBeliefUpdate::Predict(const HypothesisMixture& mixture, const Eigen::VectorXd& u,
                              ImmWorkspace* ws, HypothesisMixture* prior) const {
  CheckMixture(mixture, *ws, "mixture");
  if (&mixture == &ws->prior) {
    throw std::invalid_argument("ImmBeliefUpdate::Predict: the mixture is the workspace's prior");
  }
  if (u.size() != model_.num_inputs() || !u.allFinite()) {
    throw std::invalid_argument("ImmBeliefUpdate: control u has " + std::to_string(u.size()) +
                                " entries (expected " + std::to_string(model_.num_inputs()) +
                                ") or is not finite");
  }
  const int Q = model_.num_modes(), H = per_group_;
  ws->split_pieces = 0;
  ws->fallback_rows = 0;
  ws->merged_hypotheses = 0;
  ws->transition.setZero();
  for (int l = 0; l < ws->num_groups(); ++l) {
    ws->num_entries_ = 0;
    for (int q = 0; q < Q; ++q) {  // the unpinned entries first, one per mode (empty)
      ImmWorkspace::Entry& e = ws->entries_[ws->num_entries_++];
      e.mode = q;
      e.low = e.high = e.fixed = 0;
      e.cell = -1;
      e.a0 = 0.0;
    }
    for (int s = 0; s < H; ++s) {
      const int c = l * H + s;
      const Hypothesis& h = mixture.hypothesis(c);
      if (h.weight > 0.0) PredictHypothesis(c, h, u, ws);
    }
    AssignSlots(l, ws);
  }
  HypothesisMixture& p = ws->prior;
  double total = 0.0;
  for (int c = 0; c < p.size(); ++c) total += p.hypothesis(c).weight;
  if (!(total > 0.0)) {
    throw std::runtime_error(
        "ImmBeliefUpdate: the prediction left no hypothesis any mass (the control moved every "
        "hypothesis where the mode graph has no edge, and epsilon is 0)");
  }
  for (int c = 0; c < p.size(); ++c) {
    Hypothesis& h = p.mutable_hypothesis(c);
    h.weight /= total;  // rows are stochastic; remove round-off
    if (!h.mean.allFinite() || !h.covariance.allFinite()) {
      throw std::runtime_error("ImmBeliefUpdate: the prediction of hypothesis " +
                               std::to_string(c) + " is not finite (overflow)");
    }
  }
  if (prior != &ws->prior) *prior = ws->prior;
}

double ImmBeliefUpdate::CorrectHypothesis(int c, const Eigen::VectorXd& z, ImmWorkspace* ws,
                                          HypothesisMixture* posterior) const {
  // The hypothesis is its parent Gaussian truncated to its box: the measurement updates the
  // parent exactly (Kalman), and p(z | hypothesis) is N(z; H mu, S) of the parent times the
  // truncation's mass after over before.
  Hypothesis& h = posterior->mutable_hypothesis(c);
  const int q = h.mode;
  const ModeData& md = modes_[q];
  ws->predicted_mean_ = h.mean;  // the prior parent, read before h is written
  ws->predicted_cov_ = h.covariance;
  const Eigen::VectorXd& mu = ws->predicted_mean_;
  const Eigen::MatrixXd& Sigma = ws->predicted_cov_;
  const Eigen::MatrixXd* H = &md.C;
  if (md.affine_observation) {
    ws->z_hat_.noalias() = md.C.lazyProduct(mu);
    ws->z_hat_ += md.d;
  } else {
    model_.CalcObservation(q, mu, &ws->z_hat_);
    model_.CalcObservationJacobian(q, mu, &ws->H_);
    H = &ws->H_;
  }
  if (!FactorInnovationCovariance(*H, Sigma, md.W, &ws->filter_)) {
    throw std::runtime_error("ImmBeliefUpdate: innovation covariance of mode '" +
                             model_.mode_name(q) + "' is not positive definite");
  }
  ws->filter_.innov = z - ws->z_hat_;
  const double log_likelihood = GaussianLogLikelihood(LogLikelihoodForm::kNormalized, &ws->filter_);
  JosephUpdate(mu, Sigma, *H, md.W, &ws->filter_, &h.mean, &h.covariance);
  const double tol = 1e-6 * std::fmax(Sigma.cwiseAbs().maxCoeff(), 1e-300);
  if (!VariancesWithinPrior(h.covariance, Sigma, tol)) {
    throw std::runtime_error("ImmBeliefUpdate: the update of mode '" + model_.mode_name(q) +
                             "' lost all precision (covariance too ill-conditioned)");
  }
  const double before = mass_.ExactBoxMass(h.lower, h.upper, mu, Sigma, &ws->mass_ws_);
  if (!(before > 0.0)) return log_likelihood;
  const double after = mass_.ExactBoxMass(h.lower, h.upper, h.mean, h.covariance, &ws->mass_ws_);
  if (!(after > 0.0)) return kNegInf;  // the measurement puts the hypothesis outside its box
  return log_likelihood + std::log(after) - std::log(before);
}

void ImmBeliefUpdate::Reweight(ImmWorkspace* ws, HypothesisMixture* posterior) const {
  const int K = posterior->size();
  const double best = ws->log_joint_.maxCoeff();
  if (!std::isfinite(best)) {
    throw std::runtime_error(
        "ImmBeliefUpdate: the observation has zero likelihood under every mode hypothesis "
        "(log-likelihood -inf); the belief is inconsistent with the observation");
  }
  double total = 0.0;
  for (int c = 0; c < K; ++c) {
    double& w = posterior->mutable_hypothesis(c).weight;
    w = std::exp(ws->log_joint_(c) - best);
    total += w;
  }
  double kept = 0.0;
  for (int c = 0; c < K; ++c) {
    double& w = posterior->mutable_hypothesis(c).weight;
    w /= total;
    if (w < options_.prune_weight) w = 0.0;
    kept += w;
  }
  for (int c = 0; c < K; ++c) posterior->mutable_hypothesis(c).weight /= kept;
}

void ImmBeliefUpdate::Correct(const HypothesisMixture& prior, const Eigen::VectorXd& z,
                              ImmWorkspace* ws, HypothesisMixture* posterior) const {
  CheckMixture(prior, *ws, "prior");
  if (z.size() != model_.num_outputs()) {
    throw std::invalid_argument("ImmBeliefUpdate: observation z has " + std::to_string(z.size()) +
                                " entries, expected " + std::to_string(model_.num_outputs()));
  }
  if (!z.allFinite()) throw std::invalid_argument("ImmBeliefUpdate: observation z is not finite");
  if (posterior != &prior) *posterior = prior;  // same shape: copies without allocating
  for (int c = 0; c < prior.size(); ++c) {
    const double w = posterior->hypothesis(c).weight;
    ws->log_likelihoods(c) = kNegInf;
    ws->log_joint_(c) = kNegInf;
    if (!(w > 0.0)) continue;
    ws->log_likelihoods(c) = CorrectHypothesis(c, z, ws, posterior);
    ws->log_joint_(c) = std::log(w) + ws->log_likelihoods(c);
  }
  Reweight(ws, posterior);
}

void ImmBeliefUpdate::Update(const HypothesisMixture& mixture, const Eigen::VectorXd& u,
                             const Eigen::VectorXd& z, ImmWorkspace* ws,
                             HypothesisMixture* next) const {
  Predict(mixture, u, ws, &ws->prior);
  Correct(ws->prior, z, ws, next);
}

}  // namespace hpomdp
