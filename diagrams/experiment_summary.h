#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "hpomdp/diagrams/experiment.h"
#include "hpomdp/diagrams/scenario.h"

namespace hpomdp {

/// Median, mean, largest and sample standard deviation of a set of values (all zero for an
/// empty set; the standard deviation is zero for one value).
struct SummaryStats {
  double median = 0.0;
  double mean = 0.0;
  double max = 0.0;
  double stddev = 0.0;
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
  /// In the order the planners ran.
  std::vector<PlannerSummary> planners;
};

/// The summary of the given planners' runs on `scenario`, seeded with `seed`.
ExperimentSummary SummarizeExperiment(const Scenario& scenario, uint64_t seed,
                                      const std::vector<PlannerRuns>& results);

/// summary.json (its fields: docs/outputs.md).
std::string SummaryJson(const ExperimentSummary& summary);

/// The results table printed by `hpomdp run`.
std::string ResultsTable(const ExperimentSummary& summary);

}  // namespace hpomdp
