#pragma once

#include <memory>
#include <string>

#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/planners/direct_planner.h"

namespace hpomdp {

/// The direct planner (paper section 4.2) behind the BeliefPlanner
/// interface: plans from the belief's mixture mean and covariance, and warm
/// starts a replan from the remaining controls of the previous plan.
class DirectBeliefPlanner final : public BeliefPlanner {
 public:
  explicit DirectBeliefPlanner(std::shared_ptr<const DirectPlanner> planner)
      : planner_(std::move(planner)) {}

  BeliefPlan Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                  const BeliefPlan* previous, int steps_elapsed) const override;
  std::string name() const override { return "direct"; }
  const DirectPlanner& planner() const { return *planner_; }

 private:
  std::shared_ptr<const DirectPlanner> planner_;
};

}  // namespace hpomdp
