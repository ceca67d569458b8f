#include "hpomdp/diagrams/closed_loop.h"

#include <tuple>
#include <utility>

#include "hpomdp/diagrams/plant_kinds.h"
#include "hpomdp/estimators/estimator_kinds.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp {

namespace {

// The true plant's blocks, at 0.4 T in the step, in the fault's walls when it gives some.
PlantBlocks AddPlant(const Scenario& scenario, const PlantKind& kind, double period,
                     const ClosedLoopFaults& faults, DiagramBuilder* builder) {
  if (faults.plant_domain_lower.size() == 0) {
    return kind.AddBlocks(scenario, 0.4 * period, builder);
  }
  Scenario mismatched = scenario;  // the plant's walls only: the estimator keeps the scenario's
  mismatched.plant_lower = faults.plant_domain_lower;
  mismatched.plant_upper = faults.plant_domain_upper;
  return kind.AddBlocks(mismatched, 0.4 * period, builder);
}

// The measurement into the estimator: the sensor's, or through a SensorDropout block.
SensorDropout* ConnectMeasurement(const Scenario& scenario, const ClosedLoopFaults& faults,
                                  const NoisySensor& sensor, const BeliefEstimator& estimator,
                                  DiagramBuilder* builder) {
  if (faults.sensor_dropout.empty()) {
    builder->Connect(sensor.measurement_output(), estimator.measurement_input());
    return nullptr;
  }
  auto* dropout = builder->AddSystem(
      std::make_unique<SensorDropout>(scenario.model.num_outputs(), faults.sensor_dropout));
  dropout->set_name("sensor_dropout");
  builder->Connect(sensor.measurement_output(), dropout->measurement_input());
  builder->Connect(dropout->measurement_output(), estimator.measurement_input());
  builder->Connect(dropout->valid_output(), estimator.measurement_valid_input());
  return dropout;
}

}  // namespace

PlannerBlockOptions MakePlannerBlockOptions(const Scenario& scenario, double period) {
  PlannerBlockOptions options;
  options.period = period;
  options.offset = 0.0;
  options.goal = scenario.goal;
  options.replan_threshold = scenario.replan_threshold;
  options.goal_radius = scenario.goal_radius;
  options.max_covariance = scenario.max_covariance;
  return options;
}

BlqrControllerOptions MakeControllerOptions(const Scenario& scenario, double period) {
  BlqrControllerOptions options;
  options.period = period;
  options.offset = 0.2 * period;
  options.Q = scenario.planner.Q;
  options.R = scenario.planner.R;
  options.Q_final = scenario.planner.Q;
  options.u_lower = scenario.planner.u_lower;
  options.u_upper = scenario.planner.u_upper;
  return options;
}

BeliefEstimatorOptions MakeEstimatorOptions(const Scenario& scenario, double period) {
  BeliefEstimatorOptions options;
  options.period = period;
  options.offset = 0.8 * period;
  options.transition.epsilon = scenario.epsilon;
  options.transition.mass = scenario.estimator_region_mass;
  std::tie(options.domain_lower, options.domain_upper) = EstimatorLimits(scenario);
  return options;
}

std::unique_ptr<BeliefEstimator> MakeEstimator(const Scenario& scenario,
                                               const BeliefEstimatorOptions& options) {
  return FindEstimatorKind(scenario.estimator_kind)
      .make(scenario.estimator_model, StartBelief(scenario), options);
}

HybridBelief FirstPlanBelief(const Scenario& scenario) {
  const double T = FindPlantKind(scenario.plant.kind).period(scenario);
  const std::unique_ptr<BeliefEstimator> estimator =
      MakeEstimator(scenario, MakeEstimatorOptions(scenario, T));
  const std::unique_ptr<Context> context = estimator->CreateDefaultContext();
  return estimator->GetBelief(*context);
}

TrackingLoop AddTrackingLoop(const Scenario& scenario, DiagramBuilder* builder,
                             const ClosedLoopFaults& faults) {
  const PlantKind& kind = FindPlantKind(scenario.plant.kind);
  const double T = kind.period(scenario);
  auto* controller = builder->AddSystem(
      std::make_unique<BlqrController>(scenario.model, MakeControllerOptions(scenario, T)));
  controller->set_name("blqr");

  const PlantBlocks plant = AddPlant(scenario, kind, T, faults, builder);

  NoisySensorOptions sensor_options;
  sensor_options.period = T;
  sensor_options.offset = 0.6 * T;
  auto* sensor =
      builder->AddSystem(std::make_unique<NoisySensor>(scenario.plant_model, sensor_options));
  sensor->set_name("sensor");

  BeliefEstimatorOptions estimator_options = MakeEstimatorOptions(scenario, T);
  estimator_options.has_measurement_valid_input = !faults.sensor_dropout.empty();
  auto* estimator = builder->AddSystem(MakeEstimator(scenario, estimator_options));
  estimator->set_name("estimator");

  builder->Connect(estimator->belief_output(), controller->belief_input());
  builder->Connect(controller->control_output(), *plant.control_input);
  builder->Connect(*plant.state_output, sensor->state_input());
  builder->Connect(*plant.mode_output, sensor->mode_input());
  builder->Connect(controller->control_output(), estimator->control_input());
  SensorDropout* dropout = ConnectMeasurement(scenario, faults, *sensor, *estimator, builder);
  return {controller, plant, sensor, estimator, dropout};
}

ClosedLoop BuildClosedLoop(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                           const ClosedLoopFaults& faults) {
  const PlantKind& kind = FindPlantKind(scenario.plant.kind);
  const double T = kind.period(scenario);
  DiagramBuilder builder;
  auto* planner_block = builder.AddSystem(std::make_unique<PlannerBlock>(
      std::move(planner), scenario.model.num_states(), scenario.model.num_modes(),
      MakePlannerBlockOptions(scenario, T)));
  planner_block->set_name("planner");

  const TrackingLoop tracking = AddTrackingLoop(scenario, &builder, faults);

  builder.Connect(tracking.estimator->belief_output(), planner_block->belief_input());
  builder.Connect(planner_block->plan_output(), tracking.controller->plan_input());
  builder.Connect(planner_block->plan_step_output(), tracking.controller->plan_step_input());
  builder.ExportOutput(*tracking.plant.state_output, "true_state");
  builder.ExportOutput(tracking.estimator->belief_output(), "belief");
  builder.ExportOutput(tracking.controller->control_output(), "u");
  builder.ExportOutput(planner_block->plan_output(), "plan");
  builder.ExportOutput(planner_block->status_output(), "planner_status");

  ClosedLoop loop;
  loop.diagram = builder.Build(scenario.name + "_closed_loop");
  loop.plant_kind = &kind;
  loop.plant = tracking.plant;
  loop.sensor = tracking.sensor;
  loop.estimator = tracking.estimator;
  loop.planner = planner_block;
  loop.controller = tracking.controller;
  loop.sensor_dropout = tracking.sensor_dropout;
  loop.period = T;
  return loop;
}

}  // namespace hpomdp
