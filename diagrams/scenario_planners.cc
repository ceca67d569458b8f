#include "hpomdp/diagrams/scenario_planners.h"

#include "hpomdp/planners/hybrid_belief_dynamics.h"

namespace hpomdp {

std::shared_ptr<const BeliefDynamics> MakePlanningDynamics(const Scenario& scenario) {
  MloOptions mlo;
  mlo.transition.epsilon = scenario.epsilon;
  mlo.transition.mass = scenario.planner_region_mass;
  return std::make_shared<HybridBeliefDynamics>(scenario.model, mlo);
}

DirectPlannerOptions MakeDirectPlannerOptions(const Scenario& scenario) {
  DirectPlannerOptions options;
  options.problem = scenario.planner;
  options.problem.x_lower = scenario.domain_lower;
  options.problem.x_upper = scenario.domain_upper;
  return options;
}

std::shared_ptr<const DirectPlanner> MakeDirectPlanner(const Scenario& scenario) {
  return std::make_shared<DirectPlanner>(MakePlanningDynamics(scenario),
                                         MakeDirectPlannerOptions(scenario));
}

std::shared_ptr<const HierarchicalPlanner> MakeHierarchicalPlanner(const Scenario& scenario) {
  return std::make_shared<HierarchicalPlanner>(scenario.model, MakePlanningDynamics(scenario),
                                               MakeDirectPlannerOptions(scenario),
                                               scenario.hierarchical);
}

}  // namespace hpomdp
