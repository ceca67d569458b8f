#pragma once

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>

#include "hpomdp/framework/abstract_value.h"
#include "hpomdp/framework/input_port.h"
#include "hpomdp/framework/port_base.h"

namespace hpomdp {

class Context;
class System;

/// An output port of a System. Eval returns the cached value, computing it
/// only when one of its prerequisites changed.
class OutputPort final : public PortBase {
 public:
  /// The value of a vector port.
  const Eigen::VectorXd& Eval(const Context& context) const;
  template <typename T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;
  /// A fresh value of the port's type.
  std::unique_ptr<AbstractValue> Allocate() const { return model_->Clone(); }

 private:
  friend class System;
  OutputPort(const System* system, int index, std::string name, PortDataType type, int size,
             std::unique_ptr<AbstractValue> model);
};

}  // namespace hpomdp
