#include "hpomdp/framework/abstract_value.h"

#include <cxxabi.h>

#include <cstdlib>

namespace hpomdp {

std::string NiceTypeName(const std::type_info& info) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(info.name(), nullptr, nullptr, &status);
  std::string name = (status == 0 && demangled != nullptr) ? demangled : info.name();
  std::free(demangled);
  // Spell the standard string the way people write it.
  const std::string long_string =
      "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >";
  for (size_t at = name.find(long_string); at != std::string::npos; at = name.find(long_string)) {
    name.replace(at, long_string.size(), "std::string");
  }
  return name;
}

std::string AbstractValue::type_name() const { return NiceTypeName(type_info()); }

void AbstractValue::ThrowTypeMismatch(const std::type_info& requested) const {
  throw std::logic_error("AbstractValue: requested type " + NiceTypeName(requested) +
                         " but the value holds " + type_name());
}

}  // namespace hpomdp
