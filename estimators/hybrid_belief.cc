#include "hpomdp/estimators/hybrid_belief.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hpomdp {

HybridBelief::HybridBelief(int num_components, int num_states, int num_modes) {
  if (num_components < 1 || num_states < 1 || num_modes < 1) {
    throw std::invalid_argument(
        "HybridBelief: sizes must be >= 1 (components " + std::to_string(num_components) +
        ", states " + std::to_string(num_states) + ", modes " + std::to_string(num_modes) + ")");
  }
  weights_ = Eigen::VectorXd::Constant(num_components, 1.0 / num_components);
  means_.assign(num_components, Eigen::VectorXd::Zero(num_states));
  covariances_.assign(num_components, Eigen::MatrixXd::Zero(num_states, num_states));
  mode_probabilities_ = Eigen::VectorXd::Constant(num_modes, 1.0 / num_modes);
}

HybridBelief::HybridBelief(Eigen::VectorXd weights, std::vector<Eigen::VectorXd> means,
                           std::vector<Eigen::MatrixXd> covariances,
                           Eigen::VectorXd mode_probabilities)
    : weights_(std::move(weights)),
      means_(std::move(means)),
      covariances_(std::move(covariances)),
      mode_probabilities_(std::move(mode_probabilities)) {
  Validate();
}

HybridBelief HybridBelief::Gaussian(Eigen::VectorXd mean, Eigen::MatrixXd covariance,
                                    Eigen::VectorXd mode_probabilities) {
  return HybridBelief(Eigen::VectorXd::Ones(1), {std::move(mean)}, {std::move(covariance)},
                      std::move(mode_probabilities));
}

HybridBelief HybridBelief::ModeConditioned(Eigen::VectorXd weights,
                                           std::vector<int> component_modes,
                                           std::vector<Eigen::VectorXd> means,
                                           std::vector<Eigen::MatrixXd> covariances,
                                           int num_modes) {
  if (num_modes < 1) throw std::invalid_argument("HybridBelief: num_modes must be >= 1");
  HybridBelief b;
  b.weights_ = std::move(weights);
  b.means_ = std::move(means);
  b.covariances_ = std::move(covariances);
  b.component_modes_ = std::move(component_modes);
  b.mode_probabilities_ = Eigen::VectorXd::Zero(num_modes);
  for (std::size_t l = 0; l < b.component_modes_.size(); ++l) {
    const int q = b.component_modes_[l];
    if (q >= 0 && q < num_modes && static_cast<Eigen::Index>(l) < b.weights_.size()) {
      b.mode_probabilities_(q) += b.weights_(static_cast<Eigen::Index>(l));
    }
  }
  b.Validate();
  return b;
}

Eigen::VectorXd HybridBelief::MixtureMean() const {
  Eigen::VectorXd mu;
  CalcMixtureMean(&mu);
  return mu;
}

void HybridBelief::CalcMixtureMean(Eigen::VectorXd* mean) const {
  mean->resize(num_states());
  mean->setZero();
  for (int l = 0; l < num_components(); ++l) *mean += weights_(l) * means_[l];
}

Eigen::MatrixXd HybridBelief::MixtureCovariance() const {
  const Eigen::VectorXd mu = MixtureMean();
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(num_states(), num_states());
  for (int l = 0; l < num_components(); ++l) {
    const Eigen::VectorXd d = means_[l] - mu;
    P += weights_(l) * (covariances_[l] + d * d.transpose());
  }
  return P;
}

int HybridBelief::MostLikelyMode() const {
  if (mode_probabilities_.size() == 0) throw std::logic_error("HybridBelief: no modes");
  Eigen::Index i;
  mode_probabilities_.maxCoeff(&i);
  return static_cast<int>(i);
}

int HybridBelief::MostLikelyComponent() const {
  if (weights_.size() == 0) throw std::logic_error("HybridBelief: no components");
  Eigen::Index i;
  weights_.maxCoeff(&i);
  return static_cast<int>(i);
}

