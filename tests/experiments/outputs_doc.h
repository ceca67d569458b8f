#pragma once

// The names documented in docs/outputs.md: the first cell of each table row, in backticks, under
// a heading. HPOMDP_OUTPUTS_DOC is the page's path (tests/diagrams/CMakeLists.txt).

#include <fstream>
#include <set>
#include <string>

namespace hpomdp::test {

/// The backticked first cells of the table rows that follow the heading line `heading` (exactly),
/// up to the next heading.
inline std::set<std::string> DocumentedNames(const std::string& heading) {
  std::ifstream in(HPOMDP_OUTPUTS_DOC);
  std::set<std::string> names;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#", 0) == 0) {
      inside = line == heading;
      continue;
    }
    if (!inside || line.rfind("| `", 0) != 0) continue;
    const std::size_t end = line.find('`', 3);
    names.insert(line.substr(3, end - 3));
  }
  return names;
}

}  // namespace hpomdp::test
