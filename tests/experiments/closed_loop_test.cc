#include "hpomdp/diagrams/closed_loop.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <algorithm>

#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/episode.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/scenario.h"
#include "tests/experiments/nees.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

// Normalized estimation error squared (x - mu)' Sigma^-1 (x - mu) of one logged step; +inf when
// the covariance is singular (a belief that claims certainty it cannot have: V = 0 and W > 0).
testing::StepNees Nees(const EpisodeStep& s) {
  return testing::Nees(s.true_state, s.belief_mean, s.belief_covariance);
}

// A run that succeeded ended by the termination test, with the true state within the goal
// tolerance and the belief within the goal radius and covariance bound, before the step limit.
void ExpectSuccessIsComplete(const Scenario& scenario, const EpisodeResult& run) {
  if (run.success) {
    EXPECT_TRUE(run.terminated);
    EXPECT_LE(run.final_error.norm(), scenario.goal_tolerance);
    EXPECT_LT(run.final_max_cov_eig, scenario.max_covariance);
    EXPECT_LE((run.trajectory.back().belief_mean - scenario.goal).norm(), scenario.goal_radius);
  }
  EXPECT_LE(run.steps, scenario.max_steps);
}

// `runs` closed-loop runs of `planner` on `scenario` from seed 2024, on 2 threads.
PlannerRuns RunSeeds(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                     int runs) {
  ExperimentOptions options;
  options.runs = runs;
  options.seed = 2024;
  options.threads = 2;
  return RunPlanner(scenario, std::move(planner), options);
}

// The closed loop on the walled domain with the direct planner, from the paper's start (belief
// N([5, 5], 11.5 I), true start [3.5, 2]): the termination test holds and the true state ends
// within 0.2 of the goal. A success rate, so it is asserted over 50 seeded runs with a margin:
// these runs succeed in 49 of 50 with the default estimator (imm; gpb1, the paper's: 47); at least
// 45 are required. (10 runs asserting 9 had none: 8 or 9 of 10 is the same rate within one run.)
//
// The same runs check the belief against the true state (docs/estimators.md, "Consistency"). For a
// consistent filter the NEES of one step is chi-square with as many degrees of freedom as its
// covariance has rank (2, or fewer where imm knows a coordinate exactly on a wall: an error off
// the covariance's range is an infinite NEES, tests/experiments/nees.h):
// - at every step k = 1..20 (all 50 runs still going) the sum over the 50 independent runs is at
//   most the 0.975 quantile of chi-square(the summed degrees of freedom) (129.56 for 100): no step
//   is overconfident on average. (Measured with imm: means 0.3-2.5 per step, conservative once the
//   walls are touched; gpb1's were 1.27-2.14 of 2.)
// - at most 5 % + 1.645 binomial standard deviations of all steps exceed chi2(0.95);
// - no step is 5 sigma off (chi-square's tail 5.7e-7: 28.74 for 2 degrees of freedom, 25 for 1;
//   expected 0.0007 such steps in about 1300): the true state lies within 5 sigma of the belief.
// Before the gpb1 fixes the per-step means rose to 9.5 and 14 steps were more than 5 sigma off.
// About 30 s in a release build with 2 threads.
TEST(ClosedLoopTest, WalledDirectReachesTheGoalInAtLeast45Of50SeedsWithAConsistentBelief) {
  const Scenario scenario = test::MakeWalledScenario();
  const int runs = 50;
  const PlannerRuns result = RunSeeds(scenario, MakeDirectPlanner(scenario), runs);
  int successes = 0, steps = 0, above_95 = 0;
  Eigen::VectorXd nees_sum = Eigen::VectorXd::Zero(21);
  Eigen::VectorXi dof_sum = Eigen::VectorXi::Zero(21);
  for (const auto& run : result.runs) {
    successes += run.success ? 1 : 0;
    ExpectSuccessIsComplete(scenario, run);
    ASSERT_GT(run.trajectory.size(), 20u) << "run " << run.seed << " ended before step 20";
    for (const EpisodeStep& s : run.trajectory) {
      if (s.step == 0) continue;  // the initial belief, not an estimate
      const testing::StepNees nees = Nees(s);
      EXPECT_LE(nees.value, testing::ChiSquareFiveSigma(nees.dof))
          << "run " << run.seed << " step " << s.step << ": more than 5 sigma";
      ++steps;
      above_95 += nees.value > testing::ChiSquare95(nees.dof) ? 1 : 0;
      if (s.step <= 20) {
        nees_sum(s.step) += nees.value;
        dof_sum(s.step) += nees.dof;
      }
    }
  }
  EXPECT_GE(successes, 45);
  // The figures of docs/estimators.md ("Consistency").
  std::printf("successes %d/%d; %d steps, %d above chi2(0.95); NEES at steps 1..20:", successes,
              runs, steps, above_95);
  for (int k = 1; k <= 20; ++k) std::printf(" %.2f/%.2f", nees_sum(k) / runs, dof_sum(k) / 50.0);
  std::printf(" (NEES / degrees of freedom)\n");
  for (int k = 1; k <= 20; ++k) {
    EXPECT_LE(nees_sum(k), testing::ChiSquareUpper(dof_sum(k), 1.96)) << "NEES sum at step " << k;
  }
  const double expected = 0.05 * steps;
  EXPECT_LE(above_95, expected + 1.645 * std::sqrt(expected * 0.95)) << "of " << steps << " steps";
}

