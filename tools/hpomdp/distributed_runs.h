#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "hpomdp/experiments/experiment.h"
#include "hpomdp/experiments/experiment_summary.h"
#include "tools/hpomdp/run_distribution.h"
#include "tools/hpomdp/run_message.h"

namespace hpomdp {

/// Called with each finished run of this rank, one call at a time.
using EmitRun = std::function<void(RunMessage)>;

/// Runs this rank's share of one planner's runs (options.rank and options.ranks are set; a
/// RunPlanner or RunInsertionPlanner call), calling emit for each finished run.
using RankRuns = std::function<PlannerRuns(const ExperimentOptions&, const EmitRun&)>;

/// Rank 0: writes the outputs of one finished run (its CSV, its figure) and reports it; called
/// one run at a time, whichever rank ran it.
using WriteRun = std::function<void(const RunMessage&)>;

/// What rank 0 spent on the runs it received from the other ranks (docs/scaling.md).
struct GatherStats {
  int messages = 0;
  double bytes = 0.0;
  /// Receiving, decoding and handing them to WriteRun (s, wall-clock).
  double seconds = 0.0;
};

/// One experiment's planners run over the ranks of a RunDistribution (docs/scaling.md): every
/// rank runs RunsOfRank of each planner on its own threads; the other ranks send each finished
/// run to rank 0 as it finishes, and rank 0 writes them all. Every rank makes the same calls in
/// the same order.
///
/// Fault injection (docs/scaling.md, for tests only): when HPOMDP_FAULT_RANK_THROW_RUN=i is set,
/// the rank that runs run i throws when that run finishes, as if an exception escaped the
/// episode (the run is missing and the rank's share ends: a rank failure); with
/// HPOMDP_FAULT_RANK_CRASH_RUN=i the process that runs run i aborts (SIGABRT) instead.
class DistributedRuns {
 public:
  /// `distribution` must outlive this; `stop` (may be null) is the experiment's stop flag.
  DistributedRuns(RunDistribution* distribution, const std::atomic<bool>* stop);
  /// Waits for rank 0's own runs still under way (after a stop).
  ~DistributedRuns();
  DistributedRuns(const DistributedRuns&) = delete;
  DistributedRuns& operator=(const DistributedRuns&) = delete;

  /// Runs planner number `index` (named `name`) with `options` (runs, seed, threads, stop).
  /// On rank 0 returns every rank's finished runs (records only: no trajectory, no plans) with
  /// the others in PlannerRuns::missing, having called `write` for each; it returns as soon as
  /// the stop flag is set, with the runs written so far (none is written after). On the other
  /// ranks returns the rank's own runs. What `runs` and `write` refer to must stay valid until
  /// destruction (rank 0's own runs may still be ending after a stop).
  PlannerRuns Run(int index, const std::string& name, ExperimentOptions options,
                  const RankRuns& runs, const WriteRun& write);

  /// Rank 0: the ranks whose share failed so far (an exception), with their missing runs.
  const std::vector<RankFailure>& failures() const { return failures_; }
  /// Rank 0, after a stop: the ranks (0 included) that had not finished their share of the
  /// planner under way.
  const std::vector<int>& unfinished_ranks() const { return unfinished_; }
  const GatherStats& gather() const { return gather_; }

 private:
  struct Planner;

  EmitRun FaultHooks(EmitRun emit) const;
  PlannerRuns RunOnRank(int index, const ExperimentOptions& options, const RankRuns& runs);
  void Handle(const RunDistribution::Message& message, Planner* planner);
  PlannerRuns Close(Planner* planner, bool stopped);

  RunDistribution* distribution_;
  const std::atomic<bool>* stop_;
  int throw_run_ = -1;
  int crash_run_ = -1;
  // Rank 0: messages that came for a planner not started yet, by planner index.
  std::map<int, std::vector<RunDistribution::Message>> pending_;
  std::vector<RankFailure> failures_;
  std::vector<int> unfinished_;
  GatherStats gather_;
  // Rank 0: the state each planner's own-runs thread uses; kept until that thread ends.
  std::vector<std::shared_ptr<Planner>> planners_;
  std::vector<std::thread> threads_;
};

}  // namespace hpomdp
