#pragma once

#include <Eigen/Dense>
#include <random>
#include <string>

#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// The hybrid belief estimator of the paper (section 4.1) as a block, kind "gpb1": at
/// t = offset + k T it replaces its belief B = {b_x, b_q} by HybridBeliefUpdate's update with
/// the control held on "u" and the measurement on "z" (prior eq. 5, transition matrix eq. 4, EKF
/// bank eq. 6, mode filter eq. 7): every mixture component goes through every mode and is
/// collapsed back to one Gaussian (L stays L; the first-order generalized pseudo-Bayesian
/// filter). With domain limits (BeliefEstimatorOptions::domain_lower) its mode masses are taken
/// inside them, and after each update a component whose mean lies outside is conditioned on the
/// state lying inside (TruncateGaussianToBox); a component whose mean is inside is left as it
/// is: truncating it again every step would count the same wall as new information each time.
class HybridBeliefEstimator final : public BeliefEstimator {
 public:
  /// `combine` chooses the weights of the per-mode posteriors (BeliefUpdateOptions::combine).
  /// Throws std::invalid_argument if the initial belief does not fit the model or an option is
  /// bad.
  HybridBeliefEstimator(
      HybridModel model, HybridBelief initial_belief, BeliefEstimatorOptions options = {},
      BeliefUpdateOptions::Combine combine = BeliefUpdateOptions::Combine::kPosteriorModeWeights);

  std::string kind() const override { return "gpb1"; }
  const HybridBeliefUpdate& belief_update() const { return update_; }

 private:
  void DoUpdate(const Context& context, const Eigen::VectorXd& u, const Eigen::VectorXd* z,
                State* state) const override;

  HybridBeliefUpdate update_;
  int workspace_index_ = 0;
};

}  // namespace hpomdp
