#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "hpomdp/planners/belief_dynamics.h"
#include "hpomdp/planners/direct_planner_options.h"

namespace hpomdp {

class DirectTranscription;

/// The scratch and results of one problem (b0 to goal) of a DirectTranscription, in the project's
/// one workspace shape (docs/design.md): made by DirectTranscription::MakeWorkspace, sized by its
/// own constructor; public members are the outputs and diagnostics of the last call, private
/// members the buffers. A copyable value; one per thread.
class DirectTranscriptionWorkspace {
 public:
  /// The problem: the fixed initial belief b_0 and the goal mean.
  const Eigen::VectorXd& b0() const { return b0_; }
  const Eigen::VectorXd& goal() const { return goal_; }

  /// Phi(b, u) of the last CalcSegment and, if derivatives were asked, its chained Jacobians.
  Eigen::VectorXd segment;
  Eigen::MatrixXd segment_b, segment_u;
  /// Per segment i = 0..M-1, from the last CalcSegments: Phi(b_i, u_i), d Phi / d b_i, d Phi / d
  /// u_i.
  std::vector<Eigen::VectorXd> phi;
  std::vector<Eigen::MatrixXd> phi_b, phi_u;
  /// d^2 (lambda' Phi(b, u)) / d(b, u)^2 of the last CalcSegmentHessian, (nb + m) squared,
  /// variables in the order [b; u].
  Eigen::MatrixXd segment_hessian;
  /// Wall time spent in the belief dynamics, in their derivatives and in the Hessian of the
  /// Lagrangian, summed over calls.
  double dynamics_time_s = 0.0;
  double derivatives_time_s = 0.0;
  double hessian_time_s = 0.0;

 private:
  friend class DirectTranscription;
  DirectTranscriptionWorkspace(const DirectTranscription& problem, const Eigen::VectorXd& b0,
                               const Eigen::VectorXd& goal);

  Eigen::VectorXd b0_, goal_;
  BeliefDynamicsWorkspace step_;
  Eigen::VectorXd error_;
  Eigen::MatrixXd tmp_b_, tmp_u_;
  // Per step of every segment (slot i * steps_per_segment + k): the belief b_k, d b_k / d(b, u) as
  // an (nb + m) square [[db_k/db, db_k/du], [0, I]], the step's Fb and (second-order pass) the
  // Hessians of its outputs; the adjoint, a product, one dense block, a weighted step Hessian.
  std::vector<Eigen::VectorXd> step_b_;
  std::vector<Eigen::MatrixXd> step_J_, step_Fb_;
  std::vector<std::vector<Eigen::MatrixXd>> step_H_;
  Eigen::VectorXd adjoint_, adjoint_tmp_;
  Eigen::MatrixXd HJ_, block_, weighted_;
  // The x whose second-order data fill every slot (valid: the last CalcSegments with derivatives,
  // or FillLagrangianHessian, computed them there), so that the Hessian at the Jacobian's point
  // needs no further dynamics call.
  Eigen::VectorXd second_order_x_;
  bool second_order_valid_ = false;
};

/// The nonlinear program of the direct transcription over M segments (paper
/// appendix A), independent of the solver. Decision variables, segment by
/// segment: x = [u_0, b_1, u_1, b_2, ..., u_{M-1}, b_M] (u_i the control held
/// over segment i, b_{i+1} the knot belief at its end); b_0 is fixed.
/// Constraints g_i = b_{i+1} - Phi(b_i, u_i) = 0, Phi = steps_per_segment steps of the
/// belief dynamics (Jacobians chained through the steps).
/// Objective sum_{i=1..M} e_i' Q e_i + sum_{i=0..M-1} u_i' R u_i + e_M' Q_T e_M
/// + s_M' Lambda s_M, with e_i = mu_i - goal and s_M = vec(Sigma_M).
/// Immutable; all scratch lives in a Workspace.
class DirectTranscription {
 public:
  using Workspace = DirectTranscriptionWorkspace;

  /// Validates the options against the dynamics' sizes; throws
  /// std::invalid_argument naming the option.
  DirectTranscription(std::shared_ptr<const BeliefDynamics> dynamics, DirectPlannerOptions options);

  const BeliefDynamics& dynamics() const { return *dynamics_; }
  const DirectPlannerOptions& options() const { return options_; }
  int num_segments() const { return M_; }
  /// Steps of the belief dynamics per segment, T / M.
  int steps_per_segment() const { return steps_per_segment_; }
  int num_variables() const { return M_ * (m_ + nb_); }
  int num_constraints() const { return M_ * nb_; }
  /// Nonzeros of the constraint Jacobian: M (nb m + nb) + (M - 1) nb^2.
  int jacobian_nonzeros() const { return M_ * (nb_ * m_ + nb_) + (M_ - 1) * nb_ * nb_; }
  /// Index in x of u_i (i = 0..M-1) and of knot belief b_i (i = 1..M).
  int control_index(int i) const { return i * (m_ + nb_); }
  int knot_index(int i) const { return (i - 1) * (m_ + nb_) + m_; }

  /// Makes the scratch for planning from b0 to goal (sizes checked, throws
  /// std::invalid_argument).
  Workspace MakeWorkspace(const Eigen::VectorXd& b0, const Eigen::VectorXd& goal) const;

