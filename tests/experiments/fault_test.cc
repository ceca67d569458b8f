// The closed loop on `walled` when the world misbehaves (docs/faults.md): the sensor goes silent,
// the robot is kidnapped, the true plant differs from the model, the solver fails inside a run.
// Each test states the outcome it measured; the many-seed sweeps are in fault_long_test.cc.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/episode.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/scenario/scenario.h"
#include "tests/experiments/fault_runs.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

using testing::AllFinite;
using testing::ReplanFailsPlanner;
using testing::RunKidnapped;

// A dropout of 10 steps from step 3 (the robot is crossing free space toward the wall): during it
// the estimator predicts only, so with V = 0 the belief covariance stays exactly where it was (eq.
// (5) with A = I: Sigma + 0) and the mean moves by the controls alone; after it the run goes on.
// Measured at seeds RunSeed(2024, 0..1): both succeed.
// gpb1, whose prediction with V = 0 leaves the covariance as it is in free space: a dropout shows
// as a constant covariance. (imm's combined covariance also moves with its hypotheses' weights;
// its predict-only update is tested in imm_belief_estimator_test.)
TEST(FaultTest, SensorDropoutOfTenStepsPredictsOnlyAndTheRunGoesOn) {
  Scenario scenario = test::MakeWalledScenario();
  scenario.estimator_kind = "gpb1";
  ClosedLoopFaults faults;
  faults.sensor_dropout = {{3.0, 13.0}};
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario), faults);
  ASSERT_NE(loop.sensor_dropout, nullptr);
  for (int i = 0; i < 2; ++i) {
    const EpisodeResult run = RunEpisode(scenario, loop, RunSeed(2024, i));
    ASSERT_TRUE(AllFinite(run)) << "run " << i;
    ASSERT_GT(run.trajectory.size(), 14u);
    // trajectory[k] is the end of step k - 1; steps 3..12 had no measurement.
    for (int k = 4; k <= 13; ++k) {
      const EpisodeStep& before = run.trajectory[k - 1];
      const EpisodeStep& s = run.trajectory[k];
      EXPECT_LT((s.belief_covariance - before.belief_covariance).cwiseAbs().maxCoeff(), 1e-9)
          << "run " << i << " step " << k;
    }
    // The first measurement after the dropout shrinks the belief again.
    EXPECT_LT(run.trajectory[14].belief_covariance.trace(),
              run.trajectory[13].belief_covariance.trace())
        << "run " << i;
    EXPECT_TRUE(run.success) << "run " << i;
  }
}

// Kidnapped robot (figures measured with gpb1; imm ends every run off the goal too): at step 8 the
// true state jumps by (+4, +4) (5.66 units, 1.4 standard deviations of the free-space sensor
// noise). The belief learns of it only through the noisy readings; the
// deviation test replans (replans before -> after the jump, measured: 4 -> 8, 2 -> 3, 3 -> 4), but
// the belief converges to the termination test before it has caught up with the true state: all
// three runs end by the termination test 1.3, 4.1 and 4.6 from the goal, recorded as failures
// (success false), never a crash or a non-finite belief. (Jumps of (1, 1): one of three recovers;
// (2, 2): none; docs/faults.md.)
TEST(FaultTest, KidnappedRobotReplansAndEndsWithARecordedOutcome) {
  const Scenario scenario = test::MakeWalledScenario();
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario));
  for (int i = 0; i < 3; ++i) {
    const testing::KidnapResult r =
        RunKidnapped(scenario, loop, RunSeed(2024, i), 8, Eigen::Vector2d(4.0, 4.0));
    EXPECT_TRUE(r.finite) << "run " << i;
    EXPECT_GT(r.replans_after, r.replans_before) << "run " << i << ": no replan after the jump";
    EXPECT_TRUE(r.terminated || r.steps == scenario.max_steps) << "run " << i;
    // The outcome says what happened: a success is within the goal tolerance, a failure is not.
    EXPECT_EQ(r.success, r.terminated && r.final_error <= scenario.goal_tolerance) << "run " << i;
    EXPECT_GT(r.final_error, scenario.goal_tolerance) << "run " << i << " recovered";
  }
}

// Solver failure inside a run: every replan is solved by Ipopt with an iteration limit of 1, which
// fails (Maximum_Iterations_Exceeded). The planner block records each failure and keeps the plan it
// has; the run ends by the termination test or the step limit, never by an exception, and every
// run of the experiment is recorded.
TEST(FaultTest, FailedReplansAreRecordedAndThePreviousPlanIsKept) {
  const Scenario scenario = test::MakeWalledScenario();
  auto planner = std::make_shared<ReplanFailsPlanner>(scenario);
  ExperimentOptions options;
  options.runs = 3;
  options.seed = 2024;
  options.threads = 2;
  const PlannerRuns runs = RunPlanner(scenario, planner, options);
  ASSERT_EQ(runs.runs.size(), 3u);
  int failed = 0;
  for (const EpisodeResult& run : runs.runs) {
    EXPECT_TRUE(AllFinite(run));
    EXPECT_EQ(run.replans, 0);  // no replan succeeded
    failed += run.failed_replans;
    EXPECT_GT(run.trajectory.size(), 1u);
  }
  EXPECT_GT(failed, 0) << "no replan was attempted: the fault was not exercised";
  // A run in which no replan was attempted is the run of the plain direct planner, exactly: the
  // failures of one run do not touch another.
  const PlannerRuns reference = RunPlanner(scenario, MakeDirectPlanner(scenario), options);
  for (size_t i = 0; i < runs.runs.size(); ++i) {
    if (runs.runs[i].failed_replans > 0) continue;
    EXPECT_EQ(runs.runs[i].steps, reference.runs[i].steps) << "run " << i;
    EXPECT_EQ(runs.runs[i].final_error, reference.runs[i].final_error) << "run " << i;
  }
}

// The very first plan failing has no previous plan to keep: the run ends at step 0 with the
// solver's status in its error; in an experiment each run records it and the experiment goes on.
TEST(FaultTest, AFailedFirstPlanEndsTheRunWithTheSolverStatus) {
  const Scenario scenario = test::MakeWalledScenario();
  DirectPlannerOptions options = MakeDirectPlannerOptions(scenario);
  options.solver.max_iterations = 1;
  const auto planner = std::make_shared<DirectPlanner>(MakePlanningDynamics(scenario), options);
  const ClosedLoop loop = BuildClosedLoop(scenario, planner);
  const EpisodeResult run = RunEpisode(scenario, loop, RunSeed(2024, 0));
  EXPECT_NE(run.error.find("the first plan failed"), std::string::npos) << run.error;
  EXPECT_NE(run.error.find("Maximum_Iterations_Exceeded"), std::string::npos) << run.error;
  EXPECT_FALSE(run.success);
  EXPECT_FALSE(run.terminated);
  EXPECT_EQ(run.steps, 0);
  ASSERT_EQ(run.trajectory.size(), 1u);  // the start only
  EXPECT_EQ(run.final_error, scenario.true_start - scenario.goal);

  ExperimentOptions experiment;
  experiment.runs = 3;
  experiment.seed = 2024;
  const PlannerRuns runs = RunPlanner(scenario, planner, experiment);
  ASSERT_EQ(runs.runs.size(), 3u);
  EXPECT_TRUE(runs.missing.empty());
  for (const EpisodeResult& r : runs.runs) {
    EXPECT_NE(r.error.find("Maximum_Iterations_Exceeded"), std::string::npos) << r.run;
  }
}

}  // namespace
}  // namespace hpomdp
