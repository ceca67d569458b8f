#pragma once

/// @file
/// One hybrid belief update: prior (eq. (5)), transition matrix (eq. (4)), mode prior, EKF-bank
/// posterior (eq. (6)), mode posterior (eq. (7)) and mixture-weight update. Double precision,
/// model/workspace split.

#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "hpomdp/estimators/filter_math.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/estimators/mode_transition.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of HybridBeliefUpdate.
struct BeliefUpdateOptions {
  TransitionOptions transition;
  /// Which mode weights combine the per-mode EKF posteriors of a component.
  enum class Combine {
    /// p(q | z): b_q_hat[q] N(z; H_q(mu), S_q), normalized. The exact
    /// moments of the mixture posterior; the default.
    kPosteriorModeWeights,
    /// b_q_hat[q], eq. (6) taken literally: a mode that the observation
    /// rules out still pulls the estimate (a precise wall reading of a wall
    /// the robot is not touching). For comparison with the paper.
    kPriorModeWeights,
  };
  Combine combine = Combine::kPosteriorModeWeights;
  /// Hard limits of the state (walls the plant cannot pass), or both empty. With them the mode
  /// masses of eq. (4) are those of each prior component conditioned on the box
  /// (TruncateGaussianToBox on a copy): a Gaussian's mass beyond a wall is an artifact of the
  /// Gaussian form, not contact with the wall, and counting it as contact gives the wall mode's
  /// precise reading weight while the robot is not at the wall (docs/estimators.md). A component
  /// that cannot be conditioned on the box (a degenerate one with no mass in it) keeps its
  /// unconditioned masses (docs/faults.md).
  Eigen::VectorXd domain_lower, domain_upper;
};

class HybridBeliefUpdate;

/// Diagnostics and buffers of one update, sized for one HybridBeliefUpdate and L components; made
/// by HybridBeliefUpdate::MakeWorkspace(L) (a copyable value, e.g. a context's cache entry). After
/// Update() the public members describe the last update; the buffers are private to the update.
class BeliefUpdateWorkspace {
 public:
  HybridBelief prior;                 ///< prior (eq. (5)); its mode probabilities are b_q_hat
  Eigen::VectorXd mode_masses;        ///< Q: mass of the prior mixture in each region
  Eigen::MatrixXd transition_matrix;  ///< Q x Q: eq. (4)
  Eigen::MatrixXd log_likelihoods;    ///< L x Q: log N(z; H_q(mu_l), C_q Sigma_l C_q' + W_q)
  int transition_fallback_rows = 0;   ///< rows of eq. (4) that used the self-loop fallback

  /// Number of components L the workspace was made for.
  int num_components() const { return static_cast<int>(log_likelihoods.rows()); }

 private:
  friend class HybridBeliefUpdate;
  BeliefUpdateWorkspace(int n, int m, int k, int Q, int L, RegionMassWorkspace<double> mass_ws);

  RegionMassWorkspace<double> mass_ws_;
  FilterWorkspace<double> filter_;
  Eigen::VectorXd masses_l_;               // Q: region masses of one component
  Eigen::VectorXd mode_weights_;           // Q: weights of the per-mode posteriors
  Eigen::VectorXd z_hat_;                  // k
  Eigen::MatrixXd F_x_, F_u_, H_;          // Jacobians of a nonlinear mode
  Eigen::LLT<Eigen::MatrixXd> sigma_llt_;  // Cholesky factor of a component's covariance
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> sigma_eig_;  // its fallback (singular Sigma)
  Eigen::MatrixXd sigma_root_;                 // n x n: R with R R' = Sigma (PSD part)
  Eigen::MatrixXd root_map_;                   // n x n: F R
  Eigen::LLT<Eigen::MatrixXd> posterior_llt_;  // PSD check of a mode's posterior
  Eigen::MatrixXd shifted_;                    // n x n: that posterior plus a tolerance
  Eigen::MatrixXd h_post_;                     // k x n: H P of that posterior
  std::vector<Eigen::VectorXd> mode_means_;    // Q: per-mode predicted / updated means
  std::vector<Eigen::MatrixXd> mode_covs_;     // Q: per-mode predicted / updated covariances
  Eigen::VectorXd mean_;                       // n: moment-matched mean
  Eigen::MatrixXd cov_;                        // n x n: moment-matched covariance
  Eigen::MatrixXd joint_;                      // L x Q: joint of component and mode
};

