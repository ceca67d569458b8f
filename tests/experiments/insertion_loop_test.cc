// The insertion scenario's closed loop with the Bullet scene as the plant (plant kind
// `insertion`, diagrams/insertion_plant_kind.h), run by the one episode loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/insertion_plant_kind.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/episode.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/insertion_plant_format.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp {
namespace {

bool IsEdge(const std::string& mode) { return mode == "edge_x" || mode == "edge_y"; }

// The paper's point (section 5.2): the robot "feels around", touching an edge of the wing before
// it localizes at the corner.
TEST(InsertionLoopTest, TheHierarchicalPlanTouchesAnEdgeBeforeTheCorner) {
  const Scenario s = MakeScenario("insertion");
  const auto planner = MakeHierarchicalPlanner(s);
  const BeliefPlan plan = planner->Plan(StartBelief(s), s.goal, nullptr, 0);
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
    const ClosedLoop loop = BuildClosedLoop(s, planner);
    EXPECT_EQ(loop.plant_kind->name(), "insertion");
    EXPECT_EQ(loop.period, task.scene.step_period);
    const EpisodeResult r = RunEpisode(s, loop, 1);
    EXPECT_TRUE(r.terminated);
    EXPECT_TRUE(r.success);
    std::vector<InsertionStepValues> steps;
    for (const EpisodeStep& step : r.trajectory) steps.push_back(InsertionStepValues::Of(step));
    const auto localization_end =
        std::find_if(steps.begin(), steps.end(), [](const auto& v) { return v.phase == 2; }) - 1;
    bool touched = false;
    for (auto it = steps.begin(); it <= localization_end; ++it) {
      touched = touched || (it->contact >= static_cast<int>(InsertionContact::kEdgeX) &&
                            it->contact <= static_cast<int>(InsertionContact::kCorner));
    }
    EXPECT_TRUE(touched);
    EXPECT_EQ(localization_end->contact, static_cast<int>(InsertionContact::kCorner));
    EXPECT_LE(r.final_error.cwiseAbs().maxCoeff(), task.scene.hole_clearance);
    EXPECT_NEAR(steps.back().z, -task.scene.wing_thickness, task.scene.seat_tolerance);
    EXPECT_TRUE(steps.back().seated);
    EXPECT_LT(r.final_max_cov_eig, s.max_covariance);
  }
}

// Same seed, same result: three direct-planner runs on one thread and on two.
TEST(InsertionLoopTest, SameSeedSameResultOnOneAndTwoThreads) {
  const Scenario s = MakeScenario("insertion");
  ExperimentOptions options;
  options.runs = 3;
  options.seed = 7;
  options.threads = 1;
  const PlannerRuns one = RunPlanner(s, MakeDirectPlanner(s), options);
  options.threads = 2;
  const PlannerRuns two = RunPlanner(s, MakeDirectPlanner(s), options);
  for (int i = 0; i < options.runs; ++i) {
    const EpisodeResult& a = one.runs[i];
    const EpisodeResult& b = two.runs[i];
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.success, b.success);
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size()) << "run " << i;
    for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
      EXPECT_EQ(a.trajectory[k].true_state, b.trajectory[k].true_state) << "run " << i;
      EXPECT_EQ(a.trajectory[k].belief_mean, b.trajectory[k].belief_mean) << "run " << i;
      EXPECT_EQ(a.trajectory[k].plant_values, b.trajectory[k].plant_values) << "run " << i;
    }
  }
}

}  // namespace
}  // namespace hpomdp
