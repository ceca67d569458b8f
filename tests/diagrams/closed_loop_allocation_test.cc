// Counts heap allocations in the steady-state step of the closed loop of
// diagrams/closed_loop.cc, the planner aside (AddTrackingLoop): plant, sensor, belief estimator
// and B-LQR controller, the controller tracking a fixed plan given on its plan
// input. A count, not a timing: deterministic for a given build.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/framework/benchmarking/allocation_counter.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/planners/blqr_controller.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/systems/hybrid_plant.h"
#include "hpomdp/systems/noisy_sensor.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

struct PlanlessLoop {
  std::unique_ptr<Diagram> diagram;
  const System* plant = nullptr;  // the hybrid plant (plant kind `hybrid`)
  const BeliefEstimator* estimator = nullptr;
  const BlqrController* controller = nullptr;
};

// The loop of BuildClosedLoop without its planner (AddTrackingLoop: the same blocks, options
// and wiring), with the controller's plan and plan-step inputs exported as the diagram's inputs 0
// and 1 instead of fed by the planner.
PlanlessLoop BuildPlanlessLoop(const Scenario& scenario) {
  DiagramBuilder builder;
  const TrackingLoop tracking = AddTrackingLoop(scenario, &builder);
  builder.ExportInput(tracking.controller->plan_input(), "plan");
  builder.ExportInput(tracking.controller->plan_step_input(), "plan_step");
  PlanlessLoop loop;
  loop.diagram = builder.Build("planless_loop");
  loop.plant = tracking.plant.block;
  loop.estimator = tracking.estimator;
  loop.controller = tracking.controller;
  return loop;
}

// A straight-line plan of the scenario's horizon from the belief mean to the
// goal, each step's mode weight on the mode active at its mean.
BeliefPlan StraightLinePlan(const Scenario& scenario) {
  BeliefPlan plan;
  const int T = scenario.planner.horizon;
  const Eigen::VectorXd step = (scenario.goal - scenario.belief_mean) / T;
  for (int t = 0; t <= T; ++t) {
    plan.times.push_back(t);
    plan.means.push_back(scenario.belief_mean + t * step);
    plan.covariances.push_back(scenario.belief_covariance);
    Eigen::VectorXd weights = Eigen::VectorXd::Zero(scenario.model.num_modes());
    weights(scenario.model.ActiveMode(plan.means.back())) = 1.0;
    plan.mode_weights.push_back(weights);
    if (t < T) plan.controls.push_back(step);
  }
  plan.goal = scenario.goal;
  return plan;
}

// Heap allocations in 100 steady-state periods of the loop, after a warm-up of
// 10, counted per block: the blocks' events are at offsets 0.2 (controller),
// 0.4 (plant), 0.6 (sensor) and 0.8 (estimator) of each period, so the
// simulator is advanced through one window around each event at a time.
struct LoopAllocations {
  int64_t controller = 0, plant = 0, sensor = 0, estimator = 0, between = 0;
  int64_t unrestricted_updates = 0;
  Eigen::VectorXd state_before, state_after, control;
};

LoopAllocations CountLoopAllocations() {
  const Scenario scenario = test::MakeWalledScenario();
  const PlanlessLoop loop = BuildPlanlessLoop(scenario);
  Simulator simulator(*loop.diagram);
  loop.diagram->get_input_port(0).FixValue(&simulator.get_mutable_context(),
                                           StraightLinePlan(scenario));
  // The controller tracks the plan from its first step at every update: the
  // same work every period.
  loop.diagram->get_input_port(1).FixValue(&simulator.get_mutable_context(),
                                           Eigen::VectorXd::Zero(1).eval());
  simulator.AdvanceTo(10.1);  // warm-up: initialization and first steps of every block
  LoopAllocations counts;
  counts.state_before =
      loop.diagram->GetSubsystemContext(*loop.plant, simulator.get_context()).get_discrete_state(0);
  const int64_t updates_before = simulator.num_unrestricted_updates();
  benchmarking::AllocationCounter counter;
  counter.Pause();
  auto count_until = [&](double t, int64_t* total) {
    const int64_t before = counter.count();
    counter.Resume();
    simulator.AdvanceTo(t);
    counter.Pause();
    *total += counter.count() - before;
  };
  for (int k = 10; k < 110; ++k) {
    count_until(k + 0.3, &counts.controller);
    count_until(k + 0.5, &counts.plant);
    count_until(k + 0.7, &counts.sensor);
    count_until(k + 0.9, &counts.estimator);
    count_until(k + 1.1, &counts.between);  // no event
  }
  counts.unrestricted_updates = simulator.num_unrestricted_updates() - updates_before;
  counts.state_after =
      loop.diagram->GetSubsystemContext(*loop.plant, simulator.get_context()).get_discrete_state(0);
  counts.control = loop.diagram->GetSubsystemContext(*loop.controller, simulator.get_context())
                       .get_discrete_state(0);
  return counts;
}

TEST(ClosedLoopAllocationTest, PlantAndSensorStepsAllocateNothing) {
  const LoopAllocations counts = CountLoopAllocations();
  EXPECT_EQ(counts.plant, 0) << "100 plant steps";
  EXPECT_EQ(counts.sensor, 0) << "100 sensor samples";
  EXPECT_EQ(counts.between, 0) << "100 simulator steps without an event";
  // The loop ran: plant, sensor and estimator updated once per period each, the
  // plant moved, and the controller acted on the belief.
  EXPECT_EQ(counts.unrestricted_updates, 300);
  EXPECT_NE(counts.state_after, counts.state_before);
  EXPECT_GT(counts.control.norm(), 0.0);
}

// The estimator's update (with the wall truncation) and the controller's Riccati
// recursion and feedback run on preallocated storage too.
TEST(ClosedLoopAllocationTest, EstimatorAndControllerStepsAllocateNothing) {
  const LoopAllocations counts = CountLoopAllocations();
  EXPECT_EQ(counts.controller, 0) << "100 controller updates";
  EXPECT_EQ(counts.estimator, 0) << "100 belief updates";
}

}  // namespace
}  // namespace hpomdp
