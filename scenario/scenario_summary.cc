#include "hpomdp/scenario/scenario_summary.h"

#include <sstream>

#include "hpomdp/planners/mode_sequences.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/scenario/yaml_field.h"
namespace hpomdp {

namespace {

std::string Join(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

std::string MassName(const RegionMassOptions& o) {
  switch (o.estimator) {
    case MassEstimator::kExact:
      return "exact";
    case MassEstimator::kFixedSamples:
      return "fixed_samples (" + std::to_string(o.num_samples) + ")";
    case MassEstimator::kMonteCarlo:
      return "monte_carlo (" + std::to_string(o.num_samples) + ")";
  }
  return "?";
}

}  // namespace

std::string ScenarioSummary(const Scenario& s) {
  const HybridModel& model = s.model;
  std::ostringstream out;
  out << "scenario '" << s.name << "': " << model.num_states() << " states, " << model.num_inputs()
      << " inputs, " << model.num_outputs() << " outputs; domain " << FormatVector(s.domain_lower)
      << " to " << FormatVector(s.domain_upper) << "\n";
  out << "modes (" << model.num_modes() << "):\n";
  const int goal = model.FindMode(s.hierarchical.goal_mode);
  for (int q = 0; q < model.num_modes(); ++q) {
    const ModeSpec& m = model.mode(q);
    out << "  " << m.name << ": " << (m.region ? m.region->Describe() : "default (no region)")
        << (q == goal ? "  [goal mode]" : "") << "\n";
  }
  std::vector<std::string> edges;
  for (const auto& [from, to] : model.edges()) {
    if (from != to) edges.push_back(model.mode_name(from) + " -> " + model.mode_name(to));
  }
  out << "mode graph: " << edges.size()
      << " feasible edges (self-loops aside): " << Join(edges, ", ") << "\n";
  const HybridBelief b0 = StartBelief(s);
  const int start = b0.MostLikelyMode();
  const ModeSequenceSet candidates =
      EnumerateModeSequences(ModeGraph::Of(model), start, goal, s.hierarchical.sequences);
  out << "start: belief mean " << FormatVector(s.belief_mean);
  if (b0.num_components() > 1) out << " (a mixture of " << b0.num_components() << ")";
  out << ", most likely mode " << model.mode_name(start)
      << (s.start_mode_probabilities.size() > 0 ? " (mode probabilities given)" : "")
      << "; true start ";
  if (s.draw_true_start) {
    out << "drawn per run from the start belief\n";
  } else {
    out << FormatVector(s.true_start) << " in mode "
        << model.mode_name(model.ActiveMode(s.true_start)) << "\n";
  }
  const auto [walls_lower, walls_upper] = PlantWalls(s);
  const auto [limits_lower, limits_upper] = EstimatorLimits(s);
  out << "plant walls " << FormatVector(walls_lower) << " to " << FormatVector(walls_upper)
      << "; estimator limits " << FormatVector(limits_lower) << " to " << FormatVector(limits_upper)
      << "\n";
  out << "estimator: " << s.estimator_kind << "; region masses: planner "
      << MassName(s.planner_region_mass) << ", estimator " << MassName(s.estimator_region_mass)
      << "\n";
  out << "goal: " << FormatVector(s.goal) << " in mode " << s.hierarchical.goal_mode << ", radius "
      << FormatNumber(s.goal_radius) << ", max covariance " << FormatNumber(s.max_covariance)
      << ", success within " << FormatNumber(s.goal_tolerance) << " of the goal, at most "
      << s.max_steps << " steps\n";
  const Eigen::VectorXd& u_lower = s.planner.u_lower;
  const Eigen::VectorXd& u_upper = s.planner.u_upper;
  out << "controls: "
      << (u_lower.size() == 0 && u_upper.size() == 0
              ? std::string("unbounded")
              : (u_lower.size() ? FormatVector(u_lower) : std::string("unbounded below")) + " to " +
                    (u_upper.size() ? FormatVector(u_upper) : std::string("unbounded above")))
      << "\n";
  out << "hierarchical planner: " << candidates.sequences.size()
      << " candidate mode sequences from the start"
      << (candidates.capped ? " (capped by max_candidates)" : "") << "\n";
  return out.str();
}

}  // namespace hpomdp
