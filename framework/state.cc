#include "hpomdp/framework/state.h"

#include <stdexcept>

namespace hpomdp {

void DiscreteValues::SetFrom(const DiscreteValues& other) {
  if (other.groups_.size() != groups_.size()) {
    throw std::logic_error("DiscreteValues::SetFrom: group count differs");
  }
  for (size_t i = 0; i < groups_.size(); ++i) groups_[i] = other.groups_[i];
}

AbstractValues::AbstractValues(const AbstractValues& other) {
  values_.reserve(other.values_.size());
  for (const auto& v : other.values_) values_.push_back(v->Clone());
}

AbstractValues& AbstractValues::operator=(const AbstractValues& other) {
  if (this != &other) {
    values_.clear();
    for (const auto& v : other.values_) values_.push_back(v->Clone());
  }
  return *this;
}

void AbstractValues::SetFrom(const AbstractValues& other) {
  if (other.values_.size() != values_.size()) {
    throw std::logic_error("AbstractValues::SetFrom: value count differs");
  }
  for (size_t i = 0; i < values_.size(); ++i) values_[i]->SetFrom(*other.values_[i]);
}

void State::SetFrom(const State& other) {
  continuous_ = other.continuous_;
  discrete_.SetFrom(other.discrete_);
  abstract_.SetFrom(other.abstract_);
}

}  // namespace hpomdp