/// The hybrid belief update of paper section 4.1, as a pure function of (belief, u, z).
///
/// - Prior, eq. (5): each component l goes through each mode q by the EKF prediction (mean
/// F_q(mu_l, u),
///   covariance F_x Sigma_l F_x' + V_q); the Q results are combined with the weights b_q and
///   moment-matched into one Gaussian per component, so L stays L.
/// - Transition matrix, eq. (4): mode masses of the prior mixture (sum_l alpha_l m_q(l)), see
///   ModeTransition; with a domain (BeliefUpdateOptions::domain_lower), of the prior conditioned
///   on it. Mode prior b_q_hat = Pi' b_q.
/// - Posterior, eq. (6): per component and mode an EKF update with gain K = P C' S^{-1},
///   S = C P C' + W (Joseph form covariance, symmetric by construction); the per-mode posteriors
///   are combined with weights w_q and moment-matched (covariance = sum_q w_q (P_q + (mu_q -
///   mu)(mu_q - mu)')). Default (BeliefUpdateOptions::combine): w_q = p(q | z) ∝ b_q_hat[q] N_lq,
///   the exact moments of the mixture posterior; option kPriorModeWeights: w_q = b_q_hat[q], eq.
///   (6) literally (a mode the observation rules out, e.g. a precise wall reading away from the
///   wall, still pulls the estimate). MloBeliefStep uses b_q_hat.
/// - Mode posterior, eq. (7), and mixture weights: from the L x Q table of log-likelihoods
///   log N(z; H_q(mu_l), S_lq) (innovation covariance, not the posterior covariance), the joint
///   alpha_l b_q_hat[q] N_lq is normalized in log space (log-sum-exp); b_q = its marginal over l
///   and alpha = its marginal over q. Far-away observations therefore never give 0/0; with L = 1
///   this is exactly eq. (7).
/// Positive semi-definite covariances (V = 0, a coordinate pinned at a wall) are fine. The
/// prediction is in square-root form, (F_x R)(F_x R)' + V_q with R R' = Sigma_l (Cholesky, or for a
/// singular Sigma_l the square root of its PSD part), so that it is PSD by construction even for a
/// Sigma_l that is indefinite by round-off and an F_x of huge entries.
class HybridBeliefUpdate {
 public:
  /// Copies the model. Throws std::invalid_argument for bad options.
  explicit HybridBeliefUpdate(HybridModel model, BeliefUpdateOptions options = {});

  const HybridModel& model() const { return model_; }
  const BeliefUpdateOptions& options() const { return options_; }
  const ModeTransition& transition() const { return transition_; }

  /// Workspace for beliefs with num_components Gaussians.
  BeliefUpdateWorkspace MakeWorkspace(int num_components = 1) const;

  /// Prior, eq. (5), into *prior (same sizes as belief; its mode probabilities are copied from
  /// belief).
  void CalcPrior(const HybridBelief& belief, const Eigen::VectorXd& u, BeliefUpdateWorkspace* ws,
                 HybridBelief* prior) const;

  /// Mode masses of the prior mixture and eq. (4) into ws->mode_masses and ws->transition_matrix;
  /// rng is required (non-null) for the Monte-Carlo estimator and ignored otherwise.
  void CalcTransitionMatrix(const HybridBelief& prior, BeliefUpdateWorkspace* ws,
                            std::mt19937_64* rng = nullptr) const;

  /// Posterior, eqs. (6), (7) and the weights update. `prior`'s mode probabilities are b_q_hat.
  /// Throws std::invalid_argument if z has the wrong size or is not finite.
  void CalcPosterior(const HybridBelief& prior, const Eigen::VectorXd& z, BeliefUpdateWorkspace* ws,
                     HybridBelief* posterior) const;

