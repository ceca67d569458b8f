#pragma once

#include <Eigen/Dense>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario.h"
#include "hpomdp/planners/belief_plan.h"

namespace hpomdp {

/// The closed loop's values at the end of step k (t = k + 1).
struct EpisodeStep {
  int step = 0;
  Eigen::VectorXd true_state;
  int true_mode = 0;
  Eigen::VectorXd belief_mean;
  Eigen::MatrixXd belief_covariance;
  Eigen::VectorXd mode_probabilities;
  /// Control applied during the step.
  Eigen::VectorXd control;
  int replans = 0;
};

/// The outcome of one closed-loop run.
struct EpisodeResult {
  /// The run's index in its experiment (RunPlanner sets it; 0 otherwise).
  int run = 0;
  uint64_t seed = 0;
  /// RunEpisode was asked to stop before the run ended: the other fields are those of the steps
  /// made so far, and the run is not a finished run.
  bool stopped = false;
  /// The paper's termination test held before the step limit.
  bool terminated = false;
  /// Terminated and the true state within the scenario's goal tolerance.
  bool success = false;
  int steps = 0;
  int replans = 0;
  /// Replans whose solve failed (the previous plan was kept).
  int failed_replans = 0;
  /// Wall time of the first plan, and of all planning in the run (s).
  double first_plan_time_s = 0.0;
  double total_plan_time_s = 0.0;
  /// True final state minus the goal.
  Eigen::VectorXd final_error;
  /// Largest eigenvalue of the final belief covariance.
  double final_max_cov_eig = 0.0;
  /// Start (t = 0) followed by the end of every step.
  std::vector<EpisodeStep> trajectory;
  BeliefPlan first_plan;
  /// Most likely modes along the first plan, repeats removed.
  std::vector<std::string> mode_sequence;
};

/// Mixes a run seed into independent stream seeds (SplitMix64).
uint64_t MixSeed(uint64_t seed, uint64_t stream);

/// Runs `loop` from the scenario's start until the termination test holds or
/// max_steps pass. All noise comes from `seed`; the same seed gives the same
/// run. Throws std::runtime_error if a block fails (e.g. a planner error).
/// When `stop` is given and becomes true, the run ends before its next step with
/// EpisodeResult::stopped set (a plan under way finishes first).
EpisodeResult RunEpisode(const Scenario& scenario, const ClosedLoop& loop, uint64_t seed,
                         const std::atomic<bool>* stop = nullptr);

/// The most likely mode names along a plan, consecutive repeats removed.
std::vector<std::string> PlanModeSequence(const BeliefPlan& plan);

}  // namespace hpomdp
