#include "hpomdp/estimators/hybrid_belief_estimator.h"

#include <random>

#include <stdexcept>
#include "hpomdp/estimators/gaussian_truncation.h"

namespace hpomdp {
namespace {

// The estimator's domain is also the update's: the mode masses are taken inside it.
BeliefUpdateOptions UpdateOptions(const HybridBeliefEstimatorOptions& options) {
  BeliefUpdateOptions update = options.update;
  update.domain_lower = options.domain_lower;
  update.domain_upper = options.domain_upper;
  return update;
}

}  // namespace

HybridBeliefEstimator::HybridBeliefEstimator(HybridModel model, HybridBelief initial_belief,
                                             HybridBeliefEstimatorOptions options)
    : update_(std::move(model), UpdateOptions(options)), options_(options) {
  if (!(options_.period > 0) || !(options_.offset >= 0)) {
    throw std::invalid_argument("HybridBeliefEstimator: period must be > 0 and offset >= 0");
  }
  CheckBelief(initial_belief);
  const int n = update_.model().num_states();
  if ((options_.domain_lower.size() != 0 || options_.domain_upper.size() != 0) &&
      (options_.domain_lower.size() != n || options_.domain_upper.size() != n)) {
    throw std::invalid_argument(
        "HybridBeliefEstimator: domain_lower and domain_upper must both "
        "have size " +
        std::to_string(n) + " (or both be empty)");
  }
  const HybridModel& m = update_.model();
  DeclareVectorInputPort("u", m.num_inputs());
  DeclareVectorInputPort("z", m.num_outputs());
  if (options_.has_measurement_valid_input) DeclareVectorInputPort("z_valid", 1);
  DeclareAbstractState(initial_belief);
  DeclareAbstractState(std::mt19937_64(options_.seed));
  workspace_index_ = DeclareCacheEntry(update_.MakeWorkspace(initial_belief.num_components()));
  DeclareAbstractOutputPort("belief", initial_belief, &HybridBeliefEstimator::CalcBelief,
                            kAbstractStateTicket);
  DeclarePeriodicUnrestrictedUpdateEvent(options_.period, options_.offset,
                                         &HybridBeliefEstimator::Update);
}

void HybridBeliefEstimator::CheckBelief(const HybridBelief& belief) const {
  const HybridModel& m = update_.model();
  belief.Validate();
  if (belief.num_states() != m.num_states() || belief.num_modes() != m.num_modes()) {
    throw std::invalid_argument(
        "HybridBeliefEstimator: the belief has " + std::to_string(belief.num_states()) +
        " states and " + std::to_string(belief.num_modes()) + " modes; the model has " +
        std::to_string(m.num_states()) + " and " + std::to_string(m.num_modes()));
  }
}

const InputPort& HybridBeliefEstimator::measurement_valid_input() const {
  if (!options_.has_measurement_valid_input) {
    throw std::logic_error("HybridBeliefEstimator '" + GetSystemPathname() +
                           "': no input z_valid (options has_measurement_valid_input is off)");
  }
  return get_input_port(2);
}

const HybridBelief& HybridBeliefEstimator::GetBelief(const Context& context) const {
  ValidateContext(context);
  return context.get_abstract_state<HybridBelief>(0);
}

void HybridBeliefEstimator::SetBelief(Context* context, const HybridBelief& belief) const {
  ValidateContext(*context);
  CheckBelief(belief);
  context->get_mutable_abstract_state<HybridBelief>(0) = belief;
}

void HybridBeliefEstimator::SetSeed(Context* context, uint64_t seed) const {
  ValidateContext(*context);
  context->get_mutable_abstract_state<std::mt19937_64>(1).seed(seed);
}

EventStatus HybridBeliefEstimator::Update(const Context& context, State* state) const {
  const HybridBelief& belief = context.get_abstract_state<HybridBelief>(0);
  auto& workspace = get_mutable_cache_value<BeliefUpdateWorkspace>(context, workspace_index_);
  auto* rng = &state->get_mutable_abstract_state<std::mt19937_64>(1);
  HybridBelief& next = state->get_mutable_abstract_state<HybridBelief>(0);
  const bool missing =
      options_.has_measurement_valid_input && measurement_valid_input().Eval(context)(0) == 0.0;
  if (missing) {
    update_.Predict(belief, control_input().Eval(context), &workspace, &next, rng);
  } else {
    update_.Update(belief, control_input().Eval(context), measurement_input().Eval(context),
                   &workspace, &next, rng);
  }
  if (options_.domain_lower.size() > 0) {
    // Only a component whose mean left the domain is truncated. Truncating every step re-cut the
    // moment-matched Gaussian's tail beyond a wall at every update and counted the same wall as
    // new information each time (docs/estimators.md).
    for (int l = 0; l < next.num_components(); ++l) {
      Eigen::VectorXd& mu = next.mutable_mean(l);
      if ((mu.array() < options_.domain_lower.array()).any() ||
          (mu.array() > options_.domain_upper.array()).any()) {
        TruncateGaussianToBox(options_.domain_lower, options_.domain_upper, &mu,
                              &next.mutable_covariance(l));
      }
    }
  }
  return EventStatus::Succeeded();
}

void HybridBeliefEstimator::CalcBelief(const Context& context, HybridBelief* belief) const {
  *belief = context.get_abstract_state<HybridBelief>(0);
}

}  // namespace hpomdp
