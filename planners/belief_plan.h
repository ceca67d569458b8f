#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace hpomdp {

/// Solver statistics of one direct plan.
struct BeliefPlanStats {
  /// Ipopt's return status by name, e.g. "Solve_Succeeded".
  std::string status;
  /// Ipopt iterations.
  int iterations = 0;
  /// Evaluations of the objective, the constraints (belief dynamics), the
  /// objective gradient and the constraint Jacobian (belief derivatives).
  int objective_evaluations = 0;
  int constraint_evaluations = 0;
  int gradient_evaluations = 0;
  int jacobian_evaluations = 0;
  /// Evaluations of the Hessian of the Lagrangian (0 unless the Hessian option is kSecondOrder,
  /// or the objective's with kGaussNewton).
  int hessian_evaluations = 0;
  /// Wall time of the plan, seconds (steady clock): the set-up and the solve (in a child
  /// process, the fork and the answer included), not the wait for the process-wide Ipopt lock
  /// (that is lock_wait_s).
  double wall_time_s = 0.0;
  /// Wall time spent waiting for the Ipopt lock (other threads' solves in this process; with
  /// DirectPlannerProcess::kAuto only the moment of a fork, at most one solve's Ipopt part
  /// between two of its callbacks).
  double lock_wait_s = 0.0;
  /// Solves that ran in a solver worker process (DirectPlannerProcess): 0 or 1 for a direct plan,
  /// the legs' sum for a hierarchical one.
  int child_process_solves = 0;
  /// CPU time those workers spent on the solves (s): the calling thread's CPU time does not
  /// include it (it sleeps while a worker solves).
  double child_cpu_time_s = 0.0;
  /// Part of the wall time spent in the belief dynamics (values only).
  double dynamics_time_s = 0.0;
  /// Part spent in the belief dynamics' derivatives (CalcDiff, chained).
  double derivatives_time_s = 0.0;
  /// Part spent in the Hessian of the Lagrangian (kSecondOrder only).
  double hessian_time_s = 0.0;
  /// The rest: Ipopt itself (linear algebra, line search), cost, setup.
  double solver_time_s = 0.0;
  /// Largest |constraint| at the solution (segment defect, infinity norm).
  double max_constraint_violation = 0.0;
};

/// One candidate mode sequence of a hierarchical plan, as ranked.
struct PlanCandidate {
  /// Mode names: the start mode, the intermediate modes, the goal mode.
  std::vector<std::string> sequence;
  /// Number of legs (intermediate modes + 1).
  int legs = 0;
  /// False when one of its legs failed (`error` says which and why); it is then not ranked.
  bool feasible = false;
  std::string error;
  /// Sum of its legs' objective values.
  double cost = 0.0;
  /// Hellinger distance of the final planned belief's mode distribution from the goal mode's
  /// one-hot vector, and the ranking score (hellinger + length_penalty x intermediate modes).
  double hellinger = 1.0;
  double score = 1.0;
  /// Solve time of its legs, shared legs counted in every candidate that uses them (s).
  double time_s = 0.0;
};

/// What the hierarchical planner adds to a plan (empty for a direct plan).
struct HierarchicalPlanInfo {
  /// The chosen candidate's mode names (start, intermediates, goal mode).
  std::vector<std::string> mode_sequence;
  /// Step at which each leg starts (leg_starts[0] = 0) and each leg's goal point (the mode goals
  /// of the intermediate modes, then the task goal).
  std::vector<int> leg_starts;
  std::vector<Eigen::VectorXd> leg_goals;
  /// Every candidate, in enumeration order (the direct one first); `chosen` indexes it.
  std::vector<PlanCandidate> candidates;
  int chosen = -1;
  /// Distinct legs solved (each once per planning call).
  int legs_solved = 0;
  /// Solve time of all legs, and of ranking and stitching (s).
  double legs_time_s = 0.0;
  double ranking_time_s = 0.0;
  /// Set when the candidate cap cut the enumeration (the message says so), otherwise empty.
  std::string note;
};

/// A nominal belief-space plan: beliefs at every step t = 0..T under the
/// maximum-likely observation, and the control applied at every step.
struct BeliefPlan {
  /// Step indices 0..T (the plan's time unit is one step of the dynamics).
  std::vector<int> times;
  /// Nominal belief means mu_t, t = 0..T.
  std::vector<Eigen::VectorXd> means;
  /// Nominal belief covariances Sigma_t, t = 0..T.
  std::vector<Eigen::MatrixXd> covariances;
  /// Mode weights b^q_t, t = 0..T (entry q is mode q's weight).
  std::vector<Eigen::VectorXd> mode_weights;
  /// Mode names, index q as in mode_weights.
  std::vector<std::string> mode_names;
  /// Control applied at step t (from t to t+1), t = 0..T-1.
  std::vector<Eigen::VectorXd> controls;
  /// Knot beliefs (belief vectors) at segment ends, i = 0..M, and the control
  /// held over each segment, i = 0..M-1, as returned by the solver.
  std::vector<Eigen::VectorXd> knot_beliefs;
  std::vector<Eigen::VectorXd> segment_controls;
  /// Goal mean the plan was made for.
  Eigen::VectorXd goal;
  /// Optimal objective value (the transcription's cost at the solution).
  double cost = 0.0;
  BeliefPlanStats stats;
  /// Filled by the hierarchical planner.
  HierarchicalPlanInfo hierarchical;
  /// The solver's multipliers at the solution, for a dual warm start (DirectPlanner fills them;
  /// empty otherwise): of the constraints (M nb, segment by segment) and of the variables' lower
  /// and upper bounds (M (m + nb), in the transcription's variable order).
  Eigen::VectorXd constraint_multipliers, lower_bound_multipliers, upper_bound_multipliers;

  /// Horizon T in steps.
  int horizon() const { return static_cast<int>(controls.size()); }
  /// Index of the most likely mode at step t.
  int MostLikelyMode(int t) const {
    Eigen::Index q = 0;
    mode_weights.at(t).maxCoeff(&q);
    return static_cast<int>(q);
  }
};

}  // namespace hpomdp
