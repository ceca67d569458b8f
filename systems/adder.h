#pragma once

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// The sum of `num_inputs` vector inputs "u0", "u1", ... of equal size,
/// on output "sum"; direct feedthrough.
class Adder final : public LeafSystem {
 public:
  /// `num_inputs` >= 1, `size` >= 1.
  Adder(int num_inputs, int size);

  const OutputPort& output() const { return get_output_port(0); }

 private:
  void CalcSum(const Context& context, Eigen::VectorXd* sum) const;
};

}  // namespace hpomdp
