#include <gtest/gtest.h>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/scenario/built_in_scenarios.h"

namespace hpomdp {
namespace {

// The small statistical check: the hierarchical planner's closed loop seats the gear
// (Bullet's seated flag) in at least 8 of 10 seeded runs.
TEST(InsertionExperimentTest, HierarchicalSeatsTheGearInAtLeastEightOfTenRuns) {
  const Scenario s = MakeScenario("insertion");
  ExperimentOptions options;
  options.runs = 10;
  options.seed = 1;
  options.threads = 2;
  const PlannerRuns r = RunPlanner(s, MakeHierarchicalPlanner(s), options);
  int successes = 0;
  for (const EpisodeResult& run : r.runs) successes += run.success ? 1 : 0;
  EXPECT_GE(successes, 8);
}

}  // namespace
}  // namespace hpomdp
