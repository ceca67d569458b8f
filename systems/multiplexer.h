#pragma once

#include <vector>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// Concatenates its inputs "u0", "u1", ... (of the given sizes) into output
/// "y0", in port order; direct feedthrough.
class Multiplexer final : public LeafSystem {
 public:
  /// `num_scalar_inputs` inputs of size 1.
  explicit Multiplexer(int num_scalar_inputs);
  /// One input per entry of `input_sizes` (each >= 1).
  explicit Multiplexer(std::vector<int> input_sizes);

  const OutputPort& output() const { return get_output_port(0); }
  const std::vector<int>& input_sizes() const { return sizes_; }

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;

  std::vector<int> sizes_;
};

}  // namespace hpomdp
