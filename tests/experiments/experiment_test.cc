#include "hpomdp/experiments/experiment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hpomdp/scenario/scenario.h"
#include "tests/experiments/outputs_doc.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

TEST(ExperimentTest, RunSeedsAreDistinct) {
  EXPECT_NE(RunSeed(1, 0), RunSeed(1, 1));
  EXPECT_NE(RunSeed(1, 0), RunSeed(2, 0));
  EXPECT_EQ(RunSeed(3, 4), RunSeed(3, 4));
}

// A run of two rows on walled: the start (no plan, no observation) and one step.
EpisodeResult TwoRows() {
  EpisodeResult run;
  EpisodeStep start;
  start.true_state = Eigen::Vector2d(3.5, 2.0);
  start.belief_mean = Eigen::Vector2d(5.0, 5.0);
  start.belief_covariance = 11.5 * Eigen::Matrix2d::Identity();
  start.mode_probabilities = Eigen::Vector4d(0.7, 0.1, 0.1, 0.1);
  start.control = Eigen::Vector2d::Zero();
  EpisodeStep one = start;
  one.step = 1;
  one.true_mode = 1;
  one.control = Eigen::Vector2d(-1.5, -0.5);
  one.plan_index = 0;
  one.planned_mean = Eigen::Vector2d(3.25, 3.75);
  one.planned_covariance = (Eigen::Matrix2d() << 6.0, 0.5, 0.5, 7.0).finished();
  one.observation = Eigen::Vector2d(1.5, -2.5);
  run.trajectory = {start, one};
  return run;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// Every column of the CSV is documented in docs/outputs.md and every documented column is there
// (a name with <i>, <j> or <mode> stands for its instances).
TEST(ExperimentTest, CsvColumnsAreTheDocumentedOnes) {
  const std::string csv = TrajectoryCsv(test::MakeWalledScenario(), TwoRows());
  const std::vector<std::string> header = Split(csv.substr(0, csv.find('\n')));
  const std::set<std::string> documented =
      test::DocumentedNames("## The CSV log: `<planner>_run<i>.csv`");
  ASSERT_GE(documented.size(), 12u);
  std::set<std::string> used;
  for (const std::string& column : header) {
    int matches = 0;
    for (const std::string& name : documented) {
      const std::string pattern =
          std::regex_replace(std::regex_replace(name, std::regex("<i>|<j>"), "[0-9]"),
                             std::regex("<mode>"), "[a-z_]+");
      if (std::regex_match(column, std::regex(pattern))) {
        ++matches;
        used.insert(name);
      }
    }
    EXPECT_EQ(matches, 1) << column;
  }
  EXPECT_EQ(used, documented);
}

// The values land in their columns; row 0 leaves the plan and observation cells empty.
TEST(ExperimentTest, CsvRowsHoldTheStepsValues) {
  const std::string csv = TrajectoryCsv(test::MakeWalledScenario(), TwoRows());
  std::stringstream lines(csv);
  std::string header_line, row0_line, row1_line;
  std::getline(lines, header_line);
  std::getline(lines, row0_line);
  std::getline(lines, row1_line);
  const std::vector<std::string> header = Split(header_line), row0 = Split(row0_line),
                                 row1 = Split(row1_line);
  ASSERT_EQ(row0.size(), header.size());
  ASSERT_EQ(row1.size(), header.size());
  auto cell = [&header](const std::vector<std::string>& row, const std::string& column) {
    const auto it = std::find(header.begin(), header.end(), column);
    EXPECT_NE(it, header.end()) << column;
    return it == header.end() ? std::string("?") : row[it - header.begin()];
  };
  EXPECT_EQ(cell(row1, "true_mode"), "wall_left");
  EXPECT_EQ(cell(row1, "u0"), "-1.5");
  EXPECT_EQ(cell(row1, "plan_index"), "0");
  EXPECT_EQ(cell(row1, "planned_mean_x1"), "3.75");
  EXPECT_EQ(cell(row1, "planned_cov_10"), "0.5");
  EXPECT_EQ(cell(row1, "planned_cov_11"), "7");
  EXPECT_EQ(cell(row1, "z1"), "-2.5");
  EXPECT_EQ(cell(row1, "p_free"), "0.7");
  for (const char* empty : {"plan_index", "planned_mean_x0", "planned_cov_00", "z0", "z1"}) {
    EXPECT_EQ(cell(row0, empty), "") << empty;
  }
  EXPECT_EQ(cell(row0, "cov_11"), "11.5");
}

// keep_records_only: on_run sees each run whole, PlannerRuns keeps its record (RecordFields)
// without the trajectory and the plans, and the records are those of the whole runs.
TEST(ExperimentTest, RecordsOnlyKeepsEachRunsRecordAndDropsItsTrajectoryAndPlans) {
  auto episode = [](int i, uint64_t seed, const std::atomic<bool>*) {
    EpisodeResult r = TwoRows();
    r.seed = seed;
    r.steps = 1 + i;
    r.success = i % 2 == 0;
    r.plan_times_s = {0.1 * i};
    r.final_error = Eigen::Vector2d(0.01 * i, -0.02);
    r.plans.resize(3);
    r.plan_steps = {0, 1, 2};
    r.first_plan.means.assign(20, Eigen::Vector2d(1, 2));
    r.first_plan.hierarchical.mode_sequence = {"free", "wall_left", "goal"};
    r.mode_sequence = {"free", "goal"};
    return r;
  };
  ExperimentOptions options;
  options.runs = 5;
  options.threads = 2;
  int seen_whole = 0;
  options.on_run = [&](const std::string&, int, const EpisodeResult& r) {
    seen_whole += r.trajectory.size() == 2 && r.plans.size() == 3 ? 1 : 0;
  };
  const PlannerRuns whole = RunEpisodes("direct", episode, options);
  options.keep_records_only = true;
  const PlannerRuns records = RunEpisodes("direct", episode, options);
  EXPECT_EQ(seen_whole, 10);
  ASSERT_EQ(records.runs.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const EpisodeResult &r = records.runs[k], &w = whole.runs[k];
    EXPECT_EQ(w.trajectory.size(), 2u);
    EXPECT_TRUE(r.trajectory.empty() && r.plans.empty() && r.plan_steps.empty()) << k;
    EXPECT_TRUE(r.first_plan.means.empty()) << k;
    EXPECT_EQ(r.run, w.run);
    EXPECT_EQ(r.seed, w.seed);
    EXPECT_EQ(r.steps, w.steps);
    EXPECT_EQ(r.success, w.success);
    EXPECT_EQ(r.plan_times_s, w.plan_times_s);
    EXPECT_EQ(r.final_error, w.final_error);
    EXPECT_EQ(r.mode_sequence, w.mode_sequence);
    EXPECT_EQ(r.first_plan.hierarchical.mode_sequence, w.first_plan.hierarchical.mode_sequence);
  }
}

}  // namespace
}  // namespace hpomdp
