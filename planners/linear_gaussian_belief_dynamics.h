#pragma once

#include <any>

#include <Eigen/Dense>

#include "hpomdp/planners/belief_dynamics.h"

namespace hpomdp {

/// Single-mode linear-Gaussian belief dynamics under the maximum-likely
/// observation (MLO): x+ = A x + B u + c + v, v ~ N(0, V); z = C x + w,
/// w ~ N(0, W). With the MLO the innovation is zero, so one step is
///   mu+    = A mu + B u + c
///   Sigma- = A Sigma A' + V,  K = Sigma- C' (C Sigma- C' + W)^-1,
///   Sigma+ = (I - K C) Sigma-,
/// the Kalman filter's Riccati recursion. Derivatives are analytic:
/// dSigma+ = G dSigma G' with G = (I - K C) A; second derivatives too (only the covariance
/// block is nonzero): d2Sigma+[D1, D2] = -(I - K C)(P1 H P2 + P2 H P1)(I - K C)' with
/// Pk = A Dk A', H = C' S^-1 C, S = C Sigma- C' + W.
class LinearGaussianBeliefDynamics final : public BeliefDynamics {
 public:
  /// Throws std::invalid_argument naming the matrix when a size disagrees, when
  /// W is not symmetric positive definite or V not symmetric.
  LinearGaussianBeliefDynamics(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::VectorXd c,
                               Eigen::MatrixXd C, Eigen::MatrixXd W, Eigen::MatrixXd V);

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }
  const Eigen::VectorXd& c() const { return c_; }
  const Eigen::MatrixXd& C() const { return C_; }
  const Eigen::MatrixXd& W() const { return W_; }
  const Eigen::MatrixXd& V() const { return V_; }

  /// True: CalcWeightedHessian is the closed form above.
  bool has_exact_hessian() const override { return true; }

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

  // Fills ws->next, ws->mode_weights and the buffers' I - K C.
  void Step(const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& u,
            BeliefDynamicsWorkspace* ws, Buffers* buf) const;

  Eigen::MatrixXd A_, B_;
  Eigen::VectorXd c_;
  Eigen::MatrixXd C_, W_, V_;
};

}  // namespace hpomdp
