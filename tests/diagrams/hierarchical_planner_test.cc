#include "hpomdp/planners/hierarchical_planner.h"

#include <gtest/gtest.h>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/scenario/scenario.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

// The hierarchical planner on `walled` from the paper's start: belief N([5, 5], 11.5 I), goal 0.
// One plan per test suite (each takes about a second in the release build).
class HierarchicalWalledTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(test::MakeWalledScenario());
    planner_ = MakeHierarchicalPlanner(*scenario_);
    plan_ = new BeliefPlan(Plan(*planner_));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete scenario_;
    planner_.reset();
  }
  static BeliefPlan Plan(const HierarchicalPlanner& planner) {
    return planner.Plan(scenario_->belief_mean, scenario_->belief_covariance, scenario_->goal);
  }
  static double MaxEigenvalue(const Eigen::MatrixXd& cov) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov).eigenvalues().maxCoeff();
  }

  static Scenario* scenario_;
  static std::shared_ptr<const HierarchicalPlanner> planner_;
  static BeliefPlan* plan_;
};

Scenario* HierarchicalWalledTest::scenario_ = nullptr;
std::shared_ptr<const HierarchicalPlanner> HierarchicalWalledTest::planner_;
BeliefPlan* HierarchicalWalledTest::plan_ = nullptr;

TEST_F(HierarchicalWalledTest, VisitsAWallAndEndsMoreCertainThanFreeSpaceFilteringCan) {
  const HierarchicalPlanInfo& h = plan_->hierarchical;
  ASSERT_GE(h.mode_sequence.size(), 3u) << "the chosen sequence has no intermediate mode";
  EXPECT_EQ(h.mode_sequence.front(), "free");
  EXPECT_EQ(h.mode_sequence.back(), "goal");
  for (std::size_t i = 1; i + 1 < h.mode_sequence.size(); ++i) {
    EXPECT_TRUE(h.mode_sequence[i] == "wall_left" || h.mode_sequence[i] == "wall_bottom");
  }
  // Free-space Kalman filtering with V = 0 and W = 15 I over the plan's T steps from 11.5 I:
  // Sigma_T = 1 / (1 / 11.5 + T / 15) per axis.
  const double T = plan_->horizon();
  const double free_space = 1.0 / (1.0 / 11.5 + T / 15.0);
  EXPECT_LT(MaxEigenvalue(plan_->covariances.back()), 0.1 * free_space);
  EXPECT_LT((plan_->means.back() - scenario_->goal).norm(), scenario_->goal_radius);
}

TEST_F(HierarchicalWalledTest, TheDirectCandidateIsFirstAndIsTheDirectPlan) {
  const HierarchicalPlanInfo& h = plan_->hierarchical;
  ASSERT_EQ(h.candidates.size(), 5u);  // [], [left], [bottom], [left bottom], [bottom left]
  EXPECT_EQ(h.legs_solved, 9);         // 1 + 2 first legs + 2 second legs + 4 final legs
  EXPECT_EQ(h.candidates[0].sequence, (std::vector<std::string>{"free", "goal"}));
  const BeliefPlan direct = planner_->direct_planner().Plan(
      scenario_->belief_mean, scenario_->belief_covariance, scenario_->goal);
  EXPECT_EQ(h.candidates[0].cost, direct.cost);
  EXPECT_EQ(h.candidates[0].legs, 1);
}

TEST_F(HierarchicalWalledTest, TheChosenCandidateRanksBestAndItsLegsAreStitched) {
  const HierarchicalPlanInfo& h = plan_->hierarchical;
  const PlanCandidate& chosen = h.candidates.at(static_cast<std::size_t>(h.chosen));
  for (const PlanCandidate& c : h.candidates) {
    if (c.feasible) {
      EXPECT_LE(chosen.score, c.score + planner_->options().ranking_tolerance);
    }
  }
  EXPECT_EQ(chosen.sequence, h.mode_sequence);
  EXPECT_DOUBLE_EQ(plan_->cost, chosen.cost);
  ASSERT_EQ(h.leg_starts.size(), static_cast<std::size_t>(chosen.legs));
  ASSERT_EQ(h.leg_goals.size(), h.leg_starts.size());
  // Legs of 12 steps (scenario.hierarchical.leg_horizon) unless the direct candidate won.
  EXPECT_EQ(plan_->horizon(), chosen.legs == 1 ? 20 : 12 * chosen.legs);
  for (std::size_t l = 0; l < h.leg_starts.size(); ++l) {
    EXPECT_EQ(h.leg_starts[l], static_cast<int>(12 * l));
  }
  EXPECT_EQ(plan_->means.size(), plan_->controls.size() + 1);
  // The legs join up: the stitched controls rolled out from the start through the belief
  // dynamics give the stitched beliefs (each leg starts from the previous leg's end belief).
  const BeliefDynamics& dynamics = planner_->direct_planner().dynamics();
  BeliefDynamicsWorkspace ws = dynamics.MakeWorkspace();
  Eigen::VectorXd b = MakeBeliefVector(plan_->means[0], plan_->covariances[0]);
  for (int t = 0; t < plan_->horizon(); ++t) {
    dynamics.Calc(b, plan_->controls[static_cast<std::size_t>(t)], &ws);
    b = ws.next;
    const Eigen::VectorXd expected =
        MakeBeliefVector(plan_->means[static_cast<std::size_t>(t + 1)],
                         plan_->covariances[static_cast<std::size_t>(t + 1)]);
    ASSERT_LT((b - expected).norm(), 1e-9 * (1 + expected.norm())) << "step " << t + 1;
  }
}

TEST_F(HierarchicalWalledTest, ParallelLegsGiveTheSerialPlan) {
  Scenario scenario = *scenario_;
  scenario.hierarchical.threads = 2;
  const BeliefPlan parallel = Plan(*MakeHierarchicalPlanner(scenario));
  ASSERT_EQ(parallel.means.size(), plan_->means.size());
  for (std::size_t t = 0; t < parallel.means.size(); ++t) {
    EXPECT_EQ(parallel.means[t], plan_->means[t]) << "step " << t;
    EXPECT_EQ(parallel.covariances[t], plan_->covariances[t]) << "step " << t;
  }
  for (std::size_t c = 0; c < parallel.hierarchical.candidates.size(); ++c) {
    EXPECT_EQ(parallel.hierarchical.candidates[c].cost, plan_->hierarchical.candidates[c].cost);
  }
}

// Footnote 1's length penalty: at 1 per intermediate mode (Hellinger distances are at most 1) no
// candidate with a wall can beat the direct one, whose score is its Hellinger distance alone.
TEST_F(HierarchicalWalledTest, ALengthPenaltyOfOnePrefersTheDirectCandidate) {
  Scenario scenario = *scenario_;
  scenario.hierarchical.length_penalty = 1.0;
  const BeliefPlan plan = Plan(*MakeHierarchicalPlanner(scenario));
  EXPECT_EQ(plan.hierarchical.chosen, 0);
  EXPECT_EQ(plan.hierarchical.mode_sequence, (std::vector<std::string>{"free", "goal"}));
  for (const PlanCandidate& c : plan.hierarchical.candidates) {
    if (c.feasible) {
      EXPECT_DOUBLE_EQ(c.score, c.hellinger + (c.legs - 1) * 1.0);
    }
  }
}

TEST(HierarchicalPlannerTest, AnUnknownGoalModeIsRefusedByName) {
  Scenario scenario = test::MakeWalledScenario();
  scenario.hierarchical.goal_mode = "target";
  try {
    MakeHierarchicalPlanner(scenario);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("target"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hpomdp
