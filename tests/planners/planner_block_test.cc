#include "hpomdp/planners/planner_block.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr int kHorizon = 5;

// A hand-made plan of horizon 5 from `start`: means start + t (0.5, -0.25), covariances
// diag(2, 1) / (t + 1), controls (t, -t) + tag, mode weights (1, 0).
BeliefPlan MakePlan(const Eigen::Vector2d& start, int tag) {
  BeliefPlan plan;
  for (int t = 0; t <= kHorizon; ++t) {
    plan.times.push_back(t);
    plan.means.push_back(start + t * Eigen::Vector2d(0.5, -0.25));
    plan.covariances.push_back(Eigen::Matrix2d(Eigen::Vector2d(2.0, 1.0).asDiagonal()) / (t + 1.0));
    plan.mode_weights.push_back(Eigen::Vector2d(1.0, 0.0));
    if (t < kHorizon) plan.controls.push_back(Eigen::Vector2d(t + tag, -t + tag));
  }
  plan.mode_names = {"a", "b"};
  plan.cost = tag;
  return plan;
}

// Counts its calls, records what it was given, plans MakePlan(mean of the belief, call number) and
// throws on the calls listed in failing_calls (1-based).
class FakePlanner final : public BeliefPlanner {
 public:
  explicit FakePlanner(std::set<int> failing_calls = {})
      : failing_calls_(std::move(failing_calls)) {}

  BeliefPlan Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                  const BeliefPlan* previous, int steps_elapsed) const override {
    ++calls;
    had_previous.push_back(previous != nullptr);
    previous_costs.push_back(previous != nullptr ? previous->cost : -1.0);
    elapsed.push_back(steps_elapsed);
    goals.push_back(goal);
    if (failing_calls_.count(calls) != 0) {
      throw std::runtime_error("fake solver did not converge on call " + std::to_string(calls));
    }
    return MakePlan(belief.MixtureMean(), calls);
  }
  std::string name() const override { return "fake"; }

  mutable int calls = 0;
  mutable std::vector<bool> had_previous;
  mutable std::vector<double> previous_costs;
  mutable std::vector<int> elapsed;
  mutable std::vector<Eigen::VectorXd> goals;

 private:
  std::set<int> failing_calls_;
};

PlannerBlockOptions Options() {
  PlannerBlockOptions options;
  options.period = 1.0;
  options.offset = 0.5;  // updates at 0.5, 1.5, 2.5, ...
  options.goal = Eigen::Vector2d(10.0, 10.0);
  options.replan_threshold = 0.5;
  options.goal_radius = 0.2;
  options.max_covariance = 1.0;
  return options;
}

HybridBelief Gaussian(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov) {
  return HybridBelief::Gaussian(mean, cov, Eigen::Vector2d(0.7, 0.3));
}

// The belief the plan expects at step t, moved by d_mean and d_cov.
HybridBelief PlannedBelief(const BeliefPlan& plan, int t, const Eigen::Vector2d& d_mean = {0, 0},
                           const Eigen::Matrix2d& d_cov = Eigen::Matrix2d::Zero()) {
  return Gaussian(Eigen::Vector2d(plan.means[t]) + d_mean,
                  Eigen::Matrix2d(plan.covariances[t]) + d_cov);
}

// A block in a Simulator, with the belief fed by FixValue before each update.
struct Harness {
  explicit Harness(std::shared_ptr<FakePlanner> fake, PlannerBlockOptions options = Options())
      : planner(std::move(fake)), block(planner, 2, 2, std::move(options)) {
    block.set_name("planner_under_test");
    simulator = std::make_unique<Simulator>(block);
  }
  // Feeds `belief` and runs the update k (at 0.5 + k).
  void Update(int k, const HybridBelief& belief) {
    block.belief_input().FixValue(&simulator->get_mutable_context(), belief);
    simulator->AdvanceTo(0.5 + k + 0.25);
  }
  const PlannerStatus& status() const { return block.GetStatus(simulator->get_context()); }
  const BeliefPlan& plan() const { return block.GetPlan(simulator->get_context()); }

  std::shared_ptr<FakePlanner> planner;
  PlannerBlock block;
  std::unique_ptr<Simulator> simulator;
};

const Eigen::Vector2d kStart(1.0, 2.0);
const Eigen::Matrix2d kStartCov = 2.0 * Eigen::Matrix2d::Identity();

