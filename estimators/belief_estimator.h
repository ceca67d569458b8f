#pragma once

/// @file
/// BeliefEstimator: the interface every hybrid belief estimator block has, so that a closed loop
/// takes any of them (docs/estimators.md, "Estimator kinds").

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/estimators/mode_transition.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// The options every estimator kind has.
struct BeliefEstimatorOptions {
  /// Update period T (the sensor's rate) and offset of the first update.
  double period = 1.0;
  double offset = 0.0;
  /// The mode transition of eq. (4): epsilon and the region-mass estimator (exact box masses by
  /// default).
  TransitionOptions transition;
  /// Hard limits of the state (walls the plant cannot pass), or both empty; infinite sides
  /// allowed. Each kind says how it uses them.
  Eigen::VectorXd domain_lower, domain_upper;
  /// Seed of the block's generator (the Monte-Carlo region masses draw from it; unused
  /// otherwise). SetSeed restarts it per run.
  uint64_t seed = 0;
  /// Declare a third input "z_valid" (size 1): while it is 0 the measurement is missing (a
  /// sensor dropout, e.g. SensorDropout's "valid" output) and the update only predicts. Any other
  /// value is a measurement. Off by default: then every update reads "z".
  bool has_measurement_valid_input = false;
};

/// A hybrid belief estimator as a block. At t = offset + k T it replaces its belief
/// B = {b_x, b_q} by the update with the control held on input "u" (size m) and the measurement
/// on input "z" (size k); the belief is abstract state 0 and travels whole on the abstract output
/// "belief". Abstract state 1 is the block's seeded generator. Derived kinds implement the update
/// (DoUpdate) and may keep more state of their own (abstract states from 2 on, declared in their
/// constructor: e.g. the hypotheses behind the belief), which SetBelief sets through DoSetBelief;
/// every kind's belief is a valid HybridBelief of the model's sizes.
class BeliefEstimator : public LeafSystem {
 public:
  const InputPort& control_input() const { return get_input_port(0); }
  const InputPort& measurement_input() const { return get_input_port(1); }
  /// "z_valid"; only with BeliefEstimatorOptions::has_measurement_valid_input (throws
  /// std::logic_error naming the block otherwise).
  const InputPort& measurement_valid_input() const;
  const OutputPort& belief_output() const { return get_output_port(0); }

  const BeliefEstimatorOptions& options() const { return options_; }
  /// The kind's registered name (estimator_kinds.h), e.g. "imm".
  virtual std::string kind() const = 0;

  const HybridBelief& GetBelief(const Context& context) const;
  /// Replaces the belief in `context` by `belief` in this kind's form (DoMakeBelief). Throws
  /// std::invalid_argument if the belief is invalid or does not fit the model.
  void SetBelief(Context* context, const HybridBelief& belief) const;
  /// Restarts the generator of `context` from `seed`.
  void SetSeed(Context* context, uint64_t seed) const;

 protected:
  /// Declares the ports, the belief (abstract state 0, initially `initial_belief` in the derived
  /// kind's form: the derived constructor converts it), the generator and the periodic update.
  /// Throws std::invalid_argument for a non-positive period, a negative offset, domain limits of
  /// the wrong size or crossed, or a belief that does not fit the model.
  BeliefEstimator(const HybridModel& model, const HybridBelief& initial_belief,
                  BeliefEstimatorOptions options);

  /// One update from `context` (its belief, BeliefOf(context), and any state of the kind) with the
  /// control `u` and the measurement `z` (null when it is missing: predict only) into `state`:
  /// MutableBeliefOf(state) and the kind's own state. The state starts as a copy of the context's.
  virtual void DoUpdate(const Context& context, const Eigen::VectorXd& u, const Eigen::VectorXd* z,
                        State* state) const = 0;
  /// SetBelief's work: `belief` (validated, of the model's sizes) into the context's state in this
  /// kind's form. Default: abstract state 0 = belief.
  virtual void DoSetBelief(Context* context, const HybridBelief& belief) const;

  /// Validates `belief` and its sizes against the model (std::invalid_argument naming the block).
  void CheckBelief(const HybridBelief& belief) const;

  static const HybridBelief& BeliefOf(const Context& context);
  static HybridBelief& MutableBeliefOf(State* state);
  static std::mt19937_64& MutableGeneratorOf(State* state);

 private:
  EventStatus Update(const Context& context, State* state) const;
  void CalcBelief(const Context& context, HybridBelief* belief) const;

  BeliefEstimatorOptions options_;
  int num_states_ = 0;
  int num_modes_ = 0;
};

}  // namespace hpomdp
