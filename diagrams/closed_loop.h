#pragma once

#include <memory>
#include <vector>

#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/estimators/guard_monitor.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/framework/diagram.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/planners/blqr_controller.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/planners/hierarchical_planner.h"
#include "hpomdp/planners/planner_block.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/systems/hybrid_plant.h"
#include "hpomdp/systems/noisy_sensor.h"
#include "hpomdp/systems/sensor_dropout.h"

namespace hpomdp {

/// The closed loop (docs/design.md) as one diagram, and its blocks.
///
/// Every block runs once per step T = 1, in this order within the step
/// (the offsets make the order explicit, so each block sees the others'
/// latest values):
///   t = k + 0.0  planner: termination test, (re)plan from the belief b_k
///   t = k + 0.2  B-LQR controller: u_k from b_k and the plan
///   t = k + 0.4  plant: x_{k+1} = F_q(x_k, u_k) + v
///   t = k + 0.6  sensor: z_{k+1} = H_q(x_{k+1}) + w
///   t = k + 0.8  estimator: b_{k+1} from b_k, u_k, z_{k+1}
struct ClosedLoop {
  std::unique_ptr<Diagram> diagram;
  const HybridPlant* plant = nullptr;
  const NoisySensor* sensor = nullptr;
  const BeliefEstimator* estimator = nullptr;
  const PlannerBlock* planner = nullptr;
  const BlqrController* controller = nullptr;
  /// Watches the true state's mode (for logs).
  const GuardMonitor* guard_monitor = nullptr;
  /// Between sensor and estimator when ClosedLoopFaults::sensor_dropout is set, else null.
  const SensorDropout* sensor_dropout = nullptr;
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
  HybridPlant* plant = nullptr;
  NoisySensor* sensor = nullptr;
  BeliefEstimator* estimator = nullptr;
  SensorDropout* sensor_dropout = nullptr;  ///< with ClosedLoopFaults::sensor_dropout only
};

/// The options of the closed loop's planner block, B-LQR controller and belief estimator from the
/// scenario, for a step of `period` (s) with each block at its offset in the step (see
/// ClosedLoop): one copy for every loop built from a Scenario (this one, the insertion loop).
PlannerBlockOptions MakePlannerBlockOptions(const Scenario& scenario, double period);
BlqrControllerOptions MakeControllerOptions(const Scenario& scenario, double period);
BeliefEstimatorOptions MakeEstimatorOptions(const Scenario& scenario, double period);

/// The scenario's estimator (its kind, Scenario::estimator_kind, from EstimatorKinds()) on its
/// model (Scenario::estimator_model) from the scenario's start belief, with `options`.
std::unique_ptr<BeliefEstimator> MakeEstimator(const Scenario& scenario,
                                               const BeliefEstimatorOptions& options);

/// Adds the TrackingLoop's blocks to *builder (named "blqr", "plant", "sensor", "estimator") and
/// connects them to each other: controller -> plant -> sensor -> estimator -> controller. The
/// controller's "plan" and "plan_step" inputs are left to the caller (BuildClosedLoop feeds them
/// from the planner block).
TrackingLoop AddTrackingLoop(const Scenario& scenario, DiagramBuilder* builder,
                             const ClosedLoopFaults& faults = {});

/// The belief the scenario starts from: StartBelief (scenario_start.h), one Gaussian or a
/// mixture, with the mode probabilities given in the scenario or its masses in the regions.
HybridBelief InitialBelief(const Scenario& scenario);

/// The direct planner's options from the scenario: horizon, segments, costs, control and state
/// bounds (the planners' defaults otherwise).
DirectPlannerOptions MakeDirectPlannerOptions(const Scenario& scenario);

/// The planners' belief dynamics of the scenario: MLO on scenario.model with its epsilon.
std::shared_ptr<const BeliefDynamics> MakePlanningDynamics(const Scenario& scenario);

/// The direct planner of the scenario (section 4.2, appendix A).
std::shared_ptr<const BeliefPlanner> MakeDirectPlanner(const Scenario& scenario);

/// The hierarchical planner of the scenario (section 4.3): the direct planner's options for its
/// legs, scenario.hierarchical for the rest. Runs Algorithm 1 (the mode goals) once, here.
std::shared_ptr<const HierarchicalPlanner> MakeHierarchicalPlanner(const Scenario& scenario);

/// Assembles plant, sensor, estimator, planner block, B-LQR and guard
/// monitor for `scenario` with `planner`.
ClosedLoop BuildClosedLoop(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                           const ClosedLoopFaults& faults = {});

}  // namespace hpomdp
