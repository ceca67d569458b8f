#pragma once

#include <any>
#include <string>
#include <vector>

#include "hpomdp/estimators/mlo_belief_step.h"
#include "hpomdp/planners/belief_dynamics.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Hybrid belief dynamics for planning: the estimators' maximum-likely
/// observation step (MloBeliefStep: affine modes, one Gaussian, eqs. (4)-(7))
/// over the planner's belief vector [mu; lower triangle of Sigma]. Values come
/// from the double instantiation; Jacobians from the AutoDiff instantiation
/// seeded with the nb + m input directions (exact to round-off, needs
/// nb + m <= 32). ws->mode_weights is the mode posterior of eq. (7) after the
/// step; CalcModeWeights(b) is the region masses of N(mu, Sigma), the b_q the
/// step itself uses for belief b. CalcSecondOrder (and CalcWeightedHessian, a sum
/// of its output Hessians) is exact: one pass of the SecondOrderAutoDiff
/// instantiation (value, gradient and Hessian of every output) when nb + m <= 8
/// (kMaxSecondOrderDirections; the walled model has 7), else the forward
/// differences of the base class.
class HybridBeliefDynamics final : public BeliefDynamics {
 public:
  /// Throws std::invalid_argument for a nonlinear mode (from MloBeliefStep) or
  /// when n + n(n+1)/2 + m exceeds 32 AutoDiff directions.
  explicit HybridBeliefDynamics(const HybridModel& model, MloOptions options = {});

  const MloBeliefStep& step() const { return step_; }
  std::string mode_name(int q) const override;
  /// True when nb + m <= kMaxSecondOrderDirections (the exact second-order pass).
  bool has_exact_hessian() const override;

 private:
  struct Buffers;

  std::any DoMakeBuffers() const override;
  void DoCalc(const Eigen::Ref<const Eigen::VectorXd>& b,
              const Eigen::Ref<const Eigen::VectorXd>& u,
              BeliefDynamicsWorkspace* ws) const override;
  void DoCalcDiff(const Eigen::Ref<const Eigen::VectorXd>& b,
                  const Eigen::Ref<const Eigen::VectorXd>& u,
                  BeliefDynamicsWorkspace* ws) const override;
  void DoCalcModeWeights(const Eigen::Ref<const Eigen::VectorXd>& b,
                         Eigen::VectorXd* w) const override;
  void DoCalcWeightedHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                             const Eigen::Ref<const Eigen::VectorXd>& u,
                             const Eigen::Ref<const Eigen::VectorXd>& w,
                             BeliefDynamicsWorkspace* ws) const override;
  void DoCalcSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                         const Eigen::Ref<const Eigen::VectorXd>& u,
                         BeliefDynamicsWorkspace* ws) const override;

  MloBeliefStep step_;
  std::vector<std::string> mode_names_;
};

}  // namespace hpomdp
