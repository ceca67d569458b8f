#pragma once

#include <vector>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// Splits its input "u0" into consecutive pieces on outputs "y0", "y1", ...,
/// in port order; direct feedthrough. At most kMaxOutputs outputs.
class Demultiplexer final : public LeafSystem {
 public:
  /// The framework's output calculators carry no port index, so each output
  /// gets its own instantiated calculator from a fixed table of this size.
  static constexpr int kMaxOutputs = 64;

  /// An input of `size` split into size / output_size outputs of
  /// `output_size` each (`size` must be a positive multiple of `output_size`).
  explicit Demultiplexer(int size, int output_size = 1);
  /// One output per entry of `output_sizes` (each >= 1); the input size is
  /// their sum.
  explicit Demultiplexer(std::vector<int> output_sizes);

  const InputPort& input() const { return get_input_port(0); }
  const std::vector<int>& output_sizes() const { return sizes_; }

 private:
  template <int I>
  void CalcOutputAt(const Context& context, Eigen::VectorXd* y) const {
    CalcOutput(context, I, y);
  }
  void CalcOutput(const Context& context, int index, Eigen::VectorXd* y) const;
  void DeclareOutputs();

  std::vector<int> sizes_;
  std::vector<int> starts_;
};

}  // namespace hpomdp
