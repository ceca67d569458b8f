#include "hpomdp/diagrams/planner_kinds.h"

#include <stdexcept>

#include "hpomdp/diagrams/scenario_planners.h"

namespace hpomdp {

const std::vector<PlannerKind>& PlannerKinds() {
  static const std::vector<PlannerKind> kinds = {
      {"hierarchical",
       "the paper's hierarchical planner: candidate mode sequences, Algorithm 1's mode goals, "
       "direct-planned legs, the best by Hellinger divergence (section 4.3)",
       [](const Scenario& s) -> std::shared_ptr<const BeliefPlanner> {
         return MakeHierarchicalPlanner(s);
       }},
      {"direct", "direct transcription of the belief-space problem, solved by Ipopt (section 4.2)",
       [](const Scenario& s) -> std::shared_ptr<const BeliefPlanner> {
         return MakeDirectPlanner(s);
       }},
  };
  return kinds;
}

std::vector<std::string> PlannerKindNames() {
  std::vector<std::string> names;
  for (const PlannerKind& kind : PlannerKinds()) names.push_back(kind.name);
  return names;
}

const PlannerKind& FindPlannerKind(std::string_view name) {
  std::string known;
  for (const PlannerKind& kind : PlannerKinds()) {
    if (kind.name == name) return kind;
    known += (known.empty() ? "" : ", ") + kind.name;
  }
  throw std::invalid_argument("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace hpomdp
