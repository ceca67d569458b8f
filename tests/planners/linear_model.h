#pragma once

// The 2-D linear-Gaussian system of the direct planner's and the transcription's tests: slightly
// rotating, coupled controls, correlated observation noise.
#include <Eigen/Core>
#include <memory>

#include "hpomdp/planners/linear_gaussian_belief_dynamics.h"

namespace hpomdp {
namespace testing {

inline std::shared_ptr<LinearGaussianBeliefDynamics> MakeLinear2d() {
  Eigen::MatrixXd A(2, 2), B(2, 2), C = Eigen::MatrixXd::Identity(2, 2);
  A << 1.0, 0.1, -0.05, 0.95;
  B << 1.0, 0.2, 0.0, 0.8;
  Eigen::MatrixXd W(2, 2), V(2, 2);
  W << 2.0, 0.3, 0.3, 1.0;
  V << 0.01, 0.0, 0.0, 0.02;
  return std::make_shared<LinearGaussianBeliefDynamics>(A, B, Eigen::Vector2d(0.05, -0.02), C, W,
                                                        V);
}

}  // namespace testing
}  // namespace hpomdp
