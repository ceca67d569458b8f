// Numerical edge cases of the belief update (HybridBeliefUpdate) and the planner's MLO step
// (MloBeliefStep): near-singular covariances, observations far out, mode and mixture weights that
// underflow, huge and tiny scales (docs/faults.md). No NaN or Inf may leave either; where the
// situation has a closed form (one linear-Gaussian mode) the result is checked against it.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/estimators/mlo_belief_step.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

const std::vector<double> kScales = {1e-8, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e8};

// Covariances of standard deviation s: round, near-singular (correlation 1 - 1e-12), exactly
// singular (correlation 1) and one direction pinned (variance 1e-30 s^2).
std::vector<Eigen::Matrix2d> Covariances(double s) {
  const double s2 = s * s;
  Eigen::Matrix2d round = s2 * Eigen::Matrix2d::Identity();
  Eigen::Matrix2d near;
  near << 1.0, 1.0 - 1e-12, 1.0 - 1e-12, 1.0;
  Eigen::Matrix2d singular = Eigen::Matrix2d::Ones();
  Eigen::Matrix2d pinned = Eigen::Vector2d(1.0, 1e-30).asDiagonal();
  return {round, s2 * near, s2 * singular, s2 * pinned};
}

// Mode probabilities of the walled domain (free, wall_left, wall_bottom, goal), some underflowing.
std::vector<Eigen::Vector4d> ModeProbabilities() {
  const double tiny = 1e-300, denormal = std::numeric_limits<double>::denorm_min();
  return {Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d(1 - 2 * tiny, tiny, tiny, 0),
          Eigen::Vector4d(tiny, 1 - tiny, denormal, 0), Eigen::Vector4d(0.25, 0.25, 0.25, 0.25)};
}

void ExpectFiniteValid(const HybridBelief& b, const std::string& what) {
  for (int l = 0; l < b.num_components(); ++l) {
    ASSERT_TRUE(b.mean(l).allFinite()) << what;
    ASSERT_TRUE(b.covariance(l).allFinite()) << what;
  }
  ASSERT_TRUE(b.weights().allFinite()) << what;
  ASSERT_TRUE(b.mode_probabilities().allFinite()) << what;
  EXPECT_NO_THROW(b.Validate(1e-8)) << what;
}

// The observation sigmas out along both axes under the free mode (S = Sigma + 15 I).
Eigen::Vector2d FarObservation(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov,
                               double sigmas) {
  const Eigen::Vector2d sd = (cov.diagonal().array() + 15.0).sqrt();
  return mean + sigmas * sd;
}

