#include "hpomdp/estimators/censored_region_split.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "hpomdp/estimators/gaussian_truncation.h"
#include "hpomdp/estimators/normal_distribution.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A coordinate state (below / inside / above the walls), a piece or a part with less mass than
// this is left out.
constexpr double kPieceFloor = 1e-14;
constexpr int kBelow = 0, kInside = 1, kAbove = 2;
// Pieces per split: three coordinates at a wall at once (3^3); more are left out.
constexpr int kMaxPieces = 27;
// Distinct bounds per coordinate whose tails a split keeps (walls, regions, cells, support).
constexpr int kTailCache = 24;

bool IsPointCoordinate(double mean, double var) {
  const double scale = std::fmax(1.0, std::abs(mean));
  return !(var > 1e-24 * scale * scale);
}

// The boxes that tile what the (disjoint) box regions of the modes other than `skip` leave of
// the box [lower, upper]: each region cuts every box it overlaps (with positive volume) into the
// slabs around it, coordinate by coordinate, and the part inside it is dropped.
std::vector<GuardSet> ComplementCells(const HybridModel& model, int skip,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> cells{{lower, upper}};
  const Eigen::Index n = lower.size();
  for (int q = 0; q < model.num_modes(); ++q) {
    const std::optional<GuardSet>& r = model.mode(q).region;
    if (q == skip || !r || r->kind() != GuardKind::kBox) continue;
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> next;
    for (auto [lo, hi] : cells) {
      bool overlaps = true;
      for (Eigen::Index k = 0; k < n && overlaps; ++k) {
        overlaps = r->lower()(k) < hi(k) && r->upper()(k) > lo(k);
      }
      if (!overlaps) {
        next.emplace_back(std::move(lo), std::move(hi));
        continue;
      }
      for (Eigen::Index k = 0; k < n; ++k) {
        if (lo(k) < r->lower()(k)) {
          next.emplace_back(lo, hi);
          next.back().second(k) = r->lower()(k);
          lo(k) = r->lower()(k);
        }
        if (hi(k) > r->upper()(k)) {
          next.emplace_back(lo, hi);
          next.back().first(k) = r->upper()(k);
          hi(k) = r->upper()(k);
        }
      }
    }
    cells = std::move(next);
  }
  std::vector<GuardSet> boxes;
  for (auto& [lo, hi] : cells) boxes.push_back(GuardSet::Box(lo, hi));
  return boxes;
}

}  // namespace

CensoredSplitWorkspace::CensoredSplitWorkspace(int n, int Q, int cells, int capacity,
                                               RegionMassWorkspace<double> mass_ws)
    : masses(Eigen::VectorXd::Zero(Q)),
      parts(capacity,
            CensoredPart{0, 0, 0, 0, -1, 0.0, Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n),
                         Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)}),
      mass_ws_(std::move(mass_ws)),
      box_lo_(Eigen::VectorXd::Zero(n)),
      box_hi_(Eigen::VectorXd::Zero(n)),
      support_lo_(Eigen::VectorXd::Constant(n, -kInf)),
      support_hi_(Eigen::VectorXd::Constant(n, kInf)),
      below_(Eigen::VectorXi::Zero(n)),
      inside_(Eigen::VectorXi::Zero(n)),
      above_(Eigen::VectorXi::Zero(n)),
      state_(Eigen::VectorXi::Zero(n)),
      piece_mean_(Eigen::VectorXd::Zero(n)),
      piece_cov_(Eigen::MatrixXd::Zero(n, n)),
      piece_lo_(Eigen::VectorXd::Zero(n)),
      piece_hi_(Eigen::VectorXd::Zero(n)),
      moments_mean_(Eigen::VectorXd::Zero(n)),
      moments_cov_(Eigen::MatrixXd::Zero(n, n)),
      scratch_(Eigen::VectorXd::Zero(n)),
      normal_(Eigen::VectorXd::Zero(n)),
      cell_masses_(Eigen::VectorXd::Zero(cells)),
      sd_(Eigen::VectorXd::Zero(n)),
      tail_values_(Eigen::MatrixXd::Zero(n, kTailCache)),
      tail_below_(Eigen::MatrixXd::Zero(n, kTailCache)),
      tail_above_(Eigen::MatrixXd::Zero(n, kTailCache)),
      tail_count_(Eigen::VectorXi::Zero(n)) {}

