#include "hpomdp/scenario/insertion_plant_format.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"

namespace hpomdp {

namespace {

using Table = TablePlantFormat<InsertionTask>::Table;
using Field = Table::Field;

// A number of the scene's options, its default the scene's.
template <class Get, class Read>
Field Scene(const char* key, const char* meaning, const char* example, Get get, Read read) {
  const InsertionTask defaults;
  return NumberField<Table>({key, meaning, FormatNumber(get(defaults)), example}, get, read);
}

Field HoleCenter() {
  return {.key = "hole_center",
          .meaning = "the hole's centre (x, y) on the wing, at least 1 cm inside its arm",
          .default_text = FormatVector(InsertionSceneOptions().hole_center),
          .example = "[0.5, -18]",
          .read =
              [](const YamlField* v, const YamlField*, InsertionTask* t) {
                if (v != nullptr) t->scene.hole_center = v->Vector(2);
              },
          .write = [](const InsertionTask& t,
                      YAML::Emitter* out) { WriteVector(out, t.scene.hole_center); },
          .same =
              [](const InsertionTask& a, const InsertionTask& b) {
                return SameValue(Eigen::VectorXd(a.scene.hole_center),
                                 Eigen::VectorXd(b.scene.hole_center));
              }};
}

std::vector<Field> Fields() {
  auto scene = [](auto get) {
    return [get](auto& t) -> auto& { return get(t.scene); };
  };
  return {
      Scene("step_period", "the closed loop's step (s): the scene's update period", "0.4",
            scene([](auto& o) -> auto& { return o.step_period; }), ReadPositive),
      Scene("internal_rate", "Bullet's fixed internal rate (Hz)", "2000",
            scene([](auto& o) -> auto& { return o.internal_rate; }), ReadPositive),
      Scene("gear_half_width", "the gear's half width", "0.3",
            scene([](auto& o) -> auto& { return o.gear_half_width; }), ReadPositive),
      Scene("gear_height", "the gear's height", "2.5",
            scene([](auto& o) -> auto& { return o.gear_height; }), ReadPositive),
      Scene("gear_mass", "the gear's mass (kg)", "0.06",
            scene([](auto& o) -> auto& { return o.gear_mass; }), ReadPositive),
      Scene("wing_thickness", "the wing plate's thickness (its top face is z = 0)", "1.2",
            scene([](auto& o) -> auto& { return o.wing_thickness; }), ReadPositive),
      HoleCenter(),
      Scene("hole_clearance", "the hole's clearance on each side of the peg", "0.25",
            scene([](auto& o) -> auto& { return o.hole_clearance; }), ReadPositive),
      Scene("friction", "Coulomb friction between gear and wing", "0.2",
            scene([](auto& o) -> auto& { return o.friction; }), ReadNonNegative),
      Scene("hand_frequency", "the compliant hand's natural frequency (Hz)", "9",
            scene([](auto& o) -> auto& { return o.hand_frequency; }), ReadPositive),
      Scene("hand_damping_ratio", "the compliant hand's damping ratio", "0.9",
            scene([](auto& o) -> auto& { return o.hand_damping_ratio; }), ReadPositive),
      Scene("ramp_fraction", "the fraction of a step over which the hand's target moves", "0.6",
            scene([](auto& o) -> auto& { return o.ramp_fraction; }), ReadPositive),
      Scene("contact_force_threshold", "contact forces below this (N) are not reported", "0.02",
            scene([](auto& o) -> auto& { return o.contact_force_threshold; }), ReadNonNegative),
      Scene("seat_tolerance", "the tip within this of the hole's floor is seated", "0.15",
            scene([](auto& o) -> auto& { return o.seat_tolerance; }), ReadPositive),
      Scene(
          "localization_z", "the tip's height while localizing in the plane", "-0.6",
          [](auto& t) -> auto& { return t.localization_z; },
          [](const YamlField& v) { return v.Double(); }),
      Scene(
          "lift", "phase 2: the lift that clears the wing's top face", "1.5",
          [](auto& t) -> auto& { return t.lift; }, ReadPositive),
      Scene(
          "max_transit_step", "phase 2: the largest move per axis and step above the wing", "0.8",
          [](auto& t) -> auto& { return t.max_transit_step; }, ReadPositive),
      IntegerField<Table>(
          {"descent_steps", "phase 2: the steps of the descent into the hole", "4", "5"},
          [](auto& t) -> auto& { return t.descent_steps; }, 1),
      Scene(
          "press", "phase 2: how far below the hole's floor the hand's target goes", "0.6",
          [](auto& t) -> auto& { return t.press; }, ReadNonNegative),
  };
}

}  // namespace

const InsertionTask& InsertionTaskOf(const Scenario& scenario) {
  const auto* task = std::any_cast<InsertionTask>(&scenario.plant.config);
  if (scenario.plant.kind != "insertion" || task == nullptr) {
    throw std::invalid_argument("scenario '" + scenario.name + "': its plant is of kind '" +
                                scenario.plant.kind + "', not insertion");
  }
  return *task;
}

std::shared_ptr<const TablePlantFormat<InsertionTask>> InsertionPlantFormat() {
  static const auto format = std::make_shared<const TablePlantFormat<InsertionTask>>(
      "insertion",
      "the Bullet scene of the paper's Domain II: a landing gear moved against a wing's edges by a "
      "compliant hand, then inserted into the wing's hole (docs/insertion.md)",
      Table(Fields()), [](const YamlField& plant, const ScenarioReading& s) {
        if (s.states != 2 || s.inputs != 2) {
          plant.Get("kind").Fail(
              "the insertion plant moves in the wing's plane: it needs 2 states and 2 inputs, the "
              "scenario has " +
              std::to_string(s.states) + " and " + std::to_string(s.inputs));
        }
      });
  return format;
}

}  // namespace hpomdp
