// Many-seed fault sweeps on `walled` (labelled long; docs/faults.md and the README's table):
// the longest sensor dropout that still succeeds in at least 9 of 10 seeds, and the success rate
// against a mismatch between the true plant and the model (wall position, sensor noise).

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/scenario/scenario.h"
#include "tests/experiments/fault_runs.h"
#include "tests/experiments/nees.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

using testing::AllFinite;
using testing::RunSeedsOn;

int Successes(const std::vector<EpisodeResult>& runs) {
  int n = 0;
  for (const EpisodeResult& r : runs) {
    EXPECT_TRUE(AllFinite(r)) << "seed " << r.seed;
    n += r.success ? 1 : 0;
  }
  return n;
}

// Runs whose final belief is more than chi-square's 0.999 quantile from the true state: a belief
// that lies at the end, whether the run succeeded or not.
int FinalBeliefsBeyond999(const std::vector<EpisodeResult>& runs) {
  int n = 0;
  for (const EpisodeResult& r : runs) {
    const EpisodeStep& last = r.trajectory.back();
    const testing::StepNees nees =
        testing::Nees(last.true_state, last.belief_mean, last.belief_covariance);
    n += nees.value > testing::ChiSquare999(nees.dof) ? 1 : 0;
  }
  return n;
}

// Successes of 10 seeds (RunSeed(2024, 0..9)) of the direct planner with a dropout of k steps
// from step 3 (the robot crossing free space toward the wall); every final belief must be within
// chi-square's 0.999 quantile of the true state.
int DropoutSuccesses(int k) {
  const Scenario scenario = test::MakeWalledScenario();
  ClosedLoopFaults faults;
  faults.sensor_dropout = {{3.0, 3.0 + k}};
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario), faults);
  const std::vector<EpisodeResult> runs = RunSeedsOn(scenario, loop, 10);
  const int successes = Successes(runs);
  std::printf("dropout %d steps: %d of 10 succeed\n", k, successes);
  EXPECT_EQ(FinalBeliefsBeyond999(runs), 0) << "dropout of " << k << " steps";
  return successes;
}

// Measured at 10 seeds with the default estimator (imm): no dropout 10, k = 10: 9, k = 20: 3,
// k = 40: 4 successes (gpb1: 9, 9, 8, 8). A dropout predicts only, and imm's prediction knows the
// walls: pushed into them in the dark, its belief narrows truly (to variances of 0.2-0.5 in
// walled's corner), as gpb1's never does with V = 0. That is enough for walled's termination
// test (largest eigenvalue below 1, the belief mean within 0.2 of the goal), which then stops six
// or seven runs as soon as the readings return, 0.2-0.6 from the goal: where a standard deviation
// of 0.6 puts them, every final belief consistent (asserted). So a long dropout ends runs early
// rather than failing the belief: the termination test is looser than the success tolerance
// (docs/faults.md). Counts move by a run with round-off changes in the plans, so the tests bound
// them rather than pin them. k = 40 is the whole run. About 5 s each in a release build.
TEST(FaultLongTest, SensorDropoutOf10Steps) { EXPECT_GE(DropoutSuccesses(10), 8); }
TEST(FaultLongTest, SensorDropoutOf20Steps) { EXPECT_GE(DropoutSuccesses(20), 2); }
TEST(FaultLongTest, SensorDropoutOf40StepsEndsRunsEarlyWithAConsistentBelief) {
  EXPECT_GE(DropoutSuccesses(40), 2);
}

