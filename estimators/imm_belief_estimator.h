#pragma once

#include <string>

#include <Eigen/Core>

#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/estimators/hypothesis_mixture.h"
#include "hpomdp/estimators/imm_belief_update.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// The interacting-multiple-model hybrid belief estimator as a block, kind "imm"
/// (ImmBeliefUpdate): truncated-Gaussian hypotheses per mode and wall, the plant's walls
/// (BeliefEstimatorOptions::domain_lower) in the prediction, eq. (4)'s transitions mixing the
/// hypotheses before each update. Its hypotheses are abstract state 2 (a HypothesisMixture); its
/// belief (abstract state 0, the "belief" output) is their summary, a mode-conditioned
/// HybridBelief. A belief given to the constructor or SetBelief becomes hypotheses by
/// ImmBeliefUpdate::MakeMixture, which keeps its mixture mean, covariance and mode probabilities.
class ImmBeliefEstimator final : public BeliefEstimator {
 public:
  /// `update_options` holds this kind's own options (prune_weight, max_hypotheses); its
  /// transition and domain fields are taken from `options`. Throws std::invalid_argument if the
  /// initial belief does not fit the model or an option is bad (a Monte-Carlo region-mass
  /// estimator among them).
  ImmBeliefEstimator(HybridModel model, const HybridBelief& initial_belief,
                     const BeliefEstimatorOptions& options = {},
                     ImmBeliefUpdateOptions update_options = {});

  std::string kind() const override { return "imm"; }
  const ImmBeliefUpdate& belief_update() const { return update_; }
  /// The hypotheses behind the belief in `context`.
  const HypothesisMixture& GetHypotheses(const Context& context) const;

 private:
  ImmBeliefEstimator(ImmBeliefUpdate update, const HybridBelief& initial_belief,
                     const BeliefEstimatorOptions& options);

  void DoUpdate(const Context& context, const Eigen::VectorXd& u, const Eigen::VectorXd* z,
                State* state) const override;
  void DoSetBelief(Context* context, const HybridBelief& belief) const override;

  ImmBeliefUpdate update_;
  int mixture_index_ = 0;
  int workspace_index_ = 0;
};

}  // namespace hpomdp
