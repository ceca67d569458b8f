#pragma once

#include <Eigen/Dense>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hpomdp/diagrams/insertion_loop.h"
#include "hpomdp/experiments/episode.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/scenario/insertion_plant_format.h"

namespace hpomdp {

/// What an insertion run's steps have beyond EpisodeStep (whose true_state is the tip's (x, y)
/// and true_mode the contact's mode, InsertionContactMode).
struct InsertionStepInfo {
  /// The tip's height (cm), the scene's contact code (InsertionContact) and seated flag.
  double z = 0.0;
  int contact = 0;
  bool seated = false;
  /// 1: localization (the closed loop), 2: the move above the hole and the insertion.
  int phase = 1;
  /// The hand's motion commanded during the step (the scene's input; zero at the start).
  Eigen::Vector3d motion = Eigen::Vector3d::Zero();
};

/// One insertion run: the EpisodeResult in the fields every scenario has (terminated = the
/// localization's termination test held; success = Bullet's seated flag at the end;
/// final_error = the tip's final (x, y) minus the hole's centre; final_max_cov_eig = that of
/// the belief the insertion started from), and the steps' extra values, one per trajectory
/// entry.
struct InsertionRun {
  EpisodeResult result;
  std::vector<InsertionStepInfo> steps;
  /// Steps of the localization phase.
  int localization_steps = 0;
};

/// Runs the localization closed loop `loop` until the termination test holds or
/// scenario.max_steps pass, then (if it held) the scripted phase 2 of `task` from the belief
/// mean: lift, move above the hole, move down (docs/insertion.md). All noise comes from `seed`.
/// When `stop` is given and becomes true, the run ends before its next localization step with
/// EpisodeResult::stopped set.
InsertionRun RunInsertionEpisode(const Scenario& scenario, const InsertionTask& task,
                                 const InsertionLoop& loop, uint64_t seed,
                                 const std::atomic<bool>* stop = nullptr);

/// Runs of one planner on the insertion scenario, with each run's step extras.
struct InsertionPlannerRuns {
  PlannerRuns runs;
  std::vector<std::vector<InsertionStepInfo>> steps;
};

/// Called for each finished run with (planner, run index, result, the run's step extras).
using InsertionRunCallback = std::function<void(const std::string&, int, const EpisodeResult&,
                                                const std::vector<InsertionStepInfo>&)>;

/// options.runs insertion runs of `planner` (RunEpisodes: results independent of the threads,
/// options.stop honoured, runs stopped or not started listed in runs.missing). steps is indexed
/// by run index (EpisodeResult::run); on_run and options.on_run are called as each run finishes.
InsertionPlannerRuns RunInsertionPlanner(const Scenario& scenario, const InsertionTask& task,
                                         std::shared_ptr<const BeliefPlanner> planner,
                                         const ExperimentOptions& options,
                                         const InsertionRunCallback& on_run = {});

/// The CSV log of one run: TrajectoryCsv's columns, then true_z, contact, seated, phase,
/// motion_x, motion_y, motion_z.
std::string InsertionTrajectoryCsv(const Scenario& scenario, const EpisodeResult& run,
                                   const std::vector<InsertionStepInfo>& steps);

}  // namespace hpomdp
