#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <type_traits>

#include "hpomdp/framework/abstract_value.h"
#include "hpomdp/framework/port_base.h"

namespace hpomdp {

class Context;
class System;

/// An input port of a System. Its value comes from the output port it is
/// connected to in a Diagram, or from a value fixed in the Context.
class InputPort final : public PortBase {
 public:
  /// The value of a vector port. Throws if unconnected.
  const Eigen::VectorXd& Eval(const Context& context) const;
  /// The value of an abstract port as T. Throws if unconnected or of another type.
  template <typename T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;
  /// True if the port is connected or has a fixed value in `context`.
  bool HasValue(const Context& context) const;

  /// Fixes the value of this port in `context` (the context of this port's
  /// system), overriding any connection.
  void FixValue(Context* context, const Eigen::VectorXd& value) const;
  template <typename T>
  requires(!std::is_base_of_v<Eigen::EigenBase<T>, T>) void FixValue(Context* context,
                                                                     const T& value) const {
    FixAbstractValue(context, Value<T>(value));
  }
  void FixAbstractValue(Context* context, const AbstractValue& value) const;

 private:
  friend class System;
  InputPort(const System* system, int index, std::string name, PortDataType type, int size,
            std::unique_ptr<AbstractValue> model);
};

}  // namespace hpomdp
