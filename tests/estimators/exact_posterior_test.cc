#include "tests/estimators/exact_posterior.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/systems/random_source.h"
#include "tests/estimators/scripted_sequences.h"
#include "tests/estimators/textbook_kalman.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp::testing {
namespace {

Eigen::VectorXd Clamp(const Eigen::VectorXd& x, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi) {
  return lo.size() ? Eigen::VectorXd(x.cwiseMax(lo).cwiseMin(hi)) : x;
}

// The measurements z_1..z_T of the noise-free path from x0: the plant's step (mode of x_t, its
// dynamics, the clamp) and the sensor (mode of x_{t+1}, w = L xi, xi from DrawStandardNormals).
std::vector<Eigen::VectorXd> Measurements(const HybridModel& model, const Eigen::VectorXd& lo,
                                          const Eigen::VectorXd& hi, Eigen::VectorXd x,
                                          const std::vector<Eigen::VectorXd>& controls,
                                          uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> z;
  Eigen::VectorXd next(x.size()), xi(model.num_outputs()), h;
  for (const Eigen::VectorXd& u : controls) {
    model.CalcDynamics(model.ActiveMode(x), x, u, &next);
    x = Clamp(next, lo, hi);
    const int q = model.ActiveMode(x);
    model.CalcObservation(q, x, &h);
    DrawStandardNormals(&rng, xi);
    z.push_back(h + Eigen::LLT<Eigen::MatrixXd>(model.mode(q).W).matrixL() * xi);
  }
  return z;
}

double MaxAbs(const Eigen::MatrixXd& a) { return a.cwiseAbs().maxCoeff(); }

// Posterior moments at every step by brute force: the midpoint rule on a uniform grid of
// `per_axis`^n starts over the (finite) domain, each start's path stepped through the model's
// ActiveMode and CalcDynamics and the clamp. Weights are taken relative to `log_scale` and moments
// about `centre` (one per step; any values near the log evidence and the mean keep the sums finite
// and free of cancellation).
struct BruteForceStep {
  ReferenceBelief belief;
  double log_evidence = 0.0;
};

std::vector<BruteForceStep> BruteForcePosterior(
    const ExactPosterior& exact, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
    const Eigen::VectorXd& prior_mean, const Eigen::MatrixXd& prior_covariance,
    const std::vector<Eigen::VectorXd>& controls, const std::vector<Eigen::VectorXd>& z,
    const std::vector<double>& log_scale, const std::vector<Eigen::VectorXd>& centre,
    int per_axis) {
  const HybridModel& model = exact.model();
  const int n = model.num_states(), Q = model.num_modes();
  const size_t T = controls.size();
  std::vector<double> mass(T + 1, 0.0);
  std::vector<Eigen::VectorXd> first(T + 1, Eigen::VectorXd::Zero(n)),
      modes(T + 1, Eigen::VectorXd::Zero(Q));
  std::vector<Eigen::MatrixXd> second(T + 1, Eigen::MatrixXd::Zero(n, n));
  const Eigen::MatrixXd P0 = prior_covariance.inverse();
  const Eigen::VectorXd h = (hi - lo) / per_axis;
  std::vector<Eigen::MatrixXd> Winv;
  std::vector<double> log_norm;
  for (int q = 0; q < Q; ++q) {
    Winv.push_back(model.mode(q).W.inverse());
    log_norm.push_back(-0.5 * std::log((2.0 * std::numbers::pi * model.mode(q).W).determinant()));
  }
  Eigen::VectorXd x(n), next(n), x0(n), predicted(model.num_outputs()), r(model.num_outputs()),
      r0(n);
  const long total = n == 1 ? per_axis : static_cast<long>(per_axis) * per_axis;
  for (long index = 0; index < total; ++index) {
    x0(0) = lo(0) + (index % per_axis + 0.5) * h(0);
    if (n == 2) x0(1) = lo(1) + (index / per_axis + 0.5) * h(1);
    double log_w = -0.5 * (x0 - prior_mean).dot(P0 * (x0 - prior_mean));
    x = x0;
    for (size_t t = 0; t <= T; ++t) {
      if (t > 0) {
        model.CalcDynamics(model.ActiveMode(x), x, controls[t - 1], &next);
        x = next.cwiseMax(lo).cwiseMin(hi);
        const int q = model.ActiveMode(x);
        model.CalcObservation(q, x, &predicted);
        r = z[t - 1] - predicted;
        log_w += log_norm[q] - 0.5 * r.dot(Winv[q] * r);
      }
      const double w = std::exp(log_w - log_scale[t]);
      mass[t] += w;
      r0 = x - centre[t];
      first[t] += w * r0;
      second[t].noalias() += (w * r0) * r0.transpose();
      modes[t](model.ActiveMode(x)) += w;
    }
  }
  std::vector<BruteForceStep> steps;
  for (size_t t = 0; t <= T; ++t) {
    BruteForceStep step;
    const Eigen::VectorXd shift = first[t] / mass[t];
    step.belief.mean = centre[t] + shift;
    step.belief.covariance = second[t] / mass[t] - shift * shift.transpose();
    step.belief.mode_probabilities = modes[t] / mass[t];
    step.log_evidence = std::log(mass[t]) + log_scale[t] - std::log(mass[0]) - log_scale[0];
    steps.push_back(step);
  }
  return steps;
}

// One mode, x+ = x + B u + c, a correlated observation and prior, no walls: the posterior is the
// Kalman filter's Gaussian.
TEST(ExactPosteriorTest, EqualsTheTextbookKalmanFilterWhenNoWallIsInReach) {
  LinearGaussianModel s{Eigen::Matrix2d::Identity(),
                        Eigen::Matrix2d{{1.0, 0.2}, {-0.3, 0.8}},
                        Eigen::Vector2d(0.05, -0.02),
                        Eigen::Matrix2d{{1.0, 0.4}, {0.0, 0.7}},
                        Eigen::Vector2d(0.3, -0.1),
                        Eigen::Matrix2d::Zero(),
                        Eigen::Matrix2d{{2.0, 0.6}, {0.6, 1.5}}};
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("only", s.A, s.B, s.c, s.C, s.d, s.V, s.W, std::nullopt));
  const HybridModel model(2, 2, 2, std::move(modes));
  const Eigen::Vector2d mean(1.0, -2.0);
  const Eigen::Matrix2d covariance{{4.0, 1.5}, {1.5, 3.0}};
  std::vector<Eigen::VectorXd> controls;
  for (int t = 0; t < 20; ++t) controls.push_back(Eigen::Vector2d(std::sin(t), 0.5 * std::cos(t)));
  const std::vector<Eigen::VectorXd> z =
      Measurements(model, {}, {}, Eigen::Vector2d(2.0, -1.0), controls, 7);
  const ExactPosterior exact(model, {}, {}, mean, covariance);
  const std::vector<ExactPosteriorStep> steps = exact.Run(controls, z);
  const std::vector<KalmanStep> kalman = TextbookKalman(s, mean, covariance, controls, z);
  ASSERT_EQ(steps.size(), kalman.size());
  double mean_error = 0, covariance_error = 0, evidence_error = 0;
  for (size_t t = 0; t < steps.size(); ++t) {
    const ReferenceBelief& b = steps[t].belief;
    mean_error = std::max(mean_error, MaxAbs(b.mean - kalman[t].mean));
    covariance_error = std::max(covariance_error, MaxAbs(b.covariance - kalman[t].covariance) /
                                                      MaxAbs(kalman[t].covariance));
    evidence_error =
        std::max(evidence_error, std::abs(steps[t].log_evidence - kalman[t].log_evidence));
    EXPECT_EQ(steps[t].num_cells, 1);
    EXPECT_LT(steps[t].left_out_mass, 1e-12);
  }
  std::cout << "largest difference to the Kalman filter over 20 steps: mean " << mean_error
            << ", covariance (relative) " << covariance_error << ", log evidence " << evidence_error
            << "\n";
  EXPECT_LT(mean_error, 1e-9);
  EXPECT_LT(covariance_error, 1e-9);
  EXPECT_LT(evidence_error, 1e-9);
}

