#pragma once

/// @file
/// The planners a closed loop can be run with, by name: what `hpomdp run|plan --planner` lists,
/// and `both` runs, in this order (the paper's Table 1: hierarchical, then direct).

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// Makes a planner of one kind for a scenario.
using PlannerFactory = std::function<std::shared_ptr<const BeliefPlanner>(const Scenario&)>;

/// A registered planner kind.
struct PlannerKind {
  /// The name `--planner` takes; the planner's BeliefPlanner::name().
  std::string name;
  /// One line for `hpomdp run --help` and the docs.
  std::string description;
  PlannerFactory make;
};

/// Every registered kind, in the order `--planner both` runs them. Adding a kind is its own files
/// plus one entry in planner_kinds.cc.
const std::vector<PlannerKind>& PlannerKinds();

/// The names of PlannerKinds(), in order.
std::vector<std::string> PlannerKindNames();

/// The kind named `name`; throws std::invalid_argument listing the registered names.
const PlannerKind& FindPlannerKind(std::string_view name);

}  // namespace hpomdp
