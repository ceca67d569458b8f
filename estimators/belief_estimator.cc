#include "hpomdp/estimators/belief_estimator.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace hpomdp {

BeliefEstimator::BeliefEstimator(const HybridModel& model, const HybridBelief& initial_belief,
                                 BeliefEstimatorOptions options)
    : options_(std::move(options)), num_states_(model.num_states()), num_modes_(model.num_modes()) {
  if (!(options_.period > 0) || !(options_.offset >= 0)) {
    throw std::invalid_argument("BeliefEstimator: period must be > 0 and offset >= 0");
  }
  const int n = num_states_;
  const Eigen::Index lo = options_.domain_lower.size(), hi = options_.domain_upper.size();
  if ((lo != 0 || hi != 0) && (lo != n || hi != n)) {
    throw std::invalid_argument("BeliefEstimator: options domain_lower and domain_upper have " +
                                std::to_string(lo) + " and " + std::to_string(hi) +
                                " entries; both must have " + std::to_string(n) +
                                " (the number of states) or both be empty");
  }
  if (lo != 0 && (options_.domain_lower.array() > options_.domain_upper.array()).any()) {
    throw std::invalid_argument("BeliefEstimator: options domain_lower exceeds domain_upper");
  }
  CheckBelief(initial_belief);
  DeclareVectorInputPort("u", model.num_inputs());
  DeclareVectorInputPort("z", model.num_outputs());
  if (options_.has_measurement_valid_input) DeclareVectorInputPort("z_valid", 1);
  DeclareAbstractState(initial_belief);
  DeclareAbstractState(std::mt19937_64(options_.seed));
  DeclareAbstractOutputPort("belief", initial_belief, &BeliefEstimator::CalcBelief,
                            kAbstractStateTicket);
  DeclarePeriodicUnrestrictedUpdateEvent(options_.period, options_.offset,
                                         &BeliefEstimator::Update);
}

void BeliefEstimator::CheckBelief(const HybridBelief& belief) const {
  belief.Validate();
  if (belief.num_states() != num_states_ || belief.num_modes() != num_modes_) {
    throw std::invalid_argument("BeliefEstimator '" + get_name() + "': the belief has " +
                                std::to_string(belief.num_states()) + " states and " +
                                std::to_string(belief.num_modes()) + " modes; the model has " +
                                std::to_string(num_states_) + " and " + std::to_string(num_modes_));
  }
}

const InputPort& BeliefEstimator::measurement_valid_input() const {
  if (!options_.has_measurement_valid_input) {
    throw std::logic_error("BeliefEstimator '" + GetSystemPathname() +
                           "': no input z_valid (options has_measurement_valid_input is off)");
  }
  return get_input_port(2);
}

const HybridBelief& BeliefEstimator::GetBelief(const Context& context) const {
  ValidateContext(context);
  return context.get_abstract_state<HybridBelief>(0);
}

void BeliefEstimator::SetBelief(Context* context, const HybridBelief& belief) const {
  ValidateContext(*context);
  CheckBelief(belief);
  DoSetBelief(context, belief);
}

void BeliefEstimator::DoSetBelief(Context* context, const HybridBelief& belief) const {
  context->get_mutable_abstract_state<HybridBelief>(0) = belief;
}

const HybridBelief& BeliefEstimator::BeliefOf(const Context& context) {
  return context.get_abstract_state<HybridBelief>(0);
}

HybridBelief& BeliefEstimator::MutableBeliefOf(State* state) {
  return state->get_mutable_abstract_state<HybridBelief>(0);
}

std::mt19937_64& BeliefEstimator::MutableGeneratorOf(State* state) {
  return state->get_mutable_abstract_state<std::mt19937_64>(1);
}

void BeliefEstimator::SetSeed(Context* context, uint64_t seed) const {
  ValidateContext(*context);
  context->get_mutable_abstract_state<std::mt19937_64>(1).seed(seed);
}

EventStatus BeliefEstimator::Update(const Context& context, State* state) const {
  const bool missing =
      options_.has_measurement_valid_input && measurement_valid_input().Eval(context)(0) == 0.0;
  const Eigen::VectorXd* z = missing ? nullptr : &measurement_input().Eval(context);
  DoUpdate(context, control_input().Eval(context), z, state);
  return EventStatus::Succeeded();
}

void BeliefEstimator::CalcBelief(const Context& context, HybridBelief* belief) const {
  *belief = context.get_abstract_state<HybridBelief>(0);
}

}  // namespace hpomdp
