#include "tests/estimators/particle_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/framework/math/cholesky.h"
#include "hpomdp/systems/random_source.h"
#include "tests/estimators/exact_posterior.h"
#include "tests/estimators/scripted_sequences.h"
#include "tests/estimators/textbook_kalman.h"

namespace hpomdp::testing {
namespace {

// Measurements of a path from x0 with the plant's semantics (process noise included), from `seed`.
std::vector<Eigen::VectorXd> Measurements(const HybridModel& model, const Eigen::VectorXd& lo,
                                          const Eigen::VectorXd& hi, Eigen::VectorXd x,
                                          const std::vector<Eigen::VectorXd>& controls,
                                          uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> z;
  Eigen::VectorXd next, v(model.num_states()), w(model.num_outputs()), h;
  for (const Eigen::VectorXd& u : controls) {
    const int q = model.ActiveMode(x);
    model.CalcDynamics(q, x, u, &next);
    DrawStandardNormals(&rng, v);
    next += CovarianceFactor(model.mode(q).V) * v;
    x = lo.size() ? Eigen::VectorXd(next.cwiseMax(lo).cwiseMin(hi)) : next;
    const int q_next = model.ActiveMode(x);
    model.CalcObservation(q_next, x, &h);
    DrawStandardNormals(&rng, w);
    z.push_back(h + Eigen::LLT<Eigen::MatrixXd>(model.mode(q_next).W).matrixL() * w);
  }
  return z;
}

// R independent runs of the filter (seeds 1..R); per step, the largest distance of the runs'
// average mean, variances and mode probabilities from the reference's, in standard errors of the
// average (the runs' spread over sqrt(R)), and the largest plain difference.
struct Agreement {
  double standard_errors = 0.0;
  double difference = 0.0;
};

Agreement CompareRuns(const ParticleFilter& filter, const std::vector<Eigen::VectorXd>& controls,
                      const std::vector<Eigen::VectorXd>& z,
                      const std::vector<ReferenceBelief>& reference, int runs) {
  std::vector<std::vector<Eigen::VectorXd>> values(reference.size());  // [step][run]
  const auto flatten = [](const ReferenceBelief& b) {
    Eigen::VectorXd v(b.mean.size() * 2 + b.mode_probabilities.size());
    v << b.mean, b.covariance.diagonal(), b.mode_probabilities;
    return v;
  };
  for (int run = 1; run <= runs; ++run) {
    std::mt19937_64 rng(run);
    const std::vector<ParticleFilterStep> steps = filter.Run(controls, z, &rng);
    for (size_t t = 0; t < steps.size(); ++t) values[t].push_back(flatten(steps[t].belief));
  }
  Agreement agreement;
  for (size_t t = 0; t < reference.size(); ++t) {
    Eigen::VectorXd average = Eigen::VectorXd::Zero(values[t][0].size());
    for (const Eigen::VectorXd& v : values[t]) average += v / runs;
    Eigen::VectorXd spread = Eigen::VectorXd::Zero(average.size());
    for (const Eigen::VectorXd& v : values[t]) spread += (v - average).cwiseAbs2() / (runs - 1);
    const Eigen::VectorXd error = (average - flatten(reference[t])).cwiseAbs();
    // Round-off (1e-9) is the floor of the standard error: a variance pinned at a wall is 0 in
    // the exact posterior and 1e-28 in the particles.
    const Eigen::VectorXd se = (spread / runs).cwiseSqrt().cwiseMax(1e-9);
    for (Eigen::Index i = 0; i < error.size(); ++i) {
      agreement.difference = std::max(agreement.difference, error(i));
      agreement.standard_errors = std::max(agreement.standard_errors, error(i) / se(i));
    }
  }
  return agreement;
}

TEST(ParticleFilterTest, IsDeterministicForASeed) {
  const ScriptedSequence s =
      FindScriptedSequence("noisy walled: push into the left wall hard, then slide down");
  const ParticleFilter filter(s.model, s.domain_lower, s.domain_upper, s.start_mean,
                              s.start_covariance, {500, 0.5});
  const std::vector<Eigen::VectorXd> z =
      Measurements(s.model, s.domain_lower, s.domain_upper, s.start_mean, s.controls, 5);
  std::mt19937_64 a(9), b(9), c(10);
  const auto first = filter.Run(s.controls, z, &a), second = filter.Run(s.controls, z, &b),
             other = filter.Run(s.controls, z, &c);
  bool resampled = false;
  for (size_t t = 0; t < first.size(); ++t) {
    EXPECT_EQ(first[t].belief.mean, second[t].belief.mean) << "step " << t;
    EXPECT_EQ(first[t].belief.covariance, second[t].belief.covariance) << "step " << t;
    EXPECT_EQ(first[t].effective_sample_size, second[t].effective_sample_size) << "step " << t;
    resampled = resampled || first[t].resampled;
  }
  EXPECT_TRUE(resampled);
  EXPECT_NE(first.back().belief.mean, other.back().belief.mean);
}

// Without process noise, on a push into the wall: 40 runs of 2000 particles average to the exact
// posterior within their Monte-Carlo error.
TEST(ParticleFilterTest, AgreesWithTheExactPosteriorWithoutProcessNoise) {
  for (const char* name :
       {"1-D: push into the wall gently", "walled: push into the bottom wall, then slide left"}) {
    const ScriptedSequence s = FindScriptedSequence(name);
    const std::vector<Eigen::VectorXd> z =
        Measurements(s.model, s.domain_lower, s.domain_upper, s.start_mean, s.controls, 21);
    std::vector<ReferenceBelief> exact;
    for (const ExactPosteriorStep& step :
         ExactPosterior(s.model, s.domain_lower, s.domain_upper, s.start_mean, s.start_covariance)
             .Run(s.controls, z)) {
      exact.push_back(step.belief);
    }
    const ParticleFilter filter(s.model, s.domain_lower, s.domain_upper, s.start_mean,
                                s.start_covariance, {2000, 0.5});
    const Agreement a = CompareRuns(filter, s.controls, z, exact, 40);
    std::cout << name << ": largest distance to the exact posterior " << a.standard_errors
              << " standard errors (" << a.difference << ")\n";
    EXPECT_LT(a.standard_errors, 4.5) << name;
  }
}

// One mode with correlated process noise, no walls: the textbook Kalman filter.
TEST(ParticleFilterTest, AgreesWithTheKalmanFilterWithProcessNoise) {
  LinearGaussianModel s{Eigen::Matrix2d::Identity(),
                        Eigen::Matrix2d::Identity(),
                        Eigen::Vector2d::Zero(),
                        Eigen::Matrix2d{{1.0, 0.3}, {0.0, 1.0}},
                        Eigen::Vector2d::Zero(),
                        Eigen::Matrix2d{{0.2, 0.05}, {0.05, 0.1}},
                        Eigen::Matrix2d{{2.0, 0.4}, {0.4, 1.0}}};
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("only", s.A, s.B, s.c, s.C, s.d, s.V, s.W, std::nullopt));
  const HybridModel model(2, 2, 2, std::move(modes));
  const Eigen::Vector2d mean(0.0, 1.0);
  const Eigen::Matrix2d covariance{{3.0, 0.5}, {0.5, 2.0}};
  std::vector<Eigen::VectorXd> controls;
  for (int t = 0; t < 20; ++t) controls.push_back(Eigen::Vector2d(0.3, -0.2));
  const std::vector<Eigen::VectorXd> z = Measurements(model, {}, {}, mean, controls, 4);
  std::vector<ReferenceBelief> kalman;
  for (const KalmanStep& step : TextbookKalman(s, mean, covariance, controls, z)) {
    kalman.push_back({step.mean, step.covariance, Eigen::VectorXd::Ones(1)});
  }
  const ParticleFilter filter(model, {}, {}, mean, covariance, {2000, 0.5});
  const Agreement a = CompareRuns(filter, controls, z, kalman, 40);
  std::cout << "largest distance to the Kalman filter " << a.standard_errors << " standard errors ("
            << a.difference << ")\n";
  EXPECT_LT(a.standard_errors, 4.5);
}

}  // namespace
}  // namespace hpomdp::testing
