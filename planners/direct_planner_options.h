#pragma once

#include <Eigen/Dense>
#include <string>

namespace hpomdp {

/// How Ipopt gets the Hessian of the Lagrangian.
enum class DirectPlannerHessian {
  /// Ipopt's limited-memory BFGS (hessian_approximation limited-memory): robust
  /// on the hybrid problems for few segments, but about 120 iterations on walled
  /// for M = 5 and no convergence for M = 10, 20.
  kLimitedMemory,
  /// The objective's exact (constant, block-diagonal) Hessian with the
  /// constraints' curvature left out: a Gauss-Newton model. Converges in one
  /// or two iterations on linear-Gaussian problems; stalls on the walled domain.
  kGaussNewton,
  /// The full Hessian of the Lagrangian (Ipopt's exact-Hessian mode): the objective's block plus
  /// sum_i lambda_i' d^2 g_i, one dense (nb + m)^2 block per segment, from the belief dynamics'
  /// second derivatives (BeliefDynamics::CalcWeightedHessian) chained through the segment's steps
  /// by a second-order adjoint (DirectTranscription::CalcSegmentHessian). Exact to round-off when
  /// the dynamics are (BeliefDynamics::has_exact_hessian(): the linear-Gaussian closed form, and
  /// HybridBeliefDynamics's SecondOrderAutoDiff pass when nb + m <= 8); otherwise forward
  /// differences of the exact Jacobians (about 2e-7 relative; docs/planners.md). The default: on
  /// the walled closed loop it plans faster and better than kLimitedMemory (bench/README.md).
  kSecondOrder,
};

/// Where an Ipopt solve runs. Ipopt 3.11's only linear solver here, MUMPS, keeps process-wide
/// state and is not thread-safe, so two solves never run Ipopt's own code in one process at once;
/// a worker process has its own. Every choice gives the same plan, bit for bit (docs/planners.md,
/// Threads).
enum class DirectPlannerProcess {
  /// In this process when no other solve is running Ipopt in it, otherwise in one of the planner's
  /// solver worker processes (forked from this one when none is idle, kept for later solves):
  /// concurrent plans run in parallel and never wait for each other, and a program that plans on
  /// one thread never forks. The default. In builds with AddressSanitizer or ThreadSanitizer,
  /// whose runtimes make a fork beside other threads unsafe, kAuto solves as kThisProcess
  /// (ChildProcessPool::ForkIsSafeBesideOtherThreads).
  kAuto,
  /// Always in this process: Ipopt's own code runs under a process-wide lock (released inside
  /// the NLP callbacks), so concurrent solves wait for each other (BeliefPlanStats::lock_wait_s).
  /// For programs that must not fork: a SIGCHLD handler that reaps every child, an MPI transport
  /// that forbids fork.
  kThisProcess,
  /// Always in a solver worker process (what kAuto does for a solve that starts while another
  /// runs).
  kChildProcess,
};

/// What the direct planner's problem is (paper appendix A): the horizon and its segments, the cost
/// weights and the bounds.
struct DirectProblemOptions {
  /// Horizon T in steps; must be a multiple of num_segments.
  int horizon = 20;
  /// Number of segments M; each holds one control over
  /// steps_per_segment = T / M steps.
  int num_segments = 5;
  /// Knot mean-error weight Q (n x n, symmetric).
  Eigen::MatrixXd Q;
  /// Knot control weight R (m x m, symmetric positive definite).
  Eigen::MatrixXd R;
  /// Terminal mean-error weight: 1x1 (scalar times identity) or n x n.
  Eigen::MatrixXd Q_T = Eigen::MatrixXd::Constant(1, 1, 1e4);
  /// Final covariance weight on s = vec(Sigma_T) (all n^2 entries, column by
  /// column, as in the paper): 1x1 (scalar times identity) or n^2 x n^2.
  Eigen::MatrixXd Lambda = Eigen::MatrixXd::Constant(1, 1, 1e7);
  /// Control bounds (size m each); empty means unbounded.
  Eigen::VectorXd u_lower, u_upper;
  /// Bounds on the knot means (the state domain, size n each); empty means unbounded.
  Eigen::VectorXd x_lower, x_upper;
};

/// How Ipopt solves the direct planner's problem: tolerances, the Hessian, warm starts, MUMPS's
/// memory and the process a solve runs in. No choice here changes what the problem is.
struct DirectSolverOptions {
  /// Ipopt's tol (scaled NLP error) and constr_viol_tol.
  double tolerance = 1e-6;
  double constraint_tolerance = 1e-7;
  /// Ipopt's acceptable_tol and acceptable_iter: a solve stops "acceptable"
  /// after that many consecutive iterates within acceptable_tolerance. The
  /// limited-memory Hessian often stalls just short of tolerance (its line
  /// search then fails at an optimal point), so this is what ends such solves;
  /// the plan's status says "Solved_To_Acceptable_Level".
  double acceptable_tolerance = 1e-4;
  int acceptable_iterations = 5;
  /// Hessian model (see DirectPlannerHessian).
  DirectPlannerHessian hessian = DirectPlannerHessian::kSecondOrder;
  /// Ipopt's mu_init (initial barrier parameter) for the solves that start from a previous
  /// solution (WarmStart, PlanFromControls); the first plan (Plan) keeps Ipopt's default 0.1. A
  /// warm start is near an optimum, where a small barrier saves the iterations that shrink it:
  /// 1e-3 halves kSecondOrder replans on walled-constrained (bench/README.md). Must be > 0.
  double warm_start_mu_init = 1e-3;
  /// Dual warm start: WarmStart after a whole number of segments (steps_elapsed a multiple of
  /// steps_per_segment) also starts Ipopt from the previous plan's multipliers, shifted by the
  /// executed segments (the last segment's repeated at the end), with warm_start_init_point.
  bool warm_start_duals = false;
  /// Ipopt's mumps_mem_percent: the headroom MUMPS adds to its estimated workspace, in percent.
  /// Ipopt's default 1000 makes every factorization allocate (and free) about ten times the
  /// workspace it needs, a fixed cost per iteration on these small problems; MUMPS enlarges a
  /// workspace that turns out too small and retries, so a small value is safe. Must be >= 0.
  int mumps_mem_percent = 1;
  /// Where each Ipopt solve runs (see DirectPlannerProcess).
  DirectPlannerProcess solver_process = DirectPlannerProcess::kAuto;
  /// Ipopt's max_iter.
  int max_iterations = 500;
  /// Ipopt's print_level (0: silent).
  int print_level = 0;
  /// Runs Ipopt's first-order derivative checker before solving (testing aid).
  bool derivative_test = false;
  /// Further Ipopt options in Ipopt's options-file syntax, one "name value" per
  /// line (read after the options above, so they override them). No options
  /// file is ever read from the working directory.
  std::string ipopt_options;
};

/// Options of the direct belief-space planner: the problem (paper appendix A) and how it is
/// solved.
struct DirectPlannerOptions {
  DirectProblemOptions problem;
  DirectSolverOptions solver;
};

}  // namespace hpomdp
