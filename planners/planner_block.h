#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/planners/belief_plan.h"
#include "hpomdp/planners/belief_planner.h"

namespace hpomdp {

/// Options of PlannerBlock.
struct PlannerBlockOptions {
  double period = 1.0;
  double offset = 0.0;
  /// Goal mean.
  Eigen::VectorXd goal;
  /// Replan when the belief deviates from the plan by more than
  /// replan_threshold (state units; see PlannerBlock for the norm).
  double replan_threshold = 1.0;
  /// Termination (paper): the belief's mean within goal_radius of the goal
  /// and the largest covariance eigenvalue below max_covariance.
  double goal_radius = 0.2;
  double max_covariance = 1.0;
};

/// The planner block's replan bookkeeping, published on "status": whether a
/// plan exists, the step of it that is due, and counters. (The plan itself is
/// published on "plan".)
struct PlannerStatus {
  bool has_plan = false;
  /// Index t of the plan step due now (plan.means[t] is the belief expected now).
  int step = 0;
  int replans = 0;
  /// Wall time of the first plan, and of all plans (seconds).
  double first_plan_time_s = 0.0;
  double total_plan_time_s = 0.0;
  /// Replans whose solve failed (the previous plan was kept), and the last
  /// solver message.
  int failed_replans = 0;
  std::string last_failure;
  /// Deviation of the belief from the plan at the last update.
  double last_deviation = 0.0;
  bool terminated = false;
};

/// The planner as a block (paper sections 4.2-4.4). At t = offset + k T it
/// reads the current belief and
///   1. ends the simulation (ReachedTermination) when the paper's
///      termination test holds: |mean - goal| <= goal_radius and
///      max eig(covariance) < max_covariance;
///   2. plans from the belief if it has no plan yet;
///   3. otherwise advances one step along the plan and replans from the
///      belief when the plan is used up or the belief deviates more than
///      replan_threshold from the planned one, with deviation
///        d = max(|mean - planned mean|_2, |cov - planned cov|_F)
///      (both in the state's units: the mean error, and the covariance
///      error as a matrix norm).
/// If a replan fails (the solver did not converge), the block keeps the plan
/// it has, counts the failure in PlannerStatus::failed_replans and tries
/// again at the next step; if the very first plan fails, the simulation
/// fails with the solver's message.
/// The plan is abstract state 0, published on "plan" (a BeliefPlan, empty
/// before the first plan); the bookkeeping is abstract state 1, published on
/// "status" (PlannerStatus); the index of the plan step due now is published
/// on "plan_step" (size 1). The planner itself is shared and immutable.
class PlannerBlock final : public LeafSystem {
 public:
  PlannerBlock(std::shared_ptr<const BeliefPlanner> planner, int num_states, int num_modes,
               PlannerBlockOptions options);

  const InputPort& belief_input() const { return get_input_port(0); }
  /// The plan being followed (BeliefPlan).
  const OutputPort& plan_output() const { return get_output_port(0); }
  /// PlannerStatus::step as a 1-vector.
  const OutputPort& plan_step_output() const { return get_output_port(1); }
  /// The replan bookkeeping (PlannerStatus).
  const OutputPort& status_output() const { return get_output_port(2); }
  const BeliefPlan& GetPlan(const Context& context) const;
  const PlannerStatus& GetStatus(const Context& context) const;
  const PlannerBlockOptions& options() const { return options_; }
  const BeliefPlanner& planner() const { return *planner_; }

  /// The deviation norm above.
  static double Deviation(const HybridBelief& belief, const BeliefPlan& plan, int step);
  /// The paper's termination test.
  bool GoalReached(const HybridBelief& belief) const;

 private:
  EventStatus Update(const Context& context, State* state) const;
  void CalcPlan(const Context& context, BeliefPlan* plan) const;
  void CalcPlanStep(const Context& context, Eigen::VectorXd* step) const;
  void CalcStatus(const Context& context, PlannerStatus* status) const;
  void Replan(const HybridBelief& belief, BeliefPlan* plan, PlannerStatus* status) const;

  std::shared_ptr<const BeliefPlanner> planner_;
  PlannerBlockOptions options_;
};

}  // namespace hpomdp