// The true plant's walls at -2 + shift (both walls, with their contact bands), the model's at -2.
Scenario ShiftedWalls(double shift, ClosedLoopFaults* faults) {
  Scenario s = test::MakeWalledScenario();
  std::vector<ModeSpec> modes;
  for (int q = 0; q < s.plant_model.num_modes(); ++q) {
    ModeSpec m = s.plant_model.mode(q);
    if (m.name == "wall_left" || m.name == "wall_bottom") {
      const int i = m.name == "wall_left" ? 0 : 1;
      Eigen::VectorXd lo = m.region->lower(), hi = m.region->upper();
      hi(i) += shift;
      if (lo(1 - i) > -1e300) lo(1 - i) += shift;  // wall_bottom starts at the left band's edge
      m.region = GuardSet::Box(lo, hi);
    }
    modes.push_back(m);
  }
  s.plant_model = HybridModel(2, 2, 2, std::move(modes));
  faults->plant_domain_lower = s.domain_lower.array() + shift;
  faults->plant_domain_upper = s.domain_upper;
  return s;
}

// The true sensor's noise covariances W times `factor` in every mode.
Scenario NoisierSensor(double factor) {
  Scenario s = test::MakeWalledScenario();
  std::vector<ModeSpec> modes;
  for (int q = 0; q < s.plant_model.num_modes(); ++q) {
    ModeSpec m = s.plant_model.mode(q);
    m.W *= factor;
    modes.push_back(m);
  }
  s.plant_model = HybridModel(2, 2, 2, std::move(modes));
  return s;
}

// Successes of 10 seeds (RunSeed(2024, 0..9)) of the direct planner on a mismatched plant.
int MismatchSuccesses(const Scenario& scenario, const ClosedLoopFaults& faults,
                      const std::string& what) {
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario), faults);
  const int successes = Successes(RunSeedsOn(scenario, loop, 10));
  std::printf("mismatch %s: %d of 10 succeed\n", what.c_str(), successes);
  return successes;
}

// The README's table, with the default estimator (imm; no mismatch: 10 of 10 at these seeds;
// measured: walls 0.25 inward 2, 0.5 inward 2, 0.5 outward 0, sensor noise x2 9, x4 8; gpb1: 9,
// 6, 3, 0, 7, 7). The model's walls at -2 are hard limits for the estimator: a true wall further
// in stops the robot short of where the belief places it. imm pins its hypotheses on the model's
// wall with no variance across it (walled has no process noise), so the belief ends confidently
// 0.25 off (its largest eigenvalue 0.003-0.06 at the end): it trusts the walls' position more
// than gpb1 does and loses more runs to a wall that is not where the model says (docs/faults.md).
// A true wall further out lets the robot pass where the belief says it cannot, and no run
// recovers. A noisier sensor than modelled makes the belief overconfident, and costs imm a run or
// two. The bounds say that: an inward wall costs at least half the runs, the outward one all of
// them, a noisier sensor at most four (counts move by a run with round-off changes in the plans).
// About 2 s each.
TEST(FaultLongTest, MismatchWallsQuarterInward) {
  ClosedLoopFaults faults;
  const Scenario scenario = ShiftedWalls(0.25, &faults);
  const int successes = MismatchSuccesses(scenario, faults, "walls 0.25 inward");
  EXPECT_GE(successes, 1);
  EXPECT_LE(successes, 5);
}
TEST(FaultLongTest, MismatchWallsHalfInward) {
  ClosedLoopFaults faults;
  const Scenario scenario = ShiftedWalls(0.5, &faults);
  const int successes = MismatchSuccesses(scenario, faults, "walls 0.5 inward");
  EXPECT_GE(successes, 1);
  EXPECT_LE(successes, 5);
}
TEST(FaultLongTest, MismatchWallsHalfOutward) {
  ClosedLoopFaults faults;
  const Scenario scenario = ShiftedWalls(-0.5, &faults);
  EXPECT_EQ(MismatchSuccesses(scenario, faults, "walls 0.5 outward"), 0);
}
TEST(FaultLongTest, MismatchSensorNoiseTwice) {
  EXPECT_GE(MismatchSuccesses(NoisierSensor(2.0), {}, "sensor noise x2"), 6);
}
TEST(FaultLongTest, MismatchSensorNoiseFourTimes) {
  EXPECT_GE(MismatchSuccesses(NoisierSensor(4.0), {}, "sensor noise x4"), 6);
}

}  // namespace
}  // namespace hpomdp
