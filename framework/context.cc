#include "hpomdp/framework/context.h"

#include <stdexcept>

namespace hpomdp {

Context::Context(const System* system)
    : system_(system), owned_shared_(std::make_unique<Shared>()), shared_(owned_shared_.get()) {}

Context::~Context() = default;

void Context::SetTime(double time) {
  shared_->time = time;
  ++shared_->time_version;
  ++shared_->global_version;
}

void Context::MarkChanged(unsigned tickets) {
  for (int bit = 1; bit <= 4; ++bit) {
    if (tickets & (1u << bit)) ++local_versions_[bit - 1];
  }
  if (tickets & kTimeTicket) ++shared_->time_version;
  ++shared_->global_version;
}

State& Context::get_mutable_state() {
  MarkChanged(kAllStateTicket);
  return state_;
}

Eigen::VectorXd& Context::get_mutable_continuous_state_vector() {
  MarkChanged(kContinuousStateTicket);
  return state_.get_mutable_continuous_state();
}

Eigen::VectorXd& Context::get_mutable_discrete_state(int group) {
  MarkChanged(kDiscreteStateTicket);
  return state_.get_mutable_discrete_state(group);
}

Eigen::VectorXd& Context::get_mutable_numeric_parameter(int index) {
  MarkChanged(kParametersTicket);
  return numeric_parameters_.at(index);
}

void Context::AdoptChild(std::unique_ptr<Context> child) {
  child->parent_ = this;
  child->index_in_parent_ = static_cast<int>(children_.size());
  child->owned_shared_.reset();
  child->SetSharedRecursive(shared_);
  children_.push_back(std::move(child));
}

void Context::SetSharedRecursive(Shared* shared) {
  shared_ = shared;
  for (auto& child : children_) {
    child->owned_shared_.reset();
    child->SetSharedRecursive(shared);
  }
}

std::unique_ptr<Context> Context::CloneRecursive() const {
  std::unique_ptr<Context> copy(new Context(system_));
  copy->state_.get_mutable_continuous_state() = state_.get_continuous_state();
  copy->state_.get_mutable_discrete_state() = state_.get_discrete_state();
  copy->state_.get_mutable_abstract_state() = state_.get_abstract_state();
  copy->numeric_parameters_ = numeric_parameters_;
  copy->abstract_parameters_ = abstract_parameters_;
  copy->fixed_inputs_.resize(fixed_inputs_.size());
  for (size_t i = 0; i < fixed_inputs_.size(); ++i) {
    if (fixed_inputs_[i]) copy->fixed_inputs_[i] = fixed_inputs_[i]->Clone();
  }
  copy->cache_.resize(cache_.size());
  for (size_t i = 0; i < cache_.size(); ++i) {
    copy->cache_[i].value = cache_[i].value->Clone();
    copy->cache_[i].prerequisites = cache_[i].prerequisites;
  }
  for (const auto& child : children_) copy->AdoptChild(child->CloneRecursive());
  return copy;
}

std::unique_ptr<Context> Context::Clone() const {
  if (!is_root()) {
    throw std::logic_error("Context::Clone: only a root context can be cloned");
  }
  std::unique_ptr<Context> copy = CloneRecursive();
  copy->shared_->time = shared_->time;
  return copy;
}

}  // namespace hpomdp
