#include "hpomdp/systems/noisy_sensor.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "hpomdp/systems/random_source.h"

namespace hpomdp {

NoisySensor::NoisySensor(HybridModel model, NoisySensorOptions options)
    : model_(std::move(model)), options_(options) {
  for (int q = 0; q < model_.num_modes(); ++q) {
    noise_factors_.emplace_back(model_.mode(q).W);  // W is PD (checked by the model)
  }
  DeclareVectorInputPort("state", model_.num_states());
  DeclareVectorInputPort("mode", 1);
  DeclareDiscreteState(Eigen::VectorXd::Zero(model_.num_outputs()));
  DeclareAbstractState(std::mt19937_64(options_.seed));
  noise_index_ = DeclareCacheEntry(Eigen::VectorXd(Eigen::VectorXd::Zero(model_.num_outputs())));
  correlated_noise_index_ =
      DeclareCacheEntry(Eigen::VectorXd(Eigen::VectorXd::Zero(model_.num_outputs())));
  DeclareVectorOutputPort("z", model_.num_outputs(), &NoisySensor::CalcMeasurement,
                          kDiscreteStateTicket);
  DeclarePeriodicUnrestrictedUpdateEvent(options_.period, options_.offset, &NoisySensor::Sample);
}

void NoisySensor::SetSeed(Context* context, uint64_t seed) const {
  ValidateContext(*context);
  context->get_mutable_abstract_state<std::mt19937_64>(0).seed(seed);
}

EventStatus NoisySensor::Sample(const Context& context, State* state) const {
  const Eigen::VectorXd& x = state_input().Eval(context);
  const double mode = mode_input().Eval(context)(0);
  const int q = static_cast<int>(std::lround(mode));
  if (q < 0 || q >= model_.num_modes() || mode != q) {
    return EventStatus::Failed("mode input " + std::to_string(mode) + " is not a mode index");
  }
  Eigen::VectorXd& z = state->get_mutable_discrete_state(0);
  model_.CalcObservation(q, x, &z);
  auto& noise = get_mutable_cache_value<Eigen::VectorXd>(context, noise_index_);
  DrawStandardNormals(&state->get_mutable_abstract_state<std::mt19937_64>(0), noise);
  // L * noise into scratch, then added: the sum rounds as the plain `z += L * noise` did,
  // without its temporary.
  auto& correlated = get_mutable_cache_value<Eigen::VectorXd>(context, correlated_noise_index_);
  correlated.noalias() = noise_factors_[q].matrixL() * noise;
  z += correlated;
  return EventStatus::Succeeded();
}

void NoisySensor::CalcMeasurement(const Context& context, Eigen::VectorXd* z) const {
  *z = context.get_discrete_state(0);
}

}  // namespace hpomdp
