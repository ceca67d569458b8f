#include "hpomdp/experiments/experiment_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hpomdp/experiments/version.h"
#include "hpomdp/scenario/scenario.h"
#include "tests/experiments/outputs_doc.h"
#include "tests/scenario/walled_scenario.h"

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
    r.run = i;
    r.seed = 100 + i;
    r.plan_times_s = {0.1 * (i + 1), 0.1 * (i + 1)};
    r.plan_cpu_times_s = {0.05, 0.05};
    r.wall_time_s = 1.0 + i;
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
      SummarizeExperiment(test::MakeWalledScenario(), 7, {ThreeRuns("direct")});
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
  EXPECT_NEAR(p.final_error_norm.mean, (0.1 + std::hypot(0.1, 0.1) + std::hypot(0.2, 0.1)) / 3.0,
              1e-15);
  EXPECT_DOUBLE_EQ(p.final_max_cov_eig.mean, 0.5);
  EXPECT_DOUBLE_EQ(p.replans.mean, 1.0);
  EXPECT_DOUBLE_EQ(p.failed_replans.mean, 1.0);
  EXPECT_DOUBLE_EQ(p.steps.mean, 11.0);
  EXPECT_EQ(p.mode_sequence, (std::vector<std::string>{"free", "wall_left"}));
}

TEST(ExperimentSummaryTest, NoRunsGiveZeros) {
  PlannerRuns none;
  none.planner = "direct";
  const ExperimentSummary summary = SummarizeExperiment(test::MakeWalledScenario(), 1, {none});
  const PlannerSummary& p = summary.planners.at(0);
  EXPECT_EQ(p.runs, 0);
  EXPECT_EQ(p.success_rate, 0.0);
  EXPECT_EQ(p.plan_time_s.median, 0.0);
  EXPECT_EQ(p.final_error_mean, Eigen::VectorXd::Zero(2));
  EXPECT_EQ(p.steps.mean, 0.0);
  EXPECT_TRUE(p.mode_sequence.empty());
  EXPECT_EQ(SummarizeExperiment(test::MakeWalledScenario(), 1, {}).runs, 0);
}

// summary.json carries the documented fields with the summary's values.
TEST(ExperimentSummaryTest, SummaryJsonHasTheDocumentedFields) {
  const ExperimentSummary summary =
      SummarizeExperiment(test::MakeWalledScenario(), 7, {ThreeRuns("direct")});
  const PlannerSummary& s = summary.planners[0];
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  EXPECT_EQ(j["scenario"], "walled");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["runs"], 3);
  const auto& p = j["planners"]["direct"];
  EXPECT_EQ(p.size(), 15u);  // the fields below, as in the golden summary.json
  EXPECT_EQ(p["runs"], 3);
  EXPECT_EQ(p["errors"], 0);
  EXPECT_EQ(p["successes"], 2);
  EXPECT_EQ(p["terminated"], 2);
  EXPECT_EQ(p["success_rate"].get<double>(), s.success_rate);
  EXPECT_EQ(p["plan_time_s"]["median"].get<double>(), s.plan_time_s.median);
  EXPECT_EQ(p["plan_time_s"]["mean"].get<double>(), s.plan_time_s.mean);
  EXPECT_EQ(p["plan_time_s"]["max"].get<double>(), s.plan_time_s.max);
  EXPECT_EQ(p["total_time_s"]["mean"].get<double>(), s.total_time_s.mean);
  EXPECT_EQ(p["final_error"]["mean"][0].get<double>(), s.final_error_mean(0));
  EXPECT_EQ(p["final_error"]["mean"][1].get<double>(), s.final_error_mean(1));
  EXPECT_EQ(p["final_error"]["mean_norm"].get<double>(), s.final_error_norm.mean);
  EXPECT_EQ(p["final_max_cov_eig"]["mean"].get<double>(), 0.5);
  EXPECT_EQ(p["replans"]["mean"].get<double>(), 1.0);
  EXPECT_EQ(p["failed_replans"]["mean"].get<double>(), 1.0);
  EXPECT_EQ(p["steps"]["mean"].get<double>(), 11.0);
  EXPECT_EQ(p["mode_sequence"], nlohmann::json({"free", "wall_left"}));
  EXPECT_EQ(p["missing_runs"], nlohmann::json::array());
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_FALSE(j.contains("signal"));
}