TEST(PlannerBlockTest, FirstPlanHappensAtTheFirstUpdate) {
  Harness h(std::make_shared<FakePlanner>());
  h.block.belief_input().FixValue(&h.simulator->get_mutable_context(), Gaussian(kStart, kStartCov));
  h.simulator->AdvanceTo(0.4);
  EXPECT_EQ(h.planner->calls, 0);
  EXPECT_FALSE(h.status().has_plan);
  h.simulator->AdvanceTo(0.6);
  ASSERT_EQ(h.planner->calls, 1);
  EXPECT_FALSE(h.planner->had_previous[0]);
  EXPECT_EQ(h.planner->goals[0], Eigen::Vector2d(10.0, 10.0));
  const PlannerStatus& s = h.status();
  EXPECT_TRUE(s.has_plan);
  EXPECT_EQ(s.step, 0);
  EXPECT_EQ(s.replans, 0);
  EXPECT_EQ(h.plan().horizon(), kHorizon);
  EXPECT_EQ(h.plan().means[0], kStart);
  EXPECT_GE(s.first_plan_time_s, 0.0);
  EXPECT_EQ(s.total_plan_time_s, s.first_plan_time_s);
}

TEST(PlannerBlockTest, PublishesThePlanItsStepAndTheStatusOnSeparatePorts) {
  Harness h(std::make_shared<FakePlanner>());
  const Context& context = h.simulator->get_context();
  // Before the first update: an empty plan, step 0, no plan in the status.
  EXPECT_EQ(h.block.plan_output().Eval<BeliefPlan>(context).horizon(), 0);
  EXPECT_EQ(h.block.plan_step_output().Eval(context), Eigen::VectorXd::Zero(1));
  EXPECT_FALSE(h.block.status_output().Eval<PlannerStatus>(context).has_plan);
  h.Update(0, Gaussian(kStart, kStartCov));
  const BeliefPlan first = h.plan();
  h.Update(1, PlannedBelief(first, 1));
  h.Update(2, PlannedBelief(first, 2));
  // "plan" carries the plan the fake made first: MakePlan(kStart, 1).
  const auto& plan = h.block.plan_output().Eval<BeliefPlan>(context);
  EXPECT_EQ(plan.cost, 1.0);
  EXPECT_EQ(plan.means[3], Eigen::Vector2d(kStart + 3 * Eigen::Vector2d(0.5, -0.25)));
  EXPECT_EQ(plan.controls[2], Eigen::Vector2d(3.0, -1.0));
  // "plan_step" the step due now, "status" the bookkeeping.
  EXPECT_EQ(h.block.plan_step_output().Eval(context), Eigen::VectorXd::Constant(1, 2.0));
  const auto& status = h.block.status_output().Eval<PlannerStatus>(context);
  EXPECT_TRUE(status.has_plan);
  EXPECT_EQ(status.step, 2);
  EXPECT_EQ(status.replans, 0);
  EXPECT_EQ(h.block.get_output_port(0).get_name(), "plan");
  EXPECT_EQ(h.block.get_output_port(1).get_name(), "plan_step");
  EXPECT_EQ(h.block.get_output_port(2).get_name(), "status");
}

TEST(PlannerBlockTest, ReplansWhenTheDeviationExceedsTheThresholdAndNotOtherwise) {
  Harness h(std::make_shared<FakePlanner>());
  h.Update(0, Gaussian(kStart, kStartCov));
  const BeliefPlan first = h.plan();
  const double threshold = Options().replan_threshold;
  // Step 1: the mean is off by 0.9 threshold, the covariance as planned: keep the plan.
  h.Update(1, PlannedBelief(first, 1, Eigen::Vector2d(0.0, 0.9 * threshold)));
  EXPECT_EQ(h.planner->calls, 1);
  EXPECT_EQ(h.status().step, 1);
  EXPECT_NEAR(h.status().last_deviation, 0.9 * threshold, 1e-12);
  // Step 2: the mean is as planned, the covariance is off by 0.9 threshold in Frobenius norm: keep.
  const Eigen::Matrix2d unit = Eigen::Matrix2d::Identity() / std::sqrt(2.0);  // Frobenius norm 1
  h.Update(2, PlannedBelief(first, 2, Eigen::Vector2d::Zero(), 0.9 * threshold * unit));
  EXPECT_EQ(h.planner->calls, 1);
  EXPECT_EQ(h.status().step, 2);
  EXPECT_NEAR(h.status().last_deviation, 0.9 * threshold, 1e-12);
  // Step 3: the covariance is off by 1.1 threshold: replan from this belief.
  const HybridBelief off = PlannedBelief(first, 3, Eigen::Vector2d::Zero(), 1.1 * threshold * unit);
  h.Update(3, off);
  ASSERT_EQ(h.planner->calls, 2);
  EXPECT_TRUE(h.planner->had_previous[1]);
  EXPECT_EQ(h.planner->previous_costs[1], 1.0);  // the first plan was handed over
  EXPECT_EQ(h.planner->elapsed[1], 3);
  EXPECT_NEAR(h.status().last_deviation, 1.1 * threshold, 1e-12);
  EXPECT_EQ(h.status().replans, 1);
  EXPECT_EQ(h.status().step, 0);
  EXPECT_EQ(h.plan().cost, 2.0);
  EXPECT_EQ(h.plan().means[0], off.MixtureMean());
  // Step 1 of the new plan: the mean is off by 1.1 threshold: replan again.
  const BeliefPlan second = h.plan();
  h.Update(4, PlannedBelief(second, 1, Eigen::Vector2d(-1.1 * threshold, 0.0)));
  EXPECT_EQ(h.planner->calls, 3);
  EXPECT_EQ(h.planner->elapsed[2], 1);
  EXPECT_EQ(h.status().replans, 2);
  EXPECT_EQ(h.status().failed_replans, 0);
}

