#pragma once

#include <Eigen/Dense>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// Samples its input "u" at t = offset + k * period (a periodic discrete
/// update) and holds it on output "y" until the next sample. The held value
/// is the discrete state (group 0, initially zero); the output depends only
/// on it, so a ZeroOrderHold has no direct feedthrough and breaks algebraic
/// loops. As with every discrete update, the sample taken at t_k is visible
/// from the start of the step that begins at t_k (publish events at the end
/// of the step ending at t_k still see the previous sample).
class ZeroOrderHold final : public LeafSystem {
 public:
  /// `period` > 0 in seconds, `size` >= 1, `offset` >= 0 in seconds.
  ZeroOrderHold(double period, int size, double offset = 0.0);

  const InputPort& input() const { return get_input_port(0); }
  const OutputPort& output() const { return get_output_port(0); }
  double period() const { return period_; }
  double offset() const { return offset_; }

  /// Sets the held value in `context` (the value before the first sample).
  void SetHeldValue(Context* context, const Eigen::VectorXd& value) const;

 private:
  EventStatus Sample(const Context& context, DiscreteValues* held) const;
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;

  double period_;
  double offset_;
};

}  // namespace hpomdp
