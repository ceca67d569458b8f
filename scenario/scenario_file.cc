#include "hpomdp/scenario/scenario_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

Scenario ParseScenario(const std::string& text, const std::string& file) {
  const YamlField root = YamlField::Parse(text, file);
  if (!root.is_map()) root.Fail("a scenario file is a map of fields (docs/scenario-format.md)");
  ScenarioReading reading;
  reading.file = file;
  ScenarioFields().Read(&root, &reading);
  return Scenario(std::move(reading));
}

namespace {

// Why `path` is not a file to read a scenario from, or "" when it is one: it must exist, be a
// regular file (a directory, a FIFO or a device such as /dev/zero is refused before it is opened,
// so that nothing blocks or reads for ever) and hold at most kMaxScenarioFileBytes.
std::string NotAScenarioFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) return "no such file";
  if (error) return error.message();
  if (fs::is_directory(status)) return "is a directory, not a scenario file";
  if (!fs::is_regular_file(status)) {
    return "is not a regular file (a device, a FIFO or a socket); a scenario file is a regular "
           "file";
  }
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) return error.message();
  if (size > kMaxScenarioFileBytes) {
    return "holds " + std::to_string(size) + " bytes, more than a scenario file may (" +
           std::to_string(kMaxScenarioFileBytes) + " bytes, 16 MiB)";
  }
  return "";
}

}  // namespace

Scenario LoadScenarioFile(const std::string& path) {
  const std::string refusal = NotAScenarioFile(path);
  if (!refusal.empty())
    throw std::invalid_argument(path + ": cannot read the scenario file: " + refusal);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(path + ": cannot read the scenario file: " + std::strerror(errno));
  }
  // At most one chunk past the limit, in case the file grew since it was measured.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxScenarioFileBytes) {
      throw std::invalid_argument(path + ": cannot read the scenario file: it grew past " +
                                  std::to_string(kMaxScenarioFileBytes) + " bytes while read");
    }
  }
  if (in.bad()) {
    throw std::invalid_argument(path + ": cannot read the scenario file: " + std::strerror(errno));
  }
  return ParseScenario(text, path);
}

}  // namespace hpomdp
