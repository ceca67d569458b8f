#pragma once

#include <chrono>
#include <cstdio>
#include <string>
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
/// at a time (RunPlanner serializes ExperimentOptions::on_run).
class RunProgress {
 public:
  RunProgress(std::FILE* out, ProgressStyle style);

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
  /// The bar: planner, a 24-character bar, runs done, elapsed time and the estimate of the time
  /// left (elapsed / done x remaining, "--" before the first run ends), e.g.
  /// "direct [############------------] 10/20 runs, 0:12 elapsed, about 0:12 left".
  static std::string BarLine(const std::string& planner, int done, int runs, double elapsed_s);

 private:
  void PrintReadyLines();

  std::FILE* out_;
  ProgressStyle style_;
  std::string planner_;
  int runs_ = 0;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
  // kLines: each finished run's line until the runs before it are printed.
  std::vector<std::string> lines_;
  int next_line_ = 0;
};

}  // namespace hpomdp