CensoredRegionSplit::CensoredRegionSplit(const HybridModel& model, Eigen::VectorXd lower,
                                         Eigen::VectorXd upper, RegionMassOptions mass)
    : lower_(std::move(lower)),
      upper_(std::move(upper)),
      default_mode_(model.default_mode()),
      mass_(model.num_states(), mass, model.max_polytope_rows()) {
  const int n = model.num_states();
  if (lower_.size() == 0 && upper_.size() == 0) {
    lower_ = Eigen::VectorXd::Constant(n, -kInf);
    upper_ = Eigen::VectorXd::Constant(n, kInf);
  }
  if (lower_.size() != n || upper_.size() != n) {
    throw std::invalid_argument("CensoredRegionSplit: walls of " + std::to_string(lower_.size()) +
                                " and " + std::to_string(upper_.size()) + " entries, expected " +
                                std::to_string(n) + " (or both empty)");
  }
  if ((lower_.array() > upper_.array()).any()) {
    throw std::invalid_argument("CensoredRegionSplit: a lower wall exceeds its upper wall");
  }
  for (int q = 0; q < model.num_modes(); ++q) regions_.push_back(model.mode(q).region);
  if (default_mode_ >= 0) cells_ = ComplementCells(model, default_mode_, lower_, upper_);
}

CensoredSplitWorkspace CensoredRegionSplit::MakeWorkspace() const {
  const int cells = static_cast<int>(cells_.size());
  return CensoredSplitWorkspace(static_cast<int>(lower_.size()), num_modes(), cells,
                                kMaxPieces * (num_modes() + cells), mass_.MakeWorkspace<double>());
}

void CensoredRegionSplit::Split(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                const Eigen::VectorXd& support_lower,
                                const Eigen::VectorXd& support_upper,
                                CensoredSplitWorkspace* ws) const {
  ws->support_lo_ = support_lower;
  ws->support_hi_ = support_upper;
  ws->masses.setZero();
  ws->num_parts = 0;
  ws->pieces = 0;
  const Eigen::Index n = mean.size();
  ws->uncorrelated_ = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    ws->sd_(i) = std::sqrt(std::fmax(cov(i, i), 0.0));
    ws->tail_count_(i) = 0;
    for (Eigen::Index j = 0; j < i && ws->uncorrelated_; ++j) {
      ws->uncorrelated_ = std::abs(cov(i, j)) <= 1e-12 * ws->sd_(i) * ws->sd_(j);
    }
  }
  ChooseStates(mean, cov, ws);
  auto allowed = [ws](Eigen::Index k, int s) {
    return (s == kBelow ? ws->below_(k) : s == kInside ? ws->inside_(k) : ws->above_(k)) != 0;
  };
  auto first = [&](Eigen::Index k) {
    int s = kBelow;
    while (!allowed(k, s)) ++s;
    return s;
  };
  for (Eigen::Index k = 0; k < n; ++k) ws->state_(k) = first(k);
  // The law's mass in the support: the pieces' masses are divided by it.
  const double support_mass =
      std::fmax(BoxMass(mean, cov, ws->support_lo_, ws->support_hi_, 0.0, ws), 1e-300);
  for (;;) {
    if (ws->pieces < kMaxPieces && PieceBox(nullptr, ws)) {
      const double mass =
          BoxMass(mean, cov, ws->box_lo_, ws->box_hi_, kPieceFloor * support_mass, ws);
      if (mass > kPieceFloor * support_mass) {
        ++ws->pieces;
        SplitPiece(mean, cov, mass / support_mass, support_mass, ws);
      }
    }
    // Next piece: advance the odometer over the allowed states.
    Eigen::Index k = 0;
    for (; k < n; ++k) {
      int s = ws->state_(k) + 1;
      while (s <= kAbove && !allowed(k, s)) ++s;
      if (s <= kAbove) {
        ws->state_(k) = s;
        break;
      }
      ws->state_(k) = first(k);
    }
    if (k == n) return;
  }
}

