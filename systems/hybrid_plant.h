#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of HybridPlant.
struct HybridPlantOptions {
  /// Step period T (seconds) and the offset of the first step.
  double period = 1.0;
  double offset = 0.0;
  /// Hard limits of the state (walls): after each step the state is clamped
  /// into [domain_lower, domain_upper]. Empty: no limits.
  Eigen::VectorXd domain_lower;
  Eigen::VectorXd domain_upper;
  /// Seed of the process noise (each context may be reseeded).
  uint64_t seed = 0;
};

/// The true plant of a hybrid model, in discrete time. At t = offset + k T:
///   q = model.ActiveMode(x),  x <- clamp(F_q(x, u) + v),  v ~ N(0, V_q),
/// the clamp being the domain's walls. Outputs the true state and the true
/// active mode (as a 1-vector holding the mode index). The state and the
/// noise generator live in the Context (discrete state 0, abstract state 0).
class HybridPlant final : public LeafSystem {
 public:
  /// Throws std::invalid_argument naming the field when sizes disagree, the
  /// period is not positive or the initial state is outside the domain.
  HybridPlant(HybridModel model, Eigen::VectorXd initial_state, HybridPlantOptions options = {});

  const InputPort& control_input() const { return get_input_port(0); }
  const OutputPort& state_output() const { return get_output_port(0); }
  const OutputPort& mode_output() const { return get_output_port(1); }
  const HybridModel& model() const { return model_; }
  const HybridPlantOptions& options() const { return options_; }

  /// Sets the true state in `context` (checked against the domain).
  void SetState(Context* context, const Eigen::VectorXd& x) const;
  /// Restarts the noise sequence of `context` from `seed`.
  void SetSeed(Context* context, uint64_t seed) const;

 private:
  EventStatus Step(const Context& context, State* state) const;
  void CalcState(const Context& context, Eigen::VectorXd* x) const;
  void CalcMode(const Context& context, Eigen::VectorXd* mode) const;
  void CheckInDomain(const Eigen::VectorXd& x, const char* what) const;

  HybridModel model_;
  HybridPlantOptions options_;
  std::vector<Eigen::MatrixXd> noise_factors_;  // V_q = F F'
  // Per-context scratch: the standard normal draws and their product with F.
  int noise_index_ = 0;
  int correlated_noise_index_ = 0;
};

}  // namespace hpomdp
