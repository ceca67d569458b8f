#pragma once

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>

#include "hpomdp/framework/abstract_value.h"
#include "hpomdp/framework/input_port.h"

namespace hpomdp {

class Context;
class System;

/// An output port of a System. Eval returns the cached value, computing it
/// only when one of its prerequisites changed.
class OutputPort {
 public:
  OutputPort(const OutputPort&) = delete;
  OutputPort& operator=(const OutputPort&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  PortDataType get_data_type() const { return data_type_; }
  int size() const { return size_; }
  const AbstractValue& model_value() const { return *model_; }

  /// The value of a vector port.
  const Eigen::VectorXd& Eval(const Context& context) const;
  template <typename T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;
  /// A fresh value of the port's type.
  std::unique_ptr<AbstractValue> Allocate() const { return model_->Clone(); }

  /// "output port 'y' of system '::loop::plant'".
  std::string GetFullDescription() const;

 private:
  friend class System;
  OutputPort(const System* system, int index, std::string name, PortDataType type, int size,
             std::unique_ptr<AbstractValue> model);

  const System* system_;
  int index_;
  std::string name_;
  PortDataType data_type_;
  int size_;
  std::unique_ptr<AbstractValue> model_;
};

}  // namespace hpomdp
