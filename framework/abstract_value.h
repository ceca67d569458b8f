#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <utility>

namespace hpomdp {

/// A type-erased value: what travels on an abstract port or sits in abstract
/// state (a whole hybrid belief, a plan). Copy with Clone() or SetFrom().
class AbstractValue {
 public:
  virtual ~AbstractValue() = default;

  virtual std::unique_ptr<AbstractValue> Clone() const = 0;
  /// Copies `other`'s value into this one; both must hold the same type.
  virtual void SetFrom(const AbstractValue& other) = 0;
  virtual const std::type_info& type_info() const = 0;
  std::string type_name() const;

  template <typename T>
  const T& get_value() const;
  template <typename T>
  T& get_mutable_value();
  template <typename T>
  void set_value(const T& value) {
    get_mutable_value<T>() = value;
  }

  template <typename T>
  bool is_type() const {
    return type_info() == typeid(T);
  }

 protected:
  AbstractValue() = default;
  AbstractValue(const AbstractValue&) = default;
  AbstractValue& operator=(const AbstractValue&) = default;

  [[noreturn]] void ThrowTypeMismatch(const std::type_info& requested) const;
};

/// The concrete holder of an AbstractValue.
template <typename T>
class Value final : public AbstractValue {
 public:
  Value() = default;
  explicit Value(T value) : value_(std::move(value)) {}

  std::unique_ptr<AbstractValue> Clone() const override {
    return std::make_unique<Value<T>>(value_);
  }
  void SetFrom(const AbstractValue& other) override { value_ = other.get_value<T>(); }
  const std::type_info& type_info() const override { return typeid(T); }

  const T& get() const { return value_; }
  T& get_mutable() { return value_; }

 private:
  T value_{};
};

template <typename T>
const T& AbstractValue::get_value() const {
  if (type_info() != typeid(T)) ThrowTypeMismatch(typeid(T));
  return static_cast<const Value<T>*>(this)->get();
}

template <typename T>
T& AbstractValue::get_mutable_value() {
  if (type_info() != typeid(T)) ThrowTypeMismatch(typeid(T));
  return static_cast<Value<T>*>(this)->get_mutable();
}

/// Human-readable name of a type (demangled).
std::string NiceTypeName(const std::type_info& info);

}  // namespace hpomdp
