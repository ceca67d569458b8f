#pragma once

/// @file
/// One step of the hybrid belief dynamics under the maximum-likely observation (MLO), for planning.
/// Templated on the scalar (double, AutoDiff and SecondOrderAutoDiff instantiated: values, exact
/// Jacobians, exact Hessians), affine modes, one Gaussian (L = 1).

#include <vector>

#include <Eigen/Core>

#include "hpomdp/estimators/filter_math.h"
#include "hpomdp/estimators/gaussian_region_mass.h"
#include "hpomdp/estimators/mode_transition.h"
#include "hpomdp/framework/math/autodiff.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of MloBeliefStep. The estimator must be deterministic: kExact (default, smooth, exact
/// for the box guards of the walled domain) or kFixedSamples; kMonteCarlo is rejected.
struct MloOptions {
  TransitionOptions transition;
};

class MloBeliefStep;

/// Outputs of MloBeliefStep::Calc for one scalar type (double, AutoDiff or SecondOrderAutoDiff),
/// and its private buffers (the model data cast to Scalar, the per-mode bank); made by
/// MloBeliefStep::MakeWorkspace<Scalar>() and sized there, a copyable value. After Calc the public
/// members describe the last step.
template <class Scalar>
class MloWorkspace {
 public:
  VectorX<Scalar> next_mean;             ///< n: posterior mean
  MatrixX<Scalar> next_covariance;       ///< n x n: posterior covariance (symmetric)
  VectorX<Scalar> mode_weights;          ///< Q: b_q = region masses of the input N(mean, cov)
  VectorX<Scalar> mode_prior;            ///< Q: b_q_hat = Pi' b_q
  VectorX<Scalar> mode_posterior;        ///< Q: eq. (7) under z = expected z
  VectorX<Scalar> expected_observation;  ///< k: z = sum_q b_q_hat[q] (C_q mu_hat + d_q)
  MatrixX<Scalar> transition_matrix;     ///< Q x Q: eq. (4) on the prior
  VectorX<Scalar> prior_mean;            ///< n: eq. (5)
  MatrixX<Scalar> prior_covariance;      ///< n x n: eq. (5)

 private:
  friend class MloBeliefStep;
  MloWorkspace(const HybridModel& model, RegionMassWorkspace<Scalar> mass_ws);

  VectorX<Scalar> in_mean_, in_u_;  // inputs with coherent derivative sizes
  MatrixX<Scalar> in_cov_;
  int derivative_size_ = 0;  // derivative size the model data were made coherent with
  std::vector<MatrixX<Scalar>> A_, B_, C_, V_, W_;  // per mode
  std::vector<VectorX<Scalar>> c_, d_;
  RegionMassWorkspace<Scalar> mass_ws_;
  FilterWorkspace<Scalar> filter_;
  VectorX<Scalar> prior_masses_, log_lik_, z_q_;  // Q, Q, k
  std::vector<VectorX<Scalar>> mean_q_;           // per mode
  std::vector<MatrixX<Scalar>> cov_q_;            // per mode
};

/// MLO belief step: input N(mean, cov) and control u; the mode weights follow from the Gaussian
/// itself (b_q = mass in region(q), estimator (a) or (b)); then prior (eq. (5), moment-matched),
/// transition matrix (eq. (4)) on the prior, b_q_hat = Pi' b_q, z = expected observation, EKF-bank
/// posterior (eq. (6), Joseph form, moment-matched with weights b_q_hat) and mode posterior (eq.
/// (7)). Immutable; one object can serve many workspaces on several threads.
class MloBeliefStep {
 public:
  /// Copies what it needs from the model. Throws std::invalid_argument "planning supports affine
  /// modes only: mode '<name>' is nonlinear" for a nonlinear mode, and for kMonteCarlo.
  explicit MloBeliefStep(const HybridModel& model, MloOptions options = {});

  int num_states() const { return n_; }
  int num_inputs() const { return m_; }
  int num_outputs() const { return k_; }
  int num_modes() const { return num_modes_; }
  const MloOptions& options() const { return options_; }
  const ModeTransition& transition() const { return transition_; }

  /// Workspace with the model data cast to Scalar (double, AutoDiff or SecondOrderAutoDiff).
  template <class Scalar>
  MloWorkspace<Scalar> MakeWorkspace() const;

  /// One MLO step; outputs in ws. mean (n), cov (n x n, symmetric PSD), u (m). Sizes are checked
  /// (std::invalid_argument). With AutoDiff the derivatives of the inputs (at most 32 directions)
  /// propagate to every output; with SecondOrderAutoDiff the first and second derivatives (at most
  /// 8 directions). Nothing is allocated for any of the three (derivatives live inline). Throws
  /// std::runtime_error when a mode's innovation covariance is not positive definite, and when a
  /// mode's update "lost all precision": its mean is not finite or a variance leaves [0, the
  /// prior's] by more than 1e-6 of the prior's scale (a covariance too ill-conditioned or too large
  /// for double precision); the direct planner takes either as a failed evaluation.
  template <class Scalar>
  void Calc(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov, const VectorX<Scalar>& u,
            MloWorkspace<Scalar>* ws) const;

 private:
  // Copies the inputs into ws with one derivative size, and gives the model data that size.
  template <class Scalar>
  void MakeCoherent(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                    const VectorX<Scalar>& u, MloWorkspace<Scalar>* ws) const;
  // eq. (5): every mode with b_q != 0, moment-matched into ws->prior_mean, ws->prior_covariance.
  template <class Scalar>
  void CalcPrior(MloWorkspace<Scalar>* ws) const;
  // eq. (4) on the prior and b_q_hat = Pi' b_q, normalized.
  template <class Scalar>
  void CalcModePrior(MloWorkspace<Scalar>* ws) const;
  // Expected observation and the EKF bank of eq. (6); returns the largest log-likelihood of a mode
  // with b_q_hat > 0 (for eq. (7)).
  template <class Scalar>
  double CalcPosterior(MloWorkspace<Scalar>* ws) const;
  // What mode q's update can give: a finite mean and variances between 0 and the prior's (to
  // tol, 1e-6 of the prior's scale, computed once per step); else std::runtime_error "... lost
  // all precision ...".
  template <class Scalar>
  void CheckModePosterior(int q, double tol, const MloWorkspace<Scalar>& ws) const;
  // eq. (7): b_q ∝ b_q_hat[q] N(z; ...), normalized after subtracting max_ll.
  template <class Scalar>
  void CalcModePosterior(double max_ll, MloWorkspace<Scalar>* ws) const;

  HybridModel model_;
  MloOptions options_;
  ModeTransition transition_;
  int n_{0}, m_{0}, k_{0}, num_modes_{0};
};

}  // namespace hpomdp