// The largest differences between the exact posterior and another computation of it over all steps:
// means, standard deviations, mode probabilities, log evidence.
struct Differences {
  double mean = 0, sd = 0, mode = 0, evidence = 0;
};

template <class Step>
Differences Compare(const std::vector<ExactPosteriorStep>& exact, const std::vector<Step>& other) {
  Differences d;
  for (size_t t = 0; t < exact.size(); ++t) {
    const ReferenceBelief& a = exact[t].belief;
    const ReferenceBelief& b = other[t].belief;
    d.mean = std::max(d.mean, MaxAbs(a.mean - b.mean));
    d.sd = std::max(d.sd, MaxAbs(a.covariance.diagonal().cwiseSqrt() -
                                 b.covariance.diagonal().cwiseMax(0.0).cwiseSqrt()));
    d.mode = std::max(d.mode, MaxAbs(a.mode_probabilities - b.mode_probabilities));
    d.evidence = std::max(d.evidence, std::abs(exact[t].log_evidence - other[t].log_evidence));
  }
  return d;
}

std::ostream& operator<<(std::ostream& out, const Differences& d) {
  return out << "mean " << d.mean << ", sd " << d.sd << ", mode probability " << d.mode
             << ", log evidence " << d.evidence;
}

// Brute force of one scripted sequence against the exact posterior, with measurements of the
// noise-free path from `truth`.
Differences BruteForceDifferences(const ScriptedSequence& s, const Eigen::VectorXd& truth,
                                  int per_axis) {
  const std::vector<Eigen::VectorXd> z =
      Measurements(s.model, s.domain_lower, s.domain_upper, truth, s.controls, 11);
  const ExactPosterior exact(s.model, s.domain_lower, s.domain_upper, s.start_mean,
                             s.start_covariance);
  const std::vector<ExactPosteriorStep> steps = exact.Run(s.controls, z);
  std::vector<double> log_scale;
  std::vector<Eigen::VectorXd> centre;
  for (const ExactPosteriorStep& step : steps) {
    log_scale.push_back(step.log_evidence);
    centre.push_back(step.belief.mean);
  }
  return Compare(
      steps, BruteForcePosterior(exact, s.domain_lower, s.domain_upper, s.start_mean,
                                 s.start_covariance, s.controls, z, log_scale, centre, per_axis));
}

