// The hpomdp command line as a user meets it: every bad input is status 2 with one line naming
// what is wrong, --help shows the defaults, --version the project's version, and the progress
// report follows the rules of docs/outputs.md. Runs the tool as a child process; only the last
// test plans (three runs of the direct planner, a few seconds).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/tools/hpomdp/tool_process.h"

namespace hpomdp {
namespace {

namespace fs = std::filesystem;
using test::RunTool;
using test::ToolResult;

// `hpomdp <args>` is bad input: status 2, one line on stderr that contains `message`.
void ExpectBadInput(const std::vector<std::string>& args, const std::string& message) {
  const ToolResult result = RunTool(args, "bad_input");
  std::string command;
  for (const auto& a : args) command += " " + a;
  EXPECT_EQ(result.status, 2) << "hpomdp" << command << "\n" << result.err;
  EXPECT_NE(result.err.find(message), std::string::npos) << "hpomdp" << command << "\n"
                                                         << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_EQ(result.err.rfind("hpomdp: ", 0), 0u) << result.err;
}

TEST(HpomdpCliTest, SeedsOutsideUint64AreRefused) {
  const std::string range = "is not an integer from 0 to 18446744073709551615";
  ExpectBadInput({"run", "walled", "--seed", "-1"}, "--seed: '-1' " + range);
  ExpectBadInput({"run", "walled", "--seed", "18446744073709551616"},
                 "--seed: '18446744073709551616' " + range);
  ExpectBadInput({"run", "walled", "--seed", "12abc"}, "--seed: '12abc' " + range);
  ExpectBadInput({"run", "walled", "--seed", "+3"}, "--seed: '+3' " + range);
  // The largest seed is accepted: the error is then the next check's (--runs 0).
  ExpectBadInput({"run", "walled", "--seed", "18446744073709551615", "--runs", "0"},
                 "--runs must be at least 1");
}

TEST(HpomdpCliTest, ABadOutputFolderIsBadInputNamingThePath) {
  ExpectBadInput({"run", "walled", "--out", "/proc/hpomdp-no-such-dir"},
                 "--out: cannot use '/proc/hpomdp-no-such-dir' as the output folder");
  const fs::path file = test::FreshFolder("cli_out") / "a_file";
  std::ofstream(file) << "x\n";
  ExpectBadInput({"run", "walled", "--out", (file / "sub").string()},
                 "--out: cannot use '" + (file / "sub").string() + "' as the output folder");
}

// Only a regular file of at most 16 MiB is read (issue 26, point 3: /dev/zero and /dev/urandom
// ended in std::bad_alloc after seconds, a FIFO blocked for ever).
TEST(HpomdpCliTest, OnlyARegularFileOfBoundedSizeIsRead) {
  const fs::path dir = test::FreshFolder("cli_unbounded");
  const std::string cannot = ": cannot read the scenario file: ";
  ExpectBadInput({"check", "/dev/zero"}, "/dev/zero" + cannot + "is not a regular file");
  ExpectBadInput({"plan", "/dev/urandom"}, "/dev/urandom" + cannot + "is not a regular file");
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  ExpectBadInput({"check", fifo.string()}, fifo.string() + cannot + "is not a regular file");
  ExpectBadInput({"check", dir.string()}, dir.string() + cannot + "is a directory");
  ExpectBadInput({"run", (dir / "none.yaml").string()},
                 (dir / "none.yaml").string() + cannot + "no such file");
  const fs::path big = dir / "big.yaml";
  {
    std::ofstream out(big, std::ios::binary);
    const std::string line(1023, '#');
    for (int i = 0; i < 16 * 1024 + 1; ++i) out << line << '\n';
  }
  ExpectBadInput({"check", big.string()}, big.string() + cannot +
                                              "holds 16778240 bytes, more than a scenario file may "
                                              "(16777216 bytes, 16 MiB)");
  if (geteuid() != 0) {
    const fs::path locked = dir / "locked.yaml";
    std::ofstream(locked) << "name: locked\n";
    fs::permissions(locked, fs::perms::none);
    ExpectBadInput({"check", locked.string()}, locked.string() + cannot + "Permission denied");
  }
}

TEST(HpomdpCliTest, OtherBadInputs) {
  ExpectBadInput({"frobnicate"}, "unknown subcommand 'frobnicate' (run, plan,");
  ExpectBadInput({}, "A subcommand is required");
  ExpectBadInput({"run", "nowhere"}, "unknown scenario 'nowhere' (built-in: corridor, insertion,");
  ExpectBadInput({"run", "walled", "--runs", "0"}, "--runs must be at least 1");
  ExpectBadInput({"run", "walled", "--threads", "0"}, "--threads must be at least 1");
  ExpectBadInput({"run", "walled", "--runs", "many"}, "--runs");
  ExpectBadInput({"run", "walled", "--planner", "random"}, "--planner");
  ExpectBadInput({"run", "walled", "--colour"}, "--colour");
  ExpectBadInput({"run", "walled", "--runs", "3", "--figure-run", "3"},
                 "--figure-run 3: runs are numbered 0 to 2");
  ExpectBadInput({"plan", "walled", "--threads", "0"}, "--threads must be at least 1");
}

// CLI11's own texts in the tool's words (issue 26, point 8): the option, then what is wrong.
TEST(HpomdpCliTest, CommandLineErrorsInTheToolsWords) {
  ExpectBadInput({"run", "walled", "--seed", "1", "--seed", "2"},
                 "hpomdp: --seed given 2 times; give it once");
  ExpectBadInput({"run", "walled", "--runs", "99999999999"},
                 "hpomdp: --runs: '99999999999' is not an integer from -2147483648 to 2147483647");
  ExpectBadInput({"run", "walled", "--threads", "x"}, "hpomdp: --threads: 'x' is not an integer");
  ExpectBadInput({"run", "walled", "--planner", "random"},
                 "hpomdp: --planner: 'random' is not one of {hierarchical,direct,both}");
  ExpectBadInput({"run", "walled", "--runs"}, "hpomdp: --runs needs a value");
  ExpectBadInput({"run"}, "hpomdp: the scenario argument is missing (see --help)");
  ExpectBadInput({"check"}, "hpomdp: the file argument is missing (see --help)");
  ExpectBadInput({"run", "walled", "extra"}, "hpomdp: unexpected argument(s) extra (see --help)");
}

// `hpomdp plan --json` has the fields docs/outputs.md lists: H + 1 means and largest
// eigenvalues, H controls; a candidate's score is its hellinger plus the length penalty per
// intermediate mode (issue 26, point 10).
TEST(HpomdpCliTest, PlanJsonHasTheDocumentedFields) {
  const ToolResult direct = RunTool({"plan", "walled", "--json"}, "plan_json");
  ASSERT_EQ(direct.status, 0) << direct.err;
  const auto j = nlohmann::json::parse(direct.out);
  std::set<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.insert(key);
  EXPECT_EQ(keys, (std::set<std::string>{"scenario", "planner", "cost", "status", "iterations",
                                         "wall_time_s", "mode_sequence", "means", "max_cov_eig",
                                         "controls"}));
  EXPECT_EQ(j["means"].size(), 21u);  // walled's horizon is 20
  EXPECT_EQ(j["max_cov_eig"].size(), 21u);
  EXPECT_EQ(j["controls"].size(), 20u);
  // walled with a length penalty (the default is 0, and then score is hellinger).
  const fs::path file = test::FreshFolder("plan_json") / "penalty.yaml";
  std::string text =
      test::ReadText(fs::path(HPOMDP_README).parent_path() / "scenarios/walled.yaml");
  const std::string leg = "  leg_horizon: 12";
  text.replace(text.find(leg), leg.size(), leg + "\n  length_penalty: 0.1");
  std::ofstream(file) << text;
  const ToolResult hierarchical =
      RunTool({"plan", file.string(), "--planner", "hierarchical", "--json"}, "plan_json");
  ASSERT_EQ(hierarchical.status, 0) << hierarchical.err;
  const auto h = nlohmann::json::parse(hierarchical.out)["hierarchical"];
  for (const char* key :
       {"chosen_sequence", "leg_starts", "leg_goals", "mode_goals_time_s", "legs_solved",
        "legs_time_s", "ranking_time_s", "mode_goals", "candidates"}) {
    EXPECT_TRUE(h.contains(key)) << key;
  }
  const double penalty = 0.1;
  for (const auto& c : h["candidates"]) {
    if (!c["feasible"].get<bool>()) continue;
    EXPECT_NEAR(c["score"].get<double>(),
                c["hellinger"].get<double>() + penalty * (c["legs"].get<int>() - 1), 1e-12)
        << c.dump();
  }
}

// Every built-in scenario `hpomdp scenarios` lists is named in the README (issue 26, point 10:
// insertion-paper-noise was not).
TEST(HpomdpCliTest, TheReadmeNamesEveryBuiltInScenario) {
  const ToolResult result = RunTool({"scenarios"}, "scenarios");
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string readme = test::ReadText(HPOMDP_README);
  std::istringstream lines(result.out);
  int names = 0;
  for (std::string line; std::getline(lines, line); ++names) {
    const std::string name = line.substr(0, line.find('\t'));
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name;
  }
  EXPECT_GE(names, 7);
}

TEST(HpomdpCliTest, HelpShowsTheDefaults) {
  const ToolResult result = RunTool({"run", "--help"}, "help");
  EXPECT_EQ(result.status, 0);
  for (const char* shown :
       {"--planner TEXT:{hierarchical,direct,both}=both", "--runs INT=20", "--seed UINT64=1",
        "--threads INT=1", "hpomdp-out/<scenario>", "--overwrite", "--no-progress"}) {
    EXPECT_NE(result.out.find(shown), std::string::npos) << shown << "\n" << result.out;
  }
  const ToolResult plan = RunTool({"plan", "--help"}, "help");
  EXPECT_NE(plan.out.find("--planner TEXT:{hierarchical,direct}=direct"), std::string::npos)
      << plan.out;
}

TEST(HpomdpCliTest, VersionIsTheProjectVersion) {
  const ToolResult result = RunTool({"--version"}, "version");
  EXPECT_EQ(result.status, 0);
  EXPECT_EQ(result.out, std::string("hpomdp ") + HPOMDP_VERSION + "\n");
}

// stderr is a file here, not a terminal: one line per run, in run order although two threads
// finish them out of order; --no-progress: nothing.
TEST(HpomdpCliTest, ProgressLinesInRunOrderWhenNotATerminal) {
  const fs::path out = test::FreshFolder("cli_progress");
  const ToolResult result = RunTool({"run", "walled", "--planner", "direct", "--runs", "3",
                                     "--threads", "2", "--out", (out / "a").string()},
                                    "progress");
  ASSERT_EQ(result.status, 0) << result.err;
  const std::regex lines(
      "direct run 0 \\(of 0-2\\): [^\n]+\ndirect run 1 \\(of 0-2\\): [^\n]+\ndirect run 2 \\(of "
      "0-2\\): [^\n]+\n");
  EXPECT_TRUE(std::regex_match(result.err, lines)) << result.err;
  EXPECT_EQ(result.err.find('\r'), std::string::npos) << "no bar outside a terminal";
  const ToolResult quiet = RunTool({"run", "walled", "--planner", "direct", "--runs", "1", "--out",
                                    (out / "b").string(), "--no-progress"},
                                   "progress");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

}  // namespace
}  // namespace hpomdp
