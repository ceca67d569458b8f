#include "tools/hpomdp/run_progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace hpomdp {

ProgressStyle ProgressStyleFor(std::FILE* stream, bool enabled) {
  if (!enabled) return ProgressStyle::kNone;
  return isatty(fileno(stream)) ? ProgressStyle::kBar : ProgressStyle::kLines;
}

RunProgress::RunProgress(std::FILE* out, ProgressStyle style,
                         std::chrono::milliseconds redraw_every)
    : out_(out), style_(style), redraw_every_(redraw_every) {}

RunProgress::~RunProgress() { StopRedraws(); }

int RunProgress::TerminalColumns(std::FILE* stream) {
  winsize size{};
  if (ioctl(fileno(stream), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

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

std::string RunProgress::BarLine(const std::string& planner, int done, int runs, double elapsed_s,
                                 int columns) {
  constexpr int kWidth = 24, kNarrowest = 8;
  const std::string left =
      done > 0 ? "about " + Clock(elapsed_s / done * (runs - done)) + " left" : "-- left";
  const std::string figures = std::to_string(done) + "/" + std::to_string(runs) + " runs, " +
                              Clock(elapsed_s) + " elapsed, " + left;
  const int room = std::max(1, columns - 1);
  const int bar_width = std::min<int>(
      kWidth, room - static_cast<int>(planner.size() + figures.size()) - 4);  // " [" and "] "
  if (bar_width >= kNarrowest) {
    const int filled = runs > 0 ? bar_width * done / runs : bar_width;
    const std::string bar = std::string(filled, '#') + std::string(bar_width - filled, '-');
    return planner + " [" + bar + "] " + figures;
  }
  // Narrower: without the bar, then without the elapsed time, then cut.
  for (const std::string& line :
       {planner + " " + figures,
        planner + " " + std::to_string(done) + "/" + std::to_string(runs) + ", " + left}) {
    if (static_cast<int>(line.size()) <= room) return line;
  }
  return (planner + " " + std::to_string(done) + "/" + std::to_string(runs)).substr(0, room);
}

void RunProgress::Start(const std::string& planner, int runs) {
  StopRedraws();
  std::lock_guard<std::mutex> lock(mutex_);
  planner_ = planner;
  runs_ = runs;
  done_ = 0;
  start_ = std::chrono::steady_clock::now();
  lines_.assign(runs, std::string());
  next_line_ = 0;
  if (style_ != ProgressStyle::kBar) return;
  DrawBar();
  drawing_ = true;
  redraws_ = std::thread([this] {
    std::unique_lock<std::mutex> held(mutex_);
    while (!wake_.wait_for(held, redraw_every_, [this] { return !drawing_; })) DrawBar();
  });
}

void RunProgress::DrawBar() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(out_, "\r%s\033[K",
               BarLine(planner_, done_, runs_, elapsed, TerminalColumns(out_)).c_str());
  std::fflush(out_);
}

void RunProgress::StopRedraws() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    drawing_ = false;
  }
  wake_.notify_all();
  if (redraws_.joinable()) redraws_.join();
}

void RunProgress::Finished(int run, const EpisodeResult& result) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (style_ == ProgressStyle::kLines) {
    lines_.at(run) = RunLine(planner_, run, runs_, result);
    PrintReadyLines();
  } else if (style_ == ProgressStyle::kBar) {
    DrawBar();
  }
}

void RunProgress::PrintReadyLines() {
  while (next_line_ < runs_ && !lines_[next_line_].empty()) {
    std::fprintf(out_, "%s\n", lines_[next_line_++].c_str());
  }
  std::fflush(out_);
}

void RunProgress::Finish() {
  StopRedraws();
  std::lock_guard<std::mutex> lock(mutex_);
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
