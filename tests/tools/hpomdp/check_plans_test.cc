// `hpomdp check` accepts exactly what `hpomdp plan` can do (issue 26, point 2; issue 23): every
// file among the shipped scenarios (scenarios/), the loader's fuzz corpus, the example's and the
// 4-state file at the limits that check accepts also plans, with each planner; and a file past a
// limit (scenario/scenario_limits.h) is refused by check, plan and run alike, at its field, with
// status 2. Runs the tool as a child process.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "tests/tools/hpomdp/tool_process.h"

namespace hpomdp {
namespace {

namespace fs = std::filesystem;
using test::ReadText;
using test::RunTool;
using test::ToolResult;

std::vector<fs::path> ScenarioFiles() {
  std::vector<fs::path> files;
  for (const char* dir :
       {HPOMDP_SOURCE "/scenarios", HPOMDP_SOURCE "/tests/fuzz/corpus/scenario_loader",
        HPOMDP_SOURCE "/examples/own_plant", HPOMDP_SOURCE "/tests/tools/hpomdp/scenarios"}) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

class CheckPlansTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckPlansTest, EveryFileCheckAcceptsPlans) {
  const std::string planner = GetParam();
  int planned = 0;
  std::set<std::string> refused;
  for (const fs::path& file : ScenarioFiles()) {
    const ToolResult check = RunTool({"check", file.string()}, "check_plans");
    if (check.status != 0) {
      EXPECT_EQ(check.status, 2) << file << "\n" << check.err;
      refused.insert(file.filename().string());
      continue;
    }
    const ToolResult plan = RunTool({"plan", file.string(), "--planner", planner}, "check_plans");
    EXPECT_EQ(plan.status, 0) << file << " passes check but does not plan:\n" << plan.err;
    ++planned;
  }
  // Only the example's rail.yaml, whose plant kind only its own program registers.
  EXPECT_EQ(refused, (std::set<std::string>{"rail.yaml"}));
  EXPECT_GE(planned, 15);  // the 15 accepted files
}

// HPOMDP_PLANNER: check_plans_test plans with the direct planner (a few seconds), and
// check_plans_long_test, in the long label, with the hierarchical one (14 s on an idle machine,
// minutes on a loaded one).
INSTANTIATE_TEST_SUITE_P(Planners, CheckPlansTest, ::testing::Values(HPOMDP_PLANNER));

// The limits' test is check_plans_test's alone (HPOMDP_LIMITS_TEST), so that the two
// executables of this file register no test twice.
#if HPOMDP_LIMITS_TEST
// `text` with `from` (which must be there) replaced by `to`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// check, plan and run: status 2, one line naming the file, line, column and field.
void ExpectRefusedAlike(const std::string& text, const std::string& message) {
  const fs::path file = test::FreshFolder("check_limits") / "over.yaml";
  std::ofstream(file) << text;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", file.string()},
        std::vector<std::string>{"plan", file.string(), "--planner", "hierarchical"},
        std::vector<std::string>{"run", file.string(), "--runs", "1", "--out",
                                 (file.parent_path() / "out").string()}}) {
    const ToolResult result = RunTool(args, "check_limits");
    EXPECT_EQ(result.status, 2) << args[0] << "\n" << result.err;
    EXPECT_EQ(result.err, "hpomdp: " + file.string() + ":" + message + "\n") << args[0];
  }
  EXPECT_FALSE(fs::exists(file.parent_path() / "out"));
}

TEST(CheckLimitsTest, APastLimitIsRefusedByCheckPlanAndRunAtItsField) {
  const std::string room4d = ReadText(HPOMDP_SOURCE "/tests/tools/hpomdp/scenarios/room4d.yaml");
  const std::string limit = " (the limit of what plan and run can do, docs/scenario-format.md)";
  ExpectRefusedAlike(Replace(room4d, "states: 4,", "states: 5,"),
                     "7:22: dimensions.states: at most 4" + limit + ", got 5");
  ExpectRefusedAlike(Replace(room4d, "states: 4, inputs: 4,", "states: 6, inputs: 6,"),
                     "7:22: dimensions.states: at most 4" + limit + ", got 6");
  ExpectRefusedAlike(Replace(room4d, "inputs: 4,", "inputs: 5,"),
                     "7:33: dimensions.inputs: at most 4" + limit + ", got 5");
  const std::string walled = ReadText(HPOMDP_SOURCE "/scenarios/walled.yaml");
  ExpectRefusedAlike(Replace(walled, "horizon: 20", "horizon: 2000000000"),
                     "55:12: planner.horizon: at most 10000" + limit + ", got 2000000000");
  ExpectRefusedAlike(Replace(walled, "max_steps: 200", "max_steps: 100001"),
                     "48:14: goal.max_steps: at most 100000" + limit + ", got 100001");
  ExpectRefusedAlike(Replace(walled, "leg_horizon: 12", "leg_horizon: 12000"),
                     "63:16: hierarchical.leg_horizon: at most 10000" + limit + ", got 12000");
}

#endif  // HPOMDP_LIMITS_TEST

}  // namespace
}  // namespace hpomdp