TEST(NumericalSweep, BeliefUpdateStaysFiniteOverScalesCovariancesAndWeights) {
  const HybridModel model = testing::MakeWalledModel();
  BeliefUpdateOptions walls;
  walls.domain_lower = Eigen::Vector2d(-2, -2);
  walls.domain_upper = Eigen::Vector2d(15, 15);
  const std::vector<HybridBeliefUpdate> updates = {HybridBeliefUpdate(model),
                                                   HybridBeliefUpdate(model, walls)};
  const std::vector<Eigen::Vector2d> means = {{5, 5}, {-1.95, 3}, {-1.95, -1.95}, {0, 0}};
  int cases = 0;
  for (const HybridBeliefUpdate& update : updates) {
    auto ws = update.MakeWorkspace(2);
    for (double s : kScales) {
      const std::vector<Eigen::Matrix2d> covs = Covariances(s);
      for (size_t c = 0; c < covs.size(); ++c) {
        const Eigen::Matrix2d& cov = covs[c];
        for (const Eigen::Vector4d& bq : ModeProbabilities()) {
          for (const Eigen::Vector2d& mean : means) {
            for (double sigmas : {0.0, 10.0, 1e3}) {
              // Two components, the second with a weight that underflows against the first.
              const HybridBelief b({Eigen::Vector2d(1 - 1e-300, 1e-300)},
                                   {mean, mean + Eigen::Vector2d(3 * s, -s)}, {cov, cov}, bq);
              HybridBelief next;
              const Eigen::Vector2d z = FarObservation(mean, cov, sigmas);
              const std::string what = "s " + std::to_string(s) + " cov " + std::to_string(c) +
                                       " sigmas " + std::to_string(sigmas) + " mean " +
                                       std::to_string(mean(0)) + "," + std::to_string(mean(1));
              ASSERT_NO_THROW(update.Update(b, Eigen::Vector2d(-0.5, 0.25), z, &ws, &next)) << what;
              ExpectFiniteValid(next, what);
              ASSERT_NO_THROW(update.Predict(b, Eigen::Vector2d(-0.5, 0.25), &ws, &next)) << what;
              ExpectFiniteValid(next, what + " (predict)");
              ++cases;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 7 * 4 * 4 * 4 * 3);
}

// One linear-Gaussian mode (no regions) with diagonal covariances: the update is a scalar Kalman
// filter per coordinate, written here in the cancellation-free form mu + P / (P + W) (z - mu),
// P W / (P + W). It must hold at every scale, however far out the observation and however flat
// (P up to 1e16, W = 0.01) or pinned (P down to 1e-46) the prior.
TEST(NumericalSweep, OneModeMatchesTheScalarKalmanFilterFromTinyToHugeScales) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d V(1e-3, 0.0), W(0.01, 15.0);
  const HybridModel model(
      2, 2, 2,
      {ModeSpec::Affine("only", I, I, Eigen::Vector2d::Zero(), I, Eigen::Vector2d::Zero(),
                        Eigen::Matrix2d(V.asDiagonal()), Eigen::Matrix2d(W.asDiagonal()),
                        std::nullopt)});
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  for (double s : kScales) {
    for (const Eigen::Vector2d& var :
         {Eigen::Vector2d(s * s, s * s), Eigen::Vector2d(s * s, 1e-30 * s * s)}) {
      for (double sigmas : {0.0, 10.0, 1e6}) {
        const Eigen::Vector2d mean(3 * s, -s), u(0.5, -0.5);
        const HybridBelief b = HybridBelief::Gaussian(mean, Eigen::Matrix2d(var.asDiagonal()),
                                                      Eigen::VectorXd::Ones(1));
        const Eigen::Vector2d mu = mean + u;
        const Eigen::Vector2d P = var + V;
        const Eigen::Vector2d z = mu.array() + sigmas * (P + W).array().sqrt();
        HybridBelief next;
        const std::string what = "s " + std::to_string(s) + " sigmas " + std::to_string(sigmas);
        ASSERT_NO_THROW(update.Update(b, u, z, &ws, &next)) << what;
        ExpectFiniteValid(next, what);
        for (int i = 0; i < 2; ++i) {
          const double gain = P(i) / (P(i) + W(i));
          const double mu_kf = mu(i) + gain * (z(i) - mu(i));
          const double P_kf = P(i) * W(i) / (P(i) + W(i));
          EXPECT_NEAR(next.mean(0)(i), mu_kf, 1e-12 * std::max(1.0, std::abs(z(i)))) << what;
          EXPECT_NEAR(next.covariance(0)(i, i), P_kf, 1e-12 * P_kf) << what;
        }
        EXPECT_EQ(next.covariance(0)(0, 1), 0.0) << what;
      }
    }
  }
}

// Overflow is reported, not handed on: a belief whose covariance squares past the largest double,
// and an observation so far out that every likelihood is exactly 0.
TEST(NumericalSweep, OverflowAndZeroLikelihoodAreReportedAsRuntimeErrors) {
  const HybridModel model = testing::MakeWalledModel();
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  HybridBelief next;
  const Eigen::Vector4d bq(1, 0, 0, 0);
  const HybridBelief huge =
      HybridBelief::Gaussian(Eigen::Vector2d(5, 5), 1e308 * Eigen::Matrix2d::Identity(), bq);
  try {
    update.Update(huge, Eigen::Vector2d(1e308, 1e308), Eigen::Vector2d(1e308, 1e308), &ws, &next);
    ExpectFiniteValid(next, "huge");  // a finite result is also within the contract
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("HybridBeliefUpdate"), std::string::npos) << e.what();
  }
  const HybridBelief tight =
      HybridBelief::Gaussian(Eigen::Vector2d(5, 5), 1e-6 * Eigen::Matrix2d::Identity(), bq);
  EXPECT_THROW(
      update.Update(tight, Eigen::Vector2d(0, 0), Eigen::Vector2d(1e200, 1e200), &ws, &next),
      std::runtime_error);
}

// Found by belief_update_fuzz: a near-singular covariance of scale 1e30 (condition number far past
// 1e16) whose update gave a variance of -7e41 when the prediction was F Sigma F' (then reported as
// "lost all precision"). The square-root prediction keeps the prior PSD, and the measurement can
// only shrink variances: the update now succeeds with a posterior inside the contract.
TEST(NumericalSweep, NearSingularHugeCovarianceGivesAConsistentPosterior) {
  BeliefUpdateOptions options;
  options.transition.mass.estimator = MassEstimator::kFixedSamples;
  options.transition.mass.lattice_points = 64;
  options.domain_lower = Eigen::Vector2d(-2, -2);
  options.domain_upper = Eigen::Vector2d(15, 15);
  const HybridBeliefUpdate update(testing::MakeWalledModel(), options);
  auto ws = update.MakeWorkspace(2);
  Eigen::Matrix2d huge;
  huge << 2.70368009805679e+30, 2.80102863907814e+30, 2.80102863907814e+30, 2.90188230574131e+30;
  const double p = 2.92258294684267e-16;
  const HybridBelief b(Eigen::Vector2d(0.5, 0.5),
                       {Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1e-12)},
                       {Eigen::Matrix2d(Eigen::Vector2d(0, 1.00006103515625).asDiagonal()), huge},
                       Eigen::Vector4d(p, p, p, 1 - 3 * p));
  HybridBelief next;
  ASSERT_NO_THROW(
      update.Update(b, Eigen::Vector2d(-2.0001220703125, 0), Eigen::Vector2d(0, 0), &ws, &next));
  ExpectFiniteValid(next, "near-singular");
  for (int l = 0; l < 2; ++l) {
    for (int i = 0; i < 2; ++i) {
      const double prior = ws.prior.covariance(l)(i, i);
      EXPECT_GE(next.covariance(l)(i, i), 0.0) << "component " << l << ", coordinate " << i;
      EXPECT_LE(next.covariance(l)(i, i), prior * (1 + 1e-9)) << "component " << l << ", " << i;
    }
  }
}

TEST(NumericalSweep, NonFiniteInputsAreBadInput) {
  const HybridModel model = testing::MakeWalledModel();
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const HybridBelief good = HybridBelief::Gaussian(
      Eigen::Vector2d(5, 5), Eigen::Matrix2d::Identity(), Eigen::Vector4d(1, 0, 0, 0));
  HybridBelief next;
  EXPECT_THROW(update.Update(good, Eigen::Vector2d(nan, 0), Eigen::Vector2d(5, 5), &ws, &next),
               std::invalid_argument);
  EXPECT_THROW(update.Update(good, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, nan), &ws, &next),
               std::invalid_argument);
  HybridBelief bad = good;
  bad.mutable_mean(0)(1) = std::numeric_limits<double>::infinity();
  try {
    update.Update(bad, Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 5), &ws, &next);
    FAIL() << "an infinite mean was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite mean (component 0)"), std::string::npos)
        << e.what();
  }
}

