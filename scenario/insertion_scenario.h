#pragma once

#include <Eigen/Dense>
#include <string>

#include "hpomdp/scenario/scenario.h"
#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {

/// What the insertion scenario needs beyond Scenario: the Bullet scene and the second phase of
/// the task (docs/insertion.md). Lengths in cm.
struct InsertionTask {
  /// The scene (the wing, the hole, the hand); its step_period is the closed loop's step.
  InsertionSceneOptions scene;
  /// The tip's height while localizing in the plane (the peg meets the wing's edge faces).
  double localization_z = -0.5;
  /// Phase 2, run from the belief mean once the termination test holds: lift the tip by `lift`
  /// (one step) to clear the wing's top face, move above the hole in steps of at most
  /// `max_transit_step` per axis, then move down in `descent_steps` equal steps to `press` below
  /// the hole's floor (the hand presses the gear onto it).
  double lift = 1.0;
  double max_transit_step = 1.0;
  int descent_steps = 4;
  double press = 0.5;
};

/// The task of the built-in `insertion` scenario.
InsertionTask MakeInsertionTask();

/// The paper's process noise of Domain II (variance, cm^2), and the one the `insertion`
/// scenario uses: the paper's makes localization to the insertion's tolerance impossible in the
/// model itself (docs/insertion.md, "Process noise").
constexpr double kPaperProcessNoise = 1.0;
constexpr double kInsertionProcessNoise = 0.01;

/// Domain II of the paper (section 5.2, appendix B.2): the four-mode planning model of the
/// gear in the plane of the wing with process noise N(0, process_noise I), localizing at the
/// wing's corner; the true plant is the Bullet scene of MakeInsertionTask() (plant_kind
/// kInsertion). Named `insertion`, or `insertion-paper-noise` with kPaperProcessNoise.
/// docs/insertion.md has the choices.
Scenario MakeInsertionScenario(double process_noise = kInsertionProcessNoise);

}  // namespace hpomdp
