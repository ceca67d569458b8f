#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "hpomdp/planners/belief_plan.h"
#include "hpomdp/planners/child_process_pool.h"
#include "hpomdp/planners/direct_transcription.h"

namespace hpomdp {

/// Multipliers of a solve: of the constraints, of the lower and of the upper variable bounds
/// (sizes as BeliefPlan's multiplier fields).
struct IpoptDuals {
  Eigen::VectorXd constraints, lower, upper;
};

/// One Ipopt solve of a DirectTranscription, as DirectPlanner hands it over: everything but the
/// problem itself, so that it can be sent to a solver worker process, which has the problem from
/// its fork.
struct IpoptRequest {
  /// The start belief and the goal (the transcription's workspace is made from them).
  Eigen::VectorXd b0, goal;
  /// The initial point.
  Eigen::VectorXd x0;
  /// True when x0 comes from a previous solution: Ipopt's mu_init is then the options'
  /// warm_start_mu_init.
  bool warm = false;
  /// Multipliers to start from as well (Ipopt's warm_start_init_point); empty for none.
  IpoptDuals duals;
};

/// What one solve gives back.
struct IpoptOutcome {
  /// Ipopt::ApplicationReturnStatus.
  int status = -1;
  /// Ipopt's status by name and counts, the callbacks' times, where it ran, the lock's wait.
  BeliefPlanStats stats;
  Eigen::VectorXd x;
  IpoptDuals duals;
  double cost = 0.0;
  /// The belief dynamics' first failure during the solve, if any.
  std::string first_error;
  /// Solve_Succeeded or Solved_To_Acceptable_Level.
  bool succeeded() const;
};

/// Solves `request` with Ipopt where problem.options().solver.solver_process says: in this process,
/// Ipopt's own code under the process-wide Ipopt lock (MUMPS is not thread-safe), or in one of
/// `workers`, the problem's solver worker processes (made by ServeIpoptSolves). kAuto solves here
/// when no other solve runs Ipopt in this process, otherwise in a worker. Either way the outcome
/// is the same bit for bit (docs/planners.md, Threads).
IpoptOutcome SolveWithIpopt(const DirectTranscription& problem, ChildProcessPool* workers,
                            IpoptRequest request);

/// What the solver workers of `problem` run (ChildProcessPool's Serve): decodes a request, solves
/// it on the worker's copy of the problem, encodes the outcome, with the worker's CPU time for it
/// in stats.child_cpu_time_s.
ChildProcessPool::Serve ServeIpoptSolves(std::shared_ptr<const DirectTranscription> problem);

}  // namespace hpomdp
