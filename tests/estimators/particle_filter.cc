#include "tests/estimators/particle_filter.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "hpomdp/framework/math/cholesky.h"
#include "hpomdp/systems/random_source.h"

namespace hpomdp::testing {
namespace {

// The weighted particles' moments and mode probabilities (weights normalized; modes[i] is the
// mode of particle i).
ReferenceBelief Moments(const HybridModel& model, const std::vector<Eigen::VectorXd>& particles,
                        const std::vector<int>& modes, const Eigen::VectorXd& weights) {
  const int n = model.num_states();
  ReferenceBelief belief{Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n),
                         Eigen::VectorXd::Zero(model.num_modes())};
  for (size_t i = 0; i < particles.size(); ++i) {
    belief.mean += weights(i) * particles[i];
    belief.mode_probabilities(modes[i]) += weights(i);
  }
  Eigen::VectorXd d(n);
  for (size_t i = 0; i < particles.size(); ++i) {
    d = particles[i] - belief.mean;
    belief.covariance.noalias() += (weights(i) * d) * d.transpose();
  }
  return belief;
}

// Systematic resampling: one uniform u in [0, 1/N), the particles at u + j/N of the weights'
// cumulative sum.
void ResampleSystematic(const Eigen::VectorXd& weights, std::mt19937_64* rng,
                        std::vector<Eigen::VectorXd>* particles, std::vector<int>* modes) {
  const int N = static_cast<int>(particles->size());
  const double u = DrawUniform53(rng) / N;
  std::vector<Eigen::VectorXd> resampled;
  std::vector<int> resampled_modes;
  resampled.reserve(N);
  double cumulative = weights(0);
  int i = 0;
  for (int j = 0; j < N; ++j) {
    const double target = u + static_cast<double>(j) / N;
    while (cumulative < target && i < N - 1) cumulative += weights(++i);
    resampled.push_back((*particles)[i]);
    resampled_modes.push_back((*modes)[i]);
  }
  particles->swap(resampled);
  modes->swap(resampled_modes);
}

}  // namespace

ParticleFilter::ParticleFilter(HybridModel model, Eigen::VectorXd domain_lower,
                               Eigen::VectorXd domain_upper, Eigen::VectorXd prior_mean,
                               Eigen::MatrixXd prior_covariance, ParticleFilterOptions options)
    : model_(std::move(model)),
      domain_lower_(std::move(domain_lower)),
      domain_upper_(std::move(domain_upper)),
      prior_mean_(std::move(prior_mean)),
      options_(options) {
  const int n = model_.num_states();
  if (domain_lower_.size() != domain_upper_.size() ||
      (domain_lower_.size() != 0 && domain_lower_.size() != n)) {
    throw std::invalid_argument("ParticleFilter: domain_lower and domain_upper must both have " +
                                std::to_string(n) + " entries or both be empty");
  }
  if (prior_mean_.size() != n || prior_covariance.rows() != n || prior_covariance.cols() != n) {
    throw std::invalid_argument("ParticleFilter: the prior must have a mean of size " +
                                std::to_string(n) + " and an n x n covariance");
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(prior_covariance);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("ParticleFilter: the prior covariance is not positive definite");
  }
  if (options_.num_particles < 2 || !(options_.resample_below >= 0) ||
      !(options_.resample_below <= 1)) {
    throw std::invalid_argument(
        "ParticleFilter: options need num_particles >= 2 and resample_below in [0, 1]");
  }
  prior_factor_ = llt.matrixL();
  for (int q = 0; q < model_.num_modes(); ++q) {
    const Eigen::MatrixXd& W = model_.mode(q).W;
    noise_factors_.push_back(CovarianceFactor(model_.mode(q).V));
    observation_precisions_.push_back(W.inverse());
    observation_log_norms_.push_back(-0.5 * std::log((2.0 * std::numbers::pi * W).determinant()));
  }
}

bool ParticleFilter::InDomain(const Eigen::VectorXd& x) const {
  if (domain_lower_.size() == 0) return true;
  return (x.array() >= domain_lower_.array()).all() && (x.array() <= domain_upper_.array()).all();
}

std::vector<Eigen::VectorXd> ParticleFilter::DrawStarts(std::mt19937_64* rng) const {
  const int N = options_.num_particles;
  std::vector<Eigen::VectorXd> starts;
  Eigen::VectorXd xi(model_.num_states());
  for (long attempt = 0; static_cast<int>(starts.size()) < N; ++attempt) {
    if (attempt >= 1000L * N) {
      throw std::runtime_error(
          "ParticleFilter: fewer than 1 in 1000 draws of the prior fall in "
          "the domain");
    }
    DrawStandardNormals(rng, xi);
    Eigen::VectorXd x = prior_mean_ + prior_factor_ * xi;
    if (InDomain(x)) starts.push_back(std::move(x));
  }
  return starts;
}

std::vector<ParticleFilterStep> ParticleFilter::Run(
    const std::vector<Eigen::VectorXd>& controls, const std::vector<Eigen::VectorXd>& measurements,
    std::mt19937_64* rng) const {
  if (controls.size() != measurements.size()) {
    throw std::invalid_argument("ParticleFilter::Run: " + std::to_string(controls.size()) +
                                " controls and " + std::to_string(measurements.size()) +
                                " measurements; one of each per step is needed");
  }
  const int N = options_.num_particles;
  std::vector<Eigen::VectorXd> particles = DrawStarts(rng);
  std::vector<int> modes;
  for (const Eigen::VectorXd& x : particles) modes.push_back(model_.ActiveMode(x));
  Eigen::VectorXd log_w = Eigen::VectorXd::Zero(N), w = Eigen::VectorXd::Constant(N, 1.0 / N);
  std::vector<ParticleFilterStep> steps = {
      {Moments(model_, particles, modes, w), static_cast<double>(N), false}};
  Eigen::VectorXd next(model_.num_states()), xi(model_.num_states()), h, r;
  for (size_t t = 0; t < controls.size(); ++t) {
    if (controls[t].size() != model_.num_inputs() ||
        measurements[t].size() != model_.num_outputs()) {
      throw std::invalid_argument("ParticleFilter::Run: control or measurement " +
                                  std::to_string(t) + " has the wrong size");
    }
    for (int i = 0; i < N; ++i) {
      Eigen::VectorXd& x = particles[i];
      const int q = modes[i];
      model_.CalcDynamics(q, x, controls[t], &next);
      DrawStandardNormals(rng, xi);
      next.noalias() += noise_factors_[q] * xi;
      if (domain_lower_.size()) {
        x = next.cwiseMax(domain_lower_).cwiseMin(domain_upper_);
      } else {
        x = next;
      }
      modes[i] = model_.ActiveMode(x);
      model_.CalcObservation(modes[i], x, &h);
      r = measurements[t] - h;
      log_w(i) +=
          observation_log_norms_[modes[i]] - 0.5 * r.dot(observation_precisions_[modes[i]] * r);
    }
    w = (log_w.array() - log_w.maxCoeff()).exp();
    const double sum = w.sum();
    if (!(sum > 0) || !std::isfinite(sum)) {
      throw std::runtime_error("ParticleFilter: every particle has likelihood 0 at step " +
                               std::to_string(t + 1));
    }
    w /= sum;
    ParticleFilterStep step{Moments(model_, particles, modes, w), 1.0 / w.squaredNorm(), false};
    if (step.effective_sample_size < options_.resample_below * N) {
      ResampleSystematic(w, rng, &particles, &modes);
      log_w.setZero();
      step.resampled = true;
    } else {
      log_w = w.array().log();
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

}  // namespace hpomdp::testing
