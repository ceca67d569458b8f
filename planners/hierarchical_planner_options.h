#pragma once

#include <string>

#include "hpomdp/planners/mode_goals.h"
#include "hpomdp/planners/mode_sequences.h"

namespace hpomdp {

/// Options of the hierarchical planner (paper section 4.3). The low level is the direct planner:
/// its options come separately (HierarchicalPlanner's constructor).
struct HierarchicalPlannerOptions {
  /// The mode that is the task goal's neighbourhood (every candidate ends in it).
  std::string goal_mode = "goal";
  /// Horizon (steps) and segments of every leg of a candidate with intermediate modes; 0 means
  /// the direct planner's. The direct candidate (no intermediate mode) is always planned with the
  /// direct planner's own horizon, so it is exactly the direct planner's plan.
  int leg_horizon = 0;
  int leg_segments = 0;
  /// Candidate enumeration (cap, longest cut first).
  ModeSequenceOptions sequences;
  /// Algorithm 1 (the mode goals). Empty lower/upper mean the direct planner's x_lower/x_upper.
  ModeGoalOptions goals;
  /// Footnote 1: a candidate's score is its Hellinger distance plus length_penalty times its
  /// number of intermediate modes (0: no penalty).
  double length_penalty = 0.0;
  /// Candidates whose scores are within ranking_tolerance of the best are tied; the tie goes to
  /// the lowest cost.
  double ranking_tolerance = 1e-3;
  /// Legs at the same depth of the candidate tree are solved on this many threads (the plan does
  /// not depend on it).
  int threads = 1;
};

}  // namespace hpomdp
