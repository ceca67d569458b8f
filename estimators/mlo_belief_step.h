#pragma once

/// @file
/// One step of the hybrid belief dynamics under the maximum-likely observation (MLO), for planning.
/// Templated on the scalar (double and AutoDiff instantiated), affine modes, one Gaussian (L = 1).

#include <Eigen/Core>

#include "hpomdp/framework/math/autodiff.h"
#include "hpomdp/estimators/gaussian_region_mass.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"
#include "hpomdp/estimators/mode_transition.h"

namespace hpomdp {

/// Options of MloBeliefStep. The estimator must be deterministic: kExact (default, smooth, exact for the
/// box guards of the walled domain) or kFixedSamples; kMonteCarlo is rejected.
struct MloOptions {
  TransitionOptions transition;
};

/// Buffers and outputs of MloBeliefStep::Calc for one scalar type (made once, sized for the model).
template <class Scalar>
struct MloWorkspace {
  // ---- outputs of the last Calc ----
  VectorX<Scalar> next_mean;             ///< n: posterior mean
  MatrixX<Scalar> next_covariance;       ///< n x n: posterior covariance (symmetric)
  VectorX<Scalar> mode_weights;          ///< Q: b_q = region masses of the input N(mean, cov)
  VectorX<Scalar> mode_prior;            ///< Q: b_q_hat = Pi' b_q
  VectorX<Scalar> mode_posterior;        ///< Q: eq. (7) under z = expected z
  VectorX<Scalar> expected_observation;  ///< k: z = sum_q b_q_hat[q] (C_q mu_hat + d_q)
  MatrixX<Scalar> transition_matrix;     ///< Q x Q: eq. (4) on the prior
  VectorX<Scalar> prior_mean;            ///< n: eq. (5)
  MatrixX<Scalar> prior_covariance;      ///< n x n: eq. (5)

  // ---- model data cast to Scalar, and internal buffers ----
  VectorX<Scalar> in_mean, in_u;         // inputs with coherent derivative sizes
  MatrixX<Scalar> in_cov;
  int derivative_size = 0;               // derivative size the model data were made coherent with
  std::vector<MatrixX<Scalar>> A, B, C, V, W;  // per mode
  std::vector<VectorX<Scalar>> c, d;
  RegionMassWorkspace<Scalar> mass_ws;
  VectorX<Scalar> prior_masses, log_lik;
  std::vector<VectorX<Scalar>> mean_q;   // per mode
  std::vector<MatrixX<Scalar>> cov_q;    // per mode
  VectorX<Scalar> tmp_n, tmp_k, innov;
  MatrixX<Scalar> tmp_nn, tmp_kn, tmp_nk, S, S_chol, K, IKC;
};

/// MLO belief step: input N(mean, cov) and control u; the mode weights follow from the Gaussian itself
/// (b_q = mass in region(q), estimator (a) or (b)); then prior (eq. (5), moment-matched), transition
/// matrix (eq. (4)) on the prior, b_q_hat = Pi' b_q, z = expected observation, EKF-bank posterior
/// (eq. (6), Joseph form, moment-matched with weights b_q_hat) and mode posterior (eq. (7)).
/// Immutable; one object can serve many workspaces on several threads.
class MloBeliefStep {
 public:
  /// Copies what it needs from the model. Throws std::invalid_argument "planning supports affine modes
  /// only: mode '<name>' is nonlinear" for a nonlinear mode, and for kMonteCarlo.
  explicit MloBeliefStep(const HybridModel& model, MloOptions options = {});

  int num_states() const { return n_; }
  int num_inputs() const { return m_; }
  int num_outputs() const { return k_; }
  int num_modes() const { return num_modes_; }
  const MloOptions& options() const { return options_; }
  const ModeTransition& transition() const { return transition_; }

  /// Workspace with the model data cast to Scalar (double or AutoDiff).
  template <class Scalar>
  MloWorkspace<Scalar> MakeWorkspace() const;

  /// One MLO step; outputs in ws. mean (n), cov (n x n, symmetric PSD), u (m). Sizes are checked
  /// (std::invalid_argument). With AutoDiff the derivatives of the inputs (at most 32 directions)
  /// propagate to every output. Nothing is allocated for double; for AutoDiff nothing either (the
  /// derivative vectors live inline).
  template <class Scalar>
  void Calc(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov, const VectorX<Scalar>& u,
            MloWorkspace<Scalar>* ws) const;

 private:
  HybridModel model_;
  MloOptions options_;
  ModeTransition transition_;
  int n_{0}, m_{0}, k_{0}, num_modes_{0};
};

}  // namespace hpomdp
