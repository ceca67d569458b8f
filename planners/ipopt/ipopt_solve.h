#pragma once

/// @file
/// One Ipopt solve of a DirectTranscription, in this process under the process-wide Ipopt lock or
/// in one of the planner's solver worker processes (docs/planners.md, Threads). Internal to
/// hpomdp::planners (DirectPlanner calls it); not installed.

#include <memory>

#include "hpomdp/planners/direct_transcription.h"
#include "hpomdp/planners/ipopt/child_process_pool.h"
#include "hpomdp/planners/ipopt/ipopt_messages.h"

namespace hpomdp {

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
