#pragma once

#include <Eigen/Dense>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/episode_step.h"
#include "hpomdp/diagrams/plant_recorder.h"
#include "hpomdp/planners/belief_plan.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The outcome of one closed-loop run.
struct EpisodeResult {
  /// The run's index in its experiment (RunPlanner sets it; 0 otherwise).
  int run = 0;
  uint64_t seed = 0;
  /// RunEpisode was asked to stop before the run ended: the other fields are those of the steps
  /// made so far, and the run is not a finished run.
  bool stopped = false;
  /// A block failed during the run (for example a first plan whose solve failed, which leaves
  /// no plan to follow): its message. The run ended at that step; the other fields are those of
  /// the steps made before it. Empty otherwise.
  std::string error;
  /// The paper's termination test held before the step limit.
  bool terminated = false;
  /// Terminated and the true state within the scenario's goal tolerance.
  bool success = false;
  int steps = 0;
  int replans = 0;
  /// Replans whose solve failed (the previous plan was kept).
  int failed_replans = 0;
  /// Wall time of the first plan, and of all planning in the run (s), waits for the solver lock
  /// excluded (PlannerBlock).
  double first_plan_time_s = 0.0;
  double total_plan_time_s = 0.0;
  /// The time of every plan made, in order (first plan, then each successful replan), as in
  /// total_plan_time_s; and its CPU time: the thread's that made it, measured around the step in
  /// which it was made (so including that step's controller, plant, sensor and estimator, well
  /// under a millisecond), plus the solver worker processes' for its solves
  /// (BeliefPlanStats::child_cpu_time_s): with no wait and no preemption the two agree.
  std::vector<double> plan_times_s;
  std::vector<double> plan_cpu_times_s;
  /// Wall time of the whole run (s).
  double wall_time_s = 0.0;
  /// True final state minus the goal.
  Eigen::VectorXd final_error;
  /// Largest eigenvalue of the final belief covariance.
  double final_max_cov_eig = 0.0;
  /// Start (t = 0) followed by the end of every step.
  std::vector<EpisodeStep> trajectory;
  BeliefPlan first_plan;
  /// Every plan made, in order (plans[0] is first_plan, then each successful replan), and the
  /// time t (in steps) at which each was made: plan k's means[0] is the belief at plan_steps[k].
  std::vector<BeliefPlan> plans;
  std::vector<int> plan_steps;
  /// Most likely modes along the first plan, repeats removed.
  std::vector<std::string> mode_sequence;
};

/// The run's record: the fields of `run` that summary.json, the results table and the progress
/// report read (run, seed, error, terminated, success, steps, replans, failed_replans, the plan
/// times, wall_time_s, final_error, final_max_cov_eig, mode_sequence and the first plan's
/// hierarchical.mode_sequence), bit for bit; the trajectory, the plans and the rest left empty.
EpisodeResult RecordFields(const EpisodeResult& run);

/// Mixes a run seed into independent stream seeds (SplitMix64).
uint64_t MixSeed(uint64_t seed, uint64_t stream);

/// The true start of the run with seed `seed`: scenario.true_start, or with
/// scenario.draw_true_start a draw from the start belief (StartComponents) conditioned on the
/// plant's walls (PlantWalls): a component chosen by its weight, then its Gaussian, redrawn while
/// the point is outside the walls, all from the generator std::mt19937_64(MixSeed(seed, 3))
/// (normals by DrawStandardNormals), so that a run's start depends on its seed alone. Throws
/// std::runtime_error when 10000 draws all fall outside the walls (the loader refuses a start
/// belief with less than 1% of its mass inside them).
Eigen::VectorXd RunTrueStart(const Scenario& scenario, uint64_t seed);

/// Runs `loop` from the scenario's start until the termination test holds or max_steps steps
/// pass, recording each step with `recorder` (the loop's plant kind's, usually: the overload
/// below), which then ends the run (PlantRecorder::Finish: a task's scripted phase, the final
/// error, success). All noise comes from `seed`; the same seed gives the same run: the plant's
/// noise from MixSeed(seed, 1), the sensor's from MixSeed(seed, 2), a drawn true start from
/// MixSeed(seed, 3) (RunTrueStart), the estimator's Monte-Carlo region masses from MixSeed(seed,
/// 4). A block that fails during a step (a std::exception from the simulator, e.g. a first plan
/// that did not solve) ends the run with EpisodeResult::error set, not the experiment. When `stop`
/// is given and becomes true, the run ends before its next step with EpisodeResult::stopped set (a
/// plan under way finishes first).
EpisodeResult RunEpisode(const Scenario& scenario, const ClosedLoop& loop,
                         const PlantRecorder& recorder, uint64_t seed,
                         const std::atomic<bool>* stop = nullptr);
/// RunEpisode with the recorder of the loop's plant kind.
EpisodeResult RunEpisode(const Scenario& scenario, const ClosedLoop& loop, uint64_t seed,
                         const std::atomic<bool>* stop = nullptr);

/// The most likely mode names along a plan, consecutive repeats removed.
std::vector<std::string> PlanModeSequence(const BeliefPlan& plan);

}  // namespace hpomdp