// An interrupted experiment: the runs asked for are the finished and the missing ones, the
// summary says so, and the table says which figures it shows.
TEST(ExperimentSummaryTest, AnInterruptedExperimentListsItsMissingRuns) {
  PlannerRuns direct = ThreeRuns("direct");
  direct.missing = {3, 4};
  PlannerRuns hierarchical{"hierarchical", {}, {0, 1, 2, 3, 4}};
  ExperimentSummary summary =
      SummarizeExperiment(test::MakeWalledScenario(), 7, {direct, hierarchical});
  summary.interrupted = true;
  summary.signal = "SIGINT";
  EXPECT_EQ(summary.runs, 5);
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_EQ(j["signal"], "SIGINT");
  EXPECT_EQ(j["planners"]["direct"]["runs"], 3);
  EXPECT_EQ(j["planners"]["direct"]["missing_runs"], nlohmann::json({3, 4}));
  EXPECT_EQ(j["planners"]["hierarchical"]["runs"], 0);
  EXPECT_EQ(j["planners"]["hierarchical"]["missing_runs"].size(), 5u);
  const std::string table = ResultsTable(summary);
  EXPECT_NE(table.find("interrupted by SIGINT"), std::string::npos) << table;
  EXPECT_NE(table.find("(direct 3 of 5, hierarchical 0 of 5)"), std::string::npos) << table;
  // A planner without a finished run has no figures (issue 26, point 7: 0.000 +- 0.000 and a
  // ratio 0.00 read as perfect): "no data" in the table, null in summary.json.
  // The hierarchical column is the last but for the ratio rows, whose ratio is "no data" too.
  auto count = [](const std::string& row) {
    int n = 0;
    for (std::size_t at = row.find("no data"); at != std::string::npos;
         at = row.find("no data", at + 1)) {
      ++n;
    }
    return n;
  };
  for (const char* label :
       {"successes", "final error, mean", "steps", "replans", "failed replans"}) {
    const std::string row = Row(table, label);
    EXPECT_EQ(row.substr(row.size() - 7), "no data") << row;
    EXPECT_EQ(count(row), 1) << row;
  }
  for (const char* label : {"total planning time per run (s)", "first plan time, median (s)",
                            "final error norm", "final max belief uncertainty"}) {
    const std::string row = Row(table, label);
    EXPECT_EQ(row.substr(row.size() - 7), "no data") << row;
    EXPECT_EQ(count(row), 2) << row;
  }
  EXPECT_NE(Row(table, "runs").find("0"), std::string::npos) << table;
  EXPECT_NE(Row(table, "steps").find("11.0 +- 1.0"), std::string::npos) << "direct's figures";
  const auto& h = j["planners"]["hierarchical"];
  EXPECT_TRUE(h["success_rate"].is_null());
  EXPECT_TRUE(h["steps"].is_null());
  EXPECT_TRUE(h["final_error"]["mean"].is_null());
  EXPECT_TRUE(h["final_error"]["norm"].is_null());
  EXPECT_EQ(j["planners"]["direct"]["steps"]["mean"].get<double>(), 11.0);
}

// The table and summary.json render the same struct: a value set in the summary shows in both.
TEST(ExperimentSummaryTest, TableAndJsonRenderTheSameSummary) {
  ExperimentSummary summary =
      SummarizeExperiment(test::MakeWalledScenario(), 7, {ThreeRuns("direct"), ThreeRuns("other")});
  summary.planners[1].steps.mean = 42.5;
  summary.planners[1].final_error_mean = Eigen::Vector2d(1.25, -0.5);
  const std::string table = ResultsTable(summary);
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  EXPECT_EQ(j["planners"]["other"]["steps"]["mean"].get<double>(), 42.5);
  EXPECT_EQ(j["planners"]["other"]["final_error"]["mean"][0].get<double>(), 1.25);
  const std::string header = Row(table, "scenario walled");
  EXPECT_NE(header.find("other"), std::string::npos) << table;
  EXPECT_LT(header.find("direct"), header.find("other")) << table;
  EXPECT_NE(Row(table, "steps").find("11.0 +- 1.0"), std::string::npos) << table;
  EXPECT_NE(Row(table, "steps").find("42.5 +- 1.0"), std::string::npos) << table;
  EXPECT_NE(Row(table, "final error, mean").find("[0.100, -0.100]"), std::string::npos) << table;
  EXPECT_NE(Row(table, "final error, mean").find("[1.250, -0.500]"), std::string::npos) << table;
  EXPECT_NE(Row(table, "successes").find(" 2"), std::string::npos) << table;
  EXPECT_NE(Row(table, "first plan time, median (s)").find("0.2000"), std::string::npos) << table;
  EXPECT_NE(Row(table, "total planning time per run (s)").find("0.400 +- 0.200"), std::string::npos)
      << table;
  EXPECT_NE(Row(table, "failed replans").find("1.0 +- 1.0"), std::string::npos) << table;
  EXPECT_NE(Row(table, "final max belief uncertainty").find("0.5000 +- 0.0000"), std::string::npos)
      << table;
  EXPECT_EQ(table.find("direct/hierarchical"), std::string::npos) << "no ratios without both";
}

