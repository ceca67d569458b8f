#include "hpomdp/scenario/plant_fields.h"

#include <string>
#include <tuple>

#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"
#include "hpomdp/scenario/mode_fields.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp {

namespace {

using Field = ScenarioTable::Field;

Field KindField() {
  return {.key = "kind",
          .meaning = "the kind of plant (below)",
          .default_text = "required",
          .read =
              [](const YamlField* v, const YamlField* map, ScenarioReading*) {
                if (map == nullptr) return;  // no plant: the planning model's
                const YamlField& kind = RequiredValue(v, map, "kind");
                if (kind.String() != "hybrid") {
                  kind.Fail("unknown plant kind '" + kind.String() + "' (known: hybrid)");
                }
              },
          .write = [](const Scenario&, YAML::Emitter* out) { *out << "hybrid"; },
          .same = [](const Scenario& a, const Scenario& b) { return a.plant_kind == b.plant_kind; }};
}

// The true plant's walls (default: the domain). Walls reaching outside the domain need a default
// mode: the regions are only checked to cover the domain.
Field WallsField() {
  return {.key = "walls",
          .meaning = "`{lower: [n], upper: [n]}`: after every step the true state is clamped into "
                     "the box; lower < upper, infinities allowed, a missing side unbounded",
          .default_text = "the domain",
          .example = "{lower: [-2, -2], upper: [14, 15]}",
          .read =
              [](const YamlField* v, const YamlField*, ScenarioReading* r) {
                if (v == nullptr) return;
                std::tie(r->plant_lower, r->plant_upper) =
                    ReadBounds(*v, r->states, /*allow_infinite=*/true, /*strict=*/true);
                const bool inside = (r->plant_lower.array() >= r->domain_lower.array()).all() &&
                                    (r->plant_upper.array() <= r->domain_upper.array()).all();
                if (!inside && r->model.default_mode() < 0) {
                  v->Fail(
                      "the walls reach outside the domain, where no mode is checked to hold: give "
                      "walls inside the domain or a default mode");
                }
              },
          .write =
              [](const Scenario& s, YAML::Emitter* out) {
                const auto [lower, upper] = PlantWalls(s);
                WriteBounds(out, lower, upper);
              },
          .same = [](const Scenario& a,
                     const Scenario& b) { return SameValue(PlantWalls(a), PlantWalls(b)); }};
}

}  // namespace

const ScenarioTable& HybridPlantFields() {
  static const ScenarioTable table(
      {KindField(), WallsField(),
       ModeDifferencesField(&Scenario::plant_model,
                            "where the true plant differs from the planning model: mode name -> "
                            "any of A, B, c, C, d, V, W")});
  return table;
}

ScenarioTable::Field PlantField() {
  return {.key = "plant",
          .meaning = "the true plant: its kind and that kind's fields (below)",
          .default_text = "the planning model, walls = `domain`",
          .read = [](const YamlField* v, const YamlField*,
                     ScenarioReading* r) { HybridPlantFields().Read(v, r); },
          .write =
              [](const Scenario& s, YAML::Emitter* out) {
                *out << YAML::BeginMap;
                HybridPlantFields().Write(s, out);
                *out << YAML::EndMap;
              },
          .same = [](const Scenario& a, const Scenario& b) {
            return HybridPlantFields().FirstDifference(a, b).empty();
          }};
}

}  // namespace hpomdp
