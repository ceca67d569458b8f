#pragma once

/// @file
/// HypothesisMixture: the belief of the imm estimator, hypotheses that are truncated Gaussians
/// (docs/estimators.md, "The imm estimator").

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/estimators/hybrid_belief.h"

namespace hpomdp {

/// One hypothesis: the state is in mode `mode`, resting on the walls of `pinned_low` and
/// `pinned_high` (bit k: coordinate k on its lower / upper wall), with the coordinates of `fixed`
/// known exactly (their interval a point: on a wall, or carried from one without noise),
/// distributed as the Gaussian N(mean, covariance) (its parent) truncated to the box
/// [lower, upper] (infinite sides allowed). Weight 0: an empty slot.
struct Hypothesis {
  int mode = 0;
  uint64_t pinned_low = 0, pinned_high = 0, fixed = 0;
  double weight = 0.0;
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd lower, upper;
};

/// Hypotheses in num_groups() groups of slots_per_group() slots: group l holds the hypotheses
/// that descend from component l of the start belief. Copyable value; assigning a mixture of the
/// same sizes does not allocate.
class HypothesisMixture {
 public:
  HypothesisMixture() = default;
  /// All slots empty but the first of each group, mode 0 with weight 1 / num_groups, a standard
  /// normal parent and an unbounded box. Throws std::invalid_argument for sizes < 1.
  HypothesisMixture(int num_groups, int slots_per_group, int num_states);

  int num_groups() const { return num_groups_; }
  int slots_per_group() const { return slots_per_group_; }
  int size() const { return static_cast<int>(hypotheses_.size()); }
  int num_states() const {
    return hypotheses_.empty() ? 0 : static_cast<int>(hypotheses_[0].mean.size());
  }

  const Hypothesis& hypothesis(int c) const { return hypotheses_[c]; }
  Hypothesis& mutable_hypothesis(int c) { return hypotheses_[c]; }

  /// The summary as a mode-conditioned HybridBelief of the same number of components: component c
  /// has hypothesis c's weight and mode and the mean and covariance of its truncated Gaussian
  /// (TruncateGaussianToBox; a Gaussian too ill-conditioned for it keeps its covariance with the
  /// mean moved into the box). *summary is resized only when its shape differs.
  void CalcSummary(int num_modes, HybridBelief* summary) const;

  /// Checks sizes, finite entries, weights >= 0 summing to 1, modes in [0, num_modes), symmetric
  /// PSD covariances and lower <= upper. Throws std::invalid_argument naming the hypothesis.
  void Validate(int num_modes) const;

 private:
  int num_groups_ = 0;
  int slots_per_group_ = 0;
  std::vector<Hypothesis> hypotheses_;
};

}  // namespace hpomdp