TEST(PlannerBlockTest, ReplansWhenThePlanIsUsedUp) {
  Harness h(std::make_shared<FakePlanner>());
  h.Update(0, Gaussian(kStart, kStartCov));
  const BeliefPlan first = h.plan();
  for (int t = 1; t < kHorizon; ++t) {  // exactly on the plan: no replan
    h.Update(t, PlannedBelief(first, t));
    EXPECT_EQ(h.planner->calls, 1) << "step " << t;
    EXPECT_EQ(h.status().step, t);
    EXPECT_NEAR(h.status().last_deviation, 0.0, 1e-12);
  }
  // Step 5 = the horizon: no control left, replan even though the belief is on the plan.
  h.Update(kHorizon, PlannedBelief(first, kHorizon));
  ASSERT_EQ(h.planner->calls, 2);
  EXPECT_EQ(h.planner->elapsed[1], kHorizon);
  EXPECT_EQ(h.status().replans, 1);
  EXPECT_EQ(h.status().step, 0);
  EXPECT_EQ(h.plan().means[0], first.means[kHorizon]);
}

TEST(PlannerBlockTest, AFailedReplanKeepsTheOldPlanAndIsCounted) {
  Harness h(std::make_shared<FakePlanner>(std::set<int>{2}));
  h.Update(0, Gaussian(kStart, kStartCov));
  const BeliefPlan first = h.plan();
  h.Update(1, PlannedBelief(first, 1,
                            Eigen::Vector2d(2.0, 0.0)));  // deviation 2 > threshold: replan throws
  EXPECT_EQ(h.planner->calls, 2);
  EXPECT_EQ(h.status().failed_replans, 1);
  EXPECT_NE(h.status().last_failure.find("did not converge on call 2"), std::string::npos)
      << h.status().last_failure;
  EXPECT_EQ(h.status().replans, 0);
  EXPECT_TRUE(h.status().has_plan);
  EXPECT_EQ(h.plan().cost, 1.0);  // still the first plan
  EXPECT_EQ(h.plan().means[2], first.means[2]);
  EXPECT_EQ(h.status().step, 1);
  // Back on the plan at step 2: it is followed, no new attempt.
  h.Update(2, PlannedBelief(first, 2));
  EXPECT_EQ(h.planner->calls, 2);
  EXPECT_EQ(h.status().step, 2);
  // Off again at step 3: the replan succeeds this time.
  h.Update(3, PlannedBelief(first, 3, Eigen::Vector2d(0.0, -2.0)));
  EXPECT_EQ(h.planner->calls, 3);
  EXPECT_EQ(h.status().replans, 1);
  EXPECT_EQ(h.status().failed_replans, 1);
  EXPECT_EQ(h.plan().cost, 3.0);
  EXPECT_EQ(h.status().step, 0);
}

TEST(PlannerBlockTest, AFailedFirstPlanFailsTheSimulationNamingTheBlock) {
  Harness h(std::make_shared<FakePlanner>(std::set<int>{1}));
  h.block.belief_input().FixValue(&h.simulator->get_mutable_context(), Gaussian(kStart, kStartCov));
  try {
    h.simulator->AdvanceTo(3.0);
    FAIL() << "the simulation went on without a plan";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("planner_under_test"), std::string::npos) << what;
    EXPECT_NE(what.find("the first plan failed"), std::string::npos) << what;
    EXPECT_NE(what.find("did not converge on call 1"), std::string::npos) << what;
  }
  EXPECT_EQ(h.planner->calls, 1);
}

