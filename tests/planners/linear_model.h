#pragma once

// The 2-D linear-Gaussian system of the direct planner's and the transcription's tests: slightly
// rotating, coupled controls, correlated observation noise.
#include <Eigen/Core>
#include <memory>

#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "hpomdp/planners/linear_gaussian_belief_dynamics.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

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

// The same system as a one-mode hybrid model through HybridBeliefDynamics (the MLO step of
// estimators/, with its exact SecondOrderAutoDiff Hessian): one mode has weight 1, so its belief
// dynamics are those of MakeLinear2d().
inline std::shared_ptr<HybridBeliefDynamics> MakeLinear2dHybrid() {
  const auto lin = MakeLinear2d();
  const HybridModel model(
      2, 2, 2,
      {ModeSpec::Affine("only", lin->A(), lin->B(), lin->c(), lin->C(), Eigen::Vector2d::Zero(),
                        lin->V(), lin->W(), std::nullopt)});
  return std::make_shared<HybridBeliefDynamics>(model);
}

}  // namespace testing
}  // namespace hpomdp
