#include "tools/hpomdp/run_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace hpomdp {

ProgressStyle ProgressStyleFor(std::FILE* stream, bool enabled) {
  if (!enabled) return ProgressStyle::kNone;
  return isatty(fileno(stream)) ? ProgressStyle::kBar : ProgressStyle::kLines;
}

RunProgress::RunProgress(std::FILE* out, ProgressStyle style) : out_(out), style_(style) {}

namespace {

std::string Clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

}  // namespace

std::string RunProgress::RunLine(const std::string& planner, int run, int runs,
                                 const EpisodeResult& r) {
  char text[256];
  // Runs are numbered from 0, as the CSV logs, summary.json and --figure-run number them.
  std::snprintf(text, sizeof text,
                "%s run %d (of 0-%d): %s after %d steps, final error %.3f, %d replans",
                planner.c_str(), run, runs - 1,
                r.success ? "success" : (r.terminated ? "terminated off goal" : "step limit"),
                r.steps, r.final_error.norm(), r.replans);
  return text;
}

std::string RunProgress::BarLine(const std::string& planner, int done, int runs, double elapsed_s) {
  constexpr int kWidth = 24;
  const int filled = runs > 0 ? kWidth * done / runs : kWidth;
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '-');
  const std::string left =
      done > 0 ? "about " + Clock(elapsed_s / done * (runs - done)) + " left" : "-- left";
  return planner + " [" + bar + "] " + std::to_string(done) + "/" + std::to_string(runs) +
         " runs, " + Clock(elapsed_s) + " elapsed, " + left;
}

void RunProgress::Start(const std::string& planner, int runs) {
  planner_ = planner;
  runs_ = runs;
  done_ = 0;
  start_ = std::chrono::steady_clock::now();
  lines_.assign(runs, std::string());
  next_line_ = 0;
  if (style_ == ProgressStyle::kBar) {
    std::fprintf(out_, "\r%s\033[K", BarLine(planner_, 0, runs_, 0.0).c_str());
    std::fflush(out_);
  }
}

void RunProgress::Finished(int run, const EpisodeResult& result) {
  ++done_;
  if (style_ == ProgressStyle::kLines) {
    lines_.at(run) = RunLine(planner_, run, runs_, result);
    PrintReadyLines();
  } else if (style_ == ProgressStyle::kBar) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(out_, "\r%s\033[K", BarLine(planner_, done_, runs_, elapsed).c_str());
    std::fflush(out_);
  }
}

void RunProgress::PrintReadyLines() {
  while (next_line_ < runs_ && !lines_[next_line_].empty()) {
    std::fprintf(out_, "%s\n", lines_[next_line_++].c_str());
  }
  std::fflush(out_);
}

void RunProgress::Finish() {
  if (style_ == ProgressStyle::kLines) {
    for (; next_line_ < runs_; ++next_line_) {
      if (!lines_[next_line_].empty()) std::fprintf(out_, "%s\n", lines_[next_line_].c_str());
    }
  } else if (style_ == ProgressStyle::kBar) {
    std::fprintf(out_, "\n");
  }
  std::fflush(out_);
}

}  // namespace hpomdp
