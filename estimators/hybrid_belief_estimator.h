#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of HybridBeliefEstimator.
struct HybridBeliefEstimatorOptions {
  /// Update period T (the sensor's rate) and offset of the first update.
  double period = 1.0;
  double offset = 0.0;
  /// The belief math: transition estimator (exact box masses by default), epsilon.
  BeliefUpdateOptions update;
  /// Seed for the Monte-Carlo transition estimator (unused otherwise).
  uint64_t seed = 0;
  /// Hard limits of the state (walls), or empty. The update takes its mode
  /// masses inside them (BeliefUpdateOptions::domain_lower), and after each
  /// update a mixture component whose mean lies outside is conditioned on
  /// the state lying inside (TruncateGaussianToBox). A component whose mean
  /// is inside is left as it is: truncating it again every step would count
  /// the same wall as new information each time.
  Eigen::VectorXd domain_lower, domain_upper;
  /// Declare a third input "z_valid" (size 1): while it is 0 the measurement is missing (a
  /// sensor dropout, e.g. SensorDropout's "valid" output) and the update predicts only
  /// (HybridBeliefUpdate::Predict: the belief grows, no measurement is read). Any other value is
  /// a measurement. Off by default: then every update reads "z".
  bool has_measurement_valid_input = false;
};

/// The hybrid belief estimator of the paper (section 4.1) as a block: at
/// t = offset + k T it replaces its belief B = {b_x, b_q} by the update with
/// the control held on "u" and the measurement on "z" (prior eq. 5,
/// transition matrix eq. 4, EKF bank eq. 6, mode filter eq. 7). The belief
/// is abstract state 0 and travels whole on the abstract output "belief".
class HybridBeliefEstimator final : public LeafSystem {
 public:
  /// Throws std::invalid_argument if the initial belief does not fit the model.
  HybridBeliefEstimator(HybridModel model, HybridBelief initial_belief,
                        HybridBeliefEstimatorOptions options = {});

  const InputPort& control_input() const { return get_input_port(0); }
  const InputPort& measurement_input() const { return get_input_port(1); }
  /// "z_valid"; only with HybridBeliefEstimatorOptions::has_measurement_valid_input (throws
  /// std::logic_error otherwise).
  const InputPort& measurement_valid_input() const;
  const OutputPort& belief_output() const { return get_output_port(0); }
  const HybridBeliefUpdate& belief_update() const { return update_; }

  const HybridBelief& GetBelief(const Context& context) const;
  /// Replaces the belief in `context` (validated against the model).
  void SetBelief(Context* context, const HybridBelief& belief) const;
  /// Restarts the generator of `context` (used by the Monte-Carlo region masses only) from `seed`.
  void SetSeed(Context* context, uint64_t seed) const;

 private:
  EventStatus Update(const Context& context, State* state) const;
  void CalcBelief(const Context& context, HybridBelief* belief) const;
  void CheckBelief(const HybridBelief& belief) const;

  HybridBeliefUpdate update_;
  HybridBeliefEstimatorOptions options_;
  int workspace_index_ = 0;
};

}  // namespace hpomdp
