#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/planners/belief_dynamics.h"
#include "hpomdp/planners/belief_plan.h"
#include "hpomdp/planners/belief_planner.h"
#include "hpomdp/planners/direct_planner_options.h"
#include "hpomdp/planners/direct_transcription.h"

namespace hpomdp {

class ChildProcessPool;  // planners/ipopt/child_process_pool.h, internal
struct IpoptDuals;       // planners/ipopt/ipopt_messages.h, internal

/// Direct transcription of the belief-space planning problem over M segments,
/// solved with Ipopt (C++ TNLP interface, exact first derivatives, sparse
/// Jacobian, Hessian as DirectSolverOptions::hessian says). Decision variables:
/// the control u_i of each segment and the knot beliefs b_1..b_M; constraints
/// b_{i+1} = Phi(b_i, u_i), Phi = steps_per_segment steps of the belief
/// dynamics.
/// Cost: sum_{i=1..M} e_i' Q e_i + sum_{i=0..M-1} u_i' R u_i + e_M' Q_T e_M
/// + s_M' Lambda s_M, e_i = mu_i - goal.
///
/// As a BeliefPlanner (paper section 4.2) it plans from the belief's mixture
/// mean and covariance, and warm starts a replan from the remaining controls of
/// the previous plan.
///
/// The planner's problem is immutable: one object may plan on several threads at once.
/// (Ipopt 3.11's only linear solver here, MUMPS, is not thread-safe: a solve that starts while
/// another runs Ipopt in this process runs in one of the planner's solver worker processes, forked
/// from this one and kept for later solves; DirectSolverOptions::solver_process,
/// docs/planners.md.)
class DirectPlanner final : public BeliefPlanner {
 public:
  /// Throws std::invalid_argument naming the option when a size or value is bad.
  DirectPlanner(std::shared_ptr<const BeliefDynamics> dynamics, DirectPlannerOptions options);

  const BeliefDynamics& dynamics() const { return problem_->dynamics(); }
  const DirectPlannerOptions& options() const { return problem_->options(); }
  /// The nonlinear program being solved.
  const DirectTranscription& transcription() const { return *problem_; }
  /// Solver worker processes alive (DirectPlannerProcess; shared by copies of this planner).
  int worker_processes() const;

  /// Plans from N(belief's mixture mean, mixture covariance): with no
  /// `previous` plan by Plan(mean, cov, goal), otherwise by WarmStart from
  /// `previous` after `steps_elapsed` of its steps.
  BeliefPlan Plan(const HybridBelief& belief, const Eigen::VectorXd& goal,
                  const BeliefPlan* previous, int steps_elapsed) const override;
  /// "direct".
  std::string name() const override { return "direct"; }

  /// Plans from belief vector b0 to the goal mean, starting from the straight
  /// line to the goal: knot means on the line, each segment's control one
  /// Gauss-Newton step of the segment map toward the next knot mean (exact for
  /// affine mean dynamics), clamped to the bounds, knot beliefs rolled out.
  /// Throws std::runtime_error naming Ipopt's status when the solve fails.
  BeliefPlan Plan(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal) const;

  /// Same from N(mean, cov).
  BeliefPlan Plan(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                  const Eigen::VectorXd& goal) const;

  /// Plans starting from a given per-step control sequence (any length; a
  /// segment's initial control is the mean of the guess over its steps, zero
  /// past the guess's end), knot beliefs rolled out from b0.
  BeliefPlan PlanFromControls(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal,
                              const std::vector<Eigen::VectorXd>& control_guess) const;

  /// Warm start from a previous plan after steps_elapsed of its steps have
  /// been executed: its remaining controls are the initial guess.
  BeliefPlan WarmStart(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal,
                       const BeliefPlan& previous, int steps_elapsed) const;

 private:
  // Multipliers of a solve: of the constraints, of the lower and of the upper variable bounds
  // (sizes as BeliefPlan's multiplier fields).
  using Duals = IpoptDuals;

  // A segment's initial control: the mean of the per-step guess over its steps, zero past the
  // guess's end (throws std::invalid_argument naming the step of a wrongly sized control).
  std::vector<Eigen::VectorXd> SegmentControls(const std::vector<Eigen::VectorXd>& guess) const;

  // Shifts previous's multipliers by `segments` executed segments into *duals; false when
  // previous has none of this problem's sizes.
  bool ShiftDuals(const BeliefPlan& previous, int segments, Duals* duals) const;

  // warm: the controls come from a previous solution (Ipopt's mu_init is
  // options().solver.warm_start_mu_init); duals: multipliers to start from, or null.
  BeliefPlan Solve(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal,
                   std::vector<Eigen::VectorXd> segment_controls, bool warm,
                   const Duals* duals = nullptr) const;

  // Immutable; shared with the solver workers' copies (and with copies of this planner).
  std::shared_ptr<const DirectTranscription> problem_;
  // The processes that solve while another solve runs Ipopt in this process (thread-safe).
  std::shared_ptr<ChildProcessPool> workers_;
};

}  // namespace hpomdp
