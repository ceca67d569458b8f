#include "hpomdp/systems/hybrid_plant.h"

#include <random>
#include <sstream>
#include <stdexcept>

#include "hpomdp/framework/math/cholesky.h"
#include "hpomdp/systems/random_source.h"

namespace hpomdp {

HybridPlant::HybridPlant(HybridModel model, Eigen::VectorXd initial_state,
                         HybridPlantOptions options)
    : model_(std::move(model)), options_(std::move(options)) {
  const int n = model_.num_states();
  if (initial_state.size() != n) {
    throw std::invalid_argument("HybridPlant: initial_state has size " +
                                std::to_string(initial_state.size()) + ", the model has " +
                                std::to_string(n) + " states");
  }
  const bool has_lower = options_.domain_lower.size() > 0;
  const bool has_upper = options_.domain_upper.size() > 0;
  if ((has_lower && options_.domain_lower.size() != n) ||
      (has_upper && options_.domain_upper.size() != n)) {
    throw std::invalid_argument("HybridPlant: domain bounds must have size " + std::to_string(n));
  }
  if (has_lower != has_upper) {
    throw std::invalid_argument("HybridPlant: give both domain_lower and domain_upper, or neither");
  }
  if (has_lower && (options_.domain_lower.array() > options_.domain_upper.array()).any()) {
    throw std::invalid_argument("HybridPlant: domain_lower exceeds domain_upper");
  }
  CheckInDomain(initial_state, "initial_state");
  for (int q = 0; q < model_.num_modes(); ++q) {
    noise_factors_.push_back(CovarianceFactor(model_.mode(q).V));
  }
  DeclareVectorInputPort("u", model_.num_inputs());
  DeclareDiscreteState(initial_state);
  DeclareAbstractState(std::mt19937_64(options_.seed));
  noise_index_ = DeclareCacheEntry(Eigen::VectorXd(Eigen::VectorXd::Zero(n)));
  correlated_noise_index_ = DeclareCacheEntry(Eigen::VectorXd(Eigen::VectorXd::Zero(n)));
  DeclareVectorOutputPort("state", n, &HybridPlant::CalcState, kDiscreteStateTicket);
  DeclareVectorOutputPort("mode", 1, &HybridPlant::CalcMode, kDiscreteStateTicket);
  DeclarePeriodicUnrestrictedUpdateEvent(options_.period, options_.offset, &HybridPlant::Step);
}

void HybridPlant::CheckInDomain(const Eigen::VectorXd& x, const char* what) const {
  if (options_.domain_lower.size() == 0) return;
  for (int i = 0; i < x.size(); ++i) {
    if (x(i) < options_.domain_lower(i) || x(i) > options_.domain_upper(i)) {
      std::ostringstream message;
      message << "HybridPlant: " << what << " coordinate " << i << " = " << x(i)
              << " is outside the domain [" << options_.domain_lower(i) << ", "
              << options_.domain_upper(i) << "]";
      throw std::invalid_argument(message.str());
    }
  }
}

void HybridPlant::SetState(Context* context, const Eigen::VectorXd& x) const {
  ValidateContext(*context);
  if (x.size() != model_.num_states()) {
    throw std::invalid_argument("HybridPlant::SetState: state has size " +
                                std::to_string(x.size()) + ", expected " +
                                std::to_string(model_.num_states()));
  }
  CheckInDomain(x, "state");
  context->get_mutable_discrete_state(0) = x;
}

void HybridPlant::SetSeed(Context* context, uint64_t seed) const {
  ValidateContext(*context);
  context->get_mutable_abstract_state<std::mt19937_64>(0).seed(seed);
}

EventStatus HybridPlant::Step(const Context& context, State* state) const {
  const Eigen::VectorXd& x = context.get_discrete_state(0);
  const Eigen::VectorXd& u = control_input().Eval(context);
  const int q = model_.ActiveMode(x);
  Eigen::VectorXd& next = state->get_mutable_discrete_state(0);
  model_.CalcDynamics(q, x, u, &next);
  auto& generator = state->get_mutable_abstract_state<std::mt19937_64>(0);
  auto& noise = get_mutable_cache_value<Eigen::VectorXd>(context, noise_index_);
  DrawStandardNormals(&generator, noise);
  // F * noise into scratch, then added: the sum rounds as the plain `next += F * noise` did,
  // without its temporary.
  auto& correlated = get_mutable_cache_value<Eigen::VectorXd>(context, correlated_noise_index_);
  correlated.noalias() = noise_factors_[q] * noise;
  next += correlated;
  if (options_.domain_lower.size() > 0) {
    next = next.cwiseMax(options_.domain_lower).cwiseMin(options_.domain_upper);
  }
  return EventStatus::Succeeded();
}

void HybridPlant::CalcState(const Context& context, Eigen::VectorXd* x) const {
  *x = context.get_discrete_state(0);
}

void HybridPlant::CalcMode(const Context& context, Eigen::VectorXd* mode) const {
  (*mode)(0) = model_.ActiveMode(context.get_discrete_state(0));
}

}  // namespace hpomdp
