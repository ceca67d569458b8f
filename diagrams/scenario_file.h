#pragma once

/// @file
/// Scenario files: a hybrid planning problem in YAML (docs/scenario-format.md), read into a
/// Scenario with every problem reported as "file:line:column: field.path: reason", and written
/// back out with every default made explicit.

#include <string>
#include <vector>

#include "hpomdp/diagrams/scenario.h"
#include "hpomdp/diagrams/yaml_field.h"

namespace hpomdp {

/// The version of the format this library reads and writes (the file's optional `version`).
inline constexpr int kScenarioFormatVersion = 1;

/// Reads a scenario from the YAML `text`; `file` names it in messages. Throws YamlFileError (an
/// std::invalid_argument) at the first problem: a YAML syntax error, a wrong type or size, an
/// unknown or repeated key, a covariance that is not symmetric or not (semi)definite, overlapping
/// mode regions, part of the domain in no mode, a goal or start outside the domain, a start whose
/// most likely mode is the goal mode, an option out of range. Nothing is planned or run.
Scenario ParseScenario(const std::string& text, const std::string& file);

/// Reads the scenario file at `path` (messages name the path as given). A file that cannot be
/// read is an std::invalid_argument naming it.
Scenario LoadScenarioFile(const std::string& path);

/// The scenario as YAML that ParseScenario reads back to the same scenario: every field written,
/// the defaults included (numbers in the shortest form that reads back exactly). The true
/// plant's model is written as its differences from the planning model.
std::string WriteScenario(const Scenario& scenario);

/// The folders searched for a built-in scenario's file `<name>.yaml`, in order: each entry of the
/// environment variable HPOMDP_SCENARIO_PATH (separated by ':'), `<dir of the running
/// program>/../share/hpomdp/scenarios` (an installed tool), and the source tree's `scenarios/`
/// (a tool or test in the build tree).
std::vector<std::string> ScenarioSearchPath();

/// The file of the built-in scenario `name`: the first `<name>.yaml` in ScenarioSearchPath().
/// Throws std::invalid_argument listing the known names and the folders searched.
std::string FindBuiltInScenario(const std::string& name);

/// True when `s` names a scenario file rather than a built-in name: it names an existing file,
/// contains '/' or ends in ".yaml"/".yml".
bool LooksLikeScenarioPath(const std::string& s);

/// What `hpomdp run|plan|diagram SCENARIO` loads (defined in scenario.cc, beside MakeScenario, so
/// that the loader's own sources do not depend on the compiled scenarios): a path to a file when
/// `name_or_path` names an existing file or contains '/' or ends in ".yaml"/".yml"
/// (LooksLikeScenarioPath); otherwise the built-in scenario MakeScenario(name_or_path). Throws
/// std::invalid_argument for an unknown name (listing the built-in ones and the folders searched)
/// or a bad file.
Scenario ResolveScenario(const std::string& name_or_path);

/// The short summary `hpomdp check` prints: dimensions, modes (region, default, goal), the
/// feasible edges of the mode graph, the start and goal modes and the number of candidate mode
/// sequences the hierarchical planner would evaluate from the start belief.
std::string ScenarioSummary(const Scenario& scenario);

}  // namespace hpomdp
