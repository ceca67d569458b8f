// `mpirun -n K hpomdp run ...` (docs/scaling.md): the outputs of the golden experiment (walled,
// direct planner, seed 1) shared over 2 and 3 ranks equal one process's, and a rank that fails
// is reported with its missing runs. Every run's CSV log is also compared with the committed
// golden one (tests/diagrams/golden/walled_seed1): run i depends only on the seed and i.
// HPOMDP_MPIEXEC is CMake's MPIEXEC_EXECUTABLE (Open MPI's mpirun). CTest label `mpi`.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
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
using test::ToolResult;

constexpr int kRuns = 6;

// `mpirun --oversubscribe -n ranks hpomdp <args>` to its end, with `env` added to the
// environment. CI runs as root, which Open MPI refuses unless told (the two OMPI_ALLOW_RUN_AS_ROOT
// variables); this container needs no other MCA setting (docs/scaling.md).
ToolResult MpiRun(int ranks, const std::vector<std::string>& args,
                  const std::vector<std::string>& env, const fs::path& log_dir) {
  std::vector<std::string> argv_text{HPOMDP_MPIEXEC, "--oversubscribe", "-n", std::to_string(ranks),
                                     HPOMDP_TOOL};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<std::string> env_text{"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"};
  env_text.insert(env_text.end(), env.begin(), env.end());
  for (char** e = environ; *e != nullptr; ++e) env_text.push_back(*e);
  std::vector<char*> argv, envp;
  for (auto& a : argv_text) argv.push_back(a.data());
  for (auto& e : env_text) envp.push_back(e.data());
  argv.push_back(nullptr);
  envp.push_back(nullptr);
  const fs::path out = log_dir / "stdout.txt", err = log_dir / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, HPOMDP_MPIEXEC, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error(std::string("cannot start ") + HPOMDP_MPIEXEC);
  int raw = 0;
  waitpid(pid, &raw, 0);
  ToolResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  result.out = ReadText(out);
  result.err = ReadText(err);
  return result;
}

std::vector<std::string> RunArgs(const fs::path& out, int threads) {
  return {"run",          "walled",
          "--planner",    "direct",
          "--runs",       std::to_string(kRuns),
          "--seed",       "1",
          "--threads",    std::to_string(threads),
          "--out",        out.string(),
          "--no-progress"};
}

std::string RunCsv(int i) { return "direct_run" + std::to_string(i) + ".csv"; }

