#pragma once

#include <Eigen/Dense>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// y = D u. Input "u" of size D.cols(), output "y" of size D.rows(); direct
/// feedthrough.
class MatrixGain final : public LeafSystem {
 public:
  /// `D` must be non-empty and finite.
  explicit MatrixGain(const Eigen::MatrixXd& D);
  /// The identity gain of the given size.
  explicit MatrixGain(int size);

  const InputPort& input() const { return get_input_port(0); }
  const OutputPort& output() const { return get_output_port(0); }
  const Eigen::MatrixXd& D() const { return D_; }

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;

  Eigen::MatrixXd D_;
};

}  // namespace hpomdp
