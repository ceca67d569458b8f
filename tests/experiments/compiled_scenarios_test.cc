// The shipped walled files are the scenarios built in code (tests/scenario/walled_scenario.h): the
// same fields, and the same closed loop.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/experiments/experiment_summary.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/scenario_fields.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/scenario/scenario_writer.h"
#include "tests/scenario/insertion_scenario.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

// summary.json without the fields that time the work (as tests/tools/hpomdp/golden_check.cmake).
std::string SummaryWithoutTimes(const Scenario& s, const std::vector<PlannerRuns>& runs) {
  nlohmann::json j = nlohmann::json::parse(SummaryJson(SummarizeExperiment(s, 1, runs)));
  for (auto& [name, planner] : j["planners"].items()) {
    planner.erase("plan_time_s");
    planner.erase("total_time_s");
    for (auto& record : planner["run_records"]) {
      for (const char* time : {"first_plan_time_s", "total_plan_time_s", "plan_times_s",
                               "plan_cpu_times_s", "wall_time_s"}) {
        record.erase(time);
      }
    }
  }
  return j.dump(1);
}

// The shipped walled files are the compiled scenarios: the same fields, and the same closed loop
// (two runs of the direct planner: CSV logs byte for byte, summary.json apart from its times).
// About 4 s in the release build.
TEST(CompiledScenariosTest, ShippedWalledFilesAreTheCompiledScenarios) {
  for (const bool constrained : {false, true}) {
    const Scenario compiled = test::MakeWalledScenario(constrained);
    SCOPED_TRACE(compiled.name);
    const Scenario file = MakeScenario(compiled.name);
    EXPECT_EQ(FirstDifference(compiled, file), "");
    EXPECT_EQ(WriteScenario(compiled), WriteScenario(file));

    ExperimentOptions options;
    options.runs = 2;
    options.seed = 1;
    const PlannerRuns a = RunPlanner(compiled, MakeDirectPlanner(compiled), options);
    const PlannerRuns b = RunPlanner(file, MakeDirectPlanner(file), options);
    ASSERT_EQ(a.runs.size(), 2u);
    ASSERT_EQ(b.runs.size(), 2u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(TrajectoryCsv(compiled, a.runs[i]), TrajectoryCsv(file, b.runs[i])) << "run " << i;
    }
    EXPECT_EQ(SummaryWithoutTimes(compiled, {a}), SummaryWithoutTimes(file, {b}));
  }
}

// The shipped insertion files are the insertion scenarios built in code, field by field (the
// golden outputs run them: tests/tools/hpomdp/golden/insertion_seed1).
TEST(CompiledScenariosTest, ShippedInsertionFilesAreTheCompiledScenarios) {
  for (const double noise : {0.01, 1.0}) {
    const Scenario compiled = test::MakeInsertionScenario(noise);
    SCOPED_TRACE(compiled.name);
    const Scenario file = MakeScenario(compiled.name);
    EXPECT_EQ(FirstDifference(compiled, file), "");
    EXPECT_EQ(WriteScenario(compiled), WriteScenario(file));
  }
}

// The hierarchical planner's first plan on walled from the file and from the compiled scenario:
// the same mode sequence and the same means. About 1 s in the release build.
TEST(CompiledScenariosTest, HierarchicalPlanFromTheFileIsTheCompiledOne) {
  const Scenario compiled = test::MakeWalledScenario();
  const Scenario file = MakeScenario("walled");
  const BeliefPlan a =
      MakeHierarchicalPlanner(compiled)->Plan(StartBelief(compiled), compiled.goal, nullptr, 0);
  const BeliefPlan b =
      MakeHierarchicalPlanner(file)->Plan(StartBelief(file), file.goal, nullptr, 0);
  EXPECT_EQ(a.hierarchical.mode_sequence, b.hierarchical.mode_sequence);
  ASSERT_EQ(a.means.size(), b.means.size());
  for (std::size_t t = 0; t < a.means.size(); ++t) EXPECT_EQ(a.means[t], b.means[t]) << t;
}

}  // namespace
}  // namespace hpomdp
