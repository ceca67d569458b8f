#include "hpomdp/scenario/mode_fields.h"

#include <optional>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"
#include "hpomdp/scenario/scenario_regions.h"

namespace hpomdp {

namespace {

constexpr int kMaxModes = 64;

using Field = ModeTable::Field;

AffineDynamics& Dynamics(ModeSpec& m) { return std::get<AffineDynamics>(m.dynamics); }
const AffineDynamics& Dynamics(const ModeSpec& m) { return std::get<AffineDynamics>(m.dynamics); }
AffineObservation& Observation(ModeSpec& m) { return std::get<AffineObservation>(m.observation); }
const AffineObservation& Observation(const ModeSpec& m) {
  return std::get<AffineObservation>(m.observation);
}

void Write(YAML::Emitter* out, const Eigen::MatrixXd& M) { WriteMatrix(out, M); }
void Write(YAML::Emitter* out, const Eigen::VectorXd& v) { WriteVector(out, v); }

// A matrix or vector of a mode: `get` the member of a ModeSpec; `read` the value at its key;
// `otherwise` what an absent key means without a base (throws for a required one).
template <class Get, class Read, class Otherwise>
Field ModeMember(FieldDoc doc, Get get, Read read, Otherwise otherwise) {
  return {.key = doc.key,
          .meaning = std::move(doc.meaning),
          .default_text = std::move(doc.default_text),
          .example = std::move(doc.example),
          .read =
              [get, read, otherwise](const YamlField* v, const YamlField* map, ModeReading* r) {
                if (v != nullptr) {
                  get(r->mode) = read(*v, *r);
                } else if (r->base != nullptr) {
                  get(r->mode) = get(*r->base);
                } else {
                  get(r->mode) = otherwise(*map, *r);
                }
              },
          .write = [get](const ModeView& m, YAML::Emitter* out) { Write(out, get(*m.mode)); },
          .same = [get](const ModeView& a,
                        const ModeView& b) { return SameValue(get(*a.mode), get(*b.mode)); },
          .written =
              [get](const ModeView& m) {
                return m.base == nullptr || !SameValue(get(*m.mode), get(*m.base));
              }};
}

// The identity (when square), else a missing required key.
auto IdentityIfSquare(const char* key, int ModeReading::*rows, int ModeReading::*cols) {
  return [key, rows, cols](const YamlField& map, const ModeReading& r) -> Eigen::MatrixXd {
    if (r.*rows != r.*cols) map.Fail("missing required key '" + std::string(key) + "'");
    return Eigen::MatrixXd::Identity(r.*rows, r.*cols);
  };
}

std::vector<Field> DynamicsAndObservation() {
  auto matrix = [](int ModeReading::*rows, int ModeReading::*cols) {
    return [rows, cols](const YamlField& v, const ModeReading& r) {
      return v.Matrix(r.*rows, r.*cols);
    };
  };
  auto vector = [](int ModeReading::*size) {
    return [size](const YamlField& v, const ModeReading& r) { return v.Vector(r.*size); };
  };
  auto zeros = [](int ModeReading::*size) {
    return [size](const YamlField&, const ModeReading& r) {
      return Eigen::VectorXd::Zero(r.*size).eval();
    };
  };
  constexpr auto n = &ModeReading::states, m = &ModeReading::inputs, k = &ModeReading::outputs;
  return {
      ModeMember(
          {"A", "n x n: the dynamics x+ = A x + B u + c + v", "I", "1.5"},
          [](auto& s) -> auto& { return Dynamics(s).A; }, matrix(n, n),
          [](const YamlField&, const ModeReading& r) {
            return Eigen::MatrixXd::Identity(r.states, r.states).eval();
          }),
      ModeMember(
          {"B", "n x m", "I when n = m, else required", "0.5"},
          [](auto& s) -> auto& { return Dynamics(s).B; }, matrix(n, m),
          IdentityIfSquare("B", n, m)),
      ModeMember(
          {"c", "n", "0", "[0.1, 0]"}, [](auto& s) -> auto& { return Dynamics(s).c; }, vector(n),
          zeros(n)),
      ModeMember(
          {"C", "k x n: the observation z = C x + d + w", "I when k = n, else required",
           "[[1, 0], [0.5, 1]]"},
          [](auto& s) -> auto& { return Observation(s).C; }, matrix(k, n),
          IdentityIfSquare("C", k, n)),
      ModeMember(
          {"d", "k", "0", "[0.5, 0]"}, [](auto& s) -> auto& { return Observation(s).d; }, vector(k),
          zeros(k)),
      ModeMember(
          {"V", "n x n, PSD: the process noise v ~ N(0, V)", "0", "0.01"},
          [](auto& s) -> auto& { return s.V; },
          [](const YamlField& v, const ModeReading& r) {
            return ReadCovariance(v, r.states, false);
          },
          [](const YamlField&, const ModeReading& r) {
            return Eigen::MatrixXd::Zero(r.states, r.states).eval();
          }),
      ModeMember(
          {"W", "k x k, PD: the observation noise w ~ N(0, W)", "required", "[0.02, 15]"},
          [](auto& s) -> auto& { return s.W; },
          [](const YamlField& v, const ModeReading& r) {
            return ReadCovariance(v, r.outputs, true);
          },
          [](const YamlField& map, const ModeReading& r) {
            return ReadCovariance(map.Get("W"), r.outputs, true);
          }),
  };
}

bool SameRegion(const std::optional<GuardSet>& a, const std::optional<GuardSet>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  if (a->kind() != b->kind() || a->Describe() != b->Describe()) return false;
  if (a->kind() == GuardKind::kPolytope) {
    return SameValue(a->A(), b->A()) && SameValue(a->b(), b->b());
  }
  if (a->kind() == GuardKind::kBox) {
    return SameValue(a->lower(), b->lower()) && SameValue(a->upper(), b->upper());
  }
  return true;
}

Field NameField() {
  return {
      .key = "name",
      .meaning = "text, unique",
      .default_text = "required",
      .read =
          [](const YamlField* v, const YamlField* map, ModeReading* r) {
            const YamlField& name = RequiredValue(v, map, "name");
            r->mode.name = name.String();
            if (r->mode.name.empty()) name.Fail("a mode's name must not be empty");
          },
      .write = [](const ModeView& m, YAML::Emitter* out) { *out << m.mode->name; },
      .same = [](const ModeView& a, const ModeView& b) { return a.mode->name == b.mode->name; }};
}

Field RegionField() {
  return {.key = "region",
          .meaning = "where the mode is active (its guard: G(q', q) = region(q))",
          .default_text = "none: the default mode",
          .example = "{box: {lower: [-.inf, -.inf], upper: [-1.95, .inf]}}",
          .read =
              [](const YamlField* v, const YamlField*, ModeReading* r) {
                if (v != nullptr) r->mode.region = ReadRegion(*v, r->states);
              },
          .write = [](const ModeView& m, YAML::Emitter* out) { WriteRegion(out, *m.mode->region); },
          .same = [](const ModeView& a,
                     const ModeView& b) { return SameRegion(a.mode->region, b.mode->region); },
          .written = [](const ModeView& m) { return m.mode->region.has_value(); }};
}

ModeSpec EmptyAffineMode() {
  ModeSpec mode;
  mode.dynamics = AffineDynamics{};
  mode.observation = AffineObservation{};
  return mode;
}

// HybridModel's own checks, should one remain that the reader did not make, at `at`.
HybridModel MakeModel(const YamlField& at, const ScenarioReading& r, std::vector<ModeSpec> modes) {
  try {
    return HybridModel(r.states, r.inputs, r.outputs, std::move(modes));
  } catch (const std::invalid_argument& e) {
    at.Fail(e.what());
  }
}

// The mode `item` of `list` (q-th), checked against the modes before it.
ModeSpec ReadPlanningMode(const YamlField& item, const ScenarioReading& r,
                          const std::vector<ModeSpec>& before, int* default_mode) {
  ModeReading mode{EmptyAffineMode(), r.states, r.inputs, r.outputs, nullptr};
  PlanningModeFields().Read(&item, &mode);
  const int q = static_cast<int>(before.size());
  for (int p = 0; p < q; ++p) {
    if (before[p].name == mode.mode.name) {
      item.Get("name").Fail("mode name '" + mode.mode.name + "' is also modes[" +
                            std::to_string(p) + "]'s");
    }
  }
  if (!mode.mode.region) {
    if (*default_mode >= 0) {
      item.Fail("a second mode without a region: modes[" + std::to_string(*default_mode) + "] ('" +
                before[*default_mode].name + "') is already the default mode");
    }
    *default_mode = q;
  }
  return std::move(mode.mode);
}

void ReadModes(const YamlField* v, const YamlField* map, ScenarioReading* r) {
  const YamlField& list = RequiredValue(v, map, "modes");
  const int count = list.Size();
  if (count < 1 || count > kMaxModes) {
    list.Fail("expected 1 to " + std::to_string(kMaxModes) + " modes, got " +
              std::to_string(count));
  }
  std::vector<ModeSpec> modes;
  std::vector<YamlField> region_fields;  // where an overlap or a gap is reported
  int default_mode = -1;
  for (int q = 0; q < count; ++q) {
    const YamlField item = list.Item(q);
    modes.push_back(ReadPlanningMode(item, *r, modes, &default_mode));
    region_fields.push_back(item.Has("region") ? item.Get("region") : item);
  }
  CheckRegions(list, modes, region_fields, r->domain_lower, r->domain_upper);
  r->model = MakeModel(list, *r, std::move(modes));
  r->plant_model = r->model;
  r->estimator_model = r->model;
}

bool SameModels(const HybridModel& a, const HybridModel& b, const ModeTable& table) {
  if (a.num_modes() != b.num_modes() || a.edges() != b.edges() ||
      a.default_mode() != b.default_mode()) {
    return false;
  }
  for (int q = 0; q < a.num_modes(); ++q) {
    if (!table.FirstDifference({&a.mode(q), nullptr}, {&b.mode(q), nullptr}).empty()) return false;
  }
  return true;
}

// The mode names of `model`, the keys of a map of differences.
std::vector<std::string> ModeNames(const HybridModel& model) {
  std::vector<std::string> names;
  for (int q = 0; q < model.num_modes(); ++q) names.push_back(model.mode_name(q));
  return names;
}

bool Differs(const HybridModel& model, const HybridModel& base, int q) {
  return !ModeDifferenceFields().FirstDifference({&model.mode(q)}, {&base.mode(q)}).empty();
}

}  // namespace

const ModeTable& PlanningModeFields() {
  static const ModeTable table = [] {
    std::vector<Field> fields = {NameField()};
    for (Field& f : DynamicsAndObservation()) fields.push_back(std::move(f));
    fields.push_back(RegionField());
    return ModeTable(std::move(fields));
  }();
  return table;
}

const ModeTable& ModeDifferenceFields() {
  static const ModeTable table(DynamicsAndObservation());
  return table;
}

ScenarioTable::Field ModesField() {
  return {
      .key = "modes",
      .meaning = "the planning model's modes, a list (below)",
      .default_text = "required",
      .read = ReadModes,
      .write =
          [](const Scenario& s, YAML::Emitter* out) {
            *out << YAML::BeginSeq;
            for (int q = 0; q < s.model.num_modes(); ++q) {
              *out << YAML::BeginMap;
              PlanningModeFields().Write({&s.model.mode(q), nullptr}, out);
              *out << YAML::EndMap;
            }
            *out << YAML::EndSeq;
          },
      .same = [](const Scenario& a,
                 const Scenario& b) { return SameModels(a.model, b.model, PlanningModeFields()); }};
}

ScenarioTable::Field ModeDifferencesField(HybridModel Scenario::*model, std::string meaning) {
  return {.key = "modes",
          .meaning = std::move(meaning),
          .default_text = "none: the planning model's",
          .example = "{wall_left: {B: 0.5}}",
          .read =
              [model](const YamlField* v, const YamlField* map, ScenarioReading* r) {
                if (v == nullptr) return;
                v->ExpectKeys(ModeNames(r->model));
                std::vector<ModeSpec> modes;
                for (int q = 0; q < r->model.num_modes(); ++q) modes.push_back(r->model.mode(q));
                for (const std::string& name : v->Keys()) {
                  const int q = r->model.FindMode(name);
                  ModeReading mode{EmptyAffineMode(), r->states, r->inputs, r->outputs, &modes[q]};
                  const YamlField change = v->Get(name);
                  ModeDifferenceFields().Read(&change, &mode);
                  mode.mode.name = modes[q].name;
                  mode.mode.region = modes[q].region;
                  modes[q] = std::move(mode.mode);
                }
                r->*model = MakeModel(*map, *r, std::move(modes));
              },
          .write =
              [model](const Scenario& s, YAML::Emitter* out) {
                *out << YAML::BeginMap;
                for (int q = 0; q < s.model.num_modes(); ++q) {
                  if (!Differs(s.*model, s.model, q)) continue;
                  *out << YAML::Key << s.model.mode_name(q) << YAML::Value << YAML::BeginMap;
                  ModeDifferenceFields().Write({&(s.*model).mode(q), &s.model.mode(q)}, out);
                  *out << YAML::EndMap;
                }
                *out << YAML::EndMap;
              },
          .same =
              [model](const Scenario& a, const Scenario& b) {
                return SameModels(a.*model, b.*model, ModeDifferenceFields());
              },
          .written =
              [model](const Scenario& s) {
                for (int q = 0; q < s.model.num_modes(); ++q) {
                  if (Differs(s.*model, s.model, q)) return true;
                }
                return false;
              }};
}

}  // namespace hpomdp
