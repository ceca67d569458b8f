#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hpomdp/experiments/episode.h"
#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// Runs of one planner on one scenario.
struct PlannerRuns {
  std::string planner;
  /// The finished runs, in run order (EpisodeResult::run is each one's index).
  std::vector<EpisodeResult> runs;
  /// Indices of the runs that did not finish because the experiment was stopped, ascending.
  std::vector<int> missing;
};

/// Options of RunExperiment.
struct ExperimentOptions {
  int runs = 20;
  uint64_t seed = 1;
  /// Runs execute on this many threads; results do not depend on it.
  int threads = 1;
  /// This process's share when the runs are spread over `ranks` processes (docs/scaling.md): it
  /// runs only the runs i with i % ranks == rank (RunsOfRank); the others are neither finished
  /// nor missing in its PlannerRuns. 0 and 1: every run.
  int rank = 0;
  int ranks = 1;
  /// Called after each finished run with (planner, run index, result), one call at a time (the
  /// calls of different threads are serialized, in the order the runs finish).
  std::function<void(const std::string&, int, const EpisodeResult&)> on_run;
  /// After on_run has seen a finished run whole, keep only its record (RecordFields: what the
  /// summary reads) in PlannerRuns, not its trajectory and plans, so that an experiment's memory
  /// does not grow with its number of runs (the hpomdp tool sets it; it writes each run's CSV
  /// log and figure in on_run). Default: every run kept whole.
  bool keep_records_only = false;
  /// When set and it becomes true, no further run starts and the runs under way end before
  /// their next step; neither counts as finished (PlannerRuns::missing lists them).
  const std::atomic<bool>* stop = nullptr;
};

/// The seed of run i of an experiment seeded with `seed`.
uint64_t RunSeed(uint64_t seed, int run);

/// The rank of `ranks` that holds run `run`: run % ranks (a static assignment by run index, so
/// that no result depends on the rank count or on timing).
int RankOfRun(int run, int ranks);

/// The runs of `runs` that rank `rank` of `ranks` holds (RankOfRun), ascending: i = rank,
/// rank + ranks, ...
std::vector<int> RunsOfRank(int runs, int rank, int ranks);

/// Runs `options.runs` episodes named `planner` (of them, RunsOfRank(options.runs, options.rank,
/// options.ranks)): run i is episode(i, RunSeed(options.seed, i), options.stop), on
/// options.threads threads (episode must be safe to call from several at once).
/// An episode that returns with EpisodeResult::stopped, and every run not started once
/// options.stop is set, is missing from the result; on_run is called for each finished run.
PlannerRuns RunEpisodes(
    const std::string& planner,
    const std::function<EpisodeResult(int, uint64_t, const std::atomic<bool>*)>& episode,
    const ExperimentOptions& options);

/// Runs `options.runs` closed-loop episodes of `planner` on `scenario`. Run i
/// uses RunSeed(options.seed, i), so the results are the same for any
/// thread count. Rethrows the first exception of a run (e.g. a failed first plan).
PlannerRuns RunPlanner(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                       const ExperimentOptions& options);

/// The per-step CSV log of one run (docs/outputs.md): the columns every run has, then those of the
/// scenario's plant kind (PlantRecorder::columns). (The summary of the runs, with summary.json and
/// the results table, is in experiment_summary.h.)
std::string TrajectoryCsv(const Scenario& scenario, const EpisodeResult& run);

}  // namespace hpomdp
