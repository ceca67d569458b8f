#include "hpomdp/diagrams/experiment_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "hpomdp/diagrams/scenario.h"

namespace hpomdp {
namespace {

// Three hand-made runs: run i has first plan time 0.1 (i + 1) s, total 0.2 (i + 1) s, final
// error (0.1 i, -0.1), i replans, steps 10 + i; run 1 neither succeeds nor terminates and has 2
// failed replans, run 2 has 1.
PlannerRuns ThreeRuns(const std::string& planner) {
  PlannerRuns runs;
  runs.planner = planner;
  for (int i = 0; i < 3; ++i) {
    EpisodeResult r;
    r.success = i != 1;
    r.terminated = i != 1;
    r.steps = 10 + i;
    r.replans = i;
    r.failed_replans = i == 1 ? 2 : i == 2 ? 1 : 0;
    r.first_plan_time_s = 0.1 * (i + 1);
    r.total_plan_time_s = 0.2 * (i + 1);
    r.final_error = Eigen::Vector2d(0.1 * i, -0.1);
    r.final_max_cov_eig = 0.5;
    r.mode_sequence = {"free", "wall_left"};
    if (i > 0) r.mode_sequence.push_back("other");  // only run 0's sequence is reported
    runs.runs.push_back(r);
  }
  return runs;
}

// The table row starting with `label`, or "" if there is none.
std::string Row(const std::string& table, const std::string& label) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(label, 0) == 0) return line;
  }
  return "";
}

TEST(ExperimentSummaryTest, SummarizesTheRunsByHand) {
  const ExperimentSummary summary =
      SummarizeExperiment(MakeWalledScenario(), 7, {ThreeRuns("direct")});
  EXPECT_EQ(summary.scenario, "walled");
  EXPECT_EQ(summary.seed, 7u);
  EXPECT_EQ(summary.runs, 3);
  ASSERT_EQ(summary.planners.size(), 1u);
  const PlannerSummary& p = summary.planners[0];
  EXPECT_EQ(p.planner, "direct");
  EXPECT_EQ(p.runs, 3);
  EXPECT_EQ(p.successes, 2);
  EXPECT_EQ(p.terminated, 2);
  EXPECT_DOUBLE_EQ(p.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.plan_time_s.median, 0.2);
  EXPECT_NEAR(p.plan_time_s.mean, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(p.plan_time_s.max, 0.3);
  EXPECT_DOUBLE_EQ(p.total_time_s.median, 0.4);
  EXPECT_NEAR(p.total_time_s.mean, 0.4, 1e-15);
  EXPECT_DOUBLE_EQ(p.total_time_s.max, 0.6000000000000001);  // 0.2 * 3 in doubles
  ASSERT_EQ(p.final_error_mean.size(), 2);
  EXPECT_NEAR(p.final_error_mean(0), 0.1, 1e-15);
  EXPECT_NEAR(p.final_error_mean(1), -0.1, 1e-15);
  EXPECT_NEAR(p.final_error_mean_norm, (0.1 + std::hypot(0.1, 0.1) + std::hypot(0.2, 0.1)) / 3.0,
              1e-15);
  EXPECT_DOUBLE_EQ(p.final_max_cov_eig_mean, 0.5);
  EXPECT_DOUBLE_EQ(p.replans_mean, 1.0);
  EXPECT_DOUBLE_EQ(p.failed_replans_mean, 1.0);
  EXPECT_DOUBLE_EQ(p.steps_mean, 11.0);
  EXPECT_EQ(p.mode_sequence, (std::vector<std::string>{"free", "wall_left"}));
}

TEST(ExperimentSummaryTest, NoRunsGiveZeros) {
  PlannerRuns none;
  none.planner = "direct";
  const ExperimentSummary summary = SummarizeExperiment(MakeWalledScenario(), 1, {none});
  const PlannerSummary& p = summary.planners.at(0);
  EXPECT_EQ(p.runs, 0);
  EXPECT_EQ(p.success_rate, 0.0);
  EXPECT_EQ(p.plan_time_s.median, 0.0);
  EXPECT_EQ(p.final_error_mean, Eigen::VectorXd::Zero(2));
  EXPECT_EQ(p.steps_mean, 0.0);
  EXPECT_TRUE(p.mode_sequence.empty());
  EXPECT_EQ(SummarizeExperiment(MakeWalledScenario(), 1, {}).runs, 0);
}

// summary.json carries the documented fields with the summary's values.
TEST(ExperimentSummaryTest, SummaryJsonHasTheDocumentedFields) {
  const ExperimentSummary summary =
      SummarizeExperiment(MakeWalledScenario(), 7, {ThreeRuns("direct")});
  const PlannerSummary& s = summary.planners[0];
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  EXPECT_EQ(j["scenario"], "walled");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["runs"], 3);
  const auto& p = j["planners"]["direct"];
  EXPECT_EQ(p.size(), 12u);  // the fields below, as in the golden summary.json
  EXPECT_EQ(p["runs"], 3);
  EXPECT_EQ(p["successes"], 2);
  EXPECT_EQ(p["terminated"], 2);
  EXPECT_EQ(p["success_rate"].get<double>(), s.success_rate);
  EXPECT_EQ(p["plan_time_s"]["median"].get<double>(), s.plan_time_s.median);
  EXPECT_EQ(p["plan_time_s"]["mean"].get<double>(), s.plan_time_s.mean);
  EXPECT_EQ(p["plan_time_s"]["max"].get<double>(), s.plan_time_s.max);
  EXPECT_EQ(p["total_time_s"]["mean"].get<double>(), s.total_time_s.mean);
  EXPECT_EQ(p["final_error"]["mean"][0].get<double>(), s.final_error_mean(0));
  EXPECT_EQ(p["final_error"]["mean"][1].get<double>(), s.final_error_mean(1));
  EXPECT_EQ(p["final_error"]["mean_norm"].get<double>(), s.final_error_mean_norm);
  EXPECT_EQ(p["final_max_cov_eig"]["mean"].get<double>(), 0.5);
  EXPECT_EQ(p["replans"]["mean"].get<double>(), 1.0);
  EXPECT_EQ(p["failed_replans"]["mean"].get<double>(), 1.0);
  EXPECT_EQ(p["steps"]["mean"].get<double>(), 11.0);
  EXPECT_EQ(p["mode_sequence"], nlohmann::json({"free", "wall_left"}));
}

