#include "hpomdp/planners/planner_block.h"

#include <chrono>
#include <stdexcept>

namespace hpomdp {

PlannerBlock::PlannerBlock(std::shared_ptr<const BeliefPlanner> planner, int num_states,
                           int num_modes, PlannerBlockOptions options)
    : planner_(std::move(planner)), options_(std::move(options)) {
  if (planner_ == nullptr) throw std::invalid_argument("PlannerBlock: planner is null");
  if (options_.goal.size() != num_states) {
    throw std::invalid_argument("PlannerBlock: goal has size " +
                                std::to_string(options_.goal.size()) + ", expected " +
                                std::to_string(num_states));
  }
  if (!(options_.replan_threshold > 0) || !(options_.goal_radius > 0) ||
      !(options_.max_covariance > 0)) {
    throw std::invalid_argument(
        "PlannerBlock: replan_threshold, goal_radius and max_covariance must be > 0");
  }
  DeclareAbstractInputPort("belief", HybridBelief(1, num_states, num_modes));
  DeclareAbstractState(BeliefPlan{});
  DeclareAbstractState(PlannerStatus{});
  DeclareAbstractOutputPort("plan", BeliefPlan{}, &PlannerBlock::CalcPlan, kAbstractStateTicket);
  DeclareVectorOutputPort("plan_step", 1, &PlannerBlock::CalcPlanStep, kAbstractStateTicket);
  DeclareAbstractOutputPort("status", PlannerStatus{}, &PlannerBlock::CalcStatus,
                            kAbstractStateTicket);
  DeclarePeriodicUnrestrictedUpdateEvent(options_.period, options_.offset, &PlannerBlock::Update);
}

const BeliefPlan& PlannerBlock::GetPlan(const Context& context) const {
  ValidateContext(context);
  return context.get_abstract_state<BeliefPlan>(0);
}

const PlannerStatus& PlannerBlock::GetStatus(const Context& context) const {
  ValidateContext(context);
  return context.get_abstract_state<PlannerStatus>(1);
}

double PlannerBlock::Deviation(const HybridBelief& belief, const BeliefPlan& plan, int step) {
  const double mean_error = (belief.MixtureMean() - plan.means.at(step)).norm();
  const double cov_error = (belief.MixtureCovariance() - plan.covariances.at(step)).norm();
  return std::max(mean_error, cov_error);
}

bool PlannerBlock::GoalReached(const HybridBelief& belief) const {
  const Eigen::VectorXd mean = belief.MixtureMean();
  const Eigen::MatrixXd cov = belief.MixtureCovariance();
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov, Eigen::EigenvaluesOnly)
                             .eigenvalues()
                             .maxCoeff();
  return (mean - options_.goal).norm() <= options_.goal_radius && largest < options_.max_covariance;
}

void PlannerBlock::Replan(const HybridBelief& belief, BeliefPlan* plan,
                          PlannerStatus* status) const {
  const auto start = std::chrono::steady_clock::now();
  BeliefPlan next =
      planner_->Plan(belief, options_.goal, status->has_plan ? plan : nullptr, status->step);
  // The planner's own time: a wait for the process-wide Ipopt lock (other threads' solves) is
  // not planning.
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
      next.stats.lock_wait_s;
  if (!status->has_plan) {
    status->first_plan_time_s = seconds;
  } else {
    ++status->replans;
  }
  status->total_plan_time_s += seconds;
  *plan = std::move(next);
  status->has_plan = true;
  status->step = 0;
}

EventStatus PlannerBlock::Update(const Context& context, State* state) const {
  const auto& belief = belief_input().Eval<HybridBelief>(context);
  auto& plan = state->get_mutable_abstract_state<BeliefPlan>(0);
  auto& status = state->get_mutable_abstract_state<PlannerStatus>(1);
  if (GoalReached(belief)) {
    status.terminated = true;
    return EventStatus::ReachedTermination(
        "goal reached: belief within " + std::to_string(options_.goal_radius) +
        " of the goal with max covariance below " + std::to_string(options_.max_covariance));
  }
  if (!status.has_plan) {
    try {
      Replan(belief, &plan, &status);
    } catch (const std::runtime_error& e) {
      return EventStatus::Failed(std::string("the first plan failed: ") + e.what());
    }
    return EventStatus::Succeeded();
  }
  ++status.step;
  const bool used_up = status.step >= plan.horizon();
  if (!used_up) status.last_deviation = Deviation(belief, plan, status.step);
  if (used_up || status.last_deviation > options_.replan_threshold) {
    try {
      Replan(belief, &plan, &status);
    } catch (const std::runtime_error& e) {
      ++status.failed_replans;
      status.last_failure = e.what();
    }
  }
  return EventStatus::Succeeded();
}

void PlannerBlock::CalcPlan(const Context& context, BeliefPlan* plan) const {
  *plan = context.get_abstract_state<BeliefPlan>(0);
}

void PlannerBlock::CalcPlanStep(const Context& context, Eigen::VectorXd* step) const {
  (*step)(0) = context.get_abstract_state<PlannerStatus>(1).step;
}

void PlannerBlock::CalcStatus(const Context& context, PlannerStatus* status) const {
  *status = context.get_abstract_state<PlannerStatus>(1);
}

}  // namespace hpomdp
