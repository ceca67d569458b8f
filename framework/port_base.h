#pragma once

#include <memory>
#include <string>

#include "hpomdp/framework/abstract_value.h"

namespace hpomdp {

class System;

/// Whether a port carries an Eigen::VectorXd of fixed size or any C++ value.
enum class PortDataType { kVector, kAbstract };

/// What input and output ports have alike (Drake's PortBase): the system they belong to, their
/// index among its ports of their direction, name, data type, size and model value, and the
/// description that messages name them by.
class PortBase {
 public:
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  PortDataType get_data_type() const { return data_type_; }
  /// Vector size (0 for abstract ports).
  int size() const { return size_; }
  /// A value of the port's type (the model an abstract port was declared with).
  const AbstractValue& model_value() const { return *model_; }

  /// "input port 'u' of system '::loop::plant'" (or "output port ...").
  std::string GetFullDescription() const;

 protected:
  /// `direction`: "input" or "output", for the description.
  PortBase(const char* direction, const System* system, int index, std::string name,
           PortDataType type, int size, std::unique_ptr<AbstractValue> model);
  ~PortBase() = default;

  /// Throws std::logic_error naming the port when it is abstract (Eval of a vector on it).
  void ThrowIfAbstract() const;

  const System* system_;
  int index_;
  std::string name_;
  PortDataType data_type_;
  int size_;
  std::unique_ptr<AbstractValue> model_;

 private:
  const char* direction_;
};

}  // namespace hpomdp
