#pragma once

#include <string>

#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The scenario as YAML that ParseScenario (scenario_file.h) reads back to the same scenario: every
/// field written, the defaults included (numbers in the shortest form that reads back exactly).
/// The true plant's model is written as its differences from the planning model. Throws
/// std::invalid_argument for what the format cannot say (a nonlinear mode, a predicate region).
std::string WriteScenario(const Scenario& scenario);

}  // namespace hpomdp