  /// Variable bounds: controls, knot means (the domain), knot variances >= 0
  /// (Ipopt keeps trial points strictly inside bounds, so the dynamics never
  /// see a negative variance); off-diagonal covariance entries unbounded,
  /// given as +-2e19, beyond Ipopt's infinity).
  void CalcBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;

  double CalcObjective(const double* x, Workspace* ws) const;
  void CalcObjectiveGradient(const double* x, Workspace* ws, double* grad) const;

  /// Phi(b, u) into ws->segment and, with derivatives, its chained Jacobians into ws->segment_b,
  /// ws->segment_u.
  void CalcSegment(const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::Ref<const Eigen::VectorXd>& u, bool derivatives,
                   Workspace* ws) const;

  /// Fills ws->phi (and with derivatives ws->phi_b, ws->phi_u) for every
  /// segment at x, adding the time spent to ws's counters. Exceptions of the
  /// belief dynamics pass through. With derivatives, the kSecondOrder Hessian and exact dynamics
  /// the steps are BeliefDynamics::CalcSecondOrder passes, kept in ws, so that
  /// FillLagrangianHessian at the same x (Ipopt evaluates the Jacobian and then the Hessian at
  /// each iterate) only sums them (their time counts as derivatives).
  void CalcSegments(const double* x, bool derivatives, Workspace* ws) const;

  /// g from the segment values last computed by CalcSegments at the same x.
  void FillConstraints(const double* x, const Workspace& ws, double* g) const;
  /// Row and column of each Jacobian nonzero (C style), in FillJacobian's order.
  void JacobianStructure(int* rows, int* cols) const;
  /// Jacobian values from the derivatives last computed by CalcSegments.
  void FillJacobian(const Workspace& ws, double* values) const;

  /// Nonzeros of the objective's Hessian, lower triangle: per segment the R
  /// block and the knot mean's Q block (Q + Q_T at the end), and the final
  /// covariance's Lambda block.
  int hessian_nonzeros() const;
  /// Row and column (row >= column) of each Hessian nonzero.
  void HessianStructure(int* rows, int* cols) const;
  /// obj_factor times the objective's exact Hessian, in HessianStructure's order.
  void FillObjectiveHessian(double obj_factor, double* values) const;

  /// d^2 (lambda' Phi(b, u)) / d(b, u)^2 into ws->segment_hessian: the segment map's steps
  /// forward (their Jacobians chained), then backward with the adjoint a_d = lambda,
  /// a_k = Fb_k' a_{k+1}: sum_k J_k' [d^2 (a_{k+1}' f)(b_k, u)] J_k, J_k = d(b_k, u) / d(b, u).
  /// The step's second derivatives: with exact dynamics (BeliefDynamics::has_exact_hessian) the
  /// forward pass is BeliefDynamics::CalcSecondOrder, one call per step, and the backward pass sums
  /// its output Hessians; otherwise CalcDiff forward and CalcWeightedHessian backward.
  void CalcSegmentHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                          const Eigen::Ref<const Eigen::VectorXd>& u,
                          const Eigen::Ref<const Eigen::VectorXd>& lambda, Workspace* ws) const;

  /// Nonzeros of the Hessian of the Lagrangian, lower triangle: u_0's m x m block, per segment
  /// i = 1..M-1 the dense (nb + m) block of [b_i; u_i] (contiguous in x), b_M's nb x nb block.
  int lagrangian_hessian_nonzeros() const;
  /// Row and column (row >= column) of each nonzero, in FillLagrangianHessian's order.
  void LagrangianHessianStructure(int* rows, int* cols) const;
  /// Ipopt's Hessian of the Lagrangian at x: obj_factor times the objective's Hessian plus
  /// sum_i lambda_i' d^2 g_i = -sum_i d^2 (lambda_i' Phi(b_i, u_i)) (lambda: num_constraints(),
  /// segment by segment as g). Adds its time to ws->hessian_time_s; exceptions of the belief
  /// dynamics pass through.
  void FillLagrangianHessian(const double* x, double obj_factor, const double* lambda,
                             Workspace* ws, double* values) const;

 private:
  // True when the Jacobian pass also computes the second-order data (kSecondOrder, exact).
  bool shares_second_order_pass() const;
  // The second-order forward pass of one segment: slots slot .. slot + d - 1 of ws, ws->segment
  // and its Jacobians ws->segment_b, ws->segment_u.
  void ForwardSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                          const Eigen::Ref<const Eigen::VectorXd>& u, int slot,
                          Workspace* ws) const;
  // The backward pass from the slots of one segment into ws->segment_hessian.
  void BackwardSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& lambda, int slot,
                           Workspace* ws) const;
  bool SecondOrderDataAt(const double* x, const Workspace& ws) const;

  std::shared_ptr<const BeliefDynamics> dynamics_;
  DirectPlannerOptions options_;
  int n_, m_, nb_, M_, steps_per_segment_;
  Eigen::MatrixXd Q_T_;         // n x n
  Eigen::MatrixXd Lambda_tri_;  // weight on the covariance part of the belief vector
};

}  // namespace hpomdp