  /// The whole update: prior, transition matrix, b_q_hat = Pi' b_q, posterior. next may be &belief
  /// (the input is fully read into the workspace before *next is written).
  /// Throws std::invalid_argument on size mismatches (naming the field and sizes) and if the
  /// Monte-Carlo estimator is selected without rng.
  ///
  /// Numerical contract (docs/faults.md): a belief with a non-finite entry, a non-finite u or z
  /// is bad input (std::invalid_argument naming the field); a finite input whose update overflows
  /// or has zero likelihood everywhere gives std::runtime_error. *next is otherwise always finite.
  void Update(const HybridBelief& belief, const Eigen::VectorXd& u, const Eigen::VectorXd& z,
              BeliefUpdateWorkspace* ws, HybridBelief* next, std::mt19937_64* rng = nullptr) const;

  /// The update without a measurement (a sensor dropout): prior (eq. (5)) and mode prior
  /// b_q_hat = Pi' b_q (eq. (4)); no posterior. The mixture weights are kept. Same contract and
  /// aliasing as Update (*next may be &belief).
  void Predict(const HybridBelief& belief, const Eigen::VectorXd& u, BeliefUpdateWorkspace* ws,
               HybridBelief* next, std::mt19937_64* rng = nullptr) const;

 private:
  void CheckBelief(const HybridBelief& belief, const char* what) const;
  // The first non-finite field of a belief ("mean (component 0)"), or empty.
  static std::string NonFiniteField(const HybridBelief& belief);
  // Throws std::runtime_error if the result of an update is not finite.
  static void CheckResult(const HybridBelief& result, const char* what);
  // TruncateGaussianToBox to the domain; false (and *mean, *cov unusable) when the Gaussian has no
  // mass in it.
  bool TruncateInDomain(Eigen::VectorXd* mean, Eigen::MatrixXd* cov) const;
  // Prior, transition matrix and b_q_hat = Pi' b_q into ws->prior.
  void CalcModePrior(const HybridBelief& belief, const Eigen::VectorXd& u,
                     BeliefUpdateWorkspace* ws, std::mt19937_64* rng) const;
  static void EnsureShape(const HybridBelief& like, HybridBelief* out);
  // eq. (5) for one component: every mode with b_q > 0, moment-matched into ws->mean_, ws->cov_.
  void PredictComponent(const Eigen::VectorXd& mu, const Eigen::MatrixXd& Sigma,
                        const Eigen::VectorXd& u, const Eigen::VectorXd& bq,
                        BeliefUpdateWorkspace* ws) const;
  // eq. (6) for component l: the EKF bank, its log-likelihoods and the moment match.
  void UpdateComponent(int l, const Eigen::VectorXd& mu, const Eigen::MatrixXd& Sigma,
                       const Eigen::VectorXd& z, const Eigen::VectorXd& bq_hat,
                       BeliefUpdateWorkspace* ws) const;
  // Innovation and log N(z; H_q(mu), S) of mode q; with `update`, the Joseph update into the bank.
  double UpdateMode(int q, const Eigen::VectorXd& mu, const Eigen::MatrixXd& Sigma,
                    const Eigen::VectorXd& z, bool update, BeliefUpdateWorkspace* ws) const;
  // Throws std::runtime_error naming mode q if its posterior ws->mode_covs_[q] is not what a
  // measurement can give (see UpdateMode).
  void CheckModePosterior(int q, const Eigen::MatrixXd& Sigma, const Eigen::MatrixXd& H,
                          BeliefUpdateWorkspace* ws) const;
  // Weights w_q of component l's per-mode posteriors (BeliefUpdateOptions::combine).
  void CalcCombineWeights(int l, const Eigen::VectorXd& bq_hat, BeliefUpdateWorkspace* ws) const;
  // eq. (7) and the mixture weights from ws->log_likelihoods, in log space.
  void CalcModePosterior(const HybridBelief& prior, BeliefUpdateWorkspace* ws,
                         HybridBelief* posterior) const;

  // Per-mode data copied out of the model once (avoids variant look-ups in the hot loop).
  struct ModeData {
    bool affine_dynamics = false;
    bool affine_observation = false;
    Eigen::MatrixXd A, B, C, V, W;
    Eigen::VectorXd c, d;
  };

  HybridModel model_;
  BeliefUpdateOptions options_;
  ModeTransition transition_;
  std::vector<ModeData> modes_;
};

}  // namespace hpomdp
