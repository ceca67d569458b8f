#include "hpomdp/diagrams/closed_loop.h"

#include <tuple>

#include "hpomdp/estimators/estimator_kinds.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/planners/hierarchical_planner.h"
#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp {

namespace {
constexpr double kPeriod = 1.0;
}  // namespace

HybridBelief InitialBelief(const Scenario& scenario) { return StartBelief(scenario); }

namespace {

std::shared_ptr<const BeliefDynamics> PlanningDynamics(const Scenario& scenario) {
  MloOptions mlo;
  mlo.transition.epsilon = scenario.epsilon;
  mlo.transition.mass = scenario.planner_region_mass;
  return std::make_shared<HybridBeliefDynamics>(scenario.model, mlo);
}

DirectPlannerOptions DirectOptions(const Scenario& scenario) {
  DirectPlannerOptions options;
  options.problem = scenario.planner;
  options.problem.x_lower = scenario.domain_lower;
  options.problem.x_upper = scenario.domain_upper;
  return options;
}

}  // namespace

DirectPlannerOptions MakeDirectPlannerOptions(const Scenario& scenario) {
  return DirectOptions(scenario);
}

std::shared_ptr<const BeliefDynamics> MakePlanningDynamics(const Scenario& scenario) {
  return PlanningDynamics(scenario);
}

std::shared_ptr<const BeliefPlanner> MakeDirectPlanner(const Scenario& scenario) {
  return std::make_shared<DirectPlanner>(PlanningDynamics(scenario), DirectOptions(scenario));
}

std::shared_ptr<const HierarchicalPlanner> MakeHierarchicalPlanner(const Scenario& scenario) {
  return std::make_shared<HierarchicalPlanner>(scenario.model, PlanningDynamics(scenario),
                                               DirectOptions(scenario), scenario.hierarchical);
}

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
      .make(scenario.estimator_model, InitialBelief(scenario), options);
}

TrackingLoop AddTrackingLoop(const Scenario& scenario, DiagramBuilder* builder,
                             const ClosedLoopFaults& faults) {
  auto* controller = builder->AddSystem(
      std::make_unique<BlqrController>(scenario.model, MakeControllerOptions(scenario, kPeriod)));
  controller->set_name("blqr");

  HybridPlantOptions plant_options;
  plant_options.period = kPeriod;
  plant_options.offset = 0.4 * kPeriod;
  std::tie(plant_options.domain_lower, plant_options.domain_upper) = PlantWalls(scenario);
  if (faults.plant_domain_lower.size() > 0) {
    plant_options.domain_lower = faults.plant_domain_lower;
    plant_options.domain_upper = faults.plant_domain_upper;
  }
  auto* plant = builder->AddSystem(
      std::make_unique<HybridPlant>(scenario.plant_model, scenario.true_start, plant_options));
  plant->set_name("plant");

  NoisySensorOptions sensor_options;
  sensor_options.period = kPeriod;
  sensor_options.offset = 0.6 * kPeriod;
  auto* sensor =
      builder->AddSystem(std::make_unique<NoisySensor>(scenario.plant_model, sensor_options));
  sensor->set_name("sensor");

  BeliefEstimatorOptions estimator_options = MakeEstimatorOptions(scenario, kPeriod);
  estimator_options.has_measurement_valid_input = !faults.sensor_dropout.empty();
  auto* estimator = builder->AddSystem(MakeEstimator(scenario, estimator_options));
  estimator->set_name("estimator");

  builder->Connect(estimator->belief_output(), controller->belief_input());
  builder->Connect(controller->control_output(), plant->control_input());
  builder->Connect(plant->state_output(), sensor->state_input());
  builder->Connect(plant->mode_output(), sensor->mode_input());
  builder->Connect(controller->control_output(), estimator->control_input());
  SensorDropout* dropout = nullptr;
  if (faults.sensor_dropout.empty()) {
    builder->Connect(sensor->measurement_output(), estimator->measurement_input());
  } else {
    dropout = builder->AddSystem(
        std::make_unique<SensorDropout>(scenario.model.num_outputs(), faults.sensor_dropout));
    dropout->set_name("sensor_dropout");
    builder->Connect(sensor->measurement_output(), dropout->measurement_input());
    builder->Connect(dropout->measurement_output(), estimator->measurement_input());
    builder->Connect(dropout->valid_output(), estimator->measurement_valid_input());
  }
  return {controller, plant, sensor, estimator, dropout};
}

ClosedLoop BuildClosedLoop(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                           const ClosedLoopFaults& faults) {
  const int n = scenario.model.num_states();
  const int Q = scenario.model.num_modes();
  DiagramBuilder builder;
  ClosedLoop loop;

  auto* planner_block = builder.AddSystem(std::make_unique<PlannerBlock>(
      std::move(planner), n, Q, MakePlannerBlockOptions(scenario, kPeriod)));
  planner_block->set_name("planner");

  const TrackingLoop tracking = AddTrackingLoop(scenario, &builder, faults);

  auto* monitor = builder.AddSystem(
      std::make_unique<GuardMonitor>(scenario.plant_model, GuardMonitor::Input::kState));
  monitor->set_name("guard_monitor");

  builder.Connect(tracking.estimator->belief_output(), planner_block->belief_input());
  builder.Connect(planner_block->plan_output(), tracking.controller->plan_input());
  builder.Connect(planner_block->plan_step_output(), tracking.controller->plan_step_input());
  builder.Connect(tracking.plant->state_output(), monitor->state_input());
  builder.ExportOutput(tracking.plant->state_output(), "true_state");
  builder.ExportOutput(tracking.estimator->belief_output(), "belief");
  builder.ExportOutput(tracking.controller->control_output(), "u");
  builder.ExportOutput(planner_block->plan_output(), "plan");
  builder.ExportOutput(planner_block->status_output(), "planner_status");

  loop.diagram = builder.Build(scenario.name + "_closed_loop");
  loop.plant = tracking.plant;
  loop.sensor = tracking.sensor;
  loop.estimator = tracking.estimator;
  loop.planner = planner_block;
  loop.controller = tracking.controller;
  loop.guard_monitor = monitor;
  loop.sensor_dropout = tracking.sensor_dropout;
  return loop;
}

}  // namespace hpomdp
