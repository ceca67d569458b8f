#include "tools/hpomdp/run_progress.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <string>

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
  RunProgress progress(file, ProgressStyle::kBar);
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
