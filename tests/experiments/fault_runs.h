#pragma once

// Helpers of the fault tests (tests/diagrams/fault_test.cc, fault_long_test.cc): a closed-loop run
// with the true state moved mid-run, a planner whose replans fail in Ipopt, and a finiteness check
// of a whole run.

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/episode.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/systems/hybrid_plant.h"

namespace hpomdp::testing {

// Every logged state, belief, mode probability and control of a run is finite.
inline bool AllFinite(const EpisodeResult& run) {
  for (const EpisodeStep& s : run.trajectory) {
    if (!s.true_state.allFinite() || !s.belief_mean.allFinite() ||
        !s.belief_covariance.allFinite() || !s.mode_probabilities.allFinite() ||
        !s.control.allFinite()) {
      return false;
    }
  }
  return run.final_error.allFinite() && std::isfinite(run.final_max_cov_eig);
}

struct KidnapResult {
  bool terminated = false;
  bool success = false;
  bool finite = true;
  int steps = 0;
  int replans_before = 0;  // replans up to the jump
  int replans_after = 0;   // replans at the end of the run
  double final_error = 0.0;
};

// RunEpisode's run (same seeds of plant and sensor, same termination and success test) with the
// true state moved by `jump` (clamped into the walls) at the start of step `at_step`.
inline KidnapResult RunKidnapped(const Scenario& scenario, const ClosedLoop& loop, uint64_t seed,
                                 int at_step, const Eigen::VectorXd& jump) {
  const Diagram& d = *loop.diagram;
  Simulator simulator(d);
  Context& root = simulator.get_mutable_context();
  // The walled scenarios' plant: the hybrid kind's HybridPlant.
  const auto& hybrid = dynamic_cast<const HybridPlant&>(*loop.plant.block);
  Context& plant = d.GetMutableSubsystemContext(hybrid, &root);
  hybrid.SetSeed(&plant, MixSeed(seed, 1));
  loop.sensor->SetSeed(&d.GetMutableSubsystemContext(*loop.sensor, &root), MixSeed(seed, 2));
  simulator.Initialize();
  KidnapResult r;
  auto replans = [&]() {
    return loop.planner->GetStatus(d.GetSubsystemContext(*loop.planner, root)).replans;
  };
  for (int k = 0; k < scenario.max_steps; ++k) {
    if (k == at_step) {
      const Eigen::VectorXd x = (hybrid.state_output().Eval(plant) + jump)
                                    .cwiseMax(scenario.domain_lower)
                                    .cwiseMin(scenario.domain_upper);
      hybrid.SetState(&plant, x);
      r.replans_before = replans();
    }
    if (simulator.AdvanceTo(static_cast<double>(k + 1)).reached_termination()) {
      r.terminated = true;
      break;
    }
    r.steps = k + 1;
    const HybridBelief& b = loop.estimator->GetBelief(d.GetSubsystemContext(*loop.estimator, root));
    r.finite = r.finite && b.MixtureMean().allFinite() && b.MixtureCovariance().allFinite();
  }
  r.replans_after = replans();
  r.final_error = (hybrid.state_output().Eval(plant) - scenario.goal).norm();
  r.success = r.terminated && r.final_error <= scenario.goal_tolerance;
  return r;
}

// The scenario's direct planner for the first plan; every replan is solved with an Ipopt
// iteration limit of 1 and so fails (std::runtime_error, Maximum_Iterations_Exceeded).
class ReplanFailsPlanner final : public BeliefPlanner {
 public:
  explicit ReplanFailsPlanner(const Scenario& scenario)
      : good_(MakePlanningDynamics(scenario), MakeDirectPlannerOptions(scenario)),
        failing_(MakePlanningDynamics(scenario), OneIteration(scenario)) {}

  BeliefPlan Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                  const BeliefPlan* previous, int steps_elapsed) const override {
    if (previous == nullptr) return good_.Plan(belief, goal, nullptr, steps_elapsed);
    return failing_.Plan(belief, goal, previous, steps_elapsed);
  }
  std::string name() const override { return "direct"; }

 private:
  static DirectPlannerOptions OneIteration(const Scenario& scenario) {
    DirectPlannerOptions options = MakeDirectPlannerOptions(scenario);
    options.solver.max_iterations = 1;
    return options;
  }

  DirectPlanner good_, failing_;
};

// Runs RunEpisode(scenario, loop, RunSeed(seed, i)) for i < runs on 2 threads (results do not
// depend on the thread count: each run has its own context).
inline std::vector<EpisodeResult> RunSeedsOn(const Scenario& scenario, const ClosedLoop& loop,
                                             int runs, uint64_t seed = 2024) {
  std::vector<EpisodeResult> results(runs);
  std::atomic<int> next{0};
  auto worker = [&]() {
    for (int i = next++; i < runs; i = next++) {
      results[i] = RunEpisode(scenario, loop, RunSeed(seed, i));
    }
  };
  std::thread other(worker);
  worker();
  other.join();
  return results;
}

}  // namespace hpomdp::testing
