#pragma once

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// y = u: input "u", output "y" of the same size, with direct feedthrough.
class PassThrough final : public LeafSystem {
 public:
  /// `size` >= 1.
  explicit PassThrough(int size);

  const InputPort& input() const { return get_input_port(0); }
  const OutputPort& output() const { return get_output_port(0); }

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace hpomdp
