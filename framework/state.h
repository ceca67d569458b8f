#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "hpomdp/framework/abstract_value.h"

namespace hpomdp {

/// The discrete state of one leaf system: a list of vector groups.
class DiscreteValues {
 public:
  DiscreteValues() = default;
  explicit DiscreteValues(std::vector<Eigen::VectorXd> groups) : groups_(std::move(groups)) {}

  int num_groups() const { return static_cast<int>(groups_.size()); }
  const Eigen::VectorXd& get_value(int group = 0) const { return groups_.at(group); }
  Eigen::VectorXd& get_mutable_value(int group = 0) { return groups_.at(group); }
  /// Copies values without reallocating (sizes must agree).
  void SetFrom(const DiscreteValues& other);

 private:
  std::vector<Eigen::VectorXd> groups_;
};

/// The abstract state of one leaf system: a list of type-erased values.
class AbstractValues {
 public:
  AbstractValues() = default;
  AbstractValues(const AbstractValues& other);
  AbstractValues& operator=(const AbstractValues& other);
  AbstractValues(AbstractValues&&) = default;
  AbstractValues& operator=(AbstractValues&&) = default;

  void Add(std::unique_ptr<AbstractValue> value) { values_.push_back(std::move(value)); }
  int size() const { return static_cast<int>(values_.size()); }
  const AbstractValue& get_value(int i) const { return *values_.at(i); }
  AbstractValue& get_mutable_value(int i) { return *values_.at(i); }
  /// Copies values in place (types must agree).
  void SetFrom(const AbstractValues& other);

 private:
  std::vector<std::unique_ptr<AbstractValue>> values_;
};

/// All state of one leaf system: continuous, discrete and abstract.
class State {
 public:
  const Eigen::VectorXd& get_continuous_state() const { return continuous_; }
  Eigen::VectorXd& get_mutable_continuous_state() { return continuous_; }
  const DiscreteValues& get_discrete_state() const { return discrete_; }
  DiscreteValues& get_mutable_discrete_state() { return discrete_; }
  const Eigen::VectorXd& get_discrete_state(int group) const { return discrete_.get_value(group); }
  Eigen::VectorXd& get_mutable_discrete_state(int group) {
    return discrete_.get_mutable_value(group);
  }
  const AbstractValues& get_abstract_state() const { return abstract_; }
  AbstractValues& get_mutable_abstract_state() { return abstract_; }
  template <typename T>
  const T& get_abstract_state(int i) const {
    return abstract_.get_value(i).get_value<T>();
  }
  template <typename T>
  T& get_mutable_abstract_state(int i) {
    return abstract_.get_mutable_value(i).get_mutable_value<T>();
  }
  /// Copies all values in place, without reallocating when sizes agree.
  void SetFrom(const State& other);

 private:
  Eigen::VectorXd continuous_;
  DiscreteValues discrete_;
  AbstractValues abstract_;
};

}  // namespace hpomdp
