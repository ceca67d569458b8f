#pragma once

// The planners' tests and benchmarks use the same walled model as the
// estimators' tests (the paper's wall dynamics, contact readings).
#include <Eigen/Core>

#include "hpomdp/planners/direct_planner_options.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
using testing::MakeWalledModel;

namespace testing {

// The paper's appendix B costs on the walled domain: horizon 20 in `segments` segments,
// Q = 0.5 I, R = 10 I, Q_T = 1e4, Lambda = 1e7, knot means in [-2, 15]^2; every other option at its
// default.
inline DirectPlannerOptions WalledPlannerOptions(int segments = 5) {
  DirectPlannerOptions o;
  o.problem.horizon = 20;
  o.problem.num_segments = segments;
  o.problem.Q = Eigen::Vector2d(0.5, 0.5).asDiagonal();
  o.problem.R = Eigen::Vector2d(10, 10).asDiagonal();
  o.problem.Q_T = Eigen::MatrixXd::Constant(1, 1, 1e4);
  o.problem.Lambda = Eigen::MatrixXd::Constant(1, 1, 1e7);
  o.problem.x_lower = Eigen::Vector2d(-2, -2);
  o.problem.x_upper = Eigen::Vector2d(15, 15);
  return o;
}

}  // namespace testing

using testing::WalledPlannerOptions;
}  // namespace hpomdp
