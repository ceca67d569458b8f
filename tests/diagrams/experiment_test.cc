#include "hpomdp/diagrams/experiment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hpomdp/diagrams/scenario.h"
#include "tests/diagrams/outputs_doc.h"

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
  const std::string csv = TrajectoryCsv(MakeWalledScenario(), TwoRows());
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
  const std::string csv = TrajectoryCsv(MakeWalledScenario(), TwoRows());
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

}  // namespace
}  // namespace hpomdp