void CensoredRegionSplit::ChooseStates(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                       CensoredSplitWorkspace* ws) const {
  for (Eigen::Index k = 0; k < mean.size(); ++k) {
    const double m = mean(k), var = cov(k, k), lo = lower_(k), hi = upper_(k);
    const double slo = ws->support_lo_(k), shi = ws->support_hi_(k);
    if (IsPointCoordinate(m, var)) {
      ws->below_(k) = m < lo;
      ws->above_(k) = m > hi;
      ws->inside_(k) = !ws->below_(k) && !ws->above_(k);
      continue;
    }
    // The marginal masses of the three states within the support, relative to the support's.
    const double scale = std::fmax(CachedInterval(k, m, slo, shi, ws), 1e-300);
    ws->below_(k) = CachedInterval(k, m, slo, std::fmin(lo, shi), ws) > kPieceFloor * scale;
    ws->above_(k) = CachedInterval(k, m, std::fmax(hi, slo), shi, ws) > kPieceFloor * scale;
    ws->inside_(k) =
        CachedInterval(k, m, std::fmax(lo, slo), std::fmin(hi, shi), ws) > kPieceFloor * scale ||
        (!ws->below_(k) && !ws->above_(k));
  }
}

bool CensoredRegionSplit::PieceBox(const GuardSet* box_region, CensoredSplitWorkspace* ws) const {
  for (Eigen::Index k = 0; k < lower_.size(); ++k) {
    const double lo = lower_(k), hi = upper_(k);
    const double a = box_region ? box_region->lower()(k) : -kInf;
    const double b = box_region ? box_region->upper()(k) : kInf;
    switch (ws->state_(k)) {
      case kBelow:  // Y_k = lo: in the region when the wall is
        if (lo < a || lo > b) return false;
        ws->box_lo_(k) = -kInf;
        ws->box_hi_(k) = lo;
        break;
      case kAbove:
        if (hi < a || hi > b) return false;
        ws->box_lo_(k) = hi;
        ws->box_hi_(k) = kInf;
        break;
      default:
        ws->box_lo_(k) = std::fmax(lo, a);
        ws->box_hi_(k) = std::fmin(hi, b);
    }
    ws->box_lo_(k) = std::fmax(ws->box_lo_(k), ws->support_lo_(k));
    ws->box_hi_(k) = std::fmin(ws->box_hi_(k), ws->support_hi_(k));
    if (ws->box_lo_(k) > ws->box_hi_(k)) return false;
  }
  return true;
}

void CensoredRegionSplit::PieceGaussian(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                        CensoredSplitWorkspace* ws) const {
  ws->piece_mean_ = mean;
  ws->piece_cov_ = cov;
  // Condition on each pinned coordinate's interval of X (the others keep their box), then put the
  // coordinate on its wall.
  for (Eigen::Index k = 0; k < mean.size(); ++k) {
    ws->piece_lo_(k) = ws->box_lo_(k);
    ws->piece_hi_(k) = ws->box_hi_(k);
    if (ws->state_(k) == kInside) continue;
    if (ws->box_lo_(k) < ws->box_hi_(k)) {
      TruncateGaussianCoordinate(static_cast<int>(k), ws->box_lo_(k), ws->box_hi_(k),
                                 &ws->piece_mean_, &ws->piece_cov_);
    }
    const double wall = ws->state_(k) == kBelow ? lower_(k) : upper_(k);
    ws->piece_mean_(k) = wall;
    ws->piece_cov_.row(k).setZero();
    ws->piece_cov_.col(k).setZero();
    ws->piece_lo_(k) = wall;
    ws->piece_hi_(k) = wall;
  }
}

