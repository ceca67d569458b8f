#pragma once

/// @file
/// The scenario format's `planner` (the problem of the direct planner and of every hierarchical
/// leg: DirectProblemOptions, the replan threshold, eq. 4's epsilon and the planners' region
/// masses) and `hierarchical` (HierarchicalPlannerOptions, Algorithm 1's mode goals).

#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

/// `planner`; its horizon a multiple of its segments.
ScenarioTable::Field PlannerSection();

/// `hierarchical`; needs the goal and the termination test read before it (the defaults of
/// Algorithm 1's confidence covariance and tie-break point).
ScenarioTable::Field HierarchicalSection();

}  // namespace hpomdp
