#include "hpomdp/estimators/imm_belief_estimator.h"

#include <utility>

namespace hpomdp {
namespace {

ImmBeliefUpdateOptions UpdateOptions(const BeliefEstimatorOptions& options,
                                     ImmBeliefUpdateOptions update) {
  update.transition = options.transition;
  update.domain_lower = options.domain_lower;
  update.domain_upper = options.domain_upper;
  return update;
}

HybridBelief Summary(const ImmBeliefUpdate& update, const HypothesisMixture& mixture) {
  HybridBelief summary;
  mixture.CalcSummary(update.model().num_modes(), &summary);
  return summary;
}

}  // namespace

ImmBeliefEstimator::ImmBeliefEstimator(HybridModel model, const HybridBelief& initial_belief,
                                       const BeliefEstimatorOptions& options,
                                       ImmBeliefUpdateOptions update_options)
    : ImmBeliefEstimator(
          ImmBeliefUpdate(std::move(model), UpdateOptions(options, std::move(update_options))),
          initial_belief, options) {}

ImmBeliefEstimator::ImmBeliefEstimator(ImmBeliefUpdate update, const HybridBelief& initial_belief,
                                       const BeliefEstimatorOptions& options)
    : BeliefEstimator(update.model(), Summary(update, update.MakeMixture(initial_belief)), options),
      update_(std::move(update)) {
  const HypothesisMixture mixture = update_.MakeMixture(initial_belief);
  mixture_index_ = DeclareAbstractState(mixture);
  workspace_index_ = DeclareCacheEntry(update_.MakeWorkspace(mixture.num_groups()));
}

const HypothesisMixture& ImmBeliefEstimator::GetHypotheses(const Context& context) const {
  ValidateContext(context);
  return context.get_abstract_state<HypothesisMixture>(mixture_index_);
}

void ImmBeliefEstimator::DoSetBelief(Context* context, const HybridBelief& belief) const {
  HypothesisMixture& mixture =
      context->get_mutable_abstract_state<HypothesisMixture>(mixture_index_);
  mixture = update_.MakeMixture(belief);
  mixture.CalcSummary(update_.model().num_modes(),
                      &context->get_mutable_abstract_state<HybridBelief>(0));
}

void ImmBeliefEstimator::DoUpdate(const Context& context, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd* z, State* state) const {
  auto& workspace = get_mutable_cache_value<ImmWorkspace>(context, workspace_index_);
  const HypothesisMixture& mixture = context.get_abstract_state<HypothesisMixture>(mixture_index_);
  HypothesisMixture& next = state->get_mutable_abstract_state<HypothesisMixture>(mixture_index_);
  if (z == nullptr) {
    update_.Predict(mixture, u, &workspace, &next);
  } else {
    update_.Update(mixture, u, *z, &workspace, &next);
  }
  next.CalcSummary(update_.model().num_modes(), &MutableBeliefOf(state));
}

}  // namespace hpomdp
