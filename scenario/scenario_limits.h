#pragma once

/// @file
/// What `hpomdp plan` and `hpomdp run` can do, and so what a scenario file may ask: the one place
/// the limits are stated (docs/scenario-format.md, "Limits", has the measurements). The loader
/// refuses more at the field, "file:line:column: field: reason", so that `check`, `plan` and `run`
/// report a violation alike, with exit status 2, before anything is planned.

#include "hpomdp/framework/math/autodiff.h"
#include "hpomdp/planners/belief_vector.h"

namespace hpomdp {

/// States of the hybrid model. The first direct plan of a k-dimensional room (room3d lifted to k
/// dimensions, horizon 20 in 5 segments) takes 0.6 s at k = 3, 1.9 s at 4 and 8 s at 5 in the
/// release build on the project's 2-core machine; the first hierarchical plan 2.0 s, 8.3 s and
/// 25 s. A closed-loop run replans several times, so 4 is the most that runs in reasonable time.
inline constexpr int kMaxScenarioStates = 4;
/// Inputs (controls); measured with as many as states.
inline constexpr int kMaxScenarioInputs = 4;
/// Outputs (readings): the estimator's update solves one system of this size per step.
inline constexpr int kMaxScenarioOutputs = 64;
/// Steps planned (`planner.horizon`, `hierarchical.leg_horizon`): walled's first direct plan takes
/// 1.1 s at 400 steps and 6 s and 135 MB at 10000 (20 segments); 2000000000 ran out of memory.
inline constexpr int kMaxScenarioHorizon = 10000;
/// Direct-transcription segments (`planner.segments`, `hierarchical.leg_segments`): the NLP's
/// variables grow with them; walled's first plan at horizon 1000 takes 4 s with 1000 segments.
inline constexpr int kMaxScenarioSegments = 1000;
/// Steps of a closed-loop run (`goal.max_steps`): each step's record is kept for the CSV log.
inline constexpr int kMaxScenarioRunSteps = 100000;

// The planners' derivatives carry the belief and the control as AutoDiff directions.
static_assert(BeliefVectorSize(kMaxScenarioStates) + kMaxScenarioInputs <= kMaxAutoDiffDirections);

}  // namespace hpomdp
