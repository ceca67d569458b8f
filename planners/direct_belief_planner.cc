#include "hpomdp/planners/direct_belief_planner.h"

#include "hpomdp/planners/belief_vector.h"

namespace hpomdp {

BeliefPlan DirectBeliefPlanner::Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                                     const BeliefPlan* previous, int steps_elapsed) const {
  const Eigen::VectorXd mean = belief.MixtureMean();
  const Eigen::MatrixXd cov = belief.MixtureCovariance();
  if (previous == nullptr) return planner_->Plan(mean, cov, goal);
  Eigen::VectorXd b0(BeliefVectorSize(static_cast<int>(mean.size())));
  PackBelief<double>(mean, cov, b0);
  return planner_->WarmStart(b0, goal, *previous, steps_elapsed);
}

}  // namespace hpomdp
