#pragma once

/// @file
/// HybridBelief B = {b_x, b_q}: a mixture of L Gaussians over the continuous state and a
/// distribution over the modes (paper section 4, eq. (1)).

#include <vector>

#include <Eigen/Core>

namespace hpomdp {

/// A hybrid belief: mixture weights alpha (L), means (L vectors of size n), covariances (L n x n
/// matrices), and mode probabilities b_q (one per mode). Copyable value type; assigning a belief of
/// the same sizes does not allocate.
class HybridBelief {
 public:
  /// Empty belief (0 components).
  HybridBelief() = default;

  /// Zero-initialized belief of the given sizes: L components with weight 1/L, zero means, zero
  /// covariances, uniform mode probabilities. Throws std::invalid_argument for sizes < 1.
  HybridBelief(int num_components, int num_states, int num_modes);

  /// Full constructor; validates with Validate() (throws std::invalid_argument naming the field).
  HybridBelief(Eigen::VectorXd weights, std::vector<Eigen::VectorXd> means,
               std::vector<Eigen::MatrixXd> covariances, Eigen::VectorXd mode_probabilities);

  /// Single Gaussian (L = 1) with the given mode probabilities.
  static HybridBelief Gaussian(Eigen::VectorXd mean, Eigen::MatrixXd covariance,
                               Eigen::VectorXd mode_probabilities);

  /// A mode-conditioned mixture: component l is the belief over the state given that the mode is
  /// component_modes[l] (one Gaussian per mode hypothesis, as the interacting-multiple-model
  /// estimator keeps it), and the mode probabilities are the weights summed per mode. Validated
  /// (throws std::invalid_argument naming the field).
  static HybridBelief ModeConditioned(Eigen::VectorXd weights, std::vector<int> component_modes,
                                      std::vector<Eigen::VectorXd> means,
                                      std::vector<Eigen::MatrixXd> covariances, int num_modes);

  int num_components() const { return static_cast<int>(means_.size()); }
  int num_states() const { return means_.empty() ? 0 : static_cast<int>(means_[0].size()); }
  int num_modes() const { return static_cast<int>(mode_probabilities_.size()); }

  const Eigen::VectorXd& weights() const { return weights_; }
  double weight(int l) const { return weights_(l); }
  const Eigen::VectorXd& mean(int l) const { return means_[l]; }
  const Eigen::MatrixXd& covariance(int l) const { return covariances_[l]; }
  const Eigen::VectorXd& mode_probabilities() const { return mode_probabilities_; }
  /// The mode each component is conditioned on (ModeConditioned), or empty when the components
  /// are not tied to modes.
  const std::vector<int>& component_modes() const { return component_modes_; }
  bool is_mode_conditioned() const { return !component_modes_.empty(); }

  Eigen::VectorXd& mutable_weights() { return weights_; }
  Eigen::VectorXd& mutable_mean(int l) { return means_[l]; }
  Eigen::MatrixXd& mutable_covariance(int l) { return covariances_[l]; }
  Eigen::VectorXd& mutable_mode_probabilities() { return mode_probabilities_; }
  std::vector<int>& mutable_component_modes() { return component_modes_; }

  /// Mean of the mixture sum_l alpha_l mu_l.
  Eigen::VectorXd MixtureMean() const;
  /// The mixture mean into *mean (resized to n; no allocation once it has that size).
  void CalcMixtureMean(Eigen::VectorXd* mean) const;
  /// Covariance of the mixture sum_l alpha_l (Sigma_l + (mu_l - mu)(mu_l - mu)').
  Eigen::MatrixXd MixtureCovariance() const;
  /// Index of the largest mode probability (first on ties).
  int MostLikelyMode() const;
  /// Index of the largest mixture weight (first on ties).
  int MostLikelyComponent() const;

  /// Checks: L >= 1, consistent sizes, finite entries, weights >= 0 summing to 1 (within tol), mode
  /// probabilities >= 0 summing to 1 (within tol), covariances symmetric (relative tol) and
  /// positive semi-definite (smallest eigenvalue >= -tol * scale); for a mode-conditioned belief,
  /// one mode index in [0, Q) per component and mode probabilities equal to the weights summed per
  /// mode (within tol). Throws std::invalid_argument naming the field and component, e.g.
  /// "HybridBelief: covariance 0 is not symmetric".
  void Validate(double tol = 1e-9) const;

 private:
  void ValidateComponentModes(double tol) const;

  Eigen::VectorXd weights_;
  std::vector<Eigen::VectorXd> means_;
  std::vector<Eigen::MatrixXd> covariances_;
  Eigen::VectorXd mode_probabilities_;
  std::vector<int> component_modes_;
};

}  // namespace hpomdp
