#include "hpomdp/scenario/scenario_writer.h"

#include <yaml-cpp/yaml.h>

#include "hpomdp/scenario/scenario_file.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/scenario/yaml_field.h"

namespace hpomdp {

namespace {

YAML::Emitter& Number(YAML::Emitter& out, double v) { return out << FormatNumber(v); }

YAML::Emitter& Vector(YAML::Emitter& out, const Eigen::VectorXd& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) Number(out, v(i));
  return out << YAML::EndSeq;
}

// A square s I as s, a square diagonal matrix as its diagonal, any other as a list of rows.
YAML::Emitter& Matrix(YAML::Emitter& out, const Eigen::MatrixXd& M) {
  const bool square = M.rows() == M.cols() && M.rows() > 0;
  const Eigen::MatrixXd diagonal = square ? M.diagonal().asDiagonal().toDenseMatrix() : M;
  if (square && M == diagonal) {
    if ((M.diagonal().array() == M(0, 0)).all()) return Number(out, M(0, 0));
    return Vector(out, M.diagonal());
  }
  out << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < M.rows(); ++i) Vector(out, M.row(i).transpose());
  return out << YAML::EndSeq;
}

void Region(YAML::Emitter& out, const GuardSet& g) {
  out << YAML::Key << "region" << YAML::Value << YAML::BeginMap;
  if (g.kind() == GuardKind::kBox) {
    out << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "lower" << YAML::Value;
    Vector(out, g.lower()) << YAML::Key << "upper" << YAML::Value;
    Vector(out, g.upper()) << YAML::EndMap;
  } else if (g.kind() == GuardKind::kPolytope) {
    out << YAML::Key << "half_spaces" << YAML::Value << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < g.A().rows(); ++i) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value;
      Vector(out, g.A().row(i).transpose()) << YAML::Key << "b" << YAML::Value;
      Number(out, g.b()(i)) << YAML::EndMap;
    }
    out << YAML::EndSeq;
  } else {
    throw std::invalid_argument("WriteScenario: a predicate region (" + g.Describe() +
                                ") has no file form");
  }
  out << YAML::EndMap;
}

// The fields of mode `mode` that differ from `base` (all of them without a base).
void ModeFields(YAML::Emitter& out, const ModeSpec& mode, const ModeSpec* base) {
  if (!std::holds_alternative<AffineDynamics>(mode.dynamics) ||
      !std::holds_alternative<AffineObservation>(mode.observation)) {
    throw std::invalid_argument("WriteScenario: mode '" + mode.name +
                                "' is nonlinear and has no file form");
  }
  const auto& f = std::get<AffineDynamics>(mode.dynamics);
  const auto& h = std::get<AffineObservation>(mode.observation);
  const AffineDynamics* bf = base ? &std::get<AffineDynamics>(base->dynamics) : nullptr;
  const AffineObservation* bh = base ? &std::get<AffineObservation>(base->observation) : nullptr;
  auto matrix = [&](const char* key, const Eigen::MatrixXd& M, const Eigen::MatrixXd* from) {
    if (!from || *from != M) Matrix(out << YAML::Key << key << YAML::Value, M);
  };
  auto vector = [&](const char* key, const Eigen::VectorXd& v, const Eigen::VectorXd* from) {
    if (!from || *from != v) Vector(out << YAML::Key << key << YAML::Value, v);
  };
  matrix("A", f.A, bf ? &bf->A : nullptr);
  matrix("B", f.B, bf ? &bf->B : nullptr);
  vector("c", f.c, bf ? &bf->c : nullptr);
  matrix("C", h.C, bh ? &bh->C : nullptr);
  vector("d", h.d, bh ? &bh->d : nullptr);
  matrix("V", mode.V, base ? &base->V : nullptr);
  matrix("W", mode.W, base ? &base->W : nullptr);
}

