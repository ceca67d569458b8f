#pragma once

#include <Eigen/Dense>
#include <vector>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/planners/belief_plan.h"
#include "hpomdp/planners/blqr.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of BlqrController.
struct BlqrControllerOptions {
  double period = 1.0;
  double offset = 0.0;
  /// Costs of the tracking LQR: mean deviation Q, control deviation R, final Q_final.
  Eigen::MatrixXd Q, R, Q_final;
  /// Control limits (size m each, or empty).
  Eigen::VectorXd u_lower, u_upper;
};

/// Belief-space LQR (paper section 4.4) as a block: at t = offset + k T it
/// reads the plan (input "plan", a BeliefPlan) and the index t0 of its step
/// due now (input "plan_step", size 1), linearizes along the remaining plan
/// t0..T-1 with the most likely mode's affine dynamics at each step, runs the
/// Riccati recursion (Blqr) and holds
///   u = u_nom_t0 - K_0 (mean - mean_nom_t0),
/// clamped to the limits, on output "u" until the next update. While the plan
/// has no step t0 (no plan yet: an empty plan; or a used-up one) it holds zero.
class BlqrController final : public LeafSystem {
 public:
  BlqrController(HybridModel model, BlqrControllerOptions options);

  const InputPort& belief_input() const { return get_input_port(0); }
  const InputPort& plan_input() const { return get_input_port(1); }
  const InputPort& plan_step_input() const { return get_input_port(2); }
  const OutputPort& control_output() const { return get_output_port(0); }

 private:
  struct Workspace {
    std::vector<Eigen::MatrixXd> A, B;
    BlqrGains gains;
    Eigen::VectorXd mean;  // the belief's mixture mean
  };

  EventStatus Update(const Context& context, DiscreteValues* next) const;
  void CalcControl(const Context& context, Eigen::VectorXd* u) const;

  HybridModel model_;
  Blqr blqr_;
  int workspace_index_ = 0;
};

}  // namespace hpomdp
