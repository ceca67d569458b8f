#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hpomdp/framework/abstract_value.h"
#include "hpomdp/framework/state.h"

namespace hpomdp {

class System;

/// What a cached value (an output port, a cache entry) depends on. A value is
/// recomputed only when one of its prerequisites changed since it was cached.
enum DependencyTicket : unsigned {
  kNothingTicket = 0,
  kTimeTicket = 1u << 0,
  kContinuousStateTicket = 1u << 1,
  kDiscreteStateTicket = 1u << 2,
  kAbstractStateTicket = 1u << 3,
  kParametersTicket = 1u << 4,
  /// Any input port. Input values may change whenever anything upstream
  /// changes, so this ticket follows every change anywhere in the diagram.
  kInputsTicket = 1u << 5,
  kAllStateTicket = kContinuousStateTicket | kDiscreteStateTicket | kAbstractStateTicket,
  kAllSourcesTicket = kTimeTicket | kAllStateTicket | kParametersTicket | kInputsTicket,
};

/// Everything that changes while a System runs: time, state, parameters,
/// fixed input values and the cache of computed values. A Diagram's context
/// is a tree whose leaves belong to leaf systems; time is shared by the tree.
/// Contexts are made by System::CreateDefaultContext() and are not copyable
/// (use Clone()).
///
/// Mutable accessors mark the touched values as changed, which invalidates
/// every cached value that depends on them: take a fresh mutable reference
/// for each change rather than keeping one across Eval calls.
class Context {
 public:
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// A deep copy of the whole tree this context roots (it must be a root).
  std::unique_ptr<Context> Clone() const;

  const System& get_system() const { return *system_; }
  bool is_root() const { return parent_ == nullptr; }
  const Context* get_parent() const { return parent_; }

  /// Simulation time in seconds (shared by the whole tree).
  double get_time() const { return shared_->time; }
  /// Sets the time of the whole tree.
  void SetTime(double time);

  // ---- subcontexts of a Diagram's context ----
  int num_subcontexts() const { return static_cast<int>(children_.size()); }
  const Context& get_subcontext(int i) const { return *children_.at(i); }
  Context& get_mutable_subcontext(int i) { return *children_.at(i); }

  // ---- state of a leaf system ----
  const State& get_state() const { return state_; }
  /// Marks all of this leaf's state as changed.
  State& get_mutable_state();
  const Eigen::VectorXd& get_continuous_state_vector() const {
    return state_.get_continuous_state();
  }
  Eigen::VectorXd& get_mutable_continuous_state_vector();
  int num_discrete_state_groups() const { return state_.get_discrete_state().num_groups(); }
  const Eigen::VectorXd& get_discrete_state(int group = 0) const {
    return state_.get_discrete_state(group);
  }
  Eigen::VectorXd& get_mutable_discrete_state(int group = 0);
  int num_abstract_states() const { return state_.get_abstract_state().size(); }
  template <typename T>
  const T& get_abstract_state(int index) const {
    return state_.get_abstract_state<T>(index);
  }
  template <typename T>
  T& get_mutable_abstract_state(int index) {
    MarkChanged(kAbstractStateTicket);
    return state_.get_mutable_abstract_state<T>(index);
  }

  // ---- parameters of a leaf system ----
  int num_numeric_parameters() const { return static_cast<int>(numeric_parameters_.size()); }
  const Eigen::VectorXd& get_numeric_parameter(int index) const {
    return numeric_parameters_.at(index);
  }
  Eigen::VectorXd& get_mutable_numeric_parameter(int index);
  template <typename T>
  const T& get_abstract_parameter(int index) const {
    return abstract_parameters_.get_value(index).get_value<T>();
  }
  template <typename T>
  T& get_mutable_abstract_parameter(int index) {
    MarkChanged(kParametersTicket);
    return abstract_parameters_.get_mutable_value(index).get_mutable_value<T>();
  }

  /// A counter that increases with every change anywhere in the tree.
  uint64_t change_count() const { return shared_->global_version; }

 private:
  friend class System;
  friend class LeafSystem;
  friend class Diagram;
  friend class InputPort;

  struct Shared {
    double time = 0.0;
    uint64_t time_version = 1;
    uint64_t global_version = 1;
  };
  struct CacheSlot {
    std::unique_ptr<AbstractValue> value;
    unsigned prerequisites = kAllSourcesTicket;
    std::array<uint64_t, 6> stamp{};
    bool valid = false;
  };

  explicit Context(const System* system);
  void MarkChanged(unsigned tickets);
  // Bit 0 is time, 1-4 this leaf's state and parameters, 5 any input.
  uint64_t version(int bit) const {
    if (bit == 0) return shared_->time_version;
    if (bit == 5) return shared_->global_version;
    return local_versions_[bit - 1];
  }
  bool IsCurrent(const CacheSlot& slot) const {
    if (!slot.valid) return false;
    for (unsigned bits = slot.prerequisites; bits != 0; bits &= bits - 1) {
      const int bit = __builtin_ctz(bits);
      if (slot.stamp[bit] != version(bit)) return false;
    }
    return true;
  }
  void Stamp(CacheSlot* slot) const {
    for (unsigned bits = slot->prerequisites; bits != 0; bits &= bits - 1) {
      const int bit = __builtin_ctz(bits);
      slot->stamp[bit] = version(bit);
    }
    slot->valid = true;
  }
  void AdoptChild(std::unique_ptr<Context> child);
  void SetSharedRecursive(Shared* shared);
  std::unique_ptr<Context> CloneRecursive() const;

  const System* system_;
  Context* parent_ = nullptr;
  int index_in_parent_ = -1;
  std::unique_ptr<Shared> owned_shared_;  // only the root owns it
  Shared* shared_ = nullptr;
  std::vector<std::unique_ptr<Context>> children_;

  State state_;
  std::vector<Eigen::VectorXd> numeric_parameters_;
  AbstractValues abstract_parameters_;
  std::vector<std::unique_ptr<AbstractValue>> fixed_inputs_;  // null: not fixed
  // versions of continuous, discrete, abstract state and parameters
  std::array<uint64_t, 4> local_versions_{1, 1, 1, 1};
  mutable std::vector<CacheSlot> cache_;
};

}  // namespace hpomdp
