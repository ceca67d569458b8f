#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hpomdp/experiments/episode.h"

namespace hpomdp {

/// How `hpomdp run` reports its progress on stderr: not at all (--no-progress), one line per
/// finished run in run order (stderr not a terminal: a pipe, a log file), or a bar with the
/// elapsed time and an estimate of the time left, redrawn in place (a terminal).
enum class ProgressStyle { kNone, kLines, kBar };

/// kBar when `stream` is a terminal, otherwise kLines; kNone when `enabled` is false.
ProgressStyle ProgressStyleFor(std::FILE* stream, bool enabled);

/// The progress of one planner's runs at a time. Finished may be called from any thread, one call
/// at a time (RunPlanner serializes ExperimentOptions::on_run). The bar is redrawn every
/// `redraw_every` between runs too (its clock moves while a run plans), by a thread of its own,
/// and fitted to the terminal's width at every redraw.
class RunProgress {
 public:
  RunProgress(std::FILE* out, ProgressStyle style,
              std::chrono::milliseconds redraw_every = std::chrono::seconds(1));
  ~RunProgress();
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;

  /// A planner's `runs` runs start.
  void Start(const std::string& planner, int runs);
  /// Run `run` (its index) finished with `result`.
  void Finished(int run, const EpisodeResult& result);
  /// The planner's runs are over (all finished, or the experiment stopped): prints the lines
  /// still held back (runs finished after a missing one) or ends the bar's line.
  void Finish();

  /// The line of one finished run, numbered from 0 as the files are, e.g. "direct run 3 (of
  /// 0-19): success after 25 steps, final error 0.032, 4 replans" (direct_run3.csv).
  static std::string RunLine(const std::string& planner, int run, int runs,
                             const EpisodeResult& result);
  /// The bar: planner, a bar of up to 24 characters, runs done, elapsed time and the estimate of
  /// the time left (elapsed / done x remaining, "--" before the first run ends), e.g.
  /// "direct [############------------] 10/20 runs, 0:12 elapsed, about 0:12 left", in at most
  /// `columns` - 1 characters (a full line would wrap and leave a line behind at each redraw):
  /// the bar shrinks first, then goes, then the elapsed time, then the text is cut.
  static std::string BarLine(const std::string& planner, int done, int runs, double elapsed_s,
                             int columns = 80);
  /// The columns of the terminal `stream` is, or 80 when it is none or does not say.
  static int TerminalColumns(std::FILE* stream);

 private:
  void PrintReadyLines();
  void DrawBar();  // with mutex_ held
  void StopRedraws();

  std::FILE* out_;
  ProgressStyle style_;
  std::chrono::milliseconds redraw_every_;
  std::string planner_;
  int runs_ = 0;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
  // kLines: each finished run's line until the runs before it are printed.
  std::vector<std::string> lines_;
  int next_line_ = 0;
  // kBar: the redraw thread, between Start and Finish.
  std::mutex mutex_;
  std::condition_variable wake_;
  bool drawing_ = false;
  std::thread redraws_;
};

}  // namespace hpomdp
