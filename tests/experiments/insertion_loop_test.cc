#include "hpomdp/diagrams/insertion_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/experiments/insertion_episode.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/insertion_plant_format.h"

namespace hpomdp {
namespace {

bool IsEdge(const std::string& mode) { return mode == "edge_x" || mode == "edge_y"; }

// The paper's point (section 5.2): the robot "feels around", touching an edge of the wing before
// it localizes at the corner.
TEST(InsertionLoopTest, TheHierarchicalPlanTouchesAnEdgeBeforeTheCorner) {
  const Scenario s = MakeScenario("insertion");
  const auto planner = MakeHierarchicalPlanner(s);
  const BeliefPlan plan = planner->Plan(InitialBelief(s), s.goal, nullptr, 0);
  const std::vector<std::string>& chosen = plan.hierarchical.mode_sequence;
  ASSERT_FALSE(chosen.empty());
  EXPECT_EQ(chosen.back(), "corner");
  const auto edge = std::find_if(chosen.begin(), chosen.end(), IsEdge);
  EXPECT_NE(edge, chosen.end()) << "chosen sequence has no edge";
  // Independently of the planner's own bookkeeping: the belief's most likely mode along the plan
  // is an edge at some step before it is the corner.
  const std::vector<std::string> along = PlanModeSequence(plan);
  const auto corner = std::find(along.begin(), along.end(), "corner");
  ASSERT_NE(corner, along.end());
  EXPECT_NE(std::find_if(along.begin(), corner, IsEdge), corner);
}

// One run of each planner from the scenario's start to the gear in the hole: the localization
// closed loop ends by the termination test, the gear touched the wing's edges (Bullet's contact
// reading), and it ends seated, checked against its pose: within the hole's clearance of the
// hole's axis, on the hole's floor.
TEST(InsertionLoopTest, OneRunOfEachPlannerSeatsTheGear) {
  const Scenario s = MakeScenario("insertion");
  const InsertionTask& task = InsertionTaskOf(s);
  const std::vector<std::shared_ptr<const BeliefPlanner>> planners = {MakeDirectPlanner(s),
                                                                      MakeHierarchicalPlanner(s)};
  for (const auto& planner : planners) {
    SCOPED_TRACE(planner->name());
    const InsertionLoop loop = BuildInsertionLoop(s, task, planner);
    const InsertionRun run = RunInsertionEpisode(s, task, loop, 1);
    const EpisodeResult& r = run.result;
    EXPECT_TRUE(r.terminated);
    EXPECT_TRUE(r.success);
    ASSERT_EQ(run.steps.size(), r.trajectory.size());
    bool touched = false;
    for (int k = 0; k <= run.localization_steps; ++k) {
      const int c = run.steps[k].contact;
      touched = touched || (c >= static_cast<int>(InsertionContact::kEdgeX) &&
                            c <= static_cast<int>(InsertionContact::kCorner));
    }
    EXPECT_TRUE(touched);
    EXPECT_EQ(run.steps[run.localization_steps].contact,
              static_cast<int>(InsertionContact::kCorner));
    EXPECT_LE(r.final_error.cwiseAbs().maxCoeff(), task.scene.hole_clearance);
    EXPECT_NEAR(run.steps.back().z, -task.scene.wing_thickness, task.scene.seat_tolerance);
    EXPECT_TRUE(run.steps.back().seated);
    EXPECT_LT(r.final_max_cov_eig, s.max_covariance);
  }
}

// Same seed, same result: three direct-planner runs on one thread and on two.
TEST(InsertionLoopTest, SameSeedSameResultOnOneAndTwoThreads) {
  const Scenario s = MakeScenario("insertion");
  const InsertionTask& task = InsertionTaskOf(s);
  ExperimentOptions options;
  options.runs = 3;
  options.seed = 7;
  options.threads = 1;
  const InsertionPlannerRuns one = RunInsertionPlanner(s, task, MakeDirectPlanner(s), options);
  options.threads = 2;
  const InsertionPlannerRuns two = RunInsertionPlanner(s, task, MakeDirectPlanner(s), options);
  for (int i = 0; i < options.runs; ++i) {
    const EpisodeResult& a = one.runs.runs[i];
    const EpisodeResult& b = two.runs.runs[i];
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.success, b.success);
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size()) << "run " << i;
    for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
      EXPECT_EQ(a.trajectory[k].true_state, b.trajectory[k].true_state) << "run " << i;
      EXPECT_EQ(a.trajectory[k].belief_mean, b.trajectory[k].belief_mean) << "run " << i;
      EXPECT_EQ(one.steps[i][k].z, two.steps[i][k].z) << "run " << i;
    }
  }
}

}  // namespace
}  // namespace hpomdp