void Modes(YAML::Emitter& out, const HybridModel& model) {
  out << YAML::Key << "modes" << YAML::Value << YAML::BeginSeq;
  for (int q = 0; q < model.num_modes(); ++q) {
    const ModeSpec& mode = model.mode(q);
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << mode.name;
    ModeFields(out, mode, nullptr);
    if (mode.region) Region(out, *mode.region);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void Bounds(YAML::Emitter& out, const char* key, const Eigen::VectorXd& lower,
            const Eigen::VectorXd& upper) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "lower" << YAML::Value;
  Vector(out, lower) << YAML::Key << "upper" << YAML::Value;
  Vector(out, upper) << YAML::EndMap;
}

void Plant(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "plant" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "kind" << YAML::Value << "hybrid";
  const auto [lower, upper] = PlantWalls(s);
  Bounds(out, "walls", lower, upper);
  bool any = false;
  for (int q = 0; q < s.model.num_modes(); ++q) {
    YAML::Emitter fields;
    fields << YAML::BeginMap;
    ModeFields(fields, s.plant_model.mode(q), &s.model.mode(q));
    fields << YAML::EndMap;
    if (std::string(fields.c_str()) == "{}") continue;
    if (!any) out << YAML::Key << "modes" << YAML::Value << YAML::BeginMap;
    any = true;
    out << YAML::Key << s.model.mode_name(q) << YAML::Value << YAML::BeginMap;
    ModeFields(out, s.plant_model.mode(q), &s.model.mode(q));
    out << YAML::EndMap;
  }
  if (any) out << YAML::EndMap;
  out << YAML::EndMap;
}

template <class T>
void Entry(YAML::Emitter& out, const char* key, const T& value) {
  out << YAML::Key << key << YAML::Value << value;
}
void Real(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value;
  Number(out, value);
}

// The estimator's options that its method uses, the method first.
void RegionMass(YAML::Emitter& out, const RegionMassOptions& o) {
  out << YAML::Key << "region_mass" << YAML::Value << YAML::Flow << YAML::BeginMap;
  switch (o.estimator) {
    case MassEstimator::kExact:
      Entry(out, "method", "exact");
      Entry(out, "lattice_points", o.lattice_points);
      break;
    case MassEstimator::kFixedSamples:
      Entry(out, "method", "fixed_samples");
      Entry(out, "samples", o.num_samples);
      Entry(out, "seed", o.base_seed);
      break;
    case MassEstimator::kMonteCarlo:
      Entry(out, "method", "monte_carlo");
      Entry(out, "samples", o.num_samples);
      break;
  }
  out << YAML::EndMap;
}

void Estimator(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "estimator" << YAML::Value << YAML::BeginMap;
  Entry(out, "kind", s.estimator_kind);
  const auto [lower, upper] = EstimatorLimits(s);
  Bounds(out, "limits", lower, upper);
  RegionMass(out, s.estimator_region_mass);
  out << YAML::EndMap;
}

// The start belief (one Gaussian or its components) and its mode probabilities.
void StartBeliefFields(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "belief" << YAML::Value << YAML::BeginMap;
  if (s.belief_components.empty()) {
    Vector(out << YAML::Key << "mean" << YAML::Value, s.belief_mean);
    Matrix(out << YAML::Key << "covariance" << YAML::Value, s.belief_covariance);
  } else {
    out << YAML::Key << "components" << YAML::Value << YAML::BeginSeq;
    for (const StartComponent& c : s.belief_components) {
      out << YAML::Flow << YAML::BeginMap;
      Real(out, "weight", c.weight);
      Vector(out << YAML::Key << "mean" << YAML::Value, c.mean);
      Matrix(out << YAML::Key << "covariance" << YAML::Value, c.covariance) << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::Key << "mode_probabilities" << YAML::Value;
  if (s.start_mode_probabilities.size() == 0) {
    out << "derived";
  } else {
    out << YAML::Flow << YAML::BeginMap;
    for (int q = 0; q < s.model.num_modes(); ++q) {
      if (s.start_mode_probabilities(q) != 0) {
        Real(out, s.model.mode_name(q).c_str(), s.start_mode_probabilities(q));
      }
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void ModeGoals(YAML::Emitter& out, const Scenario& s) {
  const ModeGoalOptions& g = s.hierarchical.goals;
  const int n = s.model.num_states();
  out << YAML::Key << "mode_goals" << YAML::Value << YAML::BeginMap;
  Entry(out, "method", g.method == ModeGoalMethod::kExactConfidence ? "exact" : "sampled");
  // The planner's empty defaults written as what they mean: I, and the centre of the search box.
  const Eigen::MatrixXd cov = g.confidence_covariance.size() == 0 ? Eigen::MatrixXd::Identity(n, n)
                                                                  : g.confidence_covariance;
  Matrix(out << YAML::Key << "confidence_covariance" << YAML::Value, cov);
  const bool box = g.lower.size() > 0;
  if (box) {
    Vector(out << YAML::Key << "lower" << YAML::Value, g.lower);
    Vector(out << YAML::Key << "upper" << YAML::Value, g.upper);
  }
  const Eigen::VectorXd centre = 0.5 * (box ? Eigen::VectorXd(g.lower + g.upper)
                                            : Eigen::VectorXd(s.domain_lower + s.domain_upper));
  Vector(out << YAML::Key << "tie_break_point" << YAML::Value,
         g.tie_break_point.size() == 0 ? centre : g.tie_break_point);
  Real(out, "tie_tolerance", g.tie_tolerance);
  Entry(out, "population", g.population);
  Entry(out, "generations", g.generations);
  Entry(out, "seed", g.seed);
  Entry(out, "samples", g.samples);
  Real(out, "rbf_shape", g.rbf_shape);
  Real(out, "rbf_smoothing", g.rbf_smoothing);
  out << YAML::EndMap;
}

void Hierarchical(YAML::Emitter& out, const Scenario& s) {
  const HierarchicalPlannerOptions& h = s.hierarchical;
  out << YAML::Key << "hierarchical" << YAML::Value << YAML::BeginMap;
  Entry(out, "leg_horizon", h.leg_horizon);
  Entry(out, "leg_segments", h.leg_segments);
  Entry(out, "max_candidates", h.sequences.max_candidates);
  Entry(out, "max_intermediate_modes", h.sequences.max_intermediate_modes);
  Real(out, "length_penalty", h.length_penalty);
  Real(out, "ranking_tolerance", h.ranking_tolerance);
  ModeGoals(out, s);
  out << YAML::EndMap;
}

void StartGoalPlanner(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "start" << YAML::Value << YAML::BeginMap;
  StartBeliefFields(out, s);
  out << YAML::Key << "true_state" << YAML::Value;
  if (s.draw_true_start) {
    out << "drawn";
  } else {
    Vector(out, s.true_start);
  }
  out << YAML::EndMap;

  out << YAML::Key << "goal" << YAML::Value << YAML::BeginMap << YAML::Key << "point"
      << YAML::Value;
  Vector(out, s.goal);
  Entry(out, "mode", s.hierarchical.goal_mode);
  Real(out, "radius", s.goal_radius);
  Real(out, "tolerance", s.goal_tolerance);
  Real(out, "max_covariance", s.max_covariance);
  Entry(out, "max_steps", s.max_steps);
  out << YAML::EndMap;

  out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap << YAML::Key << "Q" << YAML::Value;
  Matrix(out, s.Q) << YAML::Key << "R" << YAML::Value;
  Matrix(out, s.R);
  Real(out, "Q_T", s.Q_T);
  Real(out, "Lambda", s.Lambda);
  Entry(out, "horizon", s.horizon);
  Entry(out, "segments", s.num_segments);
  Real(out, "replan_threshold", s.replan_threshold);
  Real(out, "epsilon", s.epsilon);
  RegionMass(out, s.planner_region_mass);
  out << YAML::EndMap;
}

}  // namespace

std::string WriteScenario(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Entry(out, "version", kScenarioFormatVersion);
  Entry(out, "name", s.name);
  Entry(out, "description", s.description);
  out << YAML::Key << "dimensions" << YAML::Value << YAML::Flow << YAML::BeginMap;
  Entry(out, "states", s.model.num_states());
  Entry(out, "inputs", s.model.num_inputs());
  Entry(out, "outputs", s.model.num_outputs());
  out << YAML::EndMap;
  Bounds(out, "domain", s.domain_lower, s.domain_upper);
  if (s.u_lower.size() > 0) Bounds(out, "controls", s.u_lower, s.u_upper);
  Modes(out, s.model);
  Plant(out, s);
  Estimator(out, s);
  StartGoalPlanner(out, s);
  Hierarchical(out, s);
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("WriteScenario: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace hpomdp
