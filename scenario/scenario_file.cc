#include "hpomdp/scenario/scenario_file.h"

#include <fstream>
#include <sstream>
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

Scenario LoadScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot read the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path);
}

}  // namespace hpomdp