void CensoredRegionSplit::SplitPiece(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                     double mass, double support_mass,
                                     CensoredSplitWorkspace* ws) const {
  PieceGaussian(mean, cov, ws);
  const int Q = num_modes();
  double rest = mass;  // what the regions leave to the default mode
  for (int q = 0; q < Q; ++q) {
    if (q == default_mode_ || !regions_[q]) continue;
    if (regions_[q]->kind() != GuardKind::kBox) {
      rest -= AddNonBoxPart(q, mass, ws);
      continue;
    }
    if (!PieceBox(&*regions_[q], ws)) continue;
    const double m =
        BoxMass(mean, cov, ws->box_lo_, ws->box_hi_, kPieceFloor * support_mass, ws) / support_mass;
    rest -= m;
    RegionPartBox(ws);
    AddPart(q, -1, m, ws->box_lo_, ws->box_hi_, ws->piece_mean_, ws->piece_cov_, ws);
  }
  if (default_mode_ >= 0) AddDefaultParts(mean, cov, rest, support_mass, ws);
}

void CensoredRegionSplit::RegionPartBox(CensoredSplitWorkspace* ws) const {
  for (Eigen::Index k = 0; k < ws->box_lo_.size(); ++k) {
    if (ws->state_(k) != kInside) ws->box_lo_(k) = ws->box_hi_(k) = ws->piece_lo_(k);
  }
}

void CensoredRegionSplit::AddDefaultParts(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                          double rest, double support_mass,
                                          CensoredSplitWorkspace* ws) const {
  const int cells = static_cast<int>(cells_.size());
  double total = 0.0;
  for (int c = 0; c < cells; ++c) {
    ws->cell_masses_(c) = PieceBox(&cells_[c], ws) ? BoxMass(mean, cov, ws->box_lo_, ws->box_hi_,
                                                             kPieceFloor * support_mass, ws) /
                                                         support_mass
                                                   : 0.0;
    total += ws->cell_masses_(c);
  }
  if (!(total > 0.0)) return;
  for (int c = 0; c < cells; ++c) {
    if (!(ws->cell_masses_(c) > 0.0) || !PieceBox(&cells_[c], ws)) continue;
    RegionPartBox(ws);
    AddPart(default_mode_, c, rest * ws->cell_masses_(c) / total, ws->box_lo_, ws->box_hi_,
            ws->piece_mean_, ws->piece_cov_, ws);
  }
}

double CensoredRegionSplit::CachedInterval(Eigen::Index k, double mean, double a, double b,
                                           CensoredSplitWorkspace* ws) {
  if (!(a < b)) return 0.0;
  const double sd = ws->sd_(k);
  // The tails at a bound: the smaller one by erfc, the other as its complement, once per bound.
  auto tails = [&](double v, double* below, double* above) {
    if (v == -kInf || v == kInf) {
      *below = v == kInf ? 1.0 : 0.0;
      *above = 1.0 - *below;
      return;
    }
    const int count = ws->tail_count_(k);
    for (int i = 0; i < count; ++i) {
      if (ws->tail_values_(k, i) == v) {
        *below = ws->tail_below_(k, i);
        *above = ws->tail_above_(k, i);
        return;
      }
    }
    const double z = (v - mean) / (sd * std::numbers::sqrt2);
    if (z < 0.0) {
      *below = 0.5 * std::erfc(-z);
      *above = 1.0 - *below;
    } else {
      *above = 0.5 * std::erfc(z);
      *below = 1.0 - *above;
    }
    if (count < kTailCache) {
      ws->tail_values_(k, count) = v;
      ws->tail_below_(k, count) = *below;
      ws->tail_above_(k, count) = *above;
      ws->tail_count_(k) = count + 1;
    }
  };
  double a_below, a_above, b_below, b_above;
  tails(a, &a_below, &a_above);
  tails(b, &b_below, &b_above);
  // The difference in the tail the interval lies in, without cancellation.
  if (a >= mean) return std::fmax(a_above - b_above, 0.0);
  if (b <= mean) return std::fmax(b_below - a_below, 0.0);
  return std::fmax(1.0 - a_below - b_above, 0.0);
}

