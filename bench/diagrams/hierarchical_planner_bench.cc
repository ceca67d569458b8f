// The first plan on the `walled` scenario (MakeWalledScenario: free motion, contact readings)
// from the paper's start, hierarchical and direct, and Algorithm 1 on its own; the first plan on
// the `insertion` scenario (the paper's Domain II planning model), hierarchical on 1 and 2 leg
// threads and direct.
//   build/release/bench/diagrams/hierarchical_planner_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>

#include "bench/planners/belief_step_loop.h"
#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "hpomdp/planners/mode_goals.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/insertion_plant_format.h"
#include "hpomdp/scenario/scenario.h"
#include "tests/scenario/walled_scenario.h"

namespace hpomdp {
namespace {

double MaxEigenvalue(const Eigen::MatrixXd& cov) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov).eigenvalues().maxCoeff();
}

void ReportPlan(const BeliefPlan& plan, benchmark::State* state) {
  state->counters["cost"] = plan.cost;
  state->counters["horizon"] = plan.horizon();
  state->counters["ipopt_iter"] = plan.stats.iterations;
  state->counters["final_max_var"] = MaxEigenvalue(plan.covariances.back());
  state->counters["final_err"] = plan.means.back().norm();
}

// Algorithm 1 for both wall modes (what the planner's constructor does once per model).
void BM_ModeGoalsWalled(benchmark::State& state) {
  const Scenario s = test::MakeWalledScenario();
  const HybridBeliefDynamics dynamics(s.model);
  ModeGoalOptions options = s.hierarchical.goals;
  options.method = static_cast<ModeGoalMethod>(state.range(0));
  options.lower = s.domain_lower;
  options.upper = s.domain_upper;
  if (options.method == ModeGoalMethod::kSampledInterpolated) options.tie_tolerance = 0.05;
  for (auto _ : state) {
    for (const char* name : {"wall_left", "wall_bottom"}) {
      benchmark::DoNotOptimize(ComputeModeGoal(dynamics, s.model.FindMode(name), options));
    }
  }
  state.SetLabel(state.range(0) == 0 ? "exact confidence" : "sampled + RBF (paper)");
}
BENCHMARK(BM_ModeGoalsWalled)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The first hierarchical plan: 5 candidates, 9 distinct legs. Counters split the time.
void BM_HierarchicalPlanWalled(benchmark::State& state) {
  const Scenario s = test::MakeWalledScenario();
  const auto planner = MakeHierarchicalPlanner(s);
  BeliefPlan plan;
  double legs_s = 0, ranking_s = 0;
  for (auto _ : state) {
    plan = planner->Plan(s.belief_mean, s.belief_covariance, s.goal);
    legs_s += plan.hierarchical.legs_time_s;
    ranking_s += plan.hierarchical.ranking_time_s;
  }
  const double k = static_cast<double>(state.iterations());
  state.counters["mode_goals_ms_once"] = 1e3 * planner->mode_goals_time_s();
  state.counters["legs_ms"] = 1e3 * legs_s / k;
  state.counters["ranking_ms"] = 1e3 * ranking_s / k;
  state.counters["legs"] = plan.hierarchical.legs_solved;
  state.counters["sequence_len"] = static_cast<double>(plan.hierarchical.mode_sequence.size());
  ReportPlan(plan, &state);
}
BENCHMARK(BM_HierarchicalPlanWalled)->Unit(benchmark::kMillisecond);

// The direct plan (the hierarchical planner's direct candidate) of scenario s, for the ratio.
void TimeDirectPlan(benchmark::State& state, const Scenario& s) {
  const auto planner = MakeHierarchicalPlanner(s);
  BeliefPlan plan;
  for (auto _ : state) {
    plan = planner->direct_planner().Plan(s.belief_mean, s.belief_covariance, s.goal);
  }
  ReportPlan(plan, &state);
}

void BM_DirectPlanWalledScenario(benchmark::State& state) {
  TimeDirectPlan(state, test::MakeWalledScenario());
}
BENCHMARK(BM_DirectPlanWalledScenario)->Unit(benchmark::kMillisecond);

// The first hierarchical plan on `insertion` with the legs of one depth on range(0) threads. The
// time is the elapsed (real) time of the whole plan; legs_ms is the legs' own solve time summed
// (the work, the figure the plan reports), so elapsed < legs_ms when legs overlap.
void BM_HierarchicalPlanInsertion(benchmark::State& state) {
  Scenario s = MakeScenario("insertion");
  s.hierarchical.threads = static_cast<int>(state.range(0));
  const auto planner = MakeHierarchicalPlanner(s);
  BeliefPlan plan;
  double legs_s = 0;
  for (auto _ : state) {
    plan = planner->Plan(s.belief_mean, s.belief_covariance, s.goal);
    legs_s += plan.hierarchical.legs_time_s;
  }
  state.counters["legs_ms"] = 1e3 * legs_s / static_cast<double>(state.iterations());
  state.counters["legs"] = plan.hierarchical.legs_solved;
  ReportPlan(plan, &state);
}
BENCHMARK(BM_HierarchicalPlanInsertion)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_DirectPlanInsertion(benchmark::State& state) {
  TimeDirectPlan(state, MakeScenario("insertion"));
}
BENCHMARK(BM_DirectPlanInsertion)->Unit(benchmark::kMillisecond);

// One MLO step of the insertion planning model (4 modes, 4 outputs, the planner's mass estimator)
// from the scenario's start belief: values (double, Arg 0), Jacobians (AutoDiff, Arg 1) or the
// weighted Hessian (the exact SecondOrderAutoDiff pass the plans above spend most of their time
// in, Arg 2).
void BM_InsertionStep(benchmark::State& state) {
  const Scenario s = MakeScenario("insertion");
  MloOptions mlo;
  mlo.transition.epsilon = s.epsilon;
  mlo.transition.mass = s.planner_region_mass;
  const HybridBeliefDynamics dyn(s.model, mlo);
  TimeBeliefStep(state, dyn, MakeBeliefVector(s.belief_mean, s.belief_covariance),
                 Eigen::Vector2d(0.5, -0.5));
}
BENCHMARK(BM_InsertionStep)->ArgName("what")->Arg(0)->Arg(1)->Arg(2);

}  // namespace
}  // namespace hpomdp

BENCHMARK_MAIN();
