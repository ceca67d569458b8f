#include "hpomdp/diagrams/insertion_loop.h"

#include <stdexcept>
#include <variant>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/systems/insertion/insertion_contact_mode.h"
#include "hpomdp/systems/matrix_gain.h"

namespace hpomdp {

namespace {

// The planner, controller and estimator blocks with the scenario's options at step T.
struct Blocks {
  PlannerBlock* planner;
  BlqrController* controller;
  BeliefEstimator* estimator;
};

Blocks AddBeliefBlocks(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                       double T, DiagramBuilder* builder) {
  auto* planner_block = builder->AddSystem(std::make_unique<PlannerBlock>(
      std::move(planner), scenario.model.num_states(), scenario.model.num_modes(),
      MakePlannerBlockOptions(scenario, T)));
  planner_block->set_name("planner");
  auto* controller = builder->AddSystem(
      std::make_unique<BlqrController>(scenario.model, MakeControllerOptions(scenario, T)));
  controller->set_name("blqr");
  auto* estimator = builder->AddSystem(MakeEstimator(scenario, MakeEstimatorOptions(scenario, T)));
  estimator->set_name("estimator");
  return {planner_block, controller, estimator};
}

}  // namespace

InsertionLoop BuildInsertionLoop(const Scenario& scenario, const InsertionTask& task,
                                 std::shared_ptr<const BeliefPlanner> planner) {
  const double T = task.scene.step_period;
  DiagramBuilder builder;
  const Blocks b = AddBeliefBlocks(scenario, std::move(planner), T, &builder);

  InsertionSceneOptions scene_options = task.scene;
  scene_options.initial_position << scenario.true_start(0), scenario.true_start(1),
      task.localization_z;
  scene_options.offset = 0.4 * T;
  auto* scene = builder.AddSystem(std::make_unique<InsertionScene>(scene_options));
  scene->set_name("scene");
  Eigen::MatrixXd to_motion = Eigen::MatrixXd::Zero(3, 2);
  to_motion.topRows<2>().setIdentity();
  auto* motion = builder.AddSystem(std::make_unique<MatrixGain>(to_motion));
  motion->set_name("to_motion");
  auto* planar = builder.AddSystem(std::make_unique<MatrixGain>(to_motion.transpose()));
  planar->set_name("planar");
  auto* contact_mode = builder.AddSystem(std::make_unique<InsertionContactMode>());
  contact_mode->set_name("contact_mode");

  NoisySensorOptions sensor_options;
  sensor_options.period = T;
  sensor_options.offset = 0.6 * T;
  auto* sensor =
      builder.AddSystem(std::make_unique<NoisySensor>(scenario.plant_model, sensor_options));
  sensor->set_name("sensor");

  builder.Connect(b.estimator->belief_output(), b.planner->belief_input());
  builder.Connect(b.planner->plan_output(), b.controller->plan_input());
  builder.Connect(b.planner->plan_step_output(), b.controller->plan_step_input());
  builder.Connect(b.estimator->belief_output(), b.controller->belief_input());
  builder.Connect(b.controller->control_output(), motion->input());
  builder.Connect(motion->output(), scene->motion_input());
  builder.Connect(scene->pose_output(), planar->input());
  builder.Connect(planar->output(), sensor->state_input());
  builder.Connect(scene->contact_output(), contact_mode->contact_input());
  builder.Connect(contact_mode->mode_output(), sensor->mode_input());
  builder.Connect(b.controller->control_output(), b.estimator->control_input());
  builder.Connect(sensor->measurement_output(), b.estimator->measurement_input());
  builder.ExportOutput(scene->pose_output(), "pose");
  builder.ExportOutput(scene->contact_output(), "contact");
  builder.ExportOutput(scene->seated_output(), "seated");
  builder.ExportOutput(b.estimator->belief_output(), "belief");
  builder.ExportOutput(b.controller->control_output(), "u");
  builder.ExportOutput(b.planner->plan_output(), "plan");
  builder.ExportOutput(b.planner->status_output(), "planner_status");

  InsertionLoop loop;
  loop.diagram = builder.Build(scenario.name + "_closed_loop");
  loop.scene = scene;
  loop.sensor = sensor;
  loop.estimator = b.estimator;
  loop.planner = b.planner;
  loop.controller = b.controller;
  loop.period = T;
  return loop;
}

}  // namespace hpomdp
