#pragma once

/// @file
/// The planners of a scenario: its belief dynamics, the direct planner's options and the
/// planners made from them (the registry by name is planner_kinds.h).

#include <memory>

#include "hpomdp/planners/belief_dynamics.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/planners/hierarchical_planner.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The planners' belief dynamics of the scenario: MLO on scenario.model with its epsilon and its
/// planners' region-mass estimator.
std::shared_ptr<const BeliefDynamics> MakePlanningDynamics(const Scenario& scenario);

/// The direct planner's options: the scenario's problem (Scenario::planner) with the knot means
/// bounded by the domain, and the solver's defaults.
DirectPlannerOptions MakeDirectPlannerOptions(const Scenario& scenario);

/// The direct planner of the scenario (section 4.2, appendix A).
std::shared_ptr<const DirectPlanner> MakeDirectPlanner(const Scenario& scenario);

/// The hierarchical planner of the scenario (section 4.3): the direct planner's options for its
/// legs, scenario.hierarchical for the rest. Runs Algorithm 1 (the mode goals) once, here.
std::shared_ptr<const HierarchicalPlanner> MakeHierarchicalPlanner(const Scenario& scenario);

}  // namespace hpomdp
