#include "hpomdp/planners/direct_planner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/ipopt/child_process_pool.h"
#include "hpomdp/planners/ipopt/ipopt_messages.h"
#include "hpomdp/planners/ipopt/ipopt_solve.h"

namespace hpomdp {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void Clamp(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, Eigen::Ref<Eigen::VectorXd> v) {
  for (int j = 0; j < v.size(); ++j) {
    if (lo.size()) v(j) = std::max(v(j), lo(j));
    if (hi.size()) v(j) = std::min(v(j), hi(j));
  }
}

}  // namespace

DirectPlanner::DirectPlanner(std::shared_ptr<const BeliefDynamics> dynamics,
                             DirectPlannerOptions options)
    : problem_(
          std::make_shared<const DirectTranscription>(std::move(dynamics), std::move(options))),
      workers_(std::make_shared<ChildProcessPool>(ServeIpoptSolves(problem_))) {}

int DirectPlanner::worker_processes() const { return workers_->size(); }

BeliefPlan DirectPlanner::Plan(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal) const {
  DirectTranscription::Workspace ws = problem_->MakeWorkspace(b0, goal);
  const DirectProblemOptions& o = problem_->options().problem;
  const int n = problem_->dynamics().state_size(), m = problem_->dynamics().control_size();
  const int M = problem_->num_segments();
  std::vector<Eigen::VectorXd> controls(M);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd b = b0;
  for (int i = 0; i < M; ++i) {
    // One Gauss-Newton step of the segment's mean map toward the line's knot.
    const Eigen::VectorXd target = b0.head(n) + (goal - b0.head(n)) * (i + 1.0) / M;
    problem_->CalcSegment(b, zero, /*derivatives=*/true, &ws);
    Eigen::VectorXd u = ws.segment_u.topRows(n).completeOrthogonalDecomposition().solve(
        target - ws.segment.head(n));
    Clamp(o.u_lower, o.u_upper, u);
    controls[i] = u;
    problem_->CalcSegment(b, u, /*derivatives=*/false, &ws);
    b = ws.segment;
  }
  return Solve(b0, goal, std::move(controls), /*warm=*/false);
}

BeliefPlan DirectPlanner::Plan(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                               const Eigen::VectorXd& goal) const {
  return Plan(MakeBeliefVector(mean, cov), goal);
}

BeliefPlan DirectPlanner::Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                               const BeliefPlan* previous, int steps_elapsed) const {
  const Eigen::VectorXd mean = belief.MixtureMean();
  const Eigen::MatrixXd cov = belief.MixtureCovariance();
  if (previous == nullptr) return Plan(mean, cov, goal);
  Eigen::VectorXd b0(BeliefVectorSize(static_cast<int>(mean.size())));
  PackBelief<double>(mean, cov, b0);
  return WarmStart(b0, goal, *previous, steps_elapsed);
}

BeliefPlan DirectPlanner::PlanFromControls(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal,
                                           const std::vector<Eigen::VectorXd>& guess) const {
  return Solve(b0, goal, SegmentControls(guess), /*warm=*/true);
}

std::vector<Eigen::VectorXd> DirectPlanner::SegmentControls(
    const std::vector<Eigen::VectorXd>& guess) const {
  const int m = problem_->dynamics().control_size();
  const int M = problem_->num_segments(), steps_per_segment = problem_->steps_per_segment();
  std::vector<Eigen::VectorXd> controls(M, Eigen::VectorXd::Zero(m));
  for (int i = 0; i < M; ++i) {
    for (int k = 0; k < steps_per_segment; ++k) {
      const std::size_t t = static_cast<std::size_t>(i * steps_per_segment + k);
      if (t >= guess.size()) break;
      if (guess[t].size() != m) {
        throw std::invalid_argument("DirectPlanner: control guess at step " + std::to_string(t) +
                                    " has size " + std::to_string(guess[t].size()) + ", expected " +
                                    std::to_string(m));
      }
      controls[i] += guess[t] / steps_per_segment;
    }
  }
  return controls;
}

BeliefPlan DirectPlanner::WarmStart(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal,
                                    const BeliefPlan& previous, int steps_elapsed) const {
  if (steps_elapsed < 0) {
    throw std::invalid_argument("DirectPlanner::WarmStart: steps_elapsed is negative");
  }
  std::vector<Eigen::VectorXd> guess;
  for (std::size_t t = static_cast<std::size_t>(steps_elapsed); t < previous.controls.size(); ++t) {
    guess.push_back(previous.controls[t]);
  }
  const int d = problem_->steps_per_segment();
  Duals duals;
  if (options().solver.warm_start_duals && steps_elapsed % d == 0 &&
      ShiftDuals(previous, steps_elapsed / d, &duals)) {
    return Solve(b0, goal, SegmentControls(guess), /*warm=*/true, &duals);
  }
  return PlanFromControls(b0, goal, guess);
}

