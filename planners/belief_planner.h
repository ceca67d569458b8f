#pragma once

#include <Eigen/Dense>
#include <string>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/planners/belief_plan.h"

namespace hpomdp {

/// Anything that turns a hybrid belief into a nominal belief-space plan to a
/// goal: the direct planner, the hierarchical planner. Implementations are
/// immutable and may be called from several threads at once.
class BeliefPlanner {
 public:
  virtual ~BeliefPlanner() = default;

  /// Plans from `belief` toward `goal`. When replanning, `previous` is the
  /// plan being replaced and `steps_elapsed` how many of its steps were
  /// executed (for a warm start); otherwise `previous` is null. Throws
  /// std::runtime_error when no plan can be found.
  virtual BeliefPlan Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                          const BeliefPlan* previous, int steps_elapsed) const = 0;

  /// "direct", "hierarchical".
  virtual std::string name() const = 0;
};

}  // namespace hpomdp
