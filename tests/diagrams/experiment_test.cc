#include "hpomdp/diagrams/experiment.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hpomdp/diagrams/scenario.h"

namespace hpomdp {
namespace {

// summary.json carries the documented fields, computed from the runs.
TEST(ExperimentTest, SummaryJsonHasTheDocumentedFields) {
  const Scenario scenario = MakeWalledScenario();
  PlannerRuns runs;
  runs.planner = "direct";
  for (int i = 0; i < 3; ++i) {
    EpisodeResult r;
    r.success = i != 1;
    r.terminated = true;
    r.steps = 10 + i;
    r.replans = i;
    r.first_plan_time_s = 0.1 * (i + 1);
    r.total_plan_time_s = 0.2 * (i + 1);
    r.final_error = Eigen::Vector2d(0.1 * i, -0.1);
    r.final_max_cov_eig = 0.5;
    r.mode_sequence = {"free", "wall_left"};
    runs.runs.push_back(r);
  }
  const auto j = nlohmann::json::parse(SummaryJson(scenario, 7, {runs}));
  EXPECT_EQ(j["scenario"], "walled");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["runs"], 3);
  const auto& p = j["planners"]["direct"];
  EXPECT_EQ(p["runs"], 3);
  EXPECT_EQ(p["successes"], 2);
  EXPECT_DOUBLE_EQ(p["success_rate"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(p["plan_time_s"]["median"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(p["plan_time_s"]["max"].get<double>(), 0.3);
  EXPECT_NEAR(p["total_time_s"]["mean"].get<double>(), 0.4, 1e-15);
  EXPECT_NEAR(p["final_error"]["mean"][0].get<double>(), 0.1, 1e-15);
  EXPECT_NEAR(p["final_error"]["mean"][1].get<double>(), -0.1, 1e-15);
  const double norms = (0.1 + std::hypot(0.1, 0.1) + std::hypot(0.2, 0.1)) / 3.0;
  EXPECT_NEAR(p["final_error"]["mean_norm"].get<double>(), norms, 1e-15);
  EXPECT_DOUBLE_EQ(p["final_max_cov_eig"]["mean"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(p["replans"]["mean"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(p["steps"]["mean"].get<double>(), 11.0);
  EXPECT_EQ(p["mode_sequence"][1], "wall_left");
}

TEST(ExperimentTest, RunSeedsAreDistinct) {
  EXPECT_NE(RunSeed(1, 0), RunSeed(1, 1));
  EXPECT_NE(RunSeed(1, 0), RunSeed(2, 0));
  EXPECT_EQ(RunSeed(3, 4), RunSeed(3, 4));
}

}  // namespace
}  // namespace hpomdp
