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

// Successes of 10 seeds (RunSeed(2024, 0..9)) of the direct planner with a dropout of k steps
// from step 3 (the robot crossing free space toward the wall).
int DropoutSuccesses(int k) {
  const Scenario scenario = test::MakeWalledScenario();
  ClosedLoopFaults faults;
  faults.sensor_dropout = {{3.0, 3.0 + k}};
  const ClosedLoop loop = BuildClosedLoop(scenario, MakeDirectPlanner(scenario), faults);
  const int successes = Successes(RunSeedsOn(scenario, loop, 10));
  std::printf("dropout %d steps: %d of 10 succeed\n", k, successes);
  return successes;
}

// Measured at 10 seeds: no dropout 9, k = 10: 9, k = 20: 8, k = 40: 8 successes. With V = 0 the
// prediction is exact in free space, and the termination test cannot hold during a dropout (the
// covariance does not shrink), so a dropout delays the run rather than failing it: every k keeps
// at least 8 of 10 (one run below no dropout is within the noise of 10 seeds; the exact count moves
// by one with round-off changes in the plans, so the tests bound it rather than pin it). k = 40 is
// the whole run: the dropout ends at step 43, after the 26 steps a run takes without one. About
// 8 s each in a release build on 2 free cores.
TEST(FaultLongTest, SensorDropoutOf10Steps) { EXPECT_GE(DropoutSuccesses(10), 8); }
TEST(FaultLongTest, SensorDropoutOf20Steps) { EXPECT_GE(DropoutSuccesses(20), 8); }
TEST(FaultLongTest, SensorDropoutOf40StepsDelaysRatherThanFails) {
  EXPECT_GE(DropoutSuccesses(40), 8);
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

// The README's table (no mismatch: 9 of 10 at these seeds; measured: walls 0.25 inward 6, 0.5
// inward 3, 0.5 outward 0, sensor noise x2 and x4 7 each). The model's walls at -2 are hard
// limits for the estimator: a true wall further in stops the robot short of where the belief
// places it, and its precise contact readings contradict the model's free-space mode; a true
// wall further out lets the robot pass where the belief says it cannot, and no run recovers. A
// noisier sensor than modelled makes the belief overconfident. The bounds say that: each mismatch
// costs runs, the larger inward shift more than the smaller, the outward one all of them (counts
// move by a run with round-off changes in the plans). About 8 s each.
TEST(FaultLongTest, MismatchWallsQuarterInward) {
  ClosedLoopFaults faults;
  const Scenario scenario = ShiftedWalls(0.25, &faults);
  const int successes = MismatchSuccesses(scenario, faults, "walls 0.25 inward");
  EXPECT_GE(successes, 4);
  EXPECT_LE(successes, 8);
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
  const int successes = MismatchSuccesses(NoisierSensor(2.0), {}, "sensor noise x2");
  EXPECT_GE(successes, 5);
  EXPECT_LE(successes, 8);
}
TEST(FaultLongTest, MismatchSensorNoiseFourTimes) {
  const int successes = MismatchSuccesses(NoisierSensor(4.0), {}, "sensor noise x4");
  EXPECT_GE(successes, 5);
  EXPECT_LE(successes, 8);
}

}  // namespace
}  // namespace hpomdp
