// The first direct plan on the walled domain (paper section 5.1) and one B-LQR
// gain computation over horizon 20.
//   build-plan/bench/planners/direct_planner_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <memory>
#include <vector>

#include "bench/planners/belief_step_loop.h"
#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/blqr.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "tests/planners/walled_model.h"

namespace hpomdp {
namespace {

// The quality of a plan beside its time: Ipopt's iterations, the cost, the final mean and the final
// largest covariance eigenvalue, and whether Ipopt stopped at its "acceptable" level.
void ReportPlanQuality(const BeliefPlan& plan, benchmark::State* state) {
  state->counters["ipopt_iter"] = plan.stats.iterations;
  state->counters["cost"] = plan.cost;
  state->counters["mu_x"] = plan.means.back()(0);
  state->counters["mu_y"] = plan.means.back()(1);
  state->counters["max_var"] =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(plan.covariances.back())
          .eigenvalues()
          .maxCoeff();
  state->counters["acceptable"] = plan.stats.status == "Solved_To_Acceptable_Level" ? 1 : 0;
}

// Args: number of segments M, Hessian (0 limited-memory, 1 Gauss-Newton, 2 second order).
void BM_DirectPlanWalled(benchmark::State& state) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions(static_cast<int>(state.range(0)));
  o.solver.hessian = static_cast<DirectPlannerHessian>(state.range(1));
  const DirectPlanner planner(dyn, o);
  const Eigen::Vector2d mean(5, 5), goal(0, 0);
  const Eigen::Matrix2d cov = Eigen::Vector2d(11.5, 11.5).asDiagonal();
  BeliefPlan plan;
  double dyn_s = 0, diff_s = 0, hess_s = 0, solver_s = 0;
  for (auto _ : state) {
    try {
      plan = planner.Plan(mean, cov, goal);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    dyn_s += plan.stats.dynamics_time_s;
    diff_s += plan.stats.derivatives_time_s;
    hess_s += plan.stats.hessian_time_s;
    solver_s += plan.stats.solver_time_s;
  }
  const double k = static_cast<double>(state.iterations());
  state.counters["f_evals"] = plan.stats.objective_evaluations;
  state.counters["g_evals"] = plan.stats.constraint_evaluations;
  state.counters["jac_evals"] = plan.stats.jacobian_evaluations;
  state.counters["dyn_ms"] = 1e3 * dyn_s / k;
  state.counters["diff_ms"] = 1e3 * diff_s / k;
  state.counters["hess_ms"] = 1e3 * hess_s / k;
  state.counters["hess_evals"] = plan.stats.hessian_evaluations;
  state.counters["solver_ms"] = 1e3 * solver_s / k;
  ReportPlanQuality(plan, &state);
}
BENCHMARK(BM_DirectPlanWalled)
    ->ArgNames({"M", "hessian"})
    ->ArgsProduct({{4, 5, 10, 20}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Ipopt's fixed cost per iteration: the first M = 5 plan on walled-constrained (second-order
// Hessian) with MUMPS's workspace headroom (mumps_mem_percent) at Ipopt's default 1000 and at 1.
void BM_DirectPlanWalledMumpsMemory(benchmark::State& state) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions(5);
  o.solver.hessian = DirectPlannerHessian::kSecondOrder;
  o.solver.mumps_mem_percent = static_cast<int>(state.range(0));
  const DirectPlanner planner(dyn, o);
  const Eigen::Vector2d mean(5, 5), goal(0, 0);
  const Eigen::Matrix2d cov = Eigen::Vector2d(11.5, 11.5).asDiagonal();
  BeliefPlan plan;
  double rest_s = 0;
  for (auto _ : state) {
    plan = planner.Plan(mean, cov, goal);
    rest_s += plan.stats.solver_time_s;
  }
  state.counters["ipopt_iter"] = plan.stats.iterations;
  state.counters["cost"] = plan.cost;
  state.counters["solver_ms"] = 1e3 * rest_s / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DirectPlanWalledMumpsMemory)
    ->ArgName("mumps_mem_percent")
    ->Arg(1000)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(6)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// Throughput of first plans on walled-constrained (M = 5) from 1 or 2 threads planning at once on
// one planner; Arg 0: Hessian as above, Arg 1: DirectSolverOptions::solver_process (0 kAuto, 1
// kThisProcess, 2 kChildProcess). With real time, items_per_second is plans per second of all
// threads together; child_solves is the share of plans solved in a child process.
void BM_DirectPlanWalledThroughput(benchmark::State& state) {
  static const auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions(5);
  o.solver.hessian = static_cast<DirectPlannerHessian>(state.range(0));
  o.solver.solver_process = static_cast<DirectPlannerProcess>(state.range(1));
  const DirectPlanner planner(dyn, o);
  const Eigen::Vector2d mean(5, 5), goal(0, 0);
  const Eigen::Matrix2d cov = Eigen::Vector2d(11.5, 11.5).asDiagonal();
  double wait_s = 0, plan_s = 0;
  int child = 0;
  for (auto _ : state) {
    const BeliefPlan plan = planner.Plan(mean, cov, goal);
    wait_s += plan.stats.lock_wait_s;
    plan_s += plan.stats.wall_time_s;
    child += plan.stats.child_process_solves;
    benchmark::DoNotOptimize(plan.cost);
  }
  const double n = static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
  // Per plan, averaged over the threads (a counter is otherwise summed over them).
  const auto per_plan = [n](double total) {
    return benchmark::Counter(total / n, benchmark::Counter::kAvgThreads);
  };
  state.counters["lock_wait_ms"] = per_plan(1e3 * wait_s);
  state.counters["plan_ms"] = per_plan(1e3 * plan_s);  // stats.wall_time_s: the solve, no wait
  state.counters["child_solves"] = per_plan(child);
}
BENCHMARK(BM_DirectPlanWalledThroughput)
    ->ArgNames({"hessian", "process"})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(12);

// A replan after k executed steps (Arg 0), warm-started from the first plan (walled-constrained,
// M = 5, Hessian Arg 1, warm_start_mu_init Arg 2: 0 for 0.1 (default), 1 for 1e-3): from the first
// plan's nominal belief at step k, its remaining controls as the initial guess. Reports the warm
// and a cold replan's iterations and costs.
void BM_DirectWarmReplanWalled(benchmark::State& state) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions(5);
  o.solver.hessian = static_cast<DirectPlannerHessian>(state.range(1));
  o.solver.warm_start_mu_init = state.range(2) == 0 ? 0.1 : 1e-3;
  const DirectPlanner planner(dyn, o);
  const int k = static_cast<int>(state.range(0));
  const Eigen::Vector2d goal(0, 0);
  const BeliefPlan first =
      planner.Plan(Eigen::Vector2d(5, 5), Eigen::Vector2d(11.5, 11.5).asDiagonal(), goal);
  const Eigen::VectorXd bk = MakeBeliefVector(first.means[k], first.covariances[k]);
  BeliefPlan warm;
  for (auto _ : state) {
    try {
      warm = planner.WarmStart(bk, goal, first, k);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  ReportPlanQuality(warm, &state);
  try {  // the straight-line start from b_k, for comparison (-1: it failed)
    const BeliefPlan cold = planner.Plan(bk, goal);
    state.counters["cold_iter"] = cold.stats.iterations;
    state.counters["cold_cost"] = cold.cost;
    state.counters["cold_ms"] = 1e3 * cold.stats.wall_time_s;
  } catch (const std::runtime_error&) {
    state.counters["cold_iter"] = -1;
  }
}
BENCHMARK(BM_DirectWarmReplanWalled)
    ->ArgNames({"k", "hessian", "small_mu"})
    ->ArgsProduct({{1, 3, 4}, {0, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Dual warm start: a replan after k = 4 or 8 steps (whole segments) with the second-order Hessian
// and warm_start_mu_init 1e-3, from the previous multipliers (Arg 1 = 1) or primal only (0).
void BM_DirectWarmReplanWalledDuals(benchmark::State& state) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions(5);
  o.solver.hessian = DirectPlannerHessian::kSecondOrder;
  o.solver.warm_start_mu_init = 1e-3;
  o.solver.warm_start_duals = state.range(1) != 0;
  const DirectPlanner planner(dyn, o);
  const int k = static_cast<int>(state.range(0));
  const Eigen::Vector2d goal(0, 0);
  const BeliefPlan first =
      planner.Plan(Eigen::Vector2d(5, 5), Eigen::Vector2d(11.5, 11.5).asDiagonal(), goal);
  const Eigen::VectorXd bk = MakeBeliefVector(first.means[k], first.covariances[k]);
  BeliefPlan warm;
  for (auto _ : state) warm = planner.WarmStart(bk, goal, first, k);
  state.counters["ipopt_iter"] = warm.stats.iterations;
  state.counters["cost"] = warm.cost;
}
BENCHMARK(BM_DirectWarmReplanWalledDuals)
    ->ArgNames({"k", "duals"})
    ->ArgsProduct({{4, 8}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// One evaluation of the Hessian of the Lagrangian (all segments) on walled-constrained at the
// first plan's solution (M segments, Ipopt without scaling) with unit multipliers, from scratch
// (its own forward pass: the point alternates between two, so nothing is reused); Args: M, and
// with_jacobian 1 for what an Ipopt iteration evaluates: the Jacobian pass (CalcSegments with
// derivatives, which with the exact dynamics also keeps the second-order data) and then the Hessian
// at the same point.
void BM_LagrangianHessianWalled(benchmark::State& state) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions(static_cast<int>(state.range(0)));
  o.solver.hessian = DirectPlannerHessian::kSecondOrder;
  // The point only: without Ipopt's scaling the M = 20 first plan converges (bench/README.md).
  o.solver.ipopt_options = "nlp_scaling_method none\n";
  const DirectPlanner planner(dyn, o);
  const Eigen::Vector2d goal(0, 0);
  const Eigen::VectorXd b0 =
      MakeBeliefVector(Eigen::Vector2d(5, 5), Eigen::Vector2d(11.5, 11.5).asDiagonal());
  const BeliefPlan plan = planner.Plan(b0, goal);
  const DirectTranscription& problem = planner.transcription();
  Eigen::VectorXd x(problem.num_variables());
  for (int i = 0; i < problem.num_segments(); ++i) {
    x.segment(problem.control_index(i), 2) = plan.segment_controls[i];
    x.segment(problem.knot_index(i + 1), 5) = plan.knot_beliefs[i + 1];
  }
  Eigen::VectorXd x2 = x;
  x2(0) += 1e-3;
  const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(problem.num_constraints());
  std::vector<double> values(problem.lagrangian_hessian_nonzeros());
  auto ws = problem.MakeWorkspace(b0, goal);
  const bool with_jacobian = state.range(1) != 0;
  bool flip = false;
  for (auto _ : state) {
    const double* point = (flip = !flip) ? x2.data() : x.data();
    if (with_jacobian) problem.CalcSegments(point, /*derivatives=*/true, &ws);
    problem.FillLagrangianHessian(point, 1.0, lambda.data(), &ws, values.data());
    benchmark::DoNotOptimize(values.data());
  }
}
BENCHMARK(BM_LagrangianHessianWalled)
    ->ArgNames({"M", "with_jacobian"})
    ->ArgsProduct({{5, 10, 20}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// The first plan on walled-constrained (second-order Hessian, M Arg 1) with further Ipopt options
// (Arg 0 indexes kIpoptVariants), reporting the plan's quality beside its time.
const char* const kIpoptVariants[] = {
    "",                                                  // 0: the defaults
    "mu_strategy adaptive\n",                            // 1
    "mehrotra_algorithm yes\n",                          // 2
    "mu_init 1e-2\n",                                    // 3
    "mu_init 1e-3\n",                                    // 4
    "bound_push 1e-4\nbound_frac 1e-4\n",                // 5
    "nlp_scaling_method none\n",                         // 6
    "mu_strategy adaptive\nmu_oracle probing\n",         // 7
    "mu_init 1e-2\nbound_push 1e-4\nbound_frac 1e-4\n",  // 8
};
void BM_DirectPlanWalledIpoptOptions(benchmark::State& state) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions(static_cast<int>(state.range(1)));
  o.solver.hessian = DirectPlannerHessian::kSecondOrder;
  o.solver.ipopt_options = kIpoptVariants[state.range(0)];
  const DirectPlanner planner(dyn, o);
  const Eigen::Vector2d mean(5, 5), goal(0, 0);
  const Eigen::Matrix2d cov = Eigen::Vector2d(11.5, 11.5).asDiagonal();
  BeliefPlan plan;
  for (auto _ : state) {
    try {
      plan = planner.Plan(mean, cov, goal);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  ReportPlanQuality(plan, &state);
}
BENCHMARK(BM_DirectPlanWalledIpoptOptions)
    ->ArgNames({"variant", "M"})
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7, 8}, {5, 10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// One MLO step of the walled model: values (double, Arg 0), Jacobians (AutoDiff, Arg 1) or the
// weighted Hessian (the exact SecondOrderAutoDiff pass, Arg 2).
void BM_WalledStep(benchmark::State& state) {
  const HybridBeliefDynamics dyn(MakeWalledModel());
  const Eigen::VectorXd b = MakeBeliefVector(
      Eigen::Vector2d(-1.5, 0.5), Eigen::Matrix2d(Eigen::Vector2d(1.0, 2.0).asDiagonal()));
  TimeBeliefStep(state, dyn, b, Eigen::Vector2d(-0.2, -0.3));
}
BENCHMARK(BM_WalledStep)->ArgName("what")->Arg(0)->Arg(1)->Arg(2);

// B-LQR gains over horizon 20 with the walled modes' (A, B): free for 8 steps,
// wall_left for 6, wall_bottom for 6.
void BM_BlqrGains20(benchmark::State& state) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  std::vector<Eigen::MatrixXd> A(20, I), B(20, I);
  for (int t = 8; t < 14; ++t) B[t] = Eigen::Vector2d(0, 1).asDiagonal();
  for (int t = 14; t < 20; ++t) B[t] = Eigen::Vector2d(1, 0).asDiagonal();
  const Blqr lqr(Eigen::Vector2d(0.5, 0.5).asDiagonal(), Eigen::Vector2d(10, 10).asDiagonal(),
                 1e4 * I, Eigen::Vector2d(-3, -3), Eigen::Vector2d(3, 3));
  BlqrGains gains;
  for (auto _ : state) {
    lqr.ComputeGains(A, B, &gains);
    benchmark::DoNotOptimize(gains.K[0].data());
  }
}
BENCHMARK(BM_BlqrGains20)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hpomdp

BENCHMARK_MAIN();