// Sample standard deviations by hand: total times 0.2, 0.4, 0.6 -> 0.2; steps 10, 11, 12 -> 1;
// failed replans 0, 2, 1 -> 1.
TEST(ExperimentSummaryTest, SpreadsAreSampleStandardDeviations) {
  const PlannerSummary p =
      SummarizeExperiment(test::MakeWalledScenario(), 7, {ThreeRuns("direct")}).planners[0];
  EXPECT_NEAR(p.total_time_s.stddev, 0.2, 1e-15);
  EXPECT_NEAR(p.steps.stddev, 1.0, 1e-15);
  EXPECT_NEAR(p.failed_replans.stddev, 1.0, 1e-15);
  EXPECT_EQ(p.final_max_cov_eig.stddev, 0.0);
}

// With both planners, the table has a direct/hierarchical column: here the direct runs take
// twice the hierarchical ones' planning time.
TEST(ExperimentSummaryTest, BothPlannersGetARatioColumn) {
  PlannerRuns hierarchical = ThreeRuns("hierarchical");
  for (auto& r : hierarchical.runs) r.total_plan_time_s /= 2;
  hierarchical.runs[0].first_plan.hierarchical.mode_sequence = {"free", "wall_left", "goal"};
  const ExperimentSummary summary =
      SummarizeExperiment(test::MakeWalledScenario(), 7, {hierarchical, ThreeRuns("direct")});
  const std::string table = ResultsTable(summary);
  EXPECT_NE(Row(table, "scenario walled").find("direct/hierarchical"), std::string::npos) << table;
  const std::string time_row = Row(table, "total planning time per run (s)");
  EXPECT_EQ(time_row.substr(time_row.size() - 4), "2.00") << table;
  EXPECT_EQ(summary.planners[0].chosen_sequences,
            (std::vector<std::vector<std::string>>{{"free", "wall_left", "goal"}}));
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  EXPECT_EQ(j["planners"]["hierarchical"]["chosen_sequences"][0][1].get<std::string>(),
            "wall_left");
  EXPECT_FALSE(j["planners"]["direct"].contains("chosen_sequences"));
}

}  // namespace
}  // namespace hpomdp