bool DirectPlanner::ShiftDuals(const BeliefPlan& previous, int segments, Duals* duals) const {
  const int M = problem_->num_segments(), nb = problem_->dynamics().belief_size();
  const int nv = problem_->dynamics().control_size() + nb;  // variables per segment
  if (previous.constraint_multipliers.size() != M * nb ||
      previous.lower_bound_multipliers.size() != M * nv ||
      previous.upper_bound_multipliers.size() != M * nv) {
    return false;
  }
  duals->constraints.resize(M * nb);
  duals->lower.resize(M * nv);
  duals->upper.resize(M * nv);
  for (int i = 0; i < M; ++i) {
    const int from = std::min(i + segments, M - 1);
    duals->constraints.segment(i * nb, nb) = previous.constraint_multipliers.segment(from * nb, nb);
    duals->lower.segment(i * nv, nv) = previous.lower_bound_multipliers.segment(from * nv, nv);
    duals->upper.segment(i * nv, nv) = previous.upper_bound_multipliers.segment(from * nv, nv);
  }
  return true;
}

BeliefPlan DirectPlanner::Solve(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal,
                                std::vector<Eigen::VectorXd> controls, bool warm,
                                const Duals* duals) const {
  const Clock::time_point start = Clock::now();
  const DirectProblemOptions& o = problem_->options().problem;
  const BeliefDynamics& dyn = problem_->dynamics();
  const int n = dyn.state_size(), m = dyn.control_size(), nb = dyn.belief_size();
  const int M = problem_->num_segments(), steps_per_segment = problem_->steps_per_segment();
  DirectTranscription::Workspace ws = problem_->MakeWorkspace(b0, goal);

  // Initial point: controls clamped to their bounds, knot beliefs rolled out
  // from b0, knot means clamped into the domain.
  Eigen::VectorXd x0(problem_->num_variables());
  Eigen::VectorXd b = b0;
  for (int i = 0; i < M; ++i) {
    Clamp(o.u_lower, o.u_upper, controls[i]);
    problem_->CalcSegment(b, controls[i], /*derivatives=*/false, &ws);
    b = ws.segment;
    x0.segment(problem_->control_index(i), m) = controls[i];
    x0.segment(problem_->knot_index(i + 1), nb) = b;
    Clamp(o.x_lower, o.x_upper, x0.segment(problem_->knot_index(i + 1), n));
  }

  IpoptRequest request{b0, goal, x0, warm, duals ? *duals : Duals{}};
  const IpoptOutcome outcome = SolveWithIpopt(*problem_, workers_.get(), std::move(request));
  BeliefPlanStats stats = outcome.stats;
  if (!outcome.succeeded()) {
    std::string message = "DirectPlanner: Ipopt failed with status " + stats.status + " after " +
                          std::to_string(stats.iterations) + " iterations";
    if (!outcome.first_error.empty()) message += " (belief dynamics: " + outcome.first_error + ")";
    throw std::runtime_error(message);
  }
  const Eigen::VectorXd& x = outcome.x;

  BeliefPlan plan;
  plan.goal = goal;
  plan.cost = outcome.cost;
  plan.constraint_multipliers = outcome.duals.constraints;
  plan.lower_bound_multipliers = outcome.duals.lower;
  plan.upper_bound_multipliers = outcome.duals.upper;
  for (int q = 0; q < dyn.num_modes(); ++q) plan.mode_names.push_back(dyn.mode_name(q));
  plan.knot_beliefs.push_back(b0);
  for (int i = 0; i < M; ++i) {
    plan.segment_controls.push_back(x.segment(problem_->control_index(i), m));
    plan.knot_beliefs.push_back(x.segment(problem_->knot_index(i + 1), nb));
  }
  problem_->CalcSegments(x.data(), /*derivatives=*/false, &ws);
  Eigen::VectorXd g(problem_->num_constraints());
  problem_->FillConstraints(x.data(), ws, g.data());
  stats.max_constraint_violation = g.lpNorm<Eigen::Infinity>();

  // The per-step nominal: the solved controls rolled out from b0.
  b = b0;
  BeliefDynamicsWorkspace rollout = dyn.MakeWorkspace();
  Eigen::VectorXd mean(n), weights;
  Eigen::MatrixXd cov(n, n);
  dyn.CalcModeWeights(b, &weights);
  for (int t = 0; t <= o.horizon; ++t) {
    UnpackBelief<double>(b, n, &mean, &cov);
    plan.times.push_back(t);
    plan.means.push_back(mean);
    plan.covariances.push_back(cov);
    plan.mode_weights.push_back(weights);
    if (t == o.horizon) break;
    const Eigen::VectorXd& u = plan.segment_controls[t / steps_per_segment];
    plan.controls.push_back(u);
    dyn.Calc(b, u, &rollout);
    b = rollout.next;
    weights = rollout.mode_weights;
  }
  stats.wall_time_s = Seconds(Clock::now() - start) - stats.lock_wait_s;
  stats.solver_time_s =
      stats.wall_time_s - stats.dynamics_time_s - stats.derivatives_time_s - stats.hessian_time_s;
  plan.stats = stats;
  return plan;
}

}  // namespace hpomdp
