#pragma once

#include <memory>
#include <vector>

#include "hpomdp/diagrams/plant_kind.h"
#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/framework/diagram.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/planners/blqr_controller.h"
#include "hpomdp/planners/planner_block.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/systems/noisy_sensor.h"
#include "hpomdp/systems/sensor_dropout.h"

namespace hpomdp {

/// The closed loop (docs/closed_loop.md) as one diagram, and its blocks: one assembly with a slot
/// for each part a scenario chooses. The true plant is the scenario's plant kind (plant_kinds.h:
/// the hybrid plant, the Bullet insertion scene, a program's own), the estimator the scenario's
/// estimator kind (estimators/estimator_kinds.h), the planner any BeliefPlanner (by name:
/// planner_kinds.h).
///
/// Every block runs once per step T (the plant kind's period), in this order within the step
/// (the offsets make the order explicit, so each block sees the others' latest values):
///   t = (k + 0.0) T  planner: termination test, (re)plan from the belief b_k
///   t = (k + 0.2) T  B-LQR controller: u_k from b_k and the plan
///   t = (k + 0.4) T  plant: x_{k+1} from x_k and u_k (the plant kind's blocks)
///   t = (k + 0.6) T  sensor: z_{k+1} = H_q(x_{k+1}) + w (the scenario's plant_model)
///   t = (k + 0.8) T  estimator: b_{k+1} from b_k, u_k, z_{k+1}
struct ClosedLoop {
  std::unique_ptr<Diagram> diagram;
  /// The true plant: its kind and the blocks the kind added.
  const PlantKind* plant_kind = nullptr;
  PlantBlocks plant;
  const NoisySensor* sensor = nullptr;
  const BeliefEstimator* estimator = nullptr;
  const PlannerBlock* planner = nullptr;
  const BlqrController* controller = nullptr;
  /// Between sensor and estimator when ClosedLoopFaults::sensor_dropout is set, else null.
  const SensorDropout* sensor_dropout = nullptr;
  /// The step T (s of simulated time).
  double period = 1.0;
};

/// Faults injected into the closed loop (docs/faults.md); none by default.
struct ClosedLoopFaults {
  /// Times during which the sensor is silent: a SensorDropout block ("sensor_dropout") sits
  /// between sensor and estimator, and the estimator predicts only while a window holds (the
  /// estimator updates at t = k + 0.8, so the window [k, k + j) drops the measurements of steps
  /// k .. k + j - 1).
  std::vector<TimeWindow> sensor_dropout;
  /// The true plant's walls when they differ from the scenario's (model mismatch: the estimator
  /// and planners keep theirs); empty: the scenario's (PlantWalls, scenario_start.h).
  Eigen::VectorXd plant_domain_lower, plant_domain_upper;
};

/// The closed loop without its planner: the B-LQR controller, plant, sensor and belief estimator,
/// each with the scenario's options and its offset in the step (see ClosedLoop).
struct TrackingLoop {
  BlqrController* controller = nullptr;
  PlantBlocks plant;
  NoisySensor* sensor = nullptr;
  BeliefEstimator* estimator = nullptr;
  SensorDropout* sensor_dropout = nullptr;  ///< with ClosedLoopFaults::sensor_dropout only
};

/// The options of the closed loop's planner block, B-LQR controller and belief estimator from the
/// scenario, for a step of `period` (s) with each block at its offset in the step (see
/// ClosedLoop).
PlannerBlockOptions MakePlannerBlockOptions(const Scenario& scenario, double period);
BlqrControllerOptions MakeControllerOptions(const Scenario& scenario, double period);
BeliefEstimatorOptions MakeEstimatorOptions(const Scenario& scenario, double period);

/// The scenario's estimator (its kind, Scenario::estimator_kind, from EstimatorKinds()) on its
/// model (Scenario::estimator_model) from the scenario's start belief, with `options`.
std::unique_ptr<BeliefEstimator> MakeEstimator(const Scenario& scenario,
                                               const BeliefEstimatorOptions& options);

/// The belief the closed loop's first plan starts from: the scenario's estimator's belief before
/// its first update (gpb1: the start belief; imm: its hypotheses' summary, the start belief's
/// components truncated to the estimator's limits, one per mode). `hpomdp plan` plans from it, so
/// that it shows a run's first plan.
HybridBelief FirstPlanBelief(const Scenario& scenario);

/// Adds the TrackingLoop's blocks to *builder (named "blqr", the plant kind's, "sensor",
/// "estimator") and connects them to each other: controller -> plant -> sensor -> estimator ->
/// controller. The controller's "plan" and "plan_step" inputs are left to the caller
/// (BuildClosedLoop feeds them from the planner block).
TrackingLoop AddTrackingLoop(const Scenario& scenario, DiagramBuilder* builder,
                             const ClosedLoopFaults& faults = {});

/// Assembles the planner block ("planner") of `planner`, the tracking loop of the scenario's
/// plant kind and estimator kind, and exports "true_state", "belief", "u", "plan" and
/// "planner_status" (and what the plant kind exports). Throws std::invalid_argument for an
/// unknown plant or estimator kind.
ClosedLoop BuildClosedLoop(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                           const ClosedLoopFaults& faults = {});

}  // namespace hpomdp
