#pragma once

#include <string>

#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The short summary `hpomdp check` prints: dimensions, modes (region, default, goal), the
/// feasible edges of the mode graph, the start and goal modes and the number of candidate mode
/// sequences the hierarchical planner would evaluate from the start belief.
std::string ScenarioSummary(const Scenario& scenario);

}  // namespace hpomdp
