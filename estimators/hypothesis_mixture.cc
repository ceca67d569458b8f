#include "hpomdp/estimators/hypothesis_mixture.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hpomdp/estimators/gaussian_truncation.h"

namespace hpomdp {

HypothesisMixture::HypothesisMixture(int num_groups, int slots_per_group, int num_states)
    : num_groups_(num_groups), slots_per_group_(slots_per_group) {
  if (num_groups < 1 || slots_per_group < 1 || num_states < 1) {
    throw std::invalid_argument(
        "HypothesisMixture: sizes must be >= 1 (groups " + std::to_string(num_groups) + ", slots " +
        std::to_string(slots_per_group) + ", states " + std::to_string(num_states) + ")");
  }
  const double inf = std::numeric_limits<double>::infinity();
  Hypothesis empty{0,
                   0,
                   0,
                   0,
                   0.0,
                   Eigen::VectorXd::Zero(num_states),
                   Eigen::MatrixXd::Identity(num_states, num_states),
                   Eigen::VectorXd::Constant(num_states, -inf),
                   Eigen::VectorXd::Constant(num_states, inf)};
  hypotheses_.assign(static_cast<std::size_t>(num_groups) * slots_per_group, empty);
  for (int l = 0; l < num_groups; ++l) hypotheses_[l * slots_per_group].weight = 1.0 / num_groups;
}

void HypothesisMixture::CalcSummary(int num_modes, HybridBelief* summary) const {
  const int K = size(), n = num_states();
  if (summary->num_components() != K || summary->num_states() != n ||
      summary->num_modes() != num_modes || !summary->is_mode_conditioned()) {
    *summary = HybridBelief::ModeConditioned(
        [&] {
          Eigen::VectorXd w = Eigen::VectorXd::Zero(K);
          w(0) = 1.0;
          return w;
        }(),
        std::vector<int>(K, 0), std::vector<Eigen::VectorXd>(K, Eigen::VectorXd::Zero(n)),
        std::vector<Eigen::MatrixXd>(K, Eigen::MatrixXd::Zero(n, n)), num_modes);
  }
  Eigen::VectorXd& b = summary->mutable_mode_probabilities();
  b.setZero();
  for (int c = 0; c < K; ++c) {
    const Hypothesis& h = hypotheses_[c];
    Eigen::VectorXd& mean = summary->mutable_mean(c);
    Eigen::MatrixXd& cov = summary->mutable_covariance(c);
    mean = h.mean;
    cov = h.covariance;
    summary->mutable_weights()(c) = h.weight;
    summary->mutable_component_modes()[c] = h.mode;
    b(h.mode) += h.weight;
    if (!(h.weight > 0.0)) continue;
    bool binds = false;  // a bound within 9 sd cuts off more than 1e-18
    for (Eigen::Index k = 0; k < n && !binds; ++k) {
      const double reach = 9.0 * std::sqrt(std::fmax(h.covariance(k, k), 0.0));
      binds = h.lower(k) > h.mean(k) - reach || h.upper(k) < h.mean(k) + reach;
    }
    if (!binds) continue;
    try {
      TruncateGaussianToBox(h.lower, h.upper, &mean, &cov);
    } catch (const std::runtime_error&) {
      mean = h.mean.cwiseMax(h.lower).cwiseMin(h.upper);  // too ill-conditioned: moved inside
    }
  }
}

void HypothesisMixture::Validate(int num_modes) const {
  const int n = num_states();
  if (size() < 1 || size() != num_groups_ * slots_per_group_) {
    throw std::invalid_argument("HypothesisMixture: " + std::to_string(size()) +
                                " hypotheses for " + std::to_string(num_groups_) + " groups of " +
                                std::to_string(slots_per_group_));
  }
  double total = 0.0;
  for (int c = 0; c < size(); ++c) {
    const Hypothesis& h = hypotheses_[c];
    const std::string id = "HypothesisMixture: hypothesis " + std::to_string(c);
    if (h.mean.size() != n || h.covariance.rows() != n || h.covariance.cols() != n ||
        h.lower.size() != n || h.upper.size() != n) {
      throw std::invalid_argument(id + " has sizes that differ from " + std::to_string(n));
    }
    if (h.mode < 0 || h.mode >= num_modes) {
      throw std::invalid_argument(id + "'s mode " + std::to_string(h.mode) + " is not in [0, " +
                                  std::to_string(num_modes) + ")");
    }
    if (!(h.weight >= 0.0) || !h.mean.allFinite() || !h.covariance.allFinite() ||
        h.lower.hasNaN() || h.upper.hasNaN() || (h.lower.array() > h.upper.array()).any()) {
      throw std::invalid_argument(id +
                                  " has a negative weight, a non-finite entry or a box with "
                                  "lower above upper");
    }
    const double scale = std::fmax(1.0, h.covariance.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(h.covariance, Eigen::EigenvaluesOnly);
    if ((h.covariance - h.covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale ||
        eig.eigenvalues()(0) < -1e-9 * scale) {
      throw std::invalid_argument(id + "'s covariance is not symmetric positive semi-definite");
    }
    total += h.weight;
  }
  if (std::abs(total - 1.0) > 1e-9 * size() + 1e-12) {
    throw std::invalid_argument("HypothesisMixture: weights sum to " + std::to_string(total));
  }
}

}  // namespace hpomdp