// The same with the hierarchical planner (a replan reruns its candidate search from the current
// belief): at least 9 of 10 seeds, every run's first plan visits a wall before the goal. The belief
// check is the known limitation of docs/estimators.md made visible: at seed 2024 one run (run 2)
// drives along the bottom wall toward the left one while the true state lags 0.9 behind; one noisy
// x reading that falls near the believed wall gives wall_left 72 % of the posterior, whose precise
// x model shrinks the x-variance from 0.049 to 0.020, and the belief stays 5-6 sigma off (NEES up
// to 33) for its last 12 steps. So at most one run of the ten may have a step beyond 5 sigma
// (NEES > 28.74); a second one is a regression. About 20 s in a release build with 2 threads.
TEST(ClosedLoopTest, WalledHierarchicalReachesTheGoalInNineOfTenSeeds) {
  const Scenario scenario = test::MakeWalledScenario();
  const PlannerRuns result = RunSeeds(scenario, MakeHierarchicalPlanner(scenario), 10);
  EXPECT_EQ(result.planner, "hierarchical");
  int successes = 0, runs_beyond_5_sigma = 0;
  for (const auto& run : result.runs) {
    successes += run.success ? 1 : 0;
    ExpectSuccessIsComplete(scenario, run);
    EXPECT_GE(run.first_plan.hierarchical.mode_sequence.size(), 3u) << "seed " << run.seed;
    bool beyond = false;
    for (const EpisodeStep& s : run.trajectory) {
      const testing::StepNees nees = Nees(s);
      beyond = beyond || (s.step > 0 && nees.value > testing::ChiSquareFiveSigma(nees.dof));
    }
    runs_beyond_5_sigma += beyond ? 1 : 0;
  }
  EXPECT_GE(successes, 9);
  EXPECT_LE(runs_beyond_5_sigma, 1);
}

// Same seed, same run, whatever the thread count.
TEST(ClosedLoopTest, RunsAreDeterministicAcrossThreadCounts) {
  Scenario scenario = test::MakeWalledScenario();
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
  // Different runs see different noise: their true states differ at some step (both may end
  // clamped in the walls' corner, where the final states are equal).
  bool differ = false;
  const std::size_t steps = std::min(a.runs[0].trajectory.size(), a.runs[1].trajectory.size());
  for (std::size_t k = 0; k < steps; ++k) {
    differ = differ || a.runs[0].trajectory[k].true_state != a.runs[1].trajectory[k].true_state;
  }
  EXPECT_TRUE(differ);
}

TEST(ClosedLoopTest, DiagramWiringIsComplete) {
  const Scenario scenario = test::MakeWalledScenario();
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario));
  const std::string dot = loop.diagram->GetGraphvizString();
  for (const char* block : {"planner", "blqr", "plant", "sensor", "estimator", "guard_monitor"}) {
    EXPECT_NE(dot.find(block), std::string::npos) << block;
  }
}

// The diagram exports the planner block's "plan" and "status" (as "planner_status"); after the
// first step they are the block's plan and bookkeeping, and the controller follows that plan.
TEST(ClosedLoopTest, ExportsThePlanAndThePlannerStatus) {
  const Scenario scenario = test::MakeWalledScenario();
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario));
  Simulator simulator(*loop.diagram);
  simulator.Initialize();
  simulator.AdvanceTo(0.5);  // planner (t = 0) and controller (t = 0.2) have run once
  const Context& root = simulator.get_context();
  const Context& planner = loop.diagram->GetSubsystemContext(*loop.planner, root);
  const auto& plan = loop.diagram->GetOutputPort("plan").Eval<BeliefPlan>(root);
  const auto& status = loop.diagram->GetOutputPort("planner_status").Eval<PlannerStatus>(root);
  ASSERT_EQ(plan.horizon(), scenario.planner.horizon);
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
