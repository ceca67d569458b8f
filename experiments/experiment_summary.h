#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "hpomdp/experiments/experiment.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// Median, mean, largest and sample standard deviation of a set of values, its smallest and its
/// 10, 25, 75 and 90 % quantiles (all zero for an empty set; the standard deviation is zero for one
/// value). Quantile q is the value at position q (n - 1) of the sorted values, linearly
/// interpolated between neighbours (numpy's default, R's type 7).
struct SummaryStats {
  double median = 0.0;
  double mean = 0.0;
  double max = 0.0;
  double stddev = 0.0;
  double min = 0.0;
  double q10 = 0.0, q25 = 0.0, q75 = 0.0, q90 = 0.0;
};

/// One finished run as summary.json records it (docs/outputs.md).
struct RunRecord {
  int run = 0;
  uint64_t seed = 0;
  /// "success", "terminated_off_goal" (the termination test held, the true state not within
  /// the goal tolerance), "step_limit" or "error" (a block failed and ended the run: `error`).
  std::string outcome;
  /// EpisodeResult::error: what failed, empty unless outcome is "error".
  std::string error;
  int steps = 0;
  int replans = 0;
  int failed_replans = 0;
  Eigen::VectorXd final_error;
  double final_error_norm = 0.0;
  double final_max_cov_eig = 0.0;
  double first_plan_time_s = 0.0;
  double total_plan_time_s = 0.0;
  std::vector<double> plan_times_s;
  std::vector<double> plan_cpu_times_s;
  double wall_time_s = 0.0;
};

/// One planner's figures over its runs (the means are over the runs; all zero
/// when there are none).
struct PlannerSummary {
  std::string planner;
  int runs = 0;
  int successes = 0;
  /// successes / runs.
  double success_rate = 0.0;
  /// Runs in which the paper's termination test held before the step limit.
  int terminated = 0;
  /// Runs that a failing block ended (outcome "error"); counted in `runs`, not in successes.
  int errors = 0;
  /// Wall time of the first plan of a run, and of all planning in a run (s).
  SummaryStats plan_time_s;
  SummaryStats total_time_s;
  /// Mean of the true final state minus the goal, and the statistics of its norm.
  Eigen::VectorXd final_error_mean;
  SummaryStats final_error_norm;
  /// The largest eigenvalue of the final belief covariance.
  SummaryStats final_max_cov_eig;
  SummaryStats replans;
  SummaryStats failed_replans;
  SummaryStats steps;
  /// Most likely modes along the first run's first plan, repeats removed.
  std::vector<std::string> mode_sequence;
  /// The hierarchical planner's chosen mode sequence of each run's first plan (empty for other
  /// planners).
  std::vector<std::vector<std::string>> chosen_sequences;
  /// Indices of the runs that did not finish (the experiment was interrupted).
  std::vector<int> missing_runs;
  /// Every finished run, in run order.
  std::vector<RunRecord> run_records;
};

/// A process of a run over several (docs/scaling.md) whose share of a planner's runs ended with
/// an exception: its runs that did not finish are missing.
struct RankFailure {
  int rank = 0;
  std::string planner;
  std::string error;
  /// The rank's runs of that planner that did not finish, ascending.
  std::vector<int> missing_runs;
};

/// The summary of an experiment, computed once by SummarizeExperiment; the
/// printed results table and summary.json are both rendered from it.
struct ExperimentSummary {
  std::string scenario;
  uint64_t seed = 0;
  /// Runs asked for per planner: the first planner's finished and missing runs. (Each
  /// PlannerSummary::runs counts its finished ones.)
  int runs = 0;
  /// The experiment was stopped by a signal before every run finished (set by the caller), and
  /// the signal's name ("SIGINT", "SIGTERM").
  bool interrupted = false;
  std::string signal;
  /// Threads the runs ran on, and the command line (set by the caller; 1 and "" otherwise).
  int threads = 1;
  std::string command_line;
  /// The processes the runs were shared over (docs/scaling.md; set by the caller), and those
  /// that failed. summary.json has `ranks` and `failed_ranks` only when ranks > 1.
  int ranks = 1;
  std::vector<RankFailure> failed_ranks;
  /// The tool's version (hpomdp::Version()).
  std::string version;
  /// In the order the planners ran.
  std::vector<PlannerSummary> planners;
};

/// The summary of the given planners' runs on `scenario`, seeded with `seed`.
ExperimentSummary SummarizeExperiment(const Scenario& scenario, uint64_t seed,
                                      const std::vector<PlannerRuns>& results);

/// summary.json (its fields: docs/outputs.md).
std::string SummaryJson(const ExperimentSummary& summary);

/// The results table printed by `hpomdp run`: a column per planner and, when two ran, the ratio of
/// the second's figures to the first's (`--planner both`: direct/hierarchical).
std::string ResultsTable(const ExperimentSummary& summary);

}  // namespace hpomdp
