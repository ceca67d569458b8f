#include "hpomdp/scenario/start_fields.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp {

namespace {

constexpr int kMaxComponents = 16;
// Weights and given mode probabilities sum to 1 to this tolerance.
constexpr double kSumTolerance = 1e-6;
// A drawn true start needs the start belief to have this much mass inside the plant's walls.
constexpr double kMinDrawMass = 0.01;

bool InBox(const Eigen::VectorXd& x, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  return (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all();
}

void CheckInDomain(const YamlField& f, const Scenario& s, const Eigen::VectorXd& x,
                   const char* what) {
  if (!InBox(x, s.domain_lower, s.domain_upper)) {
    f.Fail(std::string(what) + " " + FormatVector(x) + " is outside the domain");
  }
  const auto [lower, upper] = EstimatorLimits(s);
  if (!InBox(x, lower, upper)) {
    f.Fail(std::string(what) + " " + FormatVector(x) + " is outside the estimator's limits");
  }
}

// One Gaussian of the start belief: `mean` inside the domain, `covariance` positive definite.
StartComponent ReadComponent(const YamlField& f, const ScenarioReading& s, bool weighted) {
  f.ExpectKeys(weighted ? std::vector<std::string>{"weight", "mean", "covariance"}
                        : std::vector<std::string>{"mean", "covariance", "components",
                                                   "mode_probabilities"});
  const int n = s.states;
  StartComponent c;
  if (weighted) c.weight = ReadPositive(f.Get("weight"));
  c.mean = f.Get("mean").Vector(n);
  CheckInDomain(f.Get("mean"), s, c.mean, "the belief mean");
  c.covariance = ReadCovariance(f.Get("covariance"), n, true);
  return c;
}

// A mixture's components; belief_mean and belief_covariance become the mixture's moments.
void ReadComponents(const YamlField& list, ScenarioReading* s) {
  const int count = list.Size();
  if (count < 1 || count > kMaxComponents) {
    list.Fail("expected 1 to " + std::to_string(kMaxComponents) + " components, got " +
              std::to_string(count));
  }
  double sum = 0;
  for (int l = 0; l < count; ++l) {
    s->belief_components.push_back(ReadComponent(list.Item(l), *s, true));
    sum += s->belief_components.back().weight;
  }
  if (std::abs(sum - 1) > kSumTolerance) {
    list.Fail("the weights sum to " + FormatNumber(sum) + ", not 1");
  }
  const HybridBelief mixture = StartComponents(*s);
  s->belief_mean = mixture.MixtureMean();
  s->belief_covariance = mixture.MixtureCovariance();
}

// `derived`, or a map from mode names to probabilities (modes not named: 0) that sum to 1.
void ReadModeProbabilities(const YamlField& f, ScenarioReading* s) {
  if (f.is_scalar() && f.String() == "derived") return;
  if (!f.is_map()) f.Fail("expected 'derived' or a map from mode names to probabilities");
  std::vector<std::string> names;
  for (int q = 0; q < s->model.num_modes(); ++q) names.push_back(s->model.mode_name(q));
  f.ExpectKeys(names);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(s->model.num_modes());
  for (const std::string& name : f.Keys()) {
    p(s->model.FindMode(name)) = ReadNonNegative(f.Get(name));
  }
  if (std::abs(p.sum() - 1) > kSumTolerance) {
    f.Fail("the mode probabilities sum to " + FormatNumber(p.sum()) + ", not 1");
  }
  s->start_mode_probabilities = p;
}

// The start belief: {mean, covariance} or {components}, and its mode probabilities; its most
// likely mode may not be the goal mode.
void ReadStartBelief(const YamlField* v, const YamlField* map, ScenarioReading* s) {
  const YamlField& f = RequiredValue(v, map, "belief");
  if (const auto list = f.Find("components")) {
    f.ExpectKeys({"components", "mode_probabilities"});
    ReadComponents(*list, s);
  } else {
    const StartComponent c = ReadComponent(f, *s, false);
    s->belief_mean = c.mean;
    s->belief_covariance = c.covariance;
  }
  const auto given = f.Find("mode_probabilities");
  if (given) ReadModeProbabilities(*given, s);
  const int goal = s->model.FindMode(s->hierarchical.goal_mode);
  int most_likely = 0;
  try {
    most_likely = StartBelief(*s).MostLikelyMode();
  } catch (const std::invalid_argument& e) {
    f.Fail(e.what());
  }
  if (most_likely == goal) {
    (s->start_mode_probabilities.size() > 0 ? *given : f)
        .Fail("the start belief's most likely mode is the goal mode '" + s->hierarchical.goal_mode +
              "'");
  }
}

void WriteStartBelief(const Scenario& s, YAML::Emitter* out) {
  *out << YAML::BeginMap;
  if (s.belief_components.empty()) {
    *out << YAML::Key << "mean" << YAML::Value;
    WriteVector(out, s.belief_mean);
    *out << YAML::Key << "covariance" << YAML::Value;
    WriteMatrix(out, s.belief_covariance);
  } else {
    *out << YAML::Key << "components" << YAML::Value << YAML::BeginSeq;
    for (const StartComponent& c : s.belief_components) {
      *out << YAML::Flow << YAML::BeginMap << YAML::Key << "weight" << YAML::Value;
      WriteNumber(out, c.weight);
      *out << YAML::Key << "mean" << YAML::Value;
      WriteVector(out, c.mean);
      *out << YAML::Key << "covariance" << YAML::Value;
      WriteMatrix(out, c.covariance);
      *out << YAML::EndMap;
    }
    *out << YAML::EndSeq;
  }
  *out << YAML::Key << "mode_probabilities" << YAML::Value;
  if (s.start_mode_probabilities.size() == 0) {
    *out << "derived";
  } else {
    *out << YAML::Flow << YAML::BeginMap;
    for (int q = 0; q < s.model.num_modes(); ++q) {
      if (s.start_mode_probabilities(q) == 0) continue;
      *out << YAML::Key << s.model.mode_name(q) << YAML::Value;
      WriteNumber(out, s.start_mode_probabilities(q));
    }
    *out << YAML::EndMap;
  }
  *out << YAML::EndMap;
}

bool SameStartBelief(const Scenario& a, const Scenario& b) {
  if (!SameValue(a.belief_mean, b.belief_mean) ||
      !SameValue(a.belief_covariance, b.belief_covariance) ||
      !SameValue(a.start_mode_probabilities, b.start_mode_probabilities) ||
      a.belief_components.size() != b.belief_components.size()) {
    return false;
  }
  for (std::size_t l = 0; l < a.belief_components.size(); ++l) {
    const StartComponent &x = a.belief_components[l], &y = b.belief_components[l];
    if (x.weight != y.weight || !SameValue(x.mean, y.mean) ||
        !SameValue(x.covariance, y.covariance)) {
      return false;
    }
  }
  return true;
}

// `drawn`: the plant's state before each run draws its own; the start belief needs enough mass
// inside the walls.
void ReadDrawnTrueStart(const YamlField& f, ScenarioReading* s) {
  const auto [lower, upper] = PlantWalls(*s);
  s->draw_true_start = true;
  s->true_start = s->belief_mean.cwiseMax(lower).cwiseMin(upper);
  const double mass = StartMassInBox(*s, lower, upper);
  if (!(mass >= kMinDrawMass)) {
    f.Fail("the start belief has " + FormatNumber(mass) +
           " of its mass inside the plant's walls; drawing a true start needs at least " +
           FormatNumber(kMinDrawMass));
  }
}

// The true start: a point (inside the domain and the plant's walls, not in the goal mode), or
// `drawn` per run from the start belief.
void ReadTrueStart(const YamlField* v, const YamlField* map, ScenarioReading* s) {
  const YamlField& f = RequiredValue(v, map, "true_state");
  if (f.is_scalar() && f.String() == "drawn") return ReadDrawnTrueStart(f, s);
  const int n = s->states;
  try {
    s->true_start = f.Vector(n);
  } catch (const YamlFileError&) {
    if (f.is_scalar()) {
      f.Fail("expected a list of " + std::to_string(n) + " numbers or 'drawn', got '" + f.String() +
             "'");
    }
    throw;
  }
  const auto [lower, upper] = PlantWalls(*s);
  if (!InBox(s->true_start, s->domain_lower, s->domain_upper)) {
    f.Fail("the true start " + FormatVector(s->true_start) + " is outside the domain");
  }
  if (!InBox(s->true_start, lower, upper)) {
    f.Fail("the true start " + FormatVector(s->true_start) + " is outside the plant's walls");
  }
  int true_mode = -1;
  try {
    true_mode = s->model.ActiveMode(s->true_start);
  } catch (const std::runtime_error&) {
    f.Fail("the true start is in no mode's region and there is no default mode");
  }
  if (true_mode == s->model.FindMode(s->hierarchical.goal_mode)) {
    f.Fail("the true start is in the goal mode '" + s->hierarchical.goal_mode + "'");
  }
}

}  // namespace

ScenarioTable::Field StartBeliefField() {
  return {.key = "belief",
          .meaning = "the initial belief, one Gaussian or a mixture, and its mode probabilities",
          .default_text = "required",
          .example = "{mean: [6, 5], covariance: 11.5}",
          .read = ReadStartBelief,
          .write = WriteStartBelief,
          .same = SameStartBelief};
}

ScenarioTable::Field TrueStartField() {
  return {.key = "true_state",
          .meaning = "the true start: a point, fixed for every run, or `drawn` per run",
          .default_text = "required",
          .example = "[3.5, 2.5]",
          .read = ReadTrueStart,
          .write =
              [](const Scenario& s, YAML::Emitter* out) {
                if (s.draw_true_start) {
                  *out << "drawn";
                } else {
                  WriteVector(out, s.true_start);
                }
              },
          .same =
              [](const Scenario& a, const Scenario& b) {
                return a.draw_true_start == b.draw_true_start &&
                       SameValue(a.true_start, b.true_start);
              }};
}

}  // namespace hpomdp