std::set<std::string> FileNames(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

// summary.json without what times the work or names the host's setup: the command line, the
// thread and rank counts, the plan and wall times.
nlohmann::json WithoutTiming(nlohmann::json j) {
  for (const char* field : {"command_line", "threads", "ranks", "failed_ranks"}) j.erase(field);
  for (auto& [name, planner] : j["planners"].items()) {
    planner.erase("plan_time_s");
    planner.erase("total_time_s");
    for (auto& r : planner["run_records"]) {
      for (const char* field : {"first_plan_time_s", "total_plan_time_s", "plan_times_s",
                                "plan_cpu_times_s", "wall_time_s"}) {
        r.erase(field);
      }
    }
  }
  return j;
}

// The finished runs' CSV logs equal the golden ones.
void ExpectGoldenCsvs(const fs::path& out, const std::vector<int>& runs) {
  for (int i : runs) {
    EXPECT_EQ(ReadText(out / RunCsv(i)), ReadText(fs::path(HPOMDP_GOLDEN) / RunCsv(i)))
        << RunCsv(i);
  }
}

// One process's outputs of the 6 runs, made once.
const fs::path& SingleProcessOutputs() {
  static const fs::path out = [] {
    const fs::path dir = FreshFolder("mpi_single") / "out";
    const ToolResult r = test::RunTool(RunArgs(dir, 1), "mpi_single");
    if (r.status != 0) throw std::runtime_error("single-process run failed: " + r.err);
    return dir;
  }();
  return out;
}

void ExpectSameAsOneProcess(int ranks, int threads) {
  const fs::path single = SingleProcessOutputs();
  const fs::path dir = FreshFolder("mpi_" + std::to_string(ranks));
  const fs::path out = dir / "out";
  const ToolResult r = MpiRun(ranks, RunArgs(out, threads), {}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(ranks) + " ranks; rank 0 gathered " +
                       std::to_string(kRuns - (kRuns + ranks - 1) / ranks) + " runs"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(FileNames(out), FileNames(single));
  for (const std::string& name : FileNames(single)) {
    if (name == "summary.json") continue;
    EXPECT_EQ(ReadText(out / name), ReadText(single / name)) << name << " differs";
  }
  ExpectGoldenCsvs(out, {0, 1, 2, 3, 4, 5});
  const auto got = nlohmann::json::parse(ReadText(out / "summary.json"));
  const auto want = nlohmann::json::parse(ReadText(single / "summary.json"));
  EXPECT_EQ(WithoutTiming(got), WithoutTiming(want));
  EXPECT_EQ(got["ranks"], ranks);
  EXPECT_EQ(got["threads"], threads);
  EXPECT_EQ(got["failed_ranks"], nlohmann::json::array());
  EXPECT_FALSE(want.contains("ranks")) << "one process writes no rank fields";
}

TEST(MpiRunsTest, TwoRanksGiveTheOneProcessOutputs) { ExpectSameAsOneProcess(2, 1); }

// Three ranks on 2 threads each (more processes than cores: --oversubscribe).
TEST(MpiRunsTest, ThreeRanksOnTwoThreadsGiveTheOneProcessOutputs) { ExpectSameAsOneProcess(3, 2); }

// Both planners, one run of each per rank: a rank that is done with the hierarchical runs sends
// its direct run while rank 0 may still be on its hierarchical one, and rank 0 holds it back
// until the direct runs start. (Seed 3: no golden; compared with one process.)
TEST(MpiRunsTest, BothPlannersOnThreeRanksGiveTheOneProcessOutputs) {
  const std::vector<std::string> args{"run", "walled", "--planner", "both",          "--runs",
                                      "3",   "--seed", "3",         "--no-progress", "--out"};
  auto with_out = [&](const fs::path& out) {
    std::vector<std::string> a = args;
    a.push_back(out.string());
    return a;
  };
  const fs::path single = FreshFolder("mpi_both_single") / "out";
  const ToolResult one = test::RunTool(with_out(single), "mpi_both_single");
  ASSERT_EQ(one.status, 0) << one.err;
  const fs::path dir = FreshFolder("mpi_both");
  const ToolResult three = MpiRun(3, with_out(dir / "out"), {}, dir);
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_EQ(FileNames(dir / "out"), FileNames(single));
  for (const std::string& name : FileNames(single)) {
    if (name == "summary.json") continue;
    EXPECT_EQ(ReadText(dir / "out" / name), ReadText(single / name)) << name << " differs";
  }
  EXPECT_EQ(WithoutTiming(nlohmann::json::parse(ReadText(dir / "out" / "summary.json"))),
            WithoutTiming(nlohmann::json::parse(ReadText(single / "summary.json"))));
}

// Run 3 is rank 1's (3 % 2): with one thread rank 1 finishes run 1, then run 3 throws and its
// share ends, so run 5 never starts. Rank 0's runs are unaffected.
TEST(MpiRunsTest, ARankThatThrowsIsReportedWithItsMissingRuns) {
  const fs::path dir = FreshFolder("mpi_throw");
  const fs::path out = dir / "out";
  const ToolResult r = MpiRun(2, RunArgs(out, 1), {"HPOMDP_FAULT_RANK_THROW_RUN=3"}, dir);
  EXPECT_NE(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("hpomdp: rank 1 failed in the direct runs: fault injection "
                       "(HPOMDP_FAULT_RANK_THROW_RUN): run 3 threw; its runs 3, 5 are missing"),
            std::string::npos)
      << r.err;
  const auto summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  EXPECT_EQ(summary["interrupted"], false);
  EXPECT_EQ(summary["ranks"], 2);
  ASSERT_EQ(summary["failed_ranks"].size(), 1u);
  EXPECT_EQ(summary["failed_ranks"][0]["rank"], 1);
  EXPECT_EQ(summary["failed_ranks"][0]["planner"], "direct");
  EXPECT_EQ(summary["failed_ranks"][0]["missing_runs"], (std::vector<int>{3, 5}));
  const auto& direct = summary["planners"]["direct"];
  EXPECT_EQ(direct["missing_runs"], (std::vector<int>{3, 5}));
  EXPECT_EQ(direct["runs"], 4);
  std::vector<int> finished;
  for (const auto& record : direct["run_records"]) finished.push_back(record["run"]);
  EXPECT_EQ(finished, (std::vector<int>{0, 1, 2, 4}));
  EXPECT_EQ(FileNames(out),
            (std::set<std::string>{".hpomdp-output", "direct.svg", RunCsv(0), RunCsv(1), RunCsv(2),
                                   RunCsv(4), "summary.json"}));
  ExpectGoldenCsvs(out, {0, 1, 2, 4});
  // The partial summary is the one-process summary of the same runs.
  const auto single = nlohmann::json::parse(ReadText(SingleProcessOutputs() / "summary.json"));
  auto want = WithoutTiming(single)["planners"]["direct"]["run_records"];
  ASSERT_EQ(want.size(), static_cast<std::size_t>(kRuns));
  want.erase(5);
  want.erase(3);
  EXPECT_EQ(WithoutTiming(summary)["planners"]["direct"]["run_records"], want);
}

// The process that runs run 3 dies (SIGABRT). mpirun's default then ends the job: it names the
// rank, and sends rank 0 SIGTERM, on which rank 0 writes the summary of the runs it has (as for
// an interruption) before the job ends. Which of rank 0's runs finished by then depends on
// timing; run 1 (rank 1's first) did, runs 3 and 5 did not. Rank 0 is given 10 s between
// SIGTERM and SIGKILL rather than mpirun's 1 s, so that a loaded CI machine does not lose the
// summary (docs/scaling.md).
TEST(MpiRunsTest, ARankThatDiesLeavesAPartialSummary) {
  const fs::path dir = FreshFolder("mpi_crash");
  const fs::path out = dir / "out";
  const ToolResult r =
      MpiRun(2, RunArgs(out, 1),
             {"HPOMDP_FAULT_RANK_CRASH_RUN=3", "OMPI_MCA_odls_base_sigkill_timeout=10"}, dir);
  EXPECT_NE(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("process rank 1"), std::string::npos) << "mpirun names the rank\n" << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << r.err;
  const auto summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  EXPECT_EQ(summary["interrupted"], true);
  EXPECT_EQ(summary["signal"], "SIGTERM");
  const auto& direct = summary["planners"]["direct"];
  const auto missing = direct["missing_runs"].get<std::vector<int>>();
  std::vector<int> finished;
  for (const auto& record : direct["run_records"]) finished.push_back(record["run"]);
  EXPECT_EQ(finished.size() + missing.size(), static_cast<std::size_t>(kRuns));
  EXPECT_EQ(direct["runs"], static_cast<int>(finished.size()));
  for (int i : {3, 5}) EXPECT_NE(std::find(missing.begin(), missing.end(), i), missing.end()) << i;
  EXPECT_NE(std::find(finished.begin(), finished.end(), 1), finished.end());
  std::set<std::string> files{".hpomdp-output", "summary.json"};
  for (int i : finished) files.insert(RunCsv(i));
  if (files.count(RunCsv(0))) files.insert("direct.svg");
  EXPECT_EQ(FileNames(out), files) << "exactly the finished runs' files, no temporary ones";
  ExpectGoldenCsvs(out, finished);
}

}  // namespace
}  // namespace hpomdp
