#pragma once

/// @file
/// The fields of a plant of kind `insertion`: the Bullet scene of the paper's Domain II and the
/// scripted second phase of its task (docs/insertion.md). The blocks are InsertionPlantKind's
/// (diagrams/insertion_plant_kind.h).

#include <memory>

#include "hpomdp/scenario/plant_format.h"
#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {

/// What a plant of kind `insertion` is: the scene and the second phase of the task. Lengths in cm.
struct InsertionTask {
  /// The scene (the wing, the hole, the hand); its step_period is the closed loop's step. Its
  /// initial_position is the scenario's true start at localization_z, and its offset the closed
  /// loop's: neither is a field of the file.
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

/// The task of a scenario whose plant is of kind `insertion`; throws std::invalid_argument naming
/// the scenario and its kind otherwise.
const InsertionTask& InsertionTaskOf(const Scenario& scenario);

/// The format of kind `insertion`: its fields (docs/scenario-format.md, "`plant` of kind
/// `insertion`"), read into an InsertionTask. The scenario must be planar (2 states, 2 inputs).
std::shared_ptr<const TablePlantFormat<InsertionTask>> InsertionPlantFormat();

}  // namespace hpomdp
