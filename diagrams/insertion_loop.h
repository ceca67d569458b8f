#pragma once

#include <memory>

#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/framework/diagram.h"
#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/planners/blqr_controller.h"
#include "hpomdp/planners/planner_block.h"
#include "hpomdp/scenario/insertion_plant_format.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/systems/insertion/insertion_scene.h"
#include "hpomdp/systems/noisy_sensor.h"

namespace hpomdp {

/// The closed loop of the insertion scenario's localization phase, with the Bullet scene as the
/// true plant, and its blocks. Every block runs once per step T = task.scene.step_period, in the
/// order of ClosedLoop (diagrams/closed_loop.h):
///   t = (k + 0.0) T  planner: termination test, (re)plan from the belief b_k
///   t = (k + 0.2) T  B-LQR: the planar control u_k
///   t = (k + 0.4) T  scene: Bullet moves the hand's target by (u_k, 0) from the gear's pose
///   t = (k + 0.6) T  sensor: z_{k+1} = (x, y) of the tip + w, w ~ N(0, W_q), q = the contact
///   t = (k + 0.8) T  estimator: b_{k+1} from b_k, u_k, z_{k+1} (Scenario::estimator_model)
/// The wiring: u -> "to_motion" (u, 0) -> scene; scene pose -> "planar" (x, y) -> sensor; scene
/// contact -> "contact_mode" (InsertionContactMode) -> sensor's mode.
struct InsertionLoop {
  std::unique_ptr<Diagram> diagram;
  const InsertionScene* scene = nullptr;
  const NoisySensor* sensor = nullptr;
  const BeliefEstimator* estimator = nullptr;
  const PlannerBlock* planner = nullptr;
  const BlqrController* controller = nullptr;
  /// The step T (s of simulated time).
  double period = 0.5;
};

/// Assembles the loop for `scenario` (plant kind `insertion`) and `task` with `planner`: the
/// scene starts at the scenario's true start, at task.localization_z.
InsertionLoop BuildInsertionLoop(const Scenario& scenario, const InsertionTask& task,
                                 std::shared_ptr<const BeliefPlanner> planner);

}  // namespace hpomdp