double CensoredRegionSplit::BoxMass(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                    const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                    double negligible, CensoredSplitWorkspace* ws) const {
  if (!ws->uncorrelated_) return mass_.ExactBoxMass(lo, hi, mean, cov, &ws->mass_ws_, negligible);
  double mass = 1.0;
  for (Eigen::Index k = 0; k < mean.size(); ++k) {
    if (lo(k) == -kInf && hi(k) == kInf) continue;
    if (!(ws->sd_(k) > 0.0)) {  // known exactly: in the box or not
      if (mean(k) < lo(k) || mean(k) > hi(k)) return 0.0;
      continue;
    }
    const double inside = CachedInterval(k, mean(k), lo(k), hi(k), ws);
    if (!(inside > 0.0) || inside < negligible) return 0.0;
    mass *= inside;
  }
  return mass;
}

void CensoredRegionSplit::AddPart(int mode, int cell, double mass, const Eigen::VectorXd& lo,
                                  const Eigen::VectorXd& hi, const Eigen::VectorXd& mean,
                                  const Eigen::MatrixXd& cov, CensoredSplitWorkspace* ws) const {
  if (!(mass > kPieceFloor) || ws->num_parts >= static_cast<int>(ws->parts.size())) return;
  CensoredPart& part = ws->parts[ws->num_parts++];
  part.mode = mode;
  part.cell = cell;
  part.mass = mass;
  part.mean = mean;
  part.covariance = cov;
  part.lower = lo;
  part.upper = hi;
  // A coordinate whose box is a wall's point rests on that wall, whether the clamp put it there
  // this step or it already was: its mean is the wall and its variance 0.
  part.pinned_low = part.pinned_high = part.fixed = 0;
  for (Eigen::Index k = 0; k < lo.size(); ++k) {
    if (!(lo(k) == hi(k))) continue;
    part.fixed |= uint64_t{1} << k;
    if (lo(k) == lower_(k)) part.pinned_low |= uint64_t{1} << k;
    if (lo(k) == upper_(k)) part.pinned_high |= uint64_t{1} << k;
    part.mean(k) = lo(k);
    part.covariance.row(k).setZero();
    part.covariance.col(k).setZero();
  }
  ws->masses(mode) += mass;
}

double CensoredRegionSplit::AddNonBoxPart(int q, double mass, CensoredSplitWorkspace* ws) const {
  const GuardSet& region = *regions_[q];
  // The piece's truncated moments, conditioned on the region's half-spaces.
  ws->moments_mean_ = ws->piece_mean_;
  ws->moments_cov_ = ws->piece_cov_;
  try {
    TruncateGaussianToBox(ws->piece_lo_, ws->piece_hi_, &ws->moments_mean_, &ws->moments_cov_);
  } catch (const std::runtime_error&) {
    ws->moments_mean_ = ws->moments_mean_.cwiseMax(ws->piece_lo_).cwiseMin(ws->piece_hi_);
  }
  const MassEstimator estimator = region.kind() == GuardKind::kPredicate ||
                                          mass_.options().estimator == MassEstimator::kMonteCarlo
                                      ? MassEstimator::kFixedSamples
                                      : mass_.options().estimator;
  const double share =
      mass_.Mass(estimator, region, ws->moments_mean_, ws->moments_cov_, &ws->mass_ws_);
  if (region.kind() == GuardKind::kPolytope) {
    const Eigen::MatrixXd& A = region.A();
    for (Eigen::Index r = 0; r < A.rows(); ++r) {
      ws->normal_ = A.row(r).transpose();
      TruncateGaussianToHalfSpace(ws->normal_, region.b()(r), &ws->moments_mean_, &ws->moments_cov_,
                                  &ws->scratch_);
    }
  }
  AddPart(q, -1, mass * share, ws->piece_lo_, ws->piece_hi_, ws->moments_mean_, ws->moments_cov_,
          ws);
  return mass * share;
}

}  // namespace hpomdp
