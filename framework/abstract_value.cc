#include "framework/abstract_value.h"

#include <cxxabi.h>

#include <cstdlib>

namespace hpomdp {

std::string NiceTypeName(const std::type_info& info) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(info.name(), nullptr, nullptr, &status);
  std::string name = (status == 0 && demangled != nullptr) ? demangled : info.name();
  std::free(demangled);
  return name;
}

std::string AbstractValue::type_name() const { return NiceTypeName(type_info()); }

void AbstractValue::ThrowTypeMismatch(const std::type_info& requested) const {
  throw std::logic_error("AbstractValue: requested type " + NiceTypeName(requested) +
                         " but the value holds " + type_name());
}

}  // namespace hpomdp