// Walled as shipped, pushed into the bottom wall and slid left along it. The grid (h = 0.05) has
// an edge on every cut of the cells (region bounds and walls at multiples of 0.1 shifted by the
// controls), so its error is the midpoint rule's O(h^2), largest at the step where the path crosses
// the 0.1-thick contact band with one precise reading (sd 0.1 over 2 grid points). Measured: every
// difference is 6.3 times smaller at h = 0.02 (850 x 850 starts) and 25 times at h = 0.01.
TEST(ExactPosteriorTest, AgreesWithBruteForceOnAPushIntoTheBottomWall) {
  const Differences d = BruteForceDifferences(
      FindScriptedSequence("walled: push into the bottom wall, then slide left"),
      Eigen::Vector2d(6.0, 3.0), 340);
  std::cout << "brute force (340 x 340 starts) against the cells: " << d << "\n";
  EXPECT_LT(d.mean, 1e-3);
  EXPECT_LT(d.sd, 5e-4);
  EXPECT_LT(d.mode, 4e-4);
  EXPECT_LT(d.evidence, 2e-3);
}

// 1-D, pushed gently into the wall (0.25 per step, so a path spends a step in the contact band
// before the wall stops it): a fine grid (h = 1e-4) agrees to its O(h^2).
TEST(ExactPosteriorTest, AgreesWithAFineBruteForceInOneDimension) {
  const Differences d =
      BruteForceDifferences(FindScriptedSequence("1-D: push into the wall gently"),
                            Eigen::VectorXd::Constant(1, 3.3), 170000);
  std::cout << "brute force (170000 starts) against the cells: " << d << "\n";
  EXPECT_LT(d.mean, 1e-8);
  EXPECT_LT(d.sd, 1e-8);
  EXPECT_LT(d.mode, 1e-8);
  EXPECT_LT(d.evidence, 5e-8);
}

