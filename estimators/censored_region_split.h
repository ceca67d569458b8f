#pragma once

/// @file
/// The law of the plant's clamp of a truncated Gaussian, split by mode region and by the walls it
/// rests on: what the prediction of one hypothesis looks like once the walls have stopped it
/// (docs/estimators.md, "The prediction at a wall").

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/estimators/gaussian_region_mass.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// One part of a clamped law: the part in one mode's region with one set of coordinates resting
/// on a wall, as a Gaussian (its parent) truncated to a box.
struct CensoredPart {
  int mode = 0;
  /// Bit k: coordinate k rests on its lower (upper) wall: its box is the wall's point, its mean
  /// the wall, its variance 0.
  uint64_t pinned_low = 0, pinned_high = 0;
  /// Bit k: coordinate k is known exactly (its box is a point: on a wall, or carried from one by a
  /// motion without noise).
  uint64_t fixed = 0;
  /// For the default mode, the cell of its region the part lies in (CensoredRegionSplit's
  /// cells()); -1 for the other modes.
  int cell = -1;
  /// The part's probability (the parts of a law sum to 1, but for the pieces below the floor).
  double mass = 0.0;
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd lower, upper;
};

class CensoredRegionSplit;

/// Outputs and buffers of CensoredRegionSplit::Split for one model, made by its MakeWorkspace (a
/// copyable value). The public members describe the last call.
class CensoredSplitWorkspace {
 public:
  /// Q: P(Y in region(q)), the sum of mode q's parts.
  Eigen::VectorXd masses;
  /// The parts of Y's law: the first num_parts entries.
  std::vector<CensoredPart> parts;
  int num_parts = 0;
  /// Pieces of Y's law evaluated by the last call (a cost diagnostic).
  int pieces = 0;

 private:
  friend class CensoredRegionSplit;
  CensoredSplitWorkspace(int n, int Q, int cells, int capacity,
                         RegionMassWorkspace<double> mass_ws);

  RegionMassWorkspace<double> mass_ws_;
  Eigen::VectorXd box_lo_, box_hi_;          // n: one piece's box of X
  Eigen::VectorXd support_lo_, support_hi_;  // n: the box X is truncated to
  Eigen::VectorXi below_, inside_, above_;   // n: which states each coordinate can take
  Eigen::VectorXi state_;                    // n: the odometer: 0 below, 1 inside, 2 above
  Eigen::VectorXd piece_mean_;               // n: a piece's parent
  Eigen::MatrixXd piece_cov_;                // n x n
  Eigen::VectorXd piece_lo_, piece_hi_;      // n: its box in Y
  Eigen::VectorXd moments_mean_;             // n: a piece's truncated moments (non-box regions)
  Eigen::MatrixXd moments_cov_;              // n x n
  Eigen::VectorXd scratch_, normal_;         // n
  Eigen::VectorXd cell_masses_;              // cells: one piece's box masses in each cell
  // Per coordinate of the law's Gaussian: its sd, and the tails P(X_k < v), P(X_k > v) of the
  // bounds v met in this split (a box mass of an uncorrelated Gaussian is a product of them).
  Eigen::VectorXd sd_;
  bool uncorrelated_ = false;
  Eigen::MatrixXd tail_values_, tail_below_, tail_above_;  // n x kTailCache
  Eigen::VectorXi tail_count_;                             // n
};