// The table and summary.json render the same struct: a value set in the summary shows in both.
TEST(ExperimentSummaryTest, TableAndJsonRenderTheSameSummary) {
  ExperimentSummary summary =
      SummarizeExperiment(MakeWalledScenario(), 7, {ThreeRuns("direct"), ThreeRuns("other")});
  summary.planners[1].steps_mean = 42.5;
  summary.planners[1].final_error_mean = Eigen::Vector2d(1.25, -0.5);
  const std::string table = ResultsTable(summary);
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  EXPECT_EQ(j["planners"]["other"]["steps"]["mean"].get<double>(), 42.5);
  EXPECT_EQ(j["planners"]["other"]["final_error"]["mean"][0].get<double>(), 1.25);
  const std::string header = Row(table, "scenario walled");
  EXPECT_NE(header.find("other"), std::string::npos) << table;
  EXPECT_LT(header.find("direct"), header.find("other")) << table;
  EXPECT_NE(Row(table, "steps, mean").find("11.0"), std::string::npos) << table;
  EXPECT_NE(Row(table, "steps, mean").find("42.5"), std::string::npos) << table;
  EXPECT_NE(Row(table, "final error, mean").find("[0.100, -0.100]"), std::string::npos) << table;
  EXPECT_NE(Row(table, "final error, mean").find("[1.250, -0.500]"), std::string::npos) << table;
  EXPECT_NE(Row(table, "successes").find(" 2"), std::string::npos) << table;
  EXPECT_NE(Row(table, "first plan time, median (s)").find("0.2000"), std::string::npos) << table;
  EXPECT_NE(Row(table, "total planning time, mean (s)").find("0.4000"), std::string::npos) << table;
  EXPECT_NE(Row(table, "failed replans, mean").find("1.0"), std::string::npos) << table;
  EXPECT_NE(Row(table, "final max covariance, mean").find("0.5000"), std::string::npos) << table;
}

}  // namespace
}  // namespace hpomdp