TEST(PlannerBlockTest, TerminatesWhenThePapersTestHolds) {
  Harness h(std::make_shared<FakePlanner>());
  // |mean - goal| = 0.1 sqrt(2) <= 0.2 and eig([[0.6, 0.3], [0.3, 0.6]]) = {0.9, 0.3}: 0.9 < 1.
  h.block.belief_input().FixValue(
      &h.simulator->get_mutable_context(),
      Gaussian(Eigen::Vector2d(10.1, 9.9), Eigen::Matrix2d{{0.6, 0.3}, {0.3, 0.6}}));
  const SimulatorStatus status = h.simulator->AdvanceTo(10.0);
  EXPECT_TRUE(status.reached_termination());
  // The first update (t = 0.5) terminated, before any plan, and the Simulator stops at that
  // update's time.
  EXPECT_EQ(status.time, 0.5);
  EXPECT_NE(status.system.find("planner_under_test"), std::string::npos);
  EXPECT_TRUE(h.status().terminated);
  EXPECT_EQ(h.planner->calls, 0);

  const PlannerBlock& block = h.block;
  // Largest eigenvalue 0.6 + 0.41 = 1.01 >= 1: not reached.
  EXPECT_FALSE(block.GoalReached(
      Gaussian(Eigen::Vector2d(10.1, 9.9), Eigen::Matrix2d{{0.6, 0.41}, {0.41, 0.6}})));
  // 0.21 from the goal: not reached; 0.19: reached.
  EXPECT_FALSE(
      block.GoalReached(Gaussian(Eigen::Vector2d(10.0, 10.21), 0.5 * Eigen::Matrix2d::Identity())));
  EXPECT_TRUE(
      block.GoalReached(Gaussian(Eigen::Vector2d(10.0, 10.19), 0.5 * Eigen::Matrix2d::Identity())));
  // The test is on the mixture: two tight components 1 to each side of the goal have mixture mean
  // at the goal but mixture variance 0.1 + 1 = 1.1 along x.
  const HybridBelief split(
      Eigen::Vector2d(0.5, 0.5), {Eigen::Vector2d(9.0, 10.0), Eigen::Vector2d(11.0, 10.0)},
      {0.1 * Eigen::MatrixXd::Identity(2, 2), 0.1 * Eigen::MatrixXd::Identity(2, 2)},
      Eigen::Vector2d(1.0, 0.0));
  EXPECT_FALSE(block.GoalReached(split));

  // Far from the goal the block plans instead of terminating.
  Harness far(std::make_shared<FakePlanner>());
  far.Update(0, Gaussian(Eigen::Vector2d(10.0, 10.21), 0.5 * Eigen::Matrix2d::Identity()));
  EXPECT_FALSE(far.status().terminated);
  EXPECT_EQ(far.planner->calls, 1);
}

TEST(PlannerBlockTest, DeviationIsTheLargerOfTheMeanAndFrobeniusCovarianceErrors) {
  // Two components, weights 0.25 / 0.75: mixture mean (2.5, 1.5); mixture covariance by hand
  //   0.25 (diag(1, 2) + 2.25 J) + 0.75 ([[0.5, 0.1], [0.1, 0.3]] + 0.25 J)
  //   = [[1.375, 0.825], [0.825, 1.475]]   (J = all ones, deviations (-1.5, -1.5) and (0.5, 0.5)).
  const HybridBelief belief(Eigen::Vector2d(0.25, 0.75),
                            {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(3.0, 2.0)},
                            {Eigen::MatrixXd(Eigen::Vector2d(1.0, 2.0).asDiagonal()),
                             Eigen::MatrixXd(Eigen::Matrix2d{{0.5, 0.1}, {0.1, 0.3}})},
                            Eigen::Vector2d(0.5, 0.5));
  BeliefPlan plan = MakePlan(Eigen::Vector2d::Zero(), 0);
  // Step 2: mean error |(0, 0.5)| = 0.5, covariance error |diag(0.375, 0)|_F = 0.375 -> 0.5.
  plan.means[2] = Eigen::Vector2d(2.5, 1.0);
  plan.covariances[2] = Eigen::Matrix2d{{1.0, 0.825}, {0.825, 1.475}};
  EXPECT_NEAR(PlannerBlock::Deviation(belief, plan, 2), 0.5, 1e-12);
  // Step 3: mean error |(0.3, 0.4)| = 0.5, covariance error |diag(1, -1)|_F = sqrt(2) -> sqrt(2).
  plan.means[3] = Eigen::Vector2d(2.2, 1.1);
  plan.covariances[3] = Eigen::Matrix2d{{0.375, 0.825}, {0.825, 2.475}};
  EXPECT_NEAR(PlannerBlock::Deviation(belief, plan, 3), std::sqrt(2.0), 1e-12);
  // On the plan: zero.
  plan.means[4] = Eigen::Vector2d(2.5, 1.5);
  plan.covariances[4] = Eigen::Matrix2d{{1.375, 0.825}, {0.825, 1.475}};
  EXPECT_NEAR(PlannerBlock::Deviation(belief, plan, 4), 0.0, 1e-12);
}

}  // namespace
}  // namespace hpomdp
