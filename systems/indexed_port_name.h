#pragma once

#include <string>

namespace hpomdp {

/// "u3": the name of the index-th port of a family of ports (Adder inputs,
/// Multiplexer inputs, Demultiplexer outputs). Built by append: GCC 12 warns
/// falsely on "u" + std::to_string(i).
inline std::string IndexedPortName(char prefix, int index) {
  std::string name(1, prefix);
  name += std::to_string(index);
  return name;
}

}  // namespace hpomdp
