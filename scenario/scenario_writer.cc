#include "hpomdp/scenario/scenario_writer.h"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

std::string WriteScenario(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  ScenarioFields().Write(scenario, &out);
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("WriteScenario: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace hpomdp
