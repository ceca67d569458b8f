// What `hpomdp run` leaves in its output folder when it is interrupted, and when the folder was
// used before. The runs are the golden experiment's (walled, direct planner, seed 1), so every
// finished run's CSV log must equal the committed golden one byte for byte: run i depends only on
// the seed and i (HPOMDP_GOLDEN is tests/diagrams/golden/walled_seed1).
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tests/tools/hpomdp/tool_process.h"

namespace hpomdp {
namespace {

namespace fs = std::filesystem;
using test::FreshFolder;
using test::ReadText;
using test::ToolProcess;
using test::ToolResult;

std::set<std::string> FileNames(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

std::string RunCsv(int i) { return "direct_run" + std::to_string(i) + ".csv"; }

// Starts the golden experiment (20 runs), signals it once `wait_for` exists, and checks what it
// leaves: the exit status, a summary that says which runs are missing, and for exactly the
// finished runs a CSV equal to the golden one.
// With `again`, the same signal comes a second time once the first was caught, and must not end
// the process before its summary is written.
void InterruptAndCheck(int signal, const char* signal_name, int threads, const char* wait_for,
                       bool again = false) {
  const fs::path out = FreshFolder(std::string("interrupt_") + signal_name) / "out";
  ToolProcess tool({"run", "walled", "--planner", "direct", "--runs", "20", "--seed", "1",
                    "--threads", std::to_string(threads), "--out", out.string(), "--no-progress"},
                   out.parent_path());
  ASSERT_TRUE(test::WaitForFile(out / wait_for, 300)) << "no " << wait_for;
  tool.Signal(signal);
  if (again) {
    ASSERT_TRUE(tool.WaitForErr(std::string("hpomdp: ") + signal_name + ": stopping", 60));
    tool.Signal(signal);
  }
  const ToolResult result = tool.Wait();
  EXPECT_EQ(result.status, 128 + signal) << result.err;
  EXPECT_NE(result.err.find(std::string("interrupted by ") + signal_name), std::string::npos)
      << result.err;

  const auto summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  EXPECT_EQ(summary["interrupted"], true);
  EXPECT_EQ(summary["signal"], signal_name);
  EXPECT_EQ(summary["runs"], 20);
  const auto& direct = summary["planners"]["direct"];
  const auto missing = direct["missing_runs"].get<std::vector<int>>();
  const int finished = direct["runs"].get<int>();
  EXPECT_EQ(finished + static_cast<int>(missing.size()), 20);
  EXPECT_GE(finished, 1);
  EXPECT_LT(finished, 20) << "the signal came after the last run";

  std::set<std::string> expected{"summary.json", ".hpomdp-output"};
  for (int i = 0; i < 20; ++i) {
    if (std::find(missing.begin(), missing.end(), i) == missing.end()) expected.insert(RunCsv(i));
  }
  if (expected.count(RunCsv(0))) expected.insert("direct.svg");  // the figure draws run 0
  // The last line says what was written, not more (issue 26, point 9).
  const std::string wrote =
      "wrote " + out.string() + "/summary.json; direct: " + std::to_string(finished) + " CSV log" +
      (finished == 1 ? "" : "s") +
      (expected.count("direct.svg") ? " and direct.svg" : ", no figure (run 0 did not finish)") +
      "\n";
  EXPECT_EQ(result.out.substr(result.out.size() - std::min(result.out.size(), wrote.size())),
            wrote);
  EXPECT_EQ(FileNames(out), expected) << "exactly the finished runs' files, no temporary ones";
  for (const std::string& name : expected) {
    if (name.rfind("direct_run", 0) != 0) continue;
    EXPECT_EQ(ReadText(out / name), ReadText(fs::path(HPOMDP_GOLDEN) / name)) << name;
  }
  if (again) {
    EXPECT_NE(result.err.find("hpomdp: already stopping; writing the finished runs and "
                              "summary.json, then exiting"),
              std::string::npos)
        << result.err;
    EXPECT_NE(result.out.find("summary.json"), std::string::npos) << "no table: " << result.out;
  }
}

// Ctrl-C after two runs, one thread: runs 0 and 1 (at least) are complete, the rest missing.
TEST(RunOutputsTest, SigintKeepsTheFinishedRunsAndSaysWhichAreMissing) {
  InterruptAndCheck(SIGINT, "SIGINT", 1, "direct_run1.csv");
}

// SIGTERM with two threads: the finished runs need not be a prefix; status 143.
TEST(RunOutputsTest, SigtermWithThreadsKeepsTheFinishedRuns) {
  InterruptAndCheck(SIGTERM, "SIGTERM", 2, "direct_run0.csv");
}

// SIGHUP (a closed terminal, a dropped ssh connection) is an interruption like SIGTERM: status 129
// and a summary, instead of the default action's death without one.
TEST(RunOutputsTest, SighupIsAnInterruptionWithASummary) {
  InterruptAndCheck(SIGHUP, "SIGHUP", 1, "direct_run0.csv");
}

// A second Ctrl-C (twice under `timeout --foreground`, or an impatient user) does not end the
// process before the finished runs' summary and table are written.
TEST(RunOutputsTest, ASecondSigintStillWritesTheSummary) {
  InterruptAndCheck(SIGINT, "SIGINT", 2, "direct_run0.csv", /*again=*/true);
}

// A 3-D scenario has no figure: the last line says so instead of claiming figures (issue 26,
// point 9), and the folder holds what it names.
TEST(RunOutputsTest, TheLastLineNamesWhatWasWritten) {
  const fs::path out = FreshFolder("wrote_3d") / "out";
  const ToolResult result = test::RunTool({"run", "room3d", "--planner", "direct", "--runs", "1",
                                           "--out", out.string(), "--no-progress"},
                                          "wrote_3d");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("wrote " + out.string() +
                            "/summary.json; direct: 1 CSV log, no figure (figures are drawn for "
                            "2-D scenarios and the insertion)\n"),
            std::string::npos)
      << result.out;
  EXPECT_EQ(FileNames(out),
            (std::set<std::string>{".hpomdp-output", "direct_run0.csv", "summary.json"}));
}

// Writes files named like an earlier run's outputs (and one that is not) into a fresh folder,
// with hpomdp's marker when `marked` (a folder hpomdp run made).
fs::path UsedFolder(const std::string& name, bool marked = true) {
  const fs::path out = FreshFolder(name) / "out";
  fs::create_directories(out);
  for (const char* file : {"summary.json", "direct_run0.csv", "direct_run5.csv", "direct.svg",
                           ".direct_run3.csv.tmp", "notes.txt"}) {
    std::ofstream(out / file) << "earlier\n";
  }
  if (marked) std::ofstream(out / ".hpomdp-output") << "earlier\n";
  return out;
}

TEST(RunOutputsTest, AUsedFolderIsRefused) {
  const fs::path out = UsedFolder("refused");
  const ToolResult result = test::RunTool(
      {"run", "walled", "--planner", "direct", "--runs", "1", "--out", out.string()}, "refused");
  EXPECT_EQ(result.status, 2);
  const std::string message = out.string() + "' holds 5 files of an earlier run";
  EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("--overwrite"), std::string::npos) << result.err;
  EXPECT_EQ(ReadText(out / "direct_run5.csv"), "earlier\n") << "nothing was touched";
}

// With --overwrite the earlier outputs go first; a file the tool does not write stays.
TEST(RunOutputsTest, OverwriteLeavesNoStaleFile) {
  const fs::path out = UsedFolder("overwrite");
  const ToolResult result =
      test::RunTool({"run", "walled", "--planner", "direct", "--runs", "1", "--seed", "1", "--out",
                     out.string(), "--overwrite", "--no-progress"},
                    "overwrite");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(FileNames(out),
            (std::set<std::string>{".hpomdp-output", "direct.svg", "direct_run0.csv", "notes.txt",
                                   "summary.json"}));
  EXPECT_EQ(ReadText(out / "notes.txt"), "earlier\n");
  EXPECT_EQ(ReadText(out / "direct_run0.csv"),
            ReadText(fs::path(HPOMDP_GOLDEN) / "direct_run0.csv"));
  const auto summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  EXPECT_EQ(summary["runs"], 1);
  EXPECT_EQ(summary["interrupted"], false);
}

// --overwrite deletes only in a folder hpomdp run made (its marker file is there): a folder of
// someone else's files that happen to be named like outputs is refused, and nothing is touched.
TEST(RunOutputsTest, OverwriteRefusesAFolderHpomdpDidNotMake) {
  const fs::path out = UsedFolder("not_ours", /*marked=*/false);
  const ToolResult result = test::RunTool({"run", "walled", "--planner", "direct", "--runs", "1",
                                           "--out", out.string(), "--overwrite", "--no-progress"},
                                          "not_ours");
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("but no .hpomdp-output file: hpomdp run did not make it, and "
                            "--overwrite deletes only in folders it made"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(FileNames(out),
            (std::set<std::string>{".direct_run3.csv.tmp", "direct.svg", "direct_run0.csv",
                                   "direct_run5.csv", "notes.txt", "summary.json"}));
  EXPECT_EQ(ReadText(out / "summary.json"), "earlier\n");
}

// A scenario whose name is a path (issue 26: it wrote hpomdp-out/../../etc/x y/) is bad input,
// and nothing is written anywhere.
TEST(RunOutputsTest, AScenarioNamedLikeAPathWritesNothing) {
  const fs::path dir = FreshFolder("path_name");
  std::string text = ReadText(fs::path(HPOMDP_SCENARIOS) / "walled.yaml");
  text.replace(text.find("name: walled"), 12, "name: \"../../escaped x\"");
  std::ofstream(dir / "bad.yaml") << text;
  const ToolResult result = test::RunTool(
      {"run", (dir / "bad.yaml").string(), "--planner", "direct", "--runs", "1"}, "path_name");
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("bad.yaml:6:7: name: '../../escaped x' holds a path separator '/'"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(fs::current_path() / "hpomdp-out/../../escaped x"));
  EXPECT_FALSE(fs::exists(fs::current_path().parent_path().parent_path() / "escaped x"));
}

}  // namespace
}  // namespace hpomdp