void HybridBelief::Validate(double tol) const {
  const int L = static_cast<int>(weights_.size());
  if (L < 1) throw std::invalid_argument("HybridBelief: no mixture components");
  if (static_cast<int>(means_.size()) != L || static_cast<int>(covariances_.size()) != L) {
    throw std::invalid_argument("HybridBelief: " + std::to_string(L) + " weights but " +
                                std::to_string(means_.size()) + " means and " +
                                std::to_string(covariances_.size()) + " covariances");
  }
  if (!weights_.allFinite() || (weights_.array() < 0.0).any() ||
      std::abs(weights_.sum() - 1.0) > tol * L + 1e-12) {
    throw std::invalid_argument("HybridBelief: weights must be finite, >= 0 and sum to 1 (sum " +
                                std::to_string(weights_.sum()) + ")");
  }
  if (mode_probabilities_.size() < 1 || !mode_probabilities_.allFinite() ||
      (mode_probabilities_.array() < 0.0).any() ||
      std::abs(mode_probabilities_.sum() - 1.0) > tol * mode_probabilities_.size() + 1e-12) {
    throw std::invalid_argument(
        "HybridBelief: mode probabilities must be non-empty, finite, >= 0 and sum to 1 (sum " +
        std::to_string(mode_probabilities_.sum()) + ")");
  }
  ValidateComponentModes(tol);
  const Eigen::Index n = means_[0].size();
  if (n < 1) throw std::invalid_argument("HybridBelief: mean 0 is empty");
  for (int l = 0; l < L; ++l) {
    const std::string id = std::to_string(l);
    if (means_[l].size() != n) {
      throw std::invalid_argument("HybridBelief: mean " + id + " has " +
                                  std::to_string(means_[l].size()) + " entries, expected " +
                                  std::to_string(n));
    }
    const Eigen::MatrixXd& P = covariances_[l];
    if (P.rows() != n || P.cols() != n) {
      throw std::invalid_argument("HybridBelief: covariance " + id + " is " +
                                  std::to_string(P.rows()) + "x" + std::to_string(P.cols()) +
                                  ", expected " + std::to_string(n) + "x" + std::to_string(n));
    }
    if (!means_[l].allFinite() || !P.allFinite()) {
      throw std::invalid_argument("HybridBelief: component " + id + " has a non-finite entry");
    }
    const double scale = std::max(1.0, P.cwiseAbs().maxCoeff());
    if ((P - P.transpose()).cwiseAbs().maxCoeff() > tol * scale) {
      throw std::invalid_argument("HybridBelief: covariance " + id + " is not symmetric");
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P, Eigen::EigenvaluesOnly);
    if (eig.eigenvalues()(0) < -tol * scale) {
      throw std::invalid_argument("HybridBelief: covariance " + id +
                                  " is not positive semi-definite (smallest eigenvalue " +
                                  std::to_string(eig.eigenvalues()(0)) + ")");
    }
  }
}

void HybridBelief::ValidateComponentModes(double tol) const {
  if (component_modes_.empty()) return;
  const int L = num_components(), Q = num_modes();
  if (static_cast<int>(component_modes_.size()) != L) {
    throw std::invalid_argument("HybridBelief: " + std::to_string(component_modes_.size()) +
                                " component modes for " + std::to_string(L) + " components");
  }
  Eigen::VectorXd sums = Eigen::VectorXd::Zero(Q);
  for (int l = 0; l < L; ++l) {
    const int q = component_modes_[l];
    if (q < 0 || q >= Q) {
      throw std::invalid_argument("HybridBelief: component " + std::to_string(l) + "'s mode " +
                                  std::to_string(q) + " is not in [0, " + std::to_string(Q) + ")");
    }
    sums(q) += weights_(l);
  }
  const double off = (sums - mode_probabilities_).cwiseAbs().maxCoeff();
  if (off > tol * L + 1e-12) {
    throw std::invalid_argument(
        "HybridBelief: the mode probabilities differ from the component weights summed per mode "
        "by " +
        std::to_string(off));
  }
}

}  // namespace hpomdp
