#include "hpomdp/scenario/plant_fields.h"

#include <string>
#include <tuple>

#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"
#include "hpomdp/scenario/mode_fields.h"
#include "hpomdp/scenario/plant_format.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp {

namespace {

using Field = ScenarioTable::Field;

Field KindField() {
  return {
      .key = "kind",
      .meaning = "the kind of plant (below)",
      .default_text = "required",
      .read =
          [](const YamlField* v, const YamlField* map, ScenarioReading*) {
            if (map == nullptr) return;     // no plant: the planning model's
            RequiredValue(v, map, "kind");  // `hybrid`: PlantField dispatched on it
          },
      .write = [](const Scenario&, YAML::Emitter* out) { *out << "hybrid"; },
      .same = [](const Scenario& a, const Scenario& b) { return a.plant.kind == b.plant.kind; }};
}

// The true plant's walls (default: the domain). Walls reaching outside the domain need a default
// mode: the regions are only checked to cover the domain.
Field WallsField() {
  return {.key = "walls",
          .meaning =
              "`{lower: [n], upper: [n]}`: after every step the true state is clamped into "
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

// The format of a kind of a scenario that was read (so registered).
const PlantFormat& Format(const std::string& kind) {
  const std::shared_ptr<const PlantFormat> format = FindPlantFormat(kind);
  if (format == nullptr) throw std::logic_error("plant kind '" + kind + "' has no format");
  return *format;
}

// `kind: hybrid` and its fields (HybridPlantFields), or a registered kind and its format's.
void ReadPlant(const YamlField* v, const YamlField*, ScenarioReading* r) {
  if (v == nullptr) return;  // the planning model's, in the domain
  const YamlField kind = v->Get("kind");
  const std::string name = kind.String();
  if (name == "hybrid") return HybridPlantFields().Read(v, r);
  const std::shared_ptr<const PlantFormat> format = FindPlantFormat(name);
  if (format == nullptr) {
    std::string known = "hybrid";
    for (const auto& f : PlantFormats()) known += ", " + f->kind();
    kind.Fail("unknown plant kind '" + name + "' (known: " + known + ")");
  }
  r->plant.kind = name;
  r->plant.config = format->Read(v, *r);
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
          .read = ReadPlant,
          .write =
              [](const Scenario& s, YAML::Emitter* out) {
                *out << YAML::BeginMap;
                if (s.plant.kind == "hybrid") {
                  HybridPlantFields().Write(s, out);
                } else {
                  *out << YAML::Key << "kind" << YAML::Value << s.plant.kind;
                  Format(s.plant.kind).Write(s.plant.config, out);
                }
                *out << YAML::EndMap;
              },
          .same =
              [](const Scenario& a, const Scenario& b) {
                if (a.plant.kind != b.plant.kind) return false;
                if (a.plant.kind == "hybrid")
                  return HybridPlantFields().FirstDifference(a, b).empty();
                return Format(a.plant.kind).FirstDifference(a.plant.config, b.plant.config).empty();
              }};
}

}  // namespace hpomdp
