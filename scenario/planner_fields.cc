#include "hpomdp/scenario/planner_fields.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"
#include "hpomdp/scenario/region_mass_fields.h"
#include "hpomdp/scenario/scenario_limits.h"

namespace hpomdp {

namespace {

using Field = ScenarioTable::Field;

// A weight of the cost that the file gives as a number w (w I).
Field ScalarWeight(FieldDoc doc, Eigen::MatrixXd DirectProblemOptions::*member) {
  const std::string key = doc.key;
  return {.key = doc.key,
          .meaning = std::move(doc.meaning),
          .default_text = FormatNumber((DirectProblemOptions().*member)(0, 0)),
          .example = std::move(doc.example),
          .read =
              [member](const YamlField* v, const YamlField*, ScenarioReading* r) {
                if (v != nullptr)
                  r->planner.*member = Eigen::MatrixXd::Constant(1, 1, ReadNonNegative(*v));
              },
          .write =
              [member, key](const Scenario& s, YAML::Emitter* out) {
                const Eigen::MatrixXd& w = s.planner.*member;
                if (w.rows() != 1 || w.cols() != 1) {
                  throw std::invalid_argument(
                      "WriteScenario: planner." + key + " is " + std::to_string(w.rows()) + "x" +
                      std::to_string(w.cols()) + "; the file format has a number (w I)");
                }
                WriteNumber(out, w(0, 0));
              },
          .same =
              [member](const Scenario& a, const Scenario& b) {
                return SameValue(a.planner.*member, b.planner.*member);
              }};
}

Field CostMatrix(FieldDoc doc, Eigen::MatrixXd DirectProblemOptions::*member, bool definite,
                 int ScenarioReading::*size) {
  const std::string key = doc.key;
  return {
      .key = doc.key,
      .meaning = std::move(doc.meaning),
      .default_text = std::move(doc.default_text),
      .example = std::move(doc.example),
      .read =
          [=](const YamlField* v, const YamlField* map, ScenarioReading* r) {
            r->planner.*member = ReadCovariance(RequiredValue(v, map, key), r->*size, definite);
          },
      .write = [=](const Scenario& s, YAML::Emitter* out) { WriteMatrix(out, s.planner.*member); },
      .same = [=](const Scenario& a,
                  const Scenario& b) { return SameValue(a.planner.*member, b.planner.*member); }};
}

void CheckSegments(const YamlField* map, ScenarioReading* r) {
  if (r->planner.horizon % r->planner.num_segments == 0) return;
  const std::optional<YamlField> horizon = map->Find("horizon");
  (horizon ? *horizon : *map)
      .Fail("horizon " + std::to_string(r->planner.horizon) + " is not a multiple of " +
            std::to_string(r->planner.num_segments) + " segments");
}

}  // namespace

ScenarioTable::Field PlannerSection() {
  return SectionField<ScenarioTable>(
      "planner", "costs and the direct planner (below)",
      {CostMatrix({"Q", "n x n PSD state cost", "required", "0.6"}, &DirectProblemOptions::Q, false,
                  &ScenarioReading::states),
       CostMatrix({"R", "m x m PD control cost", "required", "[10, 12]"}, &DirectProblemOptions::R,
                  true, &ScenarioReading::inputs),
       ScalarWeight({"Q_T", "terminal cost weight (a number: `Q_T I`)", "", "5000"},
                    &DirectProblemOptions::Q_T),
       ScalarWeight({"Lambda", "terminal covariance weight (a number)", "", "1e6"},
                    &DirectProblemOptions::Lambda),
       IntegerField<ScenarioTable>(
           {"horizon", "steps planned", "", "25"},
           [](auto& s) -> auto& { return s.planner.horizon; }, 1, kMaxScenarioHorizon),
       IntegerField<ScenarioTable>(
           {"segments", "direct-transcription segments (`horizon` a multiple of it)", "", "4"},
           [](auto& s) -> auto& { return s.planner.num_segments; }, 1, kMaxScenarioSegments),
       NumberField<ScenarioTable>(
           {"replan_threshold",
            "replan when the belief deviates from the plan by more than this (the paper's "
            "delta, state units)",
            "", "1.5"},
           [](auto& s) -> auto& { return s.replan_threshold; }, ReadPositive),
       NumberField<ScenarioTable>(
           {"epsilon", "the probability of a transition without an edge (eq. 4), in [0, 1)", "",
            "1e-5"},
           [](auto& s) -> auto& { return s.epsilon; },
           [](const YamlField& v) {
             const double epsilon = ReadNonNegative(v);
             if (epsilon >= 1) v.Fail("must be below 1");
             return epsilon;
           }),
       RegionMassField(&Scenario::planner_region_mass, true)},
      true, [](const YamlField* map, ScenarioReading* r) {
        if (map != nullptr) CheckSegments(map, r);
      });
}

namespace {

Field ModeGoalMethodField() {
  return {
      .key = "method",
      .meaning =
          "`exact` (exact confidences, minimized by DE) or `sampled` (the paper's "
          "samples + RBF)",
      .default_text = "exact",
      .example = "sampled",
      .read =
          [](const YamlField* v, const YamlField*, ScenarioReading* r) {
            if (v == nullptr) return;
            const std::string method = v->String();
            if (method != "exact" && method != "sampled") {
              v->Fail("unknown method '" + method + "' (exact, sampled)");
            }
            r->hierarchical.goals.method = method == "exact" ? ModeGoalMethod::kExactConfidence
                                                             : ModeGoalMethod::kSampledInterpolated;
          },
      .write =
          [](const Scenario& s, YAML::Emitter* out) {
            *out << (s.hierarchical.goals.method == ModeGoalMethod::kExactConfidence ? "exact"
                                                                                     : "sampled");
          },
      .same =
          [](const Scenario& a, const Scenario& b) {
            return a.hierarchical.goals.method == b.hierarchical.goals.method;
          }};
}

// Algorithm 1's confidence covariance; an absent key is the termination test's covariance
// (max_covariance I), read before.
Field ConfidenceCovarianceField() {
  return {
      .key = "confidence_covariance",
      .meaning = "the covariance of the belief whose mode confidence is mapped",
      .default_text = "`max_covariance I`",
      .example = "2",
      .read =
          [](const YamlField* v, const YamlField*, ScenarioReading* r) {
            Eigen::MatrixXd& c = r->hierarchical.goals.confidence_covariance;
            c = v != nullptr
                    ? ReadCovariance(*v, r->states, true)
                    : (r->max_covariance * Eigen::MatrixXd::Identity(r->states, r->states)).eval();
          },
      .write =
          [](const Scenario& s, YAML::Emitter* out) {
            // The planner's empty default written as what it means: I.
            const Eigen::MatrixXd& c = s.hierarchical.goals.confidence_covariance;
            const int n = s.model.num_states();
            WriteMatrix(out, c.size() == 0 ? Eigen::MatrixXd::Identity(n, n) : c);
          },
      .same =
          [](const Scenario& a, const Scenario& b) {
            return SameValue(a.hierarchical.goals.confidence_covariance,
                             b.hierarchical.goals.confidence_covariance);
          }};
}

// One side of Algorithm 1's search box (both or neither; checked by the section).
Field SearchBoxSide(const char* key, Eigen::VectorXd ModeGoalOptions::*side) {
  return {.key = key,
          .meaning = "the search box",
          .default_text = "the domain",
          .read =
              [side](const YamlField* v, const YamlField*, ScenarioReading* r) {
                if (v != nullptr) r->hierarchical.goals.*side = v->Vector(r->states);
              },
          .write = [side](const Scenario& s,
                          YAML::Emitter* out) { WriteVector(out, s.hierarchical.goals.*side); },
          .same =
              [side](const Scenario& a, const Scenario& b) {
                return SameValue(a.hierarchical.goals.*side, b.hierarchical.goals.*side);
              },
          .written = [side](const Scenario& s) { return (s.hierarchical.goals.*side).size() > 0; }};
}

void CheckSearchBox(const YamlField* map, ScenarioReading* r) {
  if (map == nullptr) return;
  const ModeGoalOptions& g = r->hierarchical.goals;
  if (map->Has("lower") != map->Has("upper")) map->Fail("give both lower and upper, or neither");
  for (Eigen::Index i = 0; i < g.lower.size(); ++i) {
    if (!(g.lower(i) < g.upper(i))) {
      map->Get("upper").Fail("upper[" + std::to_string(i) + "] = " + FormatNumber(g.upper(i)) +
                             " is not above lower[" + std::to_string(i) +
                             "] = " + FormatNumber(g.lower(i)));
    }
  }
}

// The point flat minima are resolved toward; an absent key is the goal, read before.
Field TieBreakPointField() {
  return {.key = "tie_break_point",
          .meaning = "flat minima are resolved toward this point",
          .default_text = "`goal.point`",
          .example = "[0.1, 0.1]",
          .read =
              [](const YamlField* v, const YamlField*, ScenarioReading* r) {
                r->hierarchical.goals.tie_break_point =
                    v != nullptr ? v->Vector(r->states) : r->goal;
              },
          .write =
              [](const Scenario& s, YAML::Emitter* out) {
                // The planner's empty default written as what it means: the search box's centre.
                const ModeGoalOptions& g = s.hierarchical.goals;
                const bool box = g.lower.size() > 0;
                const Eigen::VectorXd centre =
                    0.5 * (box ? Eigen::VectorXd(g.lower + g.upper)
                               : Eigen::VectorXd(s.domain_lower + s.domain_upper));
                WriteVector(out, g.tie_break_point.size() == 0 ? centre : g.tie_break_point);
              },
          .same =
              [](const Scenario& a, const Scenario& b) {
                return SameValue(a.hierarchical.goals.tie_break_point,
                                 b.hierarchical.goals.tie_break_point);
              }};
}

Field ModeGoalsSection() {
  auto goals = [](auto get) {
    return [get](auto& s) -> auto& { return get(s.hierarchical.goals); };
  };
  Field section = SectionField<ScenarioTable>(
      "mode_goals", "Algorithm 1 (below)",
      {ModeGoalMethodField(),
       ConfidenceCovarianceField(),
       SearchBoxSide("lower", &ModeGoalOptions::lower),
       SearchBoxSide("upper", &ModeGoalOptions::upper),
       TieBreakPointField(),
       NumberField<ScenarioTable>(
           {"tie_tolerance", "the cost tolerance of that resolution", "", "1e-2"},
           goals([](auto& g) -> auto& { return g.tie_tolerance; }), ReadNonNegative),
       IntegerField<ScenarioTable>(
           {"population", "differential evolution's population (at least 5)", "", "25"},
           goals([](auto& g) -> auto& { return g.population; }), 5),
       IntegerField<ScenarioTable>(
           {"generations", "differential evolution's generations (at least 1)", "", "90"},
           goals([](auto& g) -> auto& { return g.generations; }), 1),
       {.key = "seed",
        .meaning = "DE's (and the samples') seed, an integer in [0, 2^53]",
        .default_text = std::to_string(ModeGoalOptions().seed),
        .example = "7",
        .read =
            [](const YamlField* v, const YamlField*, ScenarioReading* r) {
              if (v) r->hierarchical.goals.seed = ReadSeed(*v);
            },
        .write = [](const Scenario& s, YAML::Emitter* out) { *out << s.hierarchical.goals.seed; },
        .same =
            [](const Scenario& a, const Scenario& b) {
              return a.hierarchical.goals.seed == b.hierarchical.goals.seed;
            }},
       IntegerField<ScenarioTable>({"samples", "`sampled`: the number of points", "", "500"},
                                   goals([](auto& g) -> auto& { return g.samples; }), 1),
       NumberField<ScenarioTable>(
           {"rbf_shape", "`sampled`: the RBF's shape (0: from the spacing)", "", "0.5"},
           goals([](auto& g) -> auto& { return g.rbf_shape; }), ReadNonNegative),
       NumberField<ScenarioTable>({"rbf_smoothing", "`sampled`: the RBF's smoothing", "", "1e-2"},
                                  goals([](auto& g) -> auto& { return g.rbf_smoothing; }),
                                  ReadNonNegative)},
      false, CheckSearchBox);
  section.example = "{lower: [-2, -2], upper: [10, 10]}";
  return section;
}

void CheckLegs(const YamlField* map, ScenarioReading* r) {
  if (map == nullptr) return;
  const HierarchicalPlannerOptions& h = r->hierarchical;
  const int horizon = h.leg_horizon > 0 ? h.leg_horizon : r->planner.horizon;
  const int segments = h.leg_segments > 0 ? h.leg_segments : r->planner.num_segments;
  if (horizon % segments != 0) {
    map->Fail("leg horizon " + std::to_string(horizon) + " is not a multiple of " +
              std::to_string(segments) + " leg segments");
  }
}

}  // namespace

ScenarioTable::Field HierarchicalSection() {
  auto h = [](auto get) {
    return [get](auto& s) -> auto& { return get(s.hierarchical); };
  };
  return SectionField<ScenarioTable>(
      "hierarchical", "the hierarchical planner's settings (below)",
      {IntegerField<ScenarioTable>({"leg_horizon", "horizon of a leg (0: the planner's)", "", "9"},
                                   h([](auto& o) -> auto& { return o.leg_horizon; }), 0,
                                   kMaxScenarioHorizon),
       IntegerField<ScenarioTable>(
           {"leg_segments", "segments of a leg (0: the planner's)", "", "2"},
           h([](auto& o) -> auto& { return o.leg_segments; }), 0, kMaxScenarioSegments),
       IntegerField<ScenarioTable>(
           {"max_candidates", "at most this many candidate mode sequences (shortest first)", "",
            "64"},
           h([](auto& o) -> auto& { return o.sequences.max_candidates; }), 1),
       IntegerField<ScenarioTable>(
           {"max_intermediate_modes",
            "at most this many intermediate modes per candidate (-1: no limit)", "", "2"},
           h([](auto& o) -> auto& { return o.sequences.max_intermediate_modes; }), -1),
       NumberField<ScenarioTable>(
           {"length_penalty", "footnote 1: added to a candidate's score per intermediate mode", "",
            "0.1"},
           h([](auto& o) -> auto& { return o.length_penalty; }), ReadNonNegative),
       NumberField<ScenarioTable>(
           {"ranking_tolerance", "scores within this of the best are tied; the lowest cost wins",
            "", "1e-2"},
           h([](auto& o) -> auto& { return o.ranking_tolerance; }), ReadNonNegative),
       ModeGoalsSection()},
      false, CheckLegs);
}

}  // namespace hpomdp
