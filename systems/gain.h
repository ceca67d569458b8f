#pragma once

#include <Eigen/Dense>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// y = k .* u, elementwise (a scalar gain is the same k for every element).
/// Input "u", output "y"; direct feedthrough.
class Gain final : public LeafSystem {
 public:
  /// The same gain `k` on each of `size` elements.
  Gain(double k, int size);
  /// One gain per element; the size is k.size().
  explicit Gain(const Eigen::VectorXd& k);

  const InputPort& input() const { return get_input_port(0); }
  const OutputPort& output() const { return get_output_port(0); }
  /// The gain of every element.
  const Eigen::VectorXd& k() const { return k_; }

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;

  Eigen::VectorXd k_;
};

}  // namespace hpomdp
