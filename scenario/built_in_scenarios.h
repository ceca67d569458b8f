#pragma once

/// @file
/// The built-in scenarios: the shipped scenario files, found on a search path; and what a scenario
/// argument of the tool names (a built-in name or a path).

#include <string>
#include <vector>

#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The folders searched for a built-in scenario's file `<name>.yaml`, in order: each entry of the
/// environment variable HPOMDP_SCENARIO_PATH (separated by ':'), `<dir of the running
/// program>/../share/hpomdp/scenarios` (an installed tool), and the source tree's `scenarios/`
/// (a tool or test in the build tree).
std::vector<std::string> ScenarioSearchPath();

/// The file of the built-in scenario `name`: the first `<name>.yaml` in ScenarioSearchPath().
/// Throws std::invalid_argument listing the known names and the folders searched.
std::string FindBuiltInScenario(const std::string& name);

/// The names of the built-in scenarios: the `<name>.yaml` files of ScenarioSearchPath(), sorted.
std::vector<std::string> BuiltInScenarioNames();

/// A built-in scenario by name: its shipped file `<name>.yaml`, read by the same loader as a
/// user's file; throws std::invalid_argument listing the known names.
Scenario MakeScenario(const std::string& name);

/// True when `s` names a scenario file rather than a built-in name: it names an existing file,
/// contains '/' or ends in ".yaml"/".yml".
bool LooksLikeScenarioPath(const std::string& s);

/// What `hpomdp run|plan|diagram SCENARIO` loads: a path to a file when LooksLikeScenarioPath,
/// otherwise the built-in scenario MakeScenario(name_or_path). Throws std::invalid_argument for an
/// unknown name (listing the built-in ones and the folders searched) or a bad file.
Scenario ResolveScenario(const std::string& name_or_path);

}  // namespace hpomdp