// The paper's wall dynamics (tests/estimators/walled_domain.h: B with a zero column in the wall
// modes), so that the displacement depends on the mode: pushed into the corner, then along the
// bottom wall. Grid h = 0.05 (aligned with every cut); on 680 x 680 starts the differences are
// 3.5 to 7 times smaller.
TEST(ExactPosteriorTest, AgreesWithBruteForceWhenTheWallModesStopTheMotion) {
  const auto [lower, upper] = WalledDomain();
  ScriptedSequence s{"constrained corner",
                     MakeWalledModel(),
                     lower,
                     upper,
                     Eigen::Vector2d(5, 5),
                     11.5 * Eigen::Matrix2d::Identity(),
                     {}};
  for (int t = 0; t < 10; ++t) s.controls.push_back(Eigen::Vector2d(-1.0, -0.5));
  for (int t = 0; t < 8; ++t) s.controls.push_back(Eigen::Vector2d(0.5, -0.5));
  const Differences d = BruteForceDifferences(s, Eigen::Vector2d(4.0, 6.0), 340);
  std::cout << "brute force (340 x 340 starts) against the cells: " << d << "\n";
  EXPECT_LT(d.mean, 3e-4);
  EXPECT_LT(d.sd, 6e-4);
  EXPECT_LT(d.mode, 1e-4);
  EXPECT_LT(d.evidence, 1e-2);
}

// Doubling the quadrature order, halving the pieces, widening the first window and keeping every
// cell change nothing beyond 2e-10 on the wall sequences (largest seen: 5e-11, an sd).
TEST(ExactPosteriorTest, ConvergesUnderRefinement) {
  std::vector<ExactPosteriorOptions> refinements(4);
  refinements[0].quadrature_order = 16;
  refinements[1].piece_width = 1.0;
  refinements[2].window_radius = 12.0;
  refinements[3].drop_below = 0.0;
  const char* names[] = {"order 16", "pieces halved", "window 12", "no cell dropped"};
  for (const char* name :
       {"walled: push into the left wall hard, then slide down",
        "walled: drive into the corner and stop", "strip: entered and crossed"}) {
    const ScriptedSequence s = FindScriptedSequence(name);
    const std::vector<Eigen::VectorXd> z =
        Measurements(s.model, s.domain_lower, s.domain_upper, s.start_mean, s.controls, 3);
    const ExactPosterior exact(s.model, s.domain_lower, s.domain_upper, s.start_mean,
                               s.start_covariance);
    const std::vector<ExactPosteriorStep> steps = exact.Run(s.controls, z);
    for (size_t r = 0; r < refinements.size(); ++r) {
      const ExactPosterior refined(s.model, s.domain_lower, s.domain_upper, s.start_mean,
                                   s.start_covariance, refinements[r]);
      const Differences d = Compare(steps, refined.Run(s.controls, z));
      std::cout << name << ", " << names[r] << ": " << d << "\n";
      EXPECT_LT(std::max({d.mean, d.sd, d.mode, d.evidence}), 2e-10) << name << ", " << names[r];
    }
  }
}

TEST(ExactPosteriorTest, RejectsModelsOutsideItsScope) {
  const auto [lower, upper] = WalledDomain();
  const Eigen::Vector2d mean(5, 5);
  const Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  const auto make = [&](const HybridModel& model) {
    return ExactPosterior(model, lower, upper, mean, covariance);
  };
  EXPECT_THROW(make(MakeShippedWalledModel(0.01)), std::invalid_argument);  // V != 0
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  std::vector<ModeSpec> scaled;
  scaled.push_back(ModeSpec::Affine("scaled", 0.9 * I, I, zero, I, zero, 0 * I, I, std::nullopt));
  EXPECT_THROW(make(HybridModel(2, 2, 2, std::move(scaled))), std::invalid_argument);  // A != I
  std::vector<ModeSpec> polytope;
  polytope.push_back(ModeSpec::Affine("free", I, I, zero, I, zero, 0 * I, I, std::nullopt));
  polytope.push_back(ModeSpec::Affine("half", I, I, zero, I, zero, 0 * I, I,
                                      GuardSet::HalfSpace(Eigen::Vector2d(1, 1), 0.0)));
  EXPECT_THROW(make(HybridModel(2, 2, 2, std::move(polytope))), std::invalid_argument);
  EXPECT_THROW(ExactPosterior(MakeShippedWalledModel(), lower, upper, mean, -covariance),
               std::invalid_argument);
  const ExactPosterior exact = make(MakeShippedWalledModel());
  EXPECT_THROW(exact.Run({Eigen::Vector2d::Zero()}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp::testing