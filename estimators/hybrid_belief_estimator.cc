#include "hpomdp/estimators/hybrid_belief_estimator.h"

#include <utility>

#include "hpomdp/estimators/gaussian_truncation.h"

namespace hpomdp {
namespace {

// The update's options from the block's: the same transition and limits (the mode masses are
// taken inside them).
BeliefUpdateOptions UpdateOptions(const BeliefEstimatorOptions& options,
                                  BeliefUpdateOptions::Combine combine) {
  BeliefUpdateOptions update;
  update.transition = options.transition;
  update.combine = combine;
  update.domain_lower = options.domain_lower;
  update.domain_upper = options.domain_upper;
  return update;
}

}  // namespace

HybridBeliefEstimator::HybridBeliefEstimator(HybridModel model, HybridBelief initial_belief,
                                             BeliefEstimatorOptions options,
                                             BeliefUpdateOptions::Combine combine)
    : BeliefEstimator(model, initial_belief, options),
      update_(std::move(model), UpdateOptions(options, combine)) {
  workspace_index_ = DeclareCacheEntry(update_.MakeWorkspace(initial_belief.num_components()));
}

void HybridBeliefEstimator::DoUpdate(const Context& context, const Eigen::VectorXd& u,
                                     const Eigen::VectorXd* z, State* state) const {
  const HybridBelief& belief = BeliefOf(context);
  HybridBelief* next = &MutableBeliefOf(state);
  std::mt19937_64* rng = &MutableGeneratorOf(state);
  auto& workspace = get_mutable_cache_value<BeliefUpdateWorkspace>(context, workspace_index_);
  if (z == nullptr) {
    update_.Predict(belief, u, &workspace, next, rng);
  } else {
    update_.Update(belief, u, *z, &workspace, next, rng);
  }
  const BeliefEstimatorOptions& o = options();
  if (o.domain_lower.size() == 0) return;
  // Only a component whose mean left the domain is truncated. Truncating every step re-cut the
  // moment-matched Gaussian's tail beyond a wall at every update and counted the same wall as new
  // information each time (docs/estimators.md).
  for (int l = 0; l < next->num_components(); ++l) {
    Eigen::VectorXd& mu = next->mutable_mean(l);
    if ((mu.array() < o.domain_lower.array()).any() ||
        (mu.array() > o.domain_upper.array()).any()) {
      TruncateGaussianToBox(o.domain_lower, o.domain_upper, &mu, &next->mutable_covariance(l));
    }
  }
}

}  // namespace hpomdp
