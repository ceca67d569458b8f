#include "hpomdp/scenario/scenario_fields.h"

#include <cctype>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "hpomdp/estimators/estimator_kinds.h"
#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"
#include "hpomdp/scenario/mode_fields.h"
#include "hpomdp/scenario/planner_fields.h"
#include "hpomdp/scenario/plant_fields.h"
#include "hpomdp/scenario/region_mass_fields.h"
#include "hpomdp/scenario/scenario_file.h"
#include "hpomdp/scenario/scenario_limits.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/scenario/start_fields.h"

namespace hpomdp {

namespace {

using Field = ScenarioTable::Field;

// The scenario's name when the file gives none: the file name without folder and extension.
std::string ScenarioNameOf(const std::string& file) {
  std::string name = file.substr(file.find_last_of('/') + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

constexpr std::size_t kMaxScenarioNameLength = 64;
constexpr const char* kScenarioNameRule =
    "a name is 1 to 64 letters, digits, '.', '_' or '-', starting with a letter or digit, without "
    "'..' (it names the output folder)";

// The reason `name` cannot be a scenario's name, or "" when it can: it names the output folder
// (hpomdp-out/<name>), so it must be one plain folder name, never a path.
std::string NameProblem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxScenarioNameLength) {
    return "is " + std::to_string(name.size()) + " characters long; at most " +
           std::to_string(kMaxScenarioNameLength) + " allowed";
  }
  for (const char c : name) {
    const bool allowed =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    if (!allowed) {
      const std::string shown = c == '/' || c == '\\' ? std::string("a path separator '") + c + "'"
                                : std::isprint(static_cast<unsigned char>(c))
                                    ? std::string("'") + c + "'"
                                    : "a control character";
      return "holds " + shown + "; " + kScenarioNameRule;
    }
  }
  if (!std::isalnum(static_cast<unsigned char>(name[0]))) {
    return "starts with '" + name.substr(0, 1) + "'; " + kScenarioNameRule;
  }
  if (name.find("..") != std::string::npos) return "holds '..'; " + std::string(kScenarioNameRule);
  return "";
}

// ---- top level ----

Field VersionField() {
  return {.key = "version",
          .meaning = "the format's version",
          .default_text = "1",
          .read =
              [](const YamlField* v, const YamlField*, ScenarioReading*) {
                if (v != nullptr && v->Int() != kScenarioFormatVersion) {
                  v->Fail("this hpomdp reads version " + std::to_string(kScenarioFormatVersion));
                }
              },
          .write = [](const Scenario&, YAML::Emitter* out) { *out << kScenarioFormatVersion; },
          .same = [](const Scenario&, const Scenario&) { return true; }};
}

Field NameField() {
  return {.key = "name",
          .meaning =
              "the scenario's name (output folder `hpomdp-out/<name>`, summary.json's "
              "`scenario`): 1 to 64 letters, digits, '.', '_' or '-', starting with a letter or "
              "digit, no '..'",
          .default_text = "the file name without folder and extension",
          .example = "other-name",
          .read =
              [](const YamlField* v, const YamlField* map, ScenarioReading* r) {
                r->name = v != nullptr ? v->String() : ScenarioNameOf(r->file);
                const std::string problem = NameProblem(r->name);
                if (problem.empty()) return;
                if (v != nullptr) v->Fail("'" + r->name + "' " + problem);
                map->Fail("name: the file name gives the scenario name '" + r->name + "', which " +
                          problem + "; give the scenario a `name`");
              },
          .write = [](const Scenario& s, YAML::Emitter* out) { *out << s.name; },
          .same = [](const Scenario& a, const Scenario& b) { return a.name == b.name; }};
}

Field DescriptionField() {
  return {
      .key = "description",
      .meaning = "one line for `hpomdp scenarios`",
      .default_text = "empty",
      .example = "another line",
      .read = [](const YamlField* v, const YamlField*,
                 ScenarioReading* r) { r->description = v != nullptr ? v->String() : ""; },
      .write = [](const Scenario& s, YAML::Emitter* out) { *out << s.description; },
      .same = [](const Scenario& a, const Scenario& b) { return a.description == b.description; }};
}

Field DimensionsField() {
  return {.key = "dimensions",
          .meaning = "`{states: n, inputs: m, outputs: k}`",
          .default_text = "required",
          .read =
              [](const YamlField* v, const YamlField* map, ScenarioReading* r) {
                const YamlField& f = RequiredValue(v, map, "dimensions");
                f.ExpectKeys({"states", "inputs", "outputs"});
                auto read = [&](const char* key, int most) {
                  return ReadIntWithin(f.Get(key), 1, most);
                };
                r->states = read("states", kMaxScenarioStates);
                r->inputs = read("inputs", kMaxScenarioInputs);
                r->outputs = read("outputs", kMaxScenarioOutputs);
              },
          .write =
              [](const Scenario& s, YAML::Emitter* out) {
                *out << YAML::Flow << YAML::BeginMap << YAML::Key << "states" << YAML::Value
                     << s.model.num_states() << YAML::Key << "inputs" << YAML::Value
                     << s.model.num_inputs() << YAML::Key << "outputs" << YAML::Value
                     << s.model.num_outputs() << YAML::EndMap;
              },
          .same =
              [](const Scenario& a, const Scenario& b) {
                return a.model.num_states() == b.model.num_states() &&
                       a.model.num_inputs() == b.model.num_inputs() &&
                       a.model.num_outputs() == b.model.num_outputs();
              }};
}

Field DomainField() {
  return {.key = "domain",
          .meaning = "`{lower: [n], upper: [n]}`, finite, lower < upper",
          .default_text = "required",
          .example = "{lower: [-2, -2], upper: [16, 15]}",
          .read =
              [](const YamlField* v, const YamlField* map, ScenarioReading* r) {
                std::tie(r->domain_lower, r->domain_upper) =
                    ReadBounds(RequiredValue(v, map, "domain"), r->states,
                               /*allow_infinite=*/false, /*strict=*/true);
              },
          .write = [](const Scenario& s,
                      YAML::Emitter* out) { WriteBounds(out, s.domain_lower, s.domain_upper); },
          .same =
              [](const Scenario& a, const Scenario& b) {
                return SameValue(a.domain_lower, b.domain_lower) &&
                       SameValue(a.domain_upper, b.domain_upper);
              }};
}

Field ControlsField() {
  return {
      .key = "controls",
      .meaning =
          "`{lower: [m], upper: [m]}` bounds of each control, infinities allowed, a "
          "missing side unbounded",
      .default_text = "unbounded",
      .example = "{lower: [-1, -1], upper: [1, 1]}",
      .read =
          [](const YamlField* v, const YamlField*, ScenarioReading* r) {
            if (v == nullptr) return;
            std::tie(r->planner.u_lower, r->planner.u_upper) =
                ReadBounds(*v, r->inputs, /*allow_infinite=*/true, /*strict=*/false);
          },
      .write = [](const Scenario& s,
                  YAML::Emitter* out) { WriteBounds(out, s.planner.u_lower, s.planner.u_upper); },
      .same =
          [](const Scenario& a, const Scenario& b) {
            return SameValue(a.planner.u_lower, b.planner.u_lower) &&
                   SameValue(a.planner.u_upper, b.planner.u_upper);
          },
      .written = [](const Scenario& s) { return s.planner.u_lower.size() > 0; }};
}

// ---- estimator ----

Field EstimatorKindField() {
  return {.key = "kind",
          .meaning =
              "the estimator's kind, one of those `hpomdp check` lists "
              "(estimators/estimator_kinds.h; docs/estimators.md, \"Estimator kinds\")",
          .default_text = DefaultEstimatorKind(),
          .read =
              [](const YamlField* v, const YamlField*, ScenarioReading* r) {
                if (v == nullptr) return;
                r->estimator_kind = v->String();
                try {
                  FindEstimatorKind(r->estimator_kind);
                } catch (const std::invalid_argument& e) {
                  v->Fail(e.what());
                }
              },
          .write = [](const Scenario& s, YAML::Emitter* out) { *out << s.estimator_kind; },
          .same = [](const Scenario& a,
                     const Scenario& b) { return a.estimator_kind == b.estimator_kind; }};
}

Field EstimatorLimitsField() {
  return {
      .key = "limits",
      .meaning =
          "`{lower: [n], upper: [n]}`, lower < upper, infinities allowed, a missing side "
          "unbounded: the mode masses are taken of each prior component conditioned on "
          "this box, and a component whose mean leaves it is truncated back",
      .default_text = "the domain",
      .example = "{lower: [-3, -3], upper: [15, 15]}",
      .read =
          [](const YamlField* v, const YamlField*, ScenarioReading* r) {
            if (v == nullptr) return;
            std::tie(r->estimator_lower, r->estimator_upper) =
                ReadBounds(*v, r->states, /*allow_infinite=*/true, /*strict=*/true);
          },
      .write =
          [](const Scenario& s, YAML::Emitter* out) {
            const auto [lower, upper] = EstimatorLimits(s);
            WriteBounds(out, lower, upper);
          },
      .same = [](const Scenario& a,
                 const Scenario& b) { return SameValue(EstimatorLimits(a), EstimatorLimits(b)); }};
}

// What the estimator's kind cannot run with (EstimatorKind::check), at the field that asks for
// it: the region-mass estimator's method, or the section.
void CheckEstimatorKindOptions(const YamlField* map, ScenarioReading* r) {
  const EstimatorKind& kind = FindEstimatorKind(r->estimator_kind);
  if (!kind.check || map == nullptr) return;
  BeliefEstimatorOptions options;
  options.transition.mass = r->estimator_region_mass;
  try {
    kind.check(options);
  } catch (const std::invalid_argument& e) {
    const std::optional<YamlField> mass = map->Find("region_mass");
    const std::optional<YamlField> method = mass ? mass->Find("method") : std::nullopt;
    (method ? *method : mass ? *mass : *map).Fail(e.what());
  }
}

Field EstimatorSection() {
  return SectionField<ScenarioTable>(
      "estimator",
      "the belief estimator's kind, hard limits, region-mass estimator and model (below)",
      {EstimatorKindField(), EstimatorLimitsField(),
       RegionMassField(&Scenario::estimator_region_mass, false),
       ModeDifferencesField(&Scenario::estimator_model,
                            "where the estimator's model differs from the planning model: mode "
                            "name -> any of A, B, c, C, d, V, W")},
      false, CheckEstimatorKindOptions);
}

// ---- goal ----

Field GoalPointField() {
  return {.key = "point",
          .meaning = "the goal `[n]`, inside the domain",
          .default_text = "required",
          .example = "[0.05, 0]",
          .read =
              [](const YamlField* v, const YamlField* map, ScenarioReading* r) {
                const YamlField& point = RequiredValue(v, map, "point");
                r->goal = point.Vector(r->states);
                if ((r->goal.array() < r->domain_lower.array()).any() ||
                    (r->goal.array() > r->domain_upper.array()).any()) {
                  point.Fail("the goal " + FormatVector(r->goal) + " is outside the domain");
                }
              },
          .write = [](const Scenario& s, YAML::Emitter* out) { WriteVector(out, s.goal); },
          .same = [](const Scenario& a, const Scenario& b) { return SameValue(a.goal, b.goal); }};
}

Field GoalModeField() {
  return {
      .key = "mode",
      .meaning =
          "the mode that is the goal's neighbourhood (every hierarchical candidate "
          "ends in it)",
      .default_text = "required",
      .read =
          [](const YamlField* v, const YamlField* map, ScenarioReading* r) {
            const YamlField& mode = RequiredValue(v, map, "mode");
            r->hierarchical.goal_mode = mode.String();
            std::string names;
            for (int q = 0; q < r->model.num_modes(); ++q) {
              if (r->model.mode_name(q) == r->hierarchical.goal_mode) return;
              names += (q ? ", " : "") + r->model.mode_name(q);
            }
            mode.Fail("no mode named '" + r->hierarchical.goal_mode + "' (modes: " + names + ")");
          },
      .write = [](const Scenario& s, YAML::Emitter* out) { *out << s.hierarchical.goal_mode; },
      .same =
          [](const Scenario& a, const Scenario& b) {
            return a.hierarchical.goal_mode == b.hierarchical.goal_mode;
          }};
}

Field GoalSection() {
  return SectionField<ScenarioTable>(
      "goal", "the goal and the termination test (below)",
      {GoalPointField(), GoalModeField(),
       NumberField<ScenarioTable>(
           {"radius", "the termination test: belief mean within `radius` of `point` ...", "",
            "0.3"},
           [](auto& s) -> auto& { return s.goal_radius; }, ReadPositive),
       NumberField<ScenarioTable>(
           {"tolerance",
            "a run succeeds when the test holds and the true state is within `tolerance` of "
            "`point`",
            "", "0.25"},
           [](auto& s) -> auto& { return s.goal_tolerance; }, ReadPositive),
       NumberField<ScenarioTable>(
           {"max_covariance", "... and the belief covariance's largest eigenvalue below this", "",
            "0.5"},
           [](auto& s) -> auto& { return s.max_covariance; }, ReadPositive),
       IntegerField<ScenarioTable>(
           {"max_steps", "the step limit of a run", "", "150"},
           [](auto& s) -> auto& { return s.max_steps; }, 1, kMaxScenarioRunSteps)},
      true);
}

// ---- start ----

Field StartSection() {
  return SectionField<ScenarioTable>("start", "the start belief and the true start (below)",
                                     {StartBeliefField(), TrueStartField()}, true);
}

}  // namespace

const ScenarioTable& ScenarioFields() {
  static const ScenarioTable table({VersionField(), NameField(), DescriptionField(),
                                    DimensionsField(), DomainField(), ControlsField(), ModesField(),
                                    PlantField(), EstimatorSection(), GoalSection(), StartSection(),
                                    PlannerSection(), HierarchicalSection()});
  return table;
}

std::string FirstDifference(const Scenario& a, const Scenario& b) {
  return ScenarioFields().FirstDifference(a, b);
}

}  // namespace hpomdp