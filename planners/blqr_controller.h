#pragma once

#include <Eigen/Dense>

#include "hpomdp/systems/hybrid/hybrid_model.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/planners/blqr.h"
#include "hpomdp/planners/planner_block.h"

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
/// linearizes along the remaining nominal plan with the most likely mode's
/// affine dynamics at each step, runs the Riccati recursion (Blqr) and holds
///   u = u_nom_t - K_t (mean - mean_nom_t),
/// clamped to the limits, on output "u" until the next update. Before any
/// plan exists it holds zero.
class BlqrController final : public LeafSystem {
 public:
  BlqrController(HybridModel model, BlqrControllerOptions options);

  const InputPort& belief_input() const { return get_input_port(0); }
  const InputPort& plan_input() const { return get_input_port(1); }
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
