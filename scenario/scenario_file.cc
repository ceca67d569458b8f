#include "hpomdp/scenario/scenario_file.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "hpomdp/scenario/scenario_regions.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Sizes above these are refused: the format is for problems a planner can solve, and a fuzzed
// file must not allocate without bound.
constexpr int kMaxDimension = 64;
constexpr int kMaxModes = 64;
constexpr int kMaxComponents = 16;
// Samples and lattice points of a region-mass estimator: each mass evaluation costs this many, and
// the loader evaluates the start belief's (components x modes) masses.
constexpr int kMaxSamples = 10000;
// Weights and given mode probabilities sum to 1 to this tolerance.
constexpr double kSumTolerance = 1e-6;
// A drawn true start needs the start belief to have this much mass inside the plant's walls.
constexpr double kMinDrawMass = 0.01;

// The scenario's name when the file gives none: the file name without folder and extension.
std::string ScenarioNameOf(const std::string& file) {
  std::string name = file.substr(file.find_last_of('/') + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

struct Dimensions {
  int n = 0, m = 0, k = 0;
};

// A symmetric matrix, positive definite (`definite`) or semidefinite, to the relative tolerance of
// HybridModel's own check.
void CheckCovariance(const YamlField& f, const Eigen::MatrixXd& M, bool definite) {
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  const double asymmetry = (M - M.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-10 * scale) {
    f.Fail("not symmetric (largest |M - M'| entry " + FormatNumber(asymmetry) + ")");
  }
  const double smallest =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (definite ? !(smallest > 1e-10 * scale) : smallest < -1e-10 * scale) {
    f.Fail(std::string(definite ? "not positive definite" : "not positive semidefinite") +
           " (smallest eigenvalue " + FormatNumber(smallest) + ")");
  }
}

Eigen::MatrixXd ReadCovariance(const YamlField& f, int n, bool definite) {
  const Eigen::MatrixXd M = f.Matrix(n, n);
  CheckCovariance(f, M, definite);
  return M;
}

double ReadPositive(const YamlField& f) {
  const double v = f.Double();
  if (!(v > 0)) f.Fail("must be > 0, got " + FormatNumber(v));
  return v;
}

double ReadNonNegative(const YamlField& f) {
  const double v = f.Double();
  if (v < 0) f.Fail("must be >= 0, got " + FormatNumber(v));
  return v;
}

int ReadIntAtLeast(const YamlField& f, int least) {
  const int v = f.Int();
  if (v < least) f.Fail("must be >= " + std::to_string(least) + ", got " + std::to_string(v));
  return v;
}

std::uint64_t ReadSeed(const YamlField& f) {
  const double v = f.Double();
  if (v < 0 || v != std::floor(v) || v > 9007199254740992.0) {
    f.Fail("expected an integer in [0, 2^53], got " + f.String());
  }
  return static_cast<std::uint64_t>(v);
}

Dimensions ReadDimensions(const YamlField& f) {
  f.ExpectKeys({"states", "inputs", "outputs"});
  auto read = [&](const char* key) {
    const YamlField d = f.Get(key);
    const int v = ReadIntAtLeast(d, 1);
    if (v > kMaxDimension) d.Fail("at most " + std::to_string(kMaxDimension) + " supported");
    return v;
  };
  return {read("states"), read("inputs"), read("outputs")};
}

// A pair of bounds `lower`, `upper` of size n (infinite entries when `allow_infinite`, a missing
// side then meaning -inf or +inf); lower <= upper (lower < upper when `strict`).
std::pair<Eigen::VectorXd, Eigen::VectorXd> ReadBounds(const YamlField& f, int n,
                                                       bool allow_infinite, bool strict) {
  f.ExpectKeys({"lower", "upper"});
  auto side = [&](const char* key, double missing) {
    if (!allow_infinite || f.Has(key)) return f.Get(key).Vector(n, allow_infinite);
    return Eigen::VectorXd::Constant(n, missing).eval();
  };
  const Eigen::VectorXd lower = side("lower", -kInf), upper = side("upper", kInf);
  for (int i = 0; i < n; ++i) {
    if (strict ? !(lower(i) < upper(i)) : !(lower(i) <= upper(i))) {
      (f.Has("upper") ? f.Get("upper") : f)
          .Fail("upper[" + std::to_string(i) + "] = " + FormatNumber(upper(i)) +
                (strict ? " is not above" : " is below") + " lower[" + std::to_string(i) +
                "] = " + FormatNumber(lower(i)));
    }
    if ((lower(i) == kInf) || (upper(i) == -kInf)) {
      f.Fail("bound " + std::to_string(i) + " leaves the set empty");
    }
  }
  return {lower, upper};
}

GuardSet ReadRegion(const YamlField& f, int n) {
  f.ExpectKeys({"box", "half_spaces"});
  if (f.Has("box") == f.Has("half_spaces")) f.Fail("give exactly one of box or half_spaces");
  if (f.Has("box")) {
    auto [lower, upper] = ReadBounds(f.Get("box"), n, /*allow_infinite=*/true, /*strict=*/false);
    return GuardSet::Box(lower, upper);
  }
  const YamlField list = f.Get("half_spaces");
  const int r = list.Size();
  if (r < 1 || r > 4 * kMaxDimension) {
    list.Fail("expected 1 to " + std::to_string(4 * kMaxDimension) + " half-spaces, got " +
              std::to_string(r));
  }
  Eigen::MatrixXd A(r, n);
  Eigen::VectorXd b(r);
  for (int i = 0; i < r; ++i) {
    const YamlField h = list.Item(i);
    h.ExpectKeys({"a", "b"});
    A.row(i) = h.Get("a").Vector(n).transpose();
    if (A.row(i).isZero(0)) h.Get("a").Fail("the normal a of a half-space a'x <= b must not be 0");
    b(i) = h.Get("b").Double();
  }
  return GuardSet::Polytope(A, b);
}

// A mode's dynamics, observation and noises: each field from `f`, else from `base` (the planning
// model's mode, for the true plant's differences), else the format's default.
ModeSpec ReadModeFields(const YamlField& f, const Dimensions& d, const ModeSpec* base) {
  auto matrix = [&](const char* key, int rows, int cols, const Eigen::MatrixXd* from,
                    std::optional<double> identity_default) -> Eigen::MatrixXd {
    if (f.Has(key)) return f.Get(key).Matrix(rows, cols);
    if (from) return *from;
    if (!identity_default) f.Fail("missing required key '" + std::string(key) + "'");
    return *identity_default * Eigen::MatrixXd::Identity(rows, cols);
  };
  auto vector = [&](const char* key, int size, const Eigen::VectorXd* from) -> Eigen::VectorXd {
    if (f.Has(key)) return f.Get(key).Vector(size);
    return from ? *from : Eigen::VectorXd::Zero(size).eval();
  };
  const AffineDynamics* bd = base ? &std::get<AffineDynamics>(base->dynamics) : nullptr;
  const AffineObservation* bo = base ? &std::get<AffineObservation>(base->observation) : nullptr;
  // Defaults: A = I; B = I and C = I when square (else required); c = d = 0; V = 0; W required.
  const std::optional<double> one = 1.0, none;
  ModeSpec mode;
  mode.dynamics =
      AffineDynamics{matrix("A", d.n, d.n, bd ? &bd->A : nullptr, one),
                     matrix("B", d.n, d.m, bd ? &bd->B : nullptr, d.n == d.m ? one : none),
                     vector("c", d.n, bd ? &bd->c : nullptr)};
  mode.observation =
      AffineObservation{matrix("C", d.k, d.n, bo ? &bo->C : nullptr, d.k == d.n ? one : none),
                        vector("d", d.k, bo ? &bo->d : nullptr)};
  mode.V = f.Has("V") ? ReadCovariance(f.Get("V"), d.n, false)
                      : (base ? base->V : Eigen::MatrixXd::Zero(d.n, d.n).eval());
  mode.W = f.Has("W") || !base ? ReadCovariance(f.Get("W"), d.k, true) : base->W;
  return mode;
}

// The planning model's modes, with the fields that locate errors in them.
std::vector<ModeSpec> ReadModes(const YamlField& list, const Dimensions& d,
                                std::vector<YamlField>* region_fields) {
  const int count = list.Size();
  if (count < 1 || count > kMaxModes) {
    list.Fail("expected 1 to " + std::to_string(kMaxModes) + " modes, got " +
              std::to_string(count));
  }
  std::vector<ModeSpec> modes;
  int default_mode = -1;
  for (int q = 0; q < count; ++q) {
    const YamlField f = list.Item(q);
    f.ExpectKeys({"name", "A", "B", "c", "C", "d", "V", "W", "region"});
    ModeSpec mode = ReadModeFields(f, d, nullptr);
    const YamlField name = f.Get("name");
    mode.name = name.String();
    if (mode.name.empty()) name.Fail("a mode's name must not be empty");
    for (int p = 0; p < q; ++p) {
      if (modes[p].name == mode.name) {
        name.Fail("mode name '" + mode.name + "' is also modes[" + std::to_string(p) + "]'s");
      }
    }
    if (f.Has("region")) {
      mode.region = ReadRegion(f.Get("region"), d.n);
      region_fields->push_back(f.Get("region"));
    } else {
      if (default_mode >= 0) {
        f.Fail("a second mode without a region: modes[" + std::to_string(default_mode) + "] ('" +
               modes[default_mode].name + "') is already the default mode");
      }
      default_mode = q;
      region_fields->push_back(f);
    }
    modes.push_back(std::move(mode));
  }
  return modes;
}

// HybridModel's own checks, should one remain that the reader did not make, at the modes' list.
HybridModel MakeModel(const YamlField& modes, const Dimensions& d, std::vector<ModeSpec> specs) {
  try {
    return HybridModel(d.n, d.m, d.k, std::move(specs));
  } catch (const std::invalid_argument& e) {
    modes.Fail(e.what());
  }
}

// The true plant: its kind, and its modes' differences from the planning model.
HybridModel ReadPlant(const std::optional<YamlField>& f, const Dimensions& d,
                      const HybridModel& model) {
  if (!f) return model;
  f->ExpectKeys({"kind", "walls", "modes"});
  const YamlField kind = f->Get("kind");
  if (kind.String() != "hybrid") {
    kind.Fail("unknown plant kind '" + kind.String() + "' (known: hybrid)");
  }
  std::vector<ModeSpec> modes;
  for (int q = 0; q < model.num_modes(); ++q) modes.push_back(model.mode(q));
  if (const auto changes = f->Find("modes")) {
    changes->ExpectKeys([&] {
      std::vector<std::string> names;
      for (int q = 0; q < model.num_modes(); ++q) names.push_back(model.mode_name(q));
      return names;
    }());
    for (const std::string& name : changes->Keys()) {
      const int q = model.FindMode(name);
      const YamlField change = changes->Get(name);
      change.ExpectKeys({"A", "B", "c", "C", "d", "V", "W"});
      ModeSpec mode = ReadModeFields(change, d, &modes[q]);
      mode.name = modes[q].name;
      mode.region = modes[q].region;
      modes[q] = std::move(mode);
    }
  }
  return MakeModel(*f, d, std::move(modes));
}

// A region-mass estimator: `method` (default exact) and the options that method uses; an option
// of another method is an error. `planning`: Monte Carlo is refused (the planners' belief
// dynamics must be deterministic and differentiable).
RegionMassOptions ReadRegionMass(const YamlField& f, bool planning) {
  f.ExpectKeys({"method", "samples", "seed", "lattice_points"});
  RegionMassOptions o;
  std::string method = "exact";
  if (const auto v = f.Find("method")) {
    method = v->String();
    if (method == "exact") {
      o.estimator = MassEstimator::kExact;
    } else if (method == "fixed_samples") {
      o.estimator = MassEstimator::kFixedSamples;
    } else if (method == "monte_carlo" && !planning) {
      o.estimator = MassEstimator::kMonteCarlo;
    } else if (method == "monte_carlo") {
      v->Fail(
          "the planners need a deterministic estimator: exact or fixed_samples (monte_carlo "
          "is for the estimator only)");
    } else {
      v->Fail("unknown method '" + method + "' (exact, fixed_samples" +
              (planning ? "" : ", monte_carlo") + ")");
    }
  }
  auto option = [&](const char* key, bool used, const char* methods) -> std::optional<YamlField> {
    const auto v = f.Find(key);
    if (v && !used) v->Fail(std::string("used by method ") + methods + " only, not " + method);
    return v;
  };
  auto count = [&](const YamlField& v) {
    const int c = ReadIntAtLeast(v, 1);
    if (c > kMaxSamples) v.Fail("at most " + std::to_string(kMaxSamples) + " supported");
    return c;
  };
  const bool sampled = o.estimator != MassEstimator::kExact;
  if (const auto v = option("samples", sampled, "fixed_samples or monte_carlo")) {
    o.num_samples = count(*v);
  }
  if (const auto v = option("seed", o.estimator == MassEstimator::kFixedSamples, "fixed_samples")) {
    o.base_seed = ReadSeed(*v);
  }
  if (const auto v = option("lattice_points", !sampled, "exact")) o.lattice_points = count(*v);
  return o;
}

void ReadPlanner(const YamlField& f, Scenario* s) {
  f.ExpectKeys({"Q", "R", "Q_T", "Lambda", "horizon", "segments", "replan_threshold", "epsilon",
                "region_mass"});
  const int n = s->model.num_states(), m = s->model.num_inputs();
  s->Q = ReadCovariance(f.Get("Q"), n, false);
  s->R = ReadCovariance(f.Get("R"), m, true);
  if (const auto v = f.Find("Q_T")) s->Q_T = ReadNonNegative(*v);
  if (const auto v = f.Find("Lambda")) s->Lambda = ReadNonNegative(*v);
  if (const auto v = f.Find("horizon")) s->horizon = ReadIntAtLeast(*v, 1);
  if (const auto v = f.Find("segments")) s->num_segments = ReadIntAtLeast(*v, 1);
  if (s->horizon % s->num_segments != 0) {
    f.Get("horizon").Fail("horizon " + std::to_string(s->horizon) + " is not a multiple of " +
                          std::to_string(s->num_segments) + " segments");
  }
  if (const auto v = f.Find("replan_threshold")) s->replan_threshold = ReadPositive(*v);
  if (const auto v = f.Find("epsilon")) {
    s->epsilon = ReadNonNegative(*v);
    if (s->epsilon >= 1) v->Fail("must be below 1");
  }
  if (const auto v = f.Find("region_mass")) s->planner_region_mass = ReadRegionMass(*v, true);
}

void ReadModeGoals(const YamlField& f, const Scenario& s, ModeGoalOptions* g) {
  f.ExpectKeys({"method", "confidence_covariance", "lower", "upper", "tie_break_point",
                "tie_tolerance", "population", "generations", "seed", "samples", "rbf_shape",
                "rbf_smoothing"});
  const int n = s.model.num_states();
  if (const auto v = f.Find("method")) {
    const std::string method = v->String();
    if (method != "exact" && method != "sampled") {
      v->Fail("unknown method '" + method + "' (exact, sampled)");
    }
    g->method =
        method == "exact" ? ModeGoalMethod::kExactConfidence : ModeGoalMethod::kSampledInterpolated;
  }
  if (const auto v = f.Find("confidence_covariance"))
    g->confidence_covariance = ReadCovariance(*v, n, true);
  if (f.Has("lower") != f.Has("upper")) f.Fail("give both lower and upper, or neither");
  if (f.Has("lower")) {
    auto [lower, upper] = ReadBounds(f, n, /*allow_infinite=*/false, /*strict=*/true);
    g->lower = lower;
    g->upper = upper;
  }
  if (const auto v = f.Find("tie_break_point")) g->tie_break_point = v->Vector(n);
  if (const auto v = f.Find("tie_tolerance")) g->tie_tolerance = ReadNonNegative(*v);
  if (const auto v = f.Find("population")) g->population = ReadIntAtLeast(*v, 5);
  if (const auto v = f.Find("generations")) g->generations = ReadIntAtLeast(*v, 1);
  if (const auto v = f.Find("seed")) g->seed = ReadSeed(*v);
  if (const auto v = f.Find("samples")) g->samples = ReadIntAtLeast(*v, 1);
  if (const auto v = f.Find("rbf_shape")) g->rbf_shape = ReadNonNegative(*v);
  if (const auto v = f.Find("rbf_smoothing")) g->rbf_smoothing = ReadNonNegative(*v);
}

// The hierarchical planner's settings. Defaults where the file is silent: Algorithm 1's
// confidence covariance is the termination test's (max_covariance I) and its ties go toward the
// goal (docs/scenario-format.md).
void ReadHierarchical(const std::optional<YamlField>& f, Scenario* s) {
  HierarchicalPlannerOptions& h = s->hierarchical;
  const int n = s->model.num_states();
  h.goals.confidence_covariance = s->max_covariance * Eigen::MatrixXd::Identity(n, n);
  h.goals.tie_break_point = s->goal;
  if (!f) return;
  f->ExpectKeys({"leg_horizon", "leg_segments", "max_candidates", "max_intermediate_modes",
                 "length_penalty", "ranking_tolerance", "mode_goals"});
  if (const auto v = f->Find("leg_horizon")) h.leg_horizon = ReadIntAtLeast(*v, 0);
  if (const auto v = f->Find("leg_segments")) h.leg_segments = ReadIntAtLeast(*v, 0);
  const int horizon = h.leg_horizon > 0 ? h.leg_horizon : s->horizon;
  const int segments = h.leg_segments > 0 ? h.leg_segments : s->num_segments;
  if (horizon % segments != 0) {
    f->Fail("leg horizon " + std::to_string(horizon) + " is not a multiple of " +
            std::to_string(segments) + " leg segments");
  }
  if (const auto v = f->Find("max_candidates")) h.sequences.max_candidates = ReadIntAtLeast(*v, 1);
  if (const auto v = f->Find("max_intermediate_modes")) {
    h.sequences.max_intermediate_modes = ReadIntAtLeast(*v, -1);
  }
  if (const auto v = f->Find("length_penalty")) h.length_penalty = ReadNonNegative(*v);
  if (const auto v = f->Find("ranking_tolerance")) h.ranking_tolerance = ReadNonNegative(*v);
  if (const auto v = f->Find("mode_goals")) ReadModeGoals(*v, *s, &h.goals);
}

// The goal and the termination test; the goal mode's name is checked against the model.
void ReadGoal(const YamlField& f, Scenario* s) {
  f.ExpectKeys({"point", "mode", "radius", "tolerance", "max_covariance", "max_steps"});
  const int n = s->model.num_states();
  const YamlField point = f.Get("point");
  s->goal = point.Vector(n);
  if ((s->goal.array() < s->domain_lower.array()).any() ||
      (s->goal.array() > s->domain_upper.array()).any()) {
    point.Fail("the goal " + FormatVector(s->goal) + " is outside the domain");
  }
  const YamlField mode = f.Get("mode");
  s->hierarchical.goal_mode = mode.String();
  bool known = false;
  std::string names;
  for (int q = 0; q < s->model.num_modes(); ++q) {
    known = known || s->model.mode_name(q) == s->hierarchical.goal_mode;
    names += (q ? ", " : "") + s->model.mode_name(q);
  }
  if (!known) mode.Fail("no mode named '" + s->hierarchical.goal_mode + "' (modes: " + names + ")");
  if (const auto v = f.Find("radius")) s->goal_radius = ReadPositive(*v);
  if (const auto v = f.Find("tolerance")) s->goal_tolerance = ReadPositive(*v);
  if (const auto v = f.Find("max_covariance")) s->max_covariance = ReadPositive(*v);
  if (const auto v = f.Find("max_steps")) s->max_steps = ReadIntAtLeast(*v, 1);
}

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
StartComponent ReadComponent(const YamlField& f, const Scenario& s, bool weighted) {
  f.ExpectKeys(weighted ? std::vector<std::string>{"weight", "mean", "covariance"}
                        : std::vector<std::string>{"mean", "covariance", "components",
                                                   "mode_probabilities"});
  const int n = s.model.num_states();
  StartComponent c;
  if (weighted) c.weight = ReadPositive(f.Get("weight"));
  c.mean = f.Get("mean").Vector(n);
  CheckInDomain(f.Get("mean"), s, c.mean, "the belief mean");
  c.covariance = ReadCovariance(f.Get("covariance"), n, true);
  return c;
}

// A mixture's components; belief_mean and belief_covariance become the mixture's moments.
void ReadComponents(const YamlField& list, Scenario* s) {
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
void ReadModeProbabilities(const YamlField& f, Scenario* s) {
  if (f.is_scalar() && f.String() == "derived") return;
  if (!f.is_map()) f.Fail("expected 'derived' or a map from mode names to probabilities");
  std::vector<std::string> names;
  for (int q = 0; q < s->model.num_modes(); ++q) names.push_back(s->model.mode_name(q));
  f.ExpectKeys(names);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(s->model.num_modes());
  for (const std::string& name : f.Keys())
    p(s->model.FindMode(name)) = ReadNonNegative(f.Get(name));
  if (std::abs(p.sum() - 1) > kSumTolerance) {
    f.Fail("the mode probabilities sum to " + FormatNumber(p.sum()) + ", not 1");
  }
  s->start_mode_probabilities = p;
}

// The start belief: {mean, covariance} or {components}, and its mode probabilities; its most
// likely mode may not be the goal mode.
void ReadStartBelief(const YamlField& f, Scenario* s) {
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

// The true start: a point (inside the domain and the plant's walls, not in the goal mode), or
// `drawn` per run from the start belief (which needs enough mass inside the walls).
void ReadTrueStart(const YamlField& f, Scenario* s) {
  const int n = s->model.num_states();
  const auto [lower, upper] = PlantWalls(*s);
  if (f.is_scalar() && f.String() == "drawn") {
    s->draw_true_start = true;
    // The plant's state before each run draws its own.
    s->true_start = s->belief_mean.cwiseMax(lower).cwiseMin(upper);
    const double mass = StartMassInBox(*s, lower, upper);
    if (!(mass >= kMinDrawMass)) {
      f.Fail("the start belief has " + FormatNumber(mass) +
             " of its mass inside the plant's walls; drawing a true start needs at least " +
             FormatNumber(kMinDrawMass));
    }
    return;
  }
  try {
    s->true_start = f.Vector(n);
  } catch (const YamlFileError&) {
    if (f.is_scalar()) {
      f.Fail("expected a list of " + std::to_string(n) + " numbers or 'drawn', got '" + f.String() +
             "'");
    }
    throw;
  }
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

void ReadStart(const YamlField& f, Scenario* s) {
  f.ExpectKeys({"belief", "true_state"});
  ReadStartBelief(f.Get("belief"), s);
  ReadTrueStart(f.Get("true_state"), s);
}

// The true plant's walls (default: the domain). Walls reaching outside the domain need a default
// mode: the regions are only checked to cover the domain.
void ReadWalls(const YamlField& f, Scenario* s) {
  const int n = s->model.num_states();
  std::tie(s->plant_lower, s->plant_upper) = ReadBounds(f, n, /*allow_infinite=*/true, true);
  const bool inside = (s->plant_lower.array() >= s->domain_lower.array()).all() &&
                      (s->plant_upper.array() <= s->domain_upper.array()).all();
  if (!inside && s->model.default_mode() < 0) {
    f.Fail(
        "the walls reach outside the domain, where no mode is checked to hold: give walls "
        "inside the domain or a default mode");
  }
}

// The estimator: its kind, its hard limits (default: the domain) and its region-mass estimator.
void ReadEstimator(const std::optional<YamlField>& f, Scenario* s) {
  if (!f) return;
  f->ExpectKeys({"kind", "limits", "region_mass"});
  if (const auto v = f->Find("kind")) {
    s->estimator_kind = v->String();
    try {
      FindEstimatorKind(s->estimator_kind);
    } catch (const std::invalid_argument& e) {
      v->Fail(e.what());
    }
  }
  if (const auto v = f->Find("limits")) {
    std::tie(s->estimator_lower, s->estimator_upper) =
        ReadBounds(*v, s->model.num_states(), /*allow_infinite=*/true, true);
  }
  if (const auto v = f->Find("region_mass")) s->estimator_region_mass = ReadRegionMass(*v, false);
}

Scenario ReadScenario(const YamlField& root, const std::string& file) {
  root.ExpectKeys({"version", "name", "description", "dimensions", "domain", "controls", "modes",
                   "plant", "estimator", "start", "goal", "planner", "hierarchical"});
  if (const auto v = root.Find("version"); v && v->Int() != kScenarioFormatVersion) {
    v->Fail("this hpomdp reads version " + std::to_string(kScenarioFormatVersion));
  }
  const Dimensions d = ReadDimensions(root.Get("dimensions"));
  std::vector<YamlField> region_fields;
  const YamlField modes = root.Get("modes");
  std::vector<ModeSpec> specs = ReadModes(modes, d, &region_fields);
  auto [lower, upper] = ReadBounds(root.Get("domain"), d.n, /*allow_infinite=*/false, true);
  CheckRegions(modes, specs, region_fields, lower, upper);
  HybridModel model = MakeModel(modes, d, std::move(specs));
  Scenario s{.name = root.Has("name") ? root.Get("name").String() : ScenarioNameOf(file),
             .description = root.Has("description") ? root.Get("description").String() : "",
             .model = model,
             .plant_model = ReadPlant(root.Find("plant"), d, model)};
  if (s.name.empty()) root.Get("name").Fail("must not be empty");
  s.domain_lower = lower;
  s.domain_upper = upper;
  if (const auto c = root.Find("controls")) {
    std::tie(s.u_lower, s.u_upper) = ReadBounds(*c, d.m, /*allow_infinite=*/true, false);
  }
  if (const auto plant = root.Find("plant"); plant && plant->Has("walls")) {
    ReadWalls(plant->Get("walls"), &s);
  }
  ReadEstimator(root.Find("estimator"), &s);
  ReadGoal(root.Get("goal"), &s);
  ReadStart(root.Get("start"), &s);
  ReadPlanner(root.Get("planner"), &s);
  ReadHierarchical(root.Find("hierarchical"), &s);
  return s;
}

}  // namespace

Scenario ParseScenario(const std::string& text, const std::string& file) {
  const YamlField root = YamlField::Parse(text, file);
  if (!root.is_map()) root.Fail("a scenario file is a map of fields (docs/scenario-format.md)");
  return ReadScenario(root, file);
}

Scenario LoadScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot read the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path);
}

}  // namespace hpomdp