/// Y = clamp(X) with X ~ N(mean, cov) truncated to a support box: the plant's walls stop the
/// state coordinate-wise at the box [lower, upper] (HybridPlant), so the mass of X beyond a wall
/// piles onto it and keeps its statistics along the wall. Split gives, for every mode region and
/// every set of coordinates resting on a wall, the probability of that part of Y and the part
/// itself as a Gaussian truncated to a box; parts on different walls are kept apart, because a
/// Gaussian fitted to a pile on a wall and a spread beside it stands for neither.
///
/// Y's law is a sum of pieces: for every coordinate, X below its lower wall (Y pinned to it),
/// inside, or above its upper wall (pinned), within the support; a state whose marginal mass is
/// below 1e-14 is left out, and a coordinate known to double precision takes the one state its
/// mean is in. A piece is a box of X. Its Gaussian is X's conditioned on each pinned coordinate's
/// interval (one truncation each, the others following through the correlations) with the pinned
/// coordinates set to their wall; its box is the box of X in the inside coordinates and the wall
/// in the pinned ones. A box region restricts every piece's box exactly (a pinned coordinate is in
/// the region when its wall is), with the Gaussian box mass. A half-space or polytope region
/// conditions the piece's truncated moments on its half-spaces one after another
/// (TruncateGaussianToHalfSpace: exact for one half-space) and takes the result as the part's
/// Gaussian on the piece's box, with the piece's mass times that Gaussian's region mass; a
/// predicate region takes the fixed-sample mass and the piece's Gaussian as it is. The default
/// mode's region within the walls is tiled by boxes, its cells (each box region cuts the boxes it
/// overlaps into the slabs around it), and the default mode has one part per cell a piece reaches:
/// the piece restricted to the cell, with what the other (disjoint) regions leave of the piece's
/// mass shared among its cells in proportion to their box masses (the proportion is 1 without
/// regions that are not boxes). Pieces and parts with less than 1e-14 of the mass are dropped.
/// Without walls (both bounds empty) Y = X.
class CensoredRegionSplit {
 public:
  /// `lower`, `upper`: the walls (both empty: none; infinite sides allowed); `mass`: the region
  /// masses of non-box regions. Throws std::invalid_argument if sizes differ or a lower bound
  /// exceeds its upper bound.
  CensoredRegionSplit(const HybridModel& model, Eigen::VectorXd lower, Eigen::VectorXd upper,
                      RegionMassOptions mass = {});

  int num_modes() const { return static_cast<int>(regions_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  /// The boxes that tile the default mode's region within the walls (empty without a default
  /// mode).
  const std::vector<GuardSet>& cells() const { return cells_; }

  CensoredSplitWorkspace MakeWorkspace() const;

  /// The split of clamp(X), X ~ N(mean, cov) truncated to [support_lower, support_upper]
  /// (infinite sides allowed), into ws's public members; the masses are those of the truncated
  /// law. Does not allocate.
  void Split(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
             const Eigen::VectorXd& support_lower, const Eigen::VectorXd& support_upper,
             CensoredSplitWorkspace* ws) const;

 private:
  // Which states each coordinate of X can take (below / inside / above its walls) within the
  // support ws->support_lo_, ws->support_hi_.
  void ChooseStates(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                    CensoredSplitWorkspace* ws) const;
  // The box of X of the piece ws->state_ within the support and the box region (null: none);
  // false when it is empty.
  bool PieceBox(const GuardSet* box_region, CensoredSplitWorkspace* ws) const;
  // The piece's Gaussian and its box in Y (ws->piece_*), from X's Gaussian.
  void PieceGaussian(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                     CensoredSplitWorkspace* ws) const;
  // Every part of the piece ws->state_ of mass `mass` (a share of the support's mass
  // `support_mass`; ws->box_* holds its box of X).
  void SplitPiece(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, double mass,
                  double support_mass, CensoredSplitWorkspace* ws) const;
  // P(X in [lo, hi]) of the law's Gaussian (mean, cov): from the cached tails when it is
  // uncorrelated, else ExactBoxMass; 0 when some coordinate holds less than `negligible`.
  double BoxMass(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const Eigen::VectorXd& lo,
                 const Eigen::VectorXd& hi, double negligible, CensoredSplitWorkspace* ws) const;
  // P(a < X_k < b) from the cached tails of coordinate k.
  static double CachedInterval(Eigen::Index k, double mean, double a, double b,
                               CensoredSplitWorkspace* ws);
  // Appends a part of the Gaussian (mean, cov) on the box [lo, hi].
  void AddPart(int mode, int cell, double mass, const Eigen::VectorXd& lo,
               const Eigen::VectorXd& hi, const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
               CensoredSplitWorkspace* ws) const;
  // The part's box for a box region (or cell) whose box of X is in ws->box_*: the box in the
  // inside coordinates, the walls in the pinned ones.
  void RegionPartBox(CensoredSplitWorkspace* ws) const;
  // The default mode's parts of the piece: one per cell, sharing the mass `rest`.
  void AddDefaultParts(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, double rest,
                       double support_mass, CensoredSplitWorkspace* ws) const;
  // The part of the non-box region q, of a piece of mass `mass`; returns the part's mass.
  double AddNonBoxPart(int q, double mass, CensoredSplitWorkspace* ws) const;

  Eigen::VectorXd lower_, upper_;
  std::vector<std::optional<GuardSet>> regions_;
  std::vector<GuardSet> cells_;
  int default_mode_ = -1;
  GaussianRegionMass mass_;
};

}  // namespace hpomdp
