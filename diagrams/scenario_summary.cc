// ScenarioSummary (declared in scenario_file.h): what `hpomdp check` prints.
#include <sstream>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_file.h"
#include "hpomdp/planners/mode_sequences.h"

namespace hpomdp {

namespace {

std::string Join(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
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
  const HybridBelief b0 = InitialBelief(s);
  const int start = b0.MostLikelyMode();
  const ModeSequenceSet candidates =
      EnumerateModeSequences(ModeGraph::Of(model), start, goal, s.hierarchical.sequences);
  out << "start: belief mean " << FormatVector(s.belief_mean) << ", most likely mode "
      << model.mode_name(start) << "; true start " << FormatVector(s.true_start) << " in mode "
      << model.mode_name(model.ActiveMode(s.true_start)) << "\n";
  out << "goal: " << FormatVector(s.goal) << " in mode " << s.hierarchical.goal_mode << ", radius "
      << FormatNumber(s.goal_radius) << ", max covariance " << FormatNumber(s.max_covariance)
      << ", at most " << s.max_steps << " steps\n";
  out << "hierarchical planner: " << candidates.sequences.size()
      << " candidate mode sequences from the start"
      << (candidates.capped ? " (capped by max_candidates)" : "") << "\n";
  return out.str();
}

}  // namespace hpomdp