namespace hpomdp {
namespace {

std::set<std::string> Keys(const nlohmann::json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

// summary.json has exactly the fields docs/outputs.md documents, at every level (an interrupted
// hierarchical experiment, so that the optional fields are present too).
TEST(ExperimentSummaryTest, SummaryJsonHasExactlyTheDocumentedFields) {
  PlannerRuns hierarchical = ThreeRuns("hierarchical");
  hierarchical.runs[0].first_plan.hierarchical.mode_sequence = {"free", "goal"};
  hierarchical.missing = {3};
  ExperimentSummary summary = SummarizeExperiment(test::MakeWalledScenario(), 7, {hierarchical});
  summary.interrupted = true;
  summary.signal = "SIGTERM";
  summary.threads = 2;
  summary.command_line = "hpomdp run walled";
  summary.ranks = 2;  // a run over MPI ranks (docs/scaling.md), one of which failed
  summary.failed_ranks = {{1, "hierarchical", "fault", {3}}};
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  EXPECT_EQ(Keys(j), test::DocumentedNames("### Top level"));
  EXPECT_EQ(j["ranks"], 2);
  ASSERT_EQ(j["failed_ranks"].size(), 1u);
  EXPECT_EQ(Keys(j["failed_ranks"][0]), test::DocumentedNames("### `failed_ranks[]`"));
  EXPECT_EQ(j["failed_ranks"][0]["missing_runs"], std::vector<int>{3});
  const auto& p = j["planners"]["hierarchical"];
  EXPECT_EQ(Keys(p), test::DocumentedNames("### `planners.<name>`"));
  const std::set<std::string> stats = test::DocumentedNames(
      "### Statistics (`plan_time_s`, `total_time_s`, `final_error.norm`, `final_max_cov_eig`, "
      "`replans`, `failed_replans`, `steps`)");
  EXPECT_EQ(stats.size(), 9u);
  for (const char* field :
       {"plan_time_s", "total_time_s", "final_max_cov_eig", "replans", "failed_replans", "steps"}) {
    EXPECT_EQ(Keys(p[field]), stats) << field;
  }
  EXPECT_EQ(Keys(p["final_error"]["norm"]), stats);
  ASSERT_EQ(p["run_records"].size(), 3u);
  EXPECT_EQ(Keys(p["run_records"][1]), test::DocumentedNames("### `run_records[]`"));
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["version"], Version());
  EXPECT_EQ(j["command_line"], "hpomdp run walled");
}

// Run 1 of ThreeRuns as recorded: its own values, outcome step_limit (neither success nor
// termination).
TEST(ExperimentSummaryTest, RunRecordsCarryEachRunsValues) {
  const auto j = nlohmann::json::parse(
      SummaryJson(SummarizeExperiment(test::MakeWalledScenario(), 7, {ThreeRuns("direct")})));
  const auto& records = j["planners"]["direct"]["run_records"];
  EXPECT_EQ(records[0]["outcome"], "success");
  const auto& r = records[1];
  EXPECT_EQ(r["run"], 1);
  EXPECT_EQ(r["seed"], 101);
  EXPECT_EQ(r["outcome"], "step_limit");
  EXPECT_EQ(r["steps"], 11);
  EXPECT_EQ(r["replans"], 1);
  EXPECT_EQ(r["failed_replans"], 2);
  EXPECT_EQ(r["final_error"], nlohmann::json({0.1, -0.1}));
  EXPECT_DOUBLE_EQ(r["final_error_norm"].get<double>(), std::hypot(0.1, 0.1));
  EXPECT_EQ(r["final_max_cov_eig"], 0.5);
  EXPECT_EQ(r["first_plan_time_s"], 0.2);
  EXPECT_EQ(r["total_plan_time_s"], 0.4);
  EXPECT_EQ(r["plan_times_s"], nlohmann::json({0.2, 0.2}));
  EXPECT_EQ(r["plan_cpu_times_s"], nlohmann::json({0.05, 0.05}));
  EXPECT_EQ(r["wall_time_s"], 2.0);
}

// A run that a failing block ended is recorded with outcome "error" and the message, and counted
// in `errors` (and in `runs`, not in successes).
TEST(ExperimentSummaryTest, ARunEndedByAnErrorIsRecordedAsSuch) {
  PlannerRuns runs = ThreeRuns("direct");
  runs.runs[2].success = false;
  runs.runs[2].terminated = false;
  runs.runs[2].error = "planner: the first plan failed: Maximum_Iterations_Exceeded";
  const ExperimentSummary summary = SummarizeExperiment(test::MakeWalledScenario(), 7, {runs});
  EXPECT_EQ(summary.planners[0].errors, 1);
  EXPECT_EQ(summary.planners[0].successes, 1);
  const auto j = nlohmann::json::parse(SummaryJson(summary));
  const auto& p = j["planners"]["direct"];
  EXPECT_EQ(p["errors"], 1);
  EXPECT_EQ(p["runs"], 3);
  EXPECT_EQ(p["run_records"][0]["error"], "");
  EXPECT_EQ(p["run_records"][2]["outcome"], "error");
  EXPECT_EQ(p["run_records"][2]["error"], runs.runs[2].error);
}

// Quantiles by hand, numpy's linear interpolation: of 10, 11, 12 (steps) q10 = 10.2, q25 = 10.5,
// q75 = 11.5, q90 = 11.8; of one value, that value.
TEST(ExperimentSummaryTest, QuantilesInterpolateLinearly) {
  const PlannerSummary p =
      SummarizeExperiment(test::MakeWalledScenario(), 7, {ThreeRuns("direct")}).planners[0];
  EXPECT_DOUBLE_EQ(p.steps.min, 10.0);
  EXPECT_NEAR(p.steps.q10, 10.2, 1e-12);
  EXPECT_NEAR(p.steps.q25, 10.5, 1e-12);
  EXPECT_NEAR(p.steps.q75, 11.5, 1e-12);
  EXPECT_NEAR(p.steps.q90, 11.8, 1e-12);
  PlannerRuns one = ThreeRuns("direct");
  one.runs.resize(1);
  const PlannerSummary q = SummarizeExperiment(test::MakeWalledScenario(), 7, {one}).planners[0];
  EXPECT_EQ(q.steps.q10, 10.0);
  EXPECT_EQ(q.steps.q90, 10.0);
  EXPECT_EQ(q.steps.min, 10.0);
}

}  // namespace
}  // namespace hpomdp
