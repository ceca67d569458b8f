#include "hpomdp/diagrams/closed_loop.h"

#include <gtest/gtest.h>

#include "hpomdp/diagrams/episode.h"
#include "hpomdp/diagrams/experiment.h"
#include "hpomdp/diagrams/scenario.h"
#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

// The closed loop on the walled domain with the direct planner, from the paper's start (belief
// N([5, 5], 11.5 I), true start [3.5, 2]): the termination test holds and the true state ends
// within 0.2 of the goal. A success rate, so it is asserted over 50 seeded runs with a margin:
// `hpomdp run walled --runs 50 --seed 2024` succeeds in 48 of 50 (47 before the truncation fix);
// at least 45 are required, three runs of margin. (10 runs asserting 9 had none: 8 or 9 of 10 is
// the same rate within one run.) About 60 s in a release build with 2 threads.
TEST(ClosedLoopTest, WalledDirectReachesTheGoalInAtLeast45Of50Seeds) {
  const Scenario scenario = MakeWalledScenario();
  ExperimentOptions options;
  options.runs = 50;
  options.seed = 2024;
  options.threads = 2;
  const PlannerRuns result = RunPlanner(scenario, MakeDirectPlanner(scenario), options);
  int successes = 0;
  for (const auto& run : result.runs) {
    successes += run.success ? 1 : 0;
    if (run.success) {
      EXPECT_TRUE(run.terminated);
      EXPECT_LE(run.final_error.norm(), scenario.goal_tolerance);
      EXPECT_LT(run.final_max_cov_eig, scenario.max_covariance);
      EXPECT_LE((run.trajectory.back().belief_mean - scenario.goal).norm(), scenario.goal_radius);
    }
    EXPECT_LE(run.steps, scenario.max_steps);
  }
  EXPECT_GE(successes, 45);
}

// Same seed, same run, whatever the thread count.
TEST(ClosedLoopTest, RunsAreDeterministicAcrossThreadCounts) {
  Scenario scenario = MakeWalledScenario();
  scenario.max_steps = 8;
  auto planner = MakeDirectPlanner(scenario);
  ExperimentOptions one;
  one.runs = 2;
  one.seed = 5;
  one.threads = 1;
  ExperimentOptions two = one;
  two.threads = 2;
  const PlannerRuns a = RunPlanner(scenario, planner, one);
  const PlannerRuns b = RunPlanner(scenario, planner, two);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(a.runs[i].trajectory.size(), b.runs[i].trajectory.size());
    for (size_t k = 0; k < a.runs[i].trajectory.size(); ++k) {
      EXPECT_EQ(a.runs[i].trajectory[k].true_state, b.runs[i].trajectory[k].true_state);
      EXPECT_EQ(a.runs[i].trajectory[k].belief_mean, b.runs[i].trajectory[k].belief_mean);
    }
  }
  // Different runs see different noise.
  EXPECT_NE(a.runs[0].trajectory.back().true_state, a.runs[1].trajectory.back().true_state);
}

TEST(ClosedLoopTest, DiagramWiringIsComplete) {
  const Scenario scenario = MakeWalledScenario();
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario));
  const std::string dot = loop.diagram->GetGraphvizString();
  for (const char* block : {"planner", "blqr", "plant", "sensor", "estimator", "guard_monitor"}) {
    EXPECT_NE(dot.find(block), std::string::npos) << block;
  }
}

// The diagram exports the planner block's "plan" and "status" (as "planner_status"); after the
// first step they are the block's plan and bookkeeping, and the controller follows that plan.
TEST(ClosedLoopTest, ExportsThePlanAndThePlannerStatus) {
  const Scenario scenario = MakeWalledScenario();
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario));
  Simulator simulator(*loop.diagram);
  simulator.Initialize();
  simulator.AdvanceTo(0.5);  // planner (t = 0) and controller (t = 0.2) have run once
  const Context& root = simulator.get_context();
  const Context& planner = loop.diagram->GetSubsystemContext(*loop.planner, root);
  const auto& plan = loop.diagram->GetOutputPort("plan").Eval<BeliefPlan>(root);
  const auto& status = loop.diagram->GetOutputPort("planner_status").Eval<PlannerStatus>(root);
  ASSERT_EQ(plan.horizon(), scenario.horizon);
  EXPECT_EQ(plan.cost, loop.planner->GetPlan(planner).cost);
  EXPECT_TRUE(status.has_plan);
  EXPECT_EQ(status.step, 0);
  EXPECT_EQ(status.replans, 0);
  // At step 0 the belief is the plan's start, so the B-LQR applies the nominal control.
  const Eigen::VectorXd u = loop.diagram->GetOutputPort("u").Eval(root);
  EXPECT_LT((u - plan.controls[0]).norm(), 1e-9);
}

TEST(ClosedLoopTest, UnknownScenarioNamesTheKnownOnes) {
  try {
    MakeScenario("nowhere");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("walled"), std::string::npos);
  }
}

}  // namespace
}  // namespace hpomdp
