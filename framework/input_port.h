#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <type_traits>

#include "hpomdp/framework/abstract_value.h"

namespace hpomdp {

class Context;
class System;

/// Whether a port carries an Eigen::VectorXd of fixed size or any C++ value.
enum class PortDataType { kVector, kAbstract };

/// An input port of a System. Its value comes from the output port it is
/// connected to in a Diagram, or from a value fixed in the Context.
class InputPort {
 public:
  InputPort(const InputPort&) = delete;
  InputPort& operator=(const InputPort&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  PortDataType get_data_type() const { return data_type_; }
  /// Vector size (0 for abstract ports).
  int size() const { return size_; }
  /// A value of the port's type (the model an abstract port was declared with).
  const AbstractValue& model_value() const { return *model_; }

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

  /// "input port 'u' of system '::loop::plant'".
  std::string GetFullDescription() const;

 private:
  friend class System;
  InputPort(const System* system, int index, std::string name, PortDataType type, int size,
            std::unique_ptr<AbstractValue> model);

  const System* system_;
  int index_;
  std::string name_;
  PortDataType data_type_;
  int size_;
  std::unique_ptr<AbstractValue> model_;
};

}  // namespace hpomdp
