#pragma once

#include <Eigen/Dense>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// A source whose output y0 is a constant vector. The value is a numeric
/// parameter of the Context (index 0), so each context may hold its own value;
/// the output depends on nothing else.
class ConstantVectorSource final : public LeafSystem {
 public:
  /// `value` must be non-empty and finite.
  explicit ConstantVectorSource(const Eigen::VectorXd& value);

  const OutputPort& output() const { return get_output_port(0); }

  /// The value held in `context` (the context of this system).
  const Eigen::VectorXd& get_source_value(const Context& context) const;
  /// Changes the value held in `context`; `value` must have the declared size.
  void SetSourceValue(Context* context, const Eigen::VectorXd& value) const;

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace hpomdp
