#include "tools/hpomdp/run_progress.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <sys/ioctl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

namespace hpomdp {
namespace {

std::string Contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
  return text;
}

EpisodeResult Result(int steps) {
  EpisodeResult r;
  r.success = true;
  r.terminated = true;
  r.steps = steps;
  r.replans = 2;
  r.final_error = Eigen::Vector2d(0.03, 0.04);
  return r;
}

// Runs finishing 2, 0, 3, 1 (four threads): the lines come out 0, then 1 2 3.
TEST(RunProgressTest, LinesComeInRunOrder) {
  std::FILE* file = std::tmpfile();
  RunProgress progress(file, ProgressStyle::kLines);
  progress.Start("direct", 4);
  progress.Finished(2, Result(12));
  EXPECT_EQ(Contents(file), "");
  progress.Finished(0, Result(10));
  EXPECT_EQ(Contents(file),
            "direct run 0 (of 0-3): success after 10 steps, final error 0.050, 2 replans\n");
  progress.Finished(3, Result(13));
  progress.Finished(1, Result(11));
  progress.Finish();
  const std::string text = Contents(file);
  EXPECT_NE(text.find("run 1 (of 0-3): success after 11 steps"), std::string::npos) << text;
  EXPECT_LT(text.find("run 1 (of 0-3)"), text.find("run 2 (of 0-3)")) << text;
  EXPECT_LT(text.find("run 2 (of 0-3)"), text.find("run 3 (of 0-3)")) << text;
  std::fclose(file);
}

// Stopped with run 1 missing: Finish prints the runs after the gap.
TEST(RunProgressTest, FinishPrintsTheRunsAfterAMissingOne) {
  std::FILE* file = std::tmpfile();
  RunProgress progress(file, ProgressStyle::kLines);
  progress.Start("direct", 3);
  progress.Finished(0, Result(10));
  progress.Finished(2, Result(12));
  progress.Finish();
  const std::string text = Contents(file);
  EXPECT_NE(text.find("run 0 (of 0-2)"), std::string::npos) << text;
  EXPECT_EQ(text.find("run 1 (of 0-2)"), std::string::npos) << text;
  EXPECT_NE(text.find("run 2 (of 0-2)"), std::string::npos) << text;
  std::fclose(file);
}

// Half done in 12 s: about 12 s left.
TEST(RunProgressTest, BarShowsDoneElapsedAndTimeLeft) {
  EXPECT_EQ(RunProgress::BarLine("direct", 10, 20, 12.0),
            "direct [############------------] 10/20 runs, 0:12 elapsed, about 0:12 left");
  EXPECT_EQ(RunProgress::BarLine("hierarchical", 0, 20, 3.0),
            "hierarchical [------------------------] 0/20 runs, 0:03 elapsed, -- left");
  EXPECT_EQ(RunProgress::BarLine("direct", 1, 4, 65.0),
            "direct [######------------------] 1/4 runs, 1:05 elapsed, about 3:15 left");
  EXPECT_EQ(RunProgress::BarLine("direct", 4, 4, 3725.0),
            "direct [########################] 4/4 runs, 1:02:05 elapsed, about 0:00 left");
}

// The bar fits the terminal: at most columns - 1 characters, so that it never wraps (issue 26,
// point 5: the hierarchical line was 81 characters in 80 columns, and every redraw left a line).
TEST(RunProgressTest, BarFitsTheTerminalsWidth) {
  EXPECT_EQ(RunProgress::BarLine("hierarchical", 10, 20, 12.0, 80),
            "hierarchical [###########-----------] 10/20 runs, 0:12 elapsed, about 0:12 left");
  EXPECT_EQ(RunProgress::BarLine("hierarchical", 10, 20, 12.0, 80).size(), 79u);
  EXPECT_EQ(RunProgress::BarLine("hierarchical", 10, 20, 12.0, 40),
            "hierarchical 10/20, about 0:12 left");
  EXPECT_EQ(RunProgress::BarLine("hierarchical", 10, 20, 12.0, 70),
            "hierarchical [######------] 10/20 runs, 0:12 elapsed, about 0:12 left");
  EXPECT_EQ(RunProgress::BarLine("hierarchical", 10, 20, 12.0, 64),
            "hierarchical 10/20 runs, 0:12 elapsed, about 0:12 left");
  EXPECT_EQ(RunProgress::BarLine("hierarchical", 10, 20, 12.0, 12), "hierarchica");
  for (int columns : {1, 2, 20, 40, 60, 66, 67, 80, 200}) {
    for (int done : {0, 9, 10, 100}) {
      const std::string line = RunProgress::BarLine("hierarchical", done, 100, 3725.0, columns);
      EXPECT_LE(static_cast<int>(line.size()), std::max(1, columns - 1)) << line;
      EXPECT_FALSE(line.empty());
    }
  }
  std::FILE* file = std::tmpfile();
  EXPECT_EQ(RunProgress::TerminalColumns(file), 80) << "not a terminal";
  std::fclose(file);
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  winsize size{};
  size.ws_col = 40;
  size.ws_row = 24;
  ASSERT_EQ(ioctl(master, TIOCSWINSZ, &size), 0);
  std::FILE* terminal = std::fopen(ptsname(master), "w");
  ASSERT_NE(terminal, nullptr);
  EXPECT_EQ(RunProgress::TerminalColumns(terminal), 40);
  std::fclose(terminal);
  close(master);
}

// Between runs the bar is redrawn by its timer (its clock was frozen while a run planned), in
// place: more carriage returns than runs, one newline at the end.
TEST(RunProgressTest, BarIsRedrawnBetweenRuns) {
  const std::string path = ::testing::TempDir() + "/run_progress_redraws.txt";
  std::FILE* file = std::fopen(path.c_str(), "w");
  ASSERT_NE(file, nullptr);
  RunProgress progress(file, ProgressStyle::kBar, std::chrono::milliseconds(5));
  progress.Start("direct", 2);
  auto returns = [&path] {
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return std::count(text.begin(), text.end(), '\r');
  };
  // No run finishes: only the timer draws (waits for 3 redraws after the first, for up to 60 s).
  for (int i = 0; i < 12000 && returns() < 4; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  progress.Finish();
  std::fclose(file);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_GE(std::count(text.begin(), text.end(), '\r'), 4) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("0/2 runs"), std::string::npos) << text;
}

// A file gets lines, a terminal (a pseudo-terminal here) the bar, --no-progress nothing.
TEST(RunProgressTest, StyleFollowsTheStream) {
  std::FILE* file = std::tmpfile();
  EXPECT_EQ(ProgressStyleFor(file, true), ProgressStyle::kLines);
  EXPECT_EQ(ProgressStyleFor(file, false), ProgressStyle::kNone);
  std::fclose(file);
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  std::FILE* terminal = std::fopen(ptsname(master), "w");
  ASSERT_NE(terminal, nullptr);
  EXPECT_EQ(ProgressStyleFor(terminal, true), ProgressStyle::kBar);
  EXPECT_EQ(ProgressStyleFor(terminal, false), ProgressStyle::kNone);
  std::fclose(terminal);
  close(master);
}

// The bar is redrawn in place: carriage returns, no line per run, one newline at the end.
TEST(RunProgressTest, BarRedrawsOneLine) {
  std::FILE* file = std::tmpfile();
  RunProgress progress(file, ProgressStyle::kBar, std::chrono::hours(1));  // no timed redraw
  progress.Start("direct", 2);
  progress.Finished(1, Result(10));
  progress.Finished(0, Result(10));
  progress.Finish();
  const std::string text = Contents(file);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("2/2 runs"), std::string::npos) << text;
  EXPECT_EQ(text.find("success"), std::string::npos) << text;
  std::fclose(file);
}

}  // namespace
}  // namespace hpomdp
