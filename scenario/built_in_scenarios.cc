#include "hpomdp/scenario/built_in_scenarios.h"

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hpomdp/scenario/scenario_file.h"

namespace hpomdp {

Scenario MakeScenario(const std::string& name) {
  return LoadScenarioFile(FindBuiltInScenario(name));
}

Scenario ResolveScenario(const std::string& name_or_path) {
  if (LooksLikeScenarioPath(name_or_path)) return LoadScenarioFile(name_or_path);
  return MakeScenario(name_or_path);
}

bool LooksLikeScenarioPath(const std::string& s) {
  auto ends_with = [&](const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
  };
  return s.find('/') != std::string::npos || ends_with(".yaml") || ends_with(".yml") ||
         std::filesystem::is_regular_file(s);
}

std::vector<std::string> ScenarioSearchPath() {
  std::vector<std::string> path;
  if (const char* env = std::getenv("HPOMDP_SCENARIO_PATH")) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');) {
      if (!dir.empty()) path.push_back(dir);
    }
  }
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    path.push_back((exe.parent_path().parent_path() / "share" / "hpomdp" / "scenarios").string());
  }
  path.push_back(HPOMDP_SOURCE_SCENARIO_DIR);
  return path;
}

std::vector<std::string> BuiltInScenarioNames() {
  std::set<std::string> names;
  for (const std::string& dir : ScenarioSearchPath()) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
      if (entry.path().extension() == ".yaml") names.insert(entry.path().stem().string());
    }
  }
  return {names.begin(), names.end()};
}

std::string FindBuiltInScenario(const std::string& name) {
  for (const std::string& dir : ScenarioSearchPath()) {
    const std::filesystem::path file = std::filesystem::path(dir) / (name + ".yaml");
    if (std::filesystem::is_regular_file(file)) return file.string();
  }
  std::string known, searched;
  for (const auto& n : BuiltInScenarioNames()) known += (known.empty() ? "" : ", ") + n;
  for (const auto& d : ScenarioSearchPath()) searched += (searched.empty() ? "" : ":") + d;
  throw std::invalid_argument("unknown scenario '" + name + "' (built-in: " + known +
                              "; searched " + searched + "; or give a path to a .yaml file)");
}

}  // namespace hpomdp