TEST(NumericalSweep, MloStepStaysFiniteOverScalesAndCovariances) {
  const HybridModel model = testing::MakeWalledModel();
  const MloBeliefStep step(model);
  auto ws = step.MakeWorkspace<double>();
  const std::vector<Eigen::Vector2d> means = {
      {5, 5}, {-1.95, 3}, {-1.9, -1.9}, {0, 0}, {1e6, -1e6}};
  int cases = 0;
  for (double s : kScales) {
    for (const Eigen::Matrix2d& cov : Covariances(s)) {
      for (const Eigen::Vector2d& mean : means) {
        for (const Eigen::Vector2d& u : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1e3, 0)}) {
          const std::string what = "s " + std::to_string(s) + " mean " + std::to_string(mean(0));
          const Eigen::VectorXd mu = mean, uu = u;
          const Eigen::MatrixXd P = cov;
          ASSERT_NO_THROW(step.Calc<double>(mu, P, uu, &ws)) << what;
          ASSERT_TRUE(ws.next_mean.allFinite()) << what;
          ASSERT_TRUE(ws.next_covariance.allFinite()) << what;
          ASSERT_TRUE(ws.mode_posterior.allFinite()) << what;
          ASSERT_TRUE(ws.mode_prior.allFinite()) << what;
          EXPECT_NEAR(ws.mode_posterior.sum(), 1.0, 1e-12) << what;
          EXPECT_GE(ws.next_covariance.diagonal().minCoeff(), 0.0) << what;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 7 * 4 * 5 * 2);
}

// The MLO step's precision check on the belief update's fuzz finding, scaled: a covariance of
// shape [2.7037 2.8010; 2.8010 2.9019], whose smaller eigenvalue is -1.5e-15 (round-off PSD, which
// HybridBelief::Validate accepts). Up to scale 1e10 that eigenvalue stays below the noise and the
// step must succeed with every variance inside [0, prior]; at 1e30 it is -1.5e15, the prior is
// indefinite and the update is round-off: the step must report it as "lost all precision".
TEST(NumericalSweep, MloStepReportsLostPrecisionOnHugeNearSingularCovariances) {
  const HybridModel model = testing::MakeWalledModel();
  const MloBeliefStep step(model);
  auto ws = step.MakeWorkspace<double>();
  Eigen::MatrixXd shape(2, 2);
  shape << 2.70368009805679, 2.80102863907814, 2.80102863907814, 2.90188230574131;
  const Eigen::VectorXd mu = Eigen::Vector2d(0, 1e-12), u = Eigen::Vector2d(-1, -1);
  for (double scale : {1.0, 1e5, 1e10}) {
    ASSERT_NO_THROW(step.Calc<double>(mu, scale * shape, u, &ws)) << scale;
    ASSERT_TRUE(ws.next_mean.allFinite()) << scale;
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(ws.next_covariance(i, i), 0.0) << scale;
      EXPECT_LE(ws.next_covariance(i, i), ws.prior_covariance(i, i) * (1 + 1e-6)) << scale;
    }
  }
  for (double scale : {1e30, 1e35}) {
    try {
      step.Calc<double>(mu, scale * shape, u, &ws);
      ADD_FAILURE() << "scale " << scale << ": a round-off update was handed on";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("lost all precision"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hpomdp
