#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/planners/hierarchical_planner_options.h"
#include "hpomdp/planners/mode_goals.h"
#include "hpomdp/planners/mode_sequences.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// The paper's hierarchical planner (section 4.3). High level: candidate sequences of modes to
/// visit between the belief's most likely mode and the goal mode (EnumerateModeSequences), each
/// mode's continuous-state goal from Algorithm 1 (ComputeModeGoal, computed once at
/// construction). Low level: one direct plan per leg, from the end belief of the previous leg to
/// the next mode's goal, the last leg to the task goal. Candidates sharing a prefix share its legs
/// (the candidates form a tree; each distinct leg is solved once per call, legs of one depth in
/// parallel). Ranking: the Hellinger distance of the final belief's mode distribution from the
/// goal mode's one-hot vector (plus the optional length penalty), ties by cost. The chosen
/// candidate's legs are stitched into one BeliefPlan; plan.hierarchical records the sequence, the
/// leg boundaries and goals and every candidate.
///
/// Immutable after construction; Plan may run on several threads at once.
class HierarchicalPlanner final : public BeliefPlanner {
 public:
  /// `model` gives the mode graph, `dynamics` the planning belief dynamics (its modes in the
  /// model's order), `direct` the direct planner's options (the legs use them with their own
  /// horizon). Throws std::invalid_argument naming the option (an unknown goal mode, a leg
  /// horizon that is not a multiple of its segments, a missing domain box for Algorithm 1).
  HierarchicalPlanner(const HybridModel& model, std::shared_ptr<const BeliefDynamics> dynamics,
                      DirectPlannerOptions direct, HierarchicalPlannerOptions options);

  /// Plans from the belief's mixture mean and covariance; the start mode is the belief's most
  /// likely mode. A replan reruns the candidate search (the mode goals are reused).
  BeliefPlan Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                  const BeliefPlan* previous, int steps_elapsed) const override;
  /// "hierarchical".
  std::string name() const override { return "hierarchical"; }

  /// Plans from N(mean, cov) with the given start mode (-1: the most likely mode of N(mean, cov)
  /// under the dynamics' mode weights). Throws std::runtime_error when every candidate fails.
  BeliefPlan Plan(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                  const Eigen::VectorXd& goal, int start_mode = -1) const;

  const HierarchicalPlannerOptions& options() const { return options_; }
  const DirectPlanner& direct_planner() const { return direct_; }
  /// The continuous-state goal of every mode but the default and the goal mode (indexed by
  /// mode; an unused entry has mode -1).
  const std::vector<ModeGoal>& mode_goals() const { return mode_goals_; }
  /// Time Algorithm 1 took at construction (s).
  double mode_goals_time_s() const { return mode_goals_time_s_; }
  int goal_mode() const { return goal_mode_; }

 private:
  HierarchicalPlannerOptions options_;
  ModeGraph graph_;
  std::vector<std::string> mode_names_;
  int goal_mode_ = -1;
  DirectPlanner direct_;
  DirectPlanner leg_planner_;
  std::vector<ModeGoal> mode_goals_;
  double mode_goals_time_s_ = 0.0;
};

}  // namespace hpomdp
