#pragma once

/// @file
/// What crosses the socket between a DirectPlanner and its solver worker processes: the request of
/// one Ipopt solve and its outcome, as bytes (the same binary on both ends). Internal to
/// hpomdp::planners; not installed.

#include <Eigen/Dense>
#include <string>

#include "hpomdp/planners/belief_plan.h"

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

/// The request and the outcome as bytes, and back. Decoding throws std::runtime_error when the
/// bytes are truncated.
std::string EncodeIpoptRequest(const IpoptRequest& request);
IpoptRequest DecodeIpoptRequest(const std::string& bytes);
std::string EncodeIpoptOutcome(const IpoptOutcome& outcome);
IpoptOutcome DecodeIpoptOutcome(const std::string& bytes);

}  // namespace hpomdp
