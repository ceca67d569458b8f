#include "hpomdp/estimators/hybrid_belief_update.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "hpomdp/systems/random_source.h"
#include "tests/estimators/truncated_moments.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd RandomSpd(int n, std::mt19937_64* rng, double floor) {
  std::normal_distribution<double> nd;
  Eigen::MatrixXd G(n, n);
  for (int i = 0; i < n * n; ++i) G.data()[i] = nd(*rng);
  return G * G.transpose() / n + floor * Eigen::MatrixXd::Identity(n, n);
}

Eigen::MatrixXd RandomMatrix(int r, int c, std::mt19937_64* rng, double scale) {
  std::normal_distribution<double> nd;
  Eigen::MatrixXd M(r, c);
  for (int i = 0; i < r * c; ++i) M.data()[i] = scale * nd(*rng);
  return M;
}

Eigen::VectorXd SampleGaussian(const Eigen::MatrixXd& cov, std::mt19937_64* rng) {
  std::normal_distribution<double> nd;
  Eigen::VectorXd xi(cov.rows());
  for (Eigen::Index i = 0; i < xi.size(); ++i) xi(i) = nd(*rng);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(cov);
  // L D^{1/2} xi, with the permutation.
  Eigen::VectorXd y = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt().asDiagonal() * xi;
  y = ldlt.matrixL() * y;
  return ldlt.transpositionsP().transpose() * y;
}

TEST(HybridBeliefUpdate, OneModeEqualsTextbookKalmanFilter) {
  std::mt19937_64 rng(42);
  const int n = 3, m = 2, k = 2;
  // A stable A (spectral radius < 1) keeps the state O(1), so 1e-12 is an absolute and relative
  // bound.
  const Eigen::MatrixXd A = 0.9 * Eigen::MatrixXd::Identity(n, n) + RandomMatrix(n, n, &rng, 0.05);
  const Eigen::MatrixXd B = RandomMatrix(n, m, &rng, 1.0);
  const Eigen::VectorXd c = RandomMatrix(n, 1, &rng, 0.1);
  const Eigen::MatrixXd C = RandomMatrix(k, n, &rng, 1.0);
  const Eigen::VectorXd d = RandomMatrix(k, 1, &rng, 0.5);
  const Eigen::MatrixXd V = RandomSpd(n, &rng, 0.01);
  const Eigen::MatrixXd W = RandomSpd(k, &rng, 0.1);
  const HybridModel model(n, m, k, {ModeSpec::Affine("only", A, B, c, C, d, V, W, std::nullopt)});
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  Eigen::VectorXd x_true = RandomMatrix(n, 1, &rng, 1.0);
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd P = 2.0 * Eigen::MatrixXd::Identity(n, n);
  HybridBelief belief = HybridBelief::Gaussian(mu, P, Eigen::VectorXd::Ones(1));
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXd u = RandomMatrix(m, 1, &rng, 1.0);
    x_true = A * x_true + B * u + c + SampleGaussian(V, &rng);
    const Eigen::VectorXd z = C * x_true + d + SampleGaussian(W, &rng);
    // Textbook Kalman filter.
    mu = A * mu + B * u + c;
    P = A * P * A.transpose() + V;
    const Eigen::MatrixXd S = C * P * C.transpose() + W;
    const Eigen::MatrixXd K = P * C.transpose() * S.inverse();
    mu = mu + K * (z - C * mu - d);
    P = (Eigen::MatrixXd::Identity(n, n) - K * C) * P;
    update.Update(belief, u, z, &ws, &belief);
    ASSERT_LT((belief.mean(0) - mu).cwiseAbs().maxCoeff(), 1e-12) << "step " << t;
    ASSERT_LT((belief.covariance(0) - P).cwiseAbs().maxCoeff(), 1e-12) << "step " << t;
    ASSERT_EQ(belief.mode_probabilities()(0), 1.0);
    ASSERT_LT(mu.norm(), 50.0);
    ASSERT_EQ(belief.covariance(0), belief.covariance(0).transpose());  // symmetric by construction
  }
}

TEST(HybridBeliefUpdate, MixtureWeightsFollowBayes) {
  // One mode, L = 2: alpha_l' ∝ alpha_l N(z; C mu_l^-, C P_l^- C' + W), computed by hand.
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d W = Eigen::Vector2d(0.5, 2.0).asDiagonal();
  const HybridModel model(2, 2, 2,
                          {ModeSpec::Affine("m", I, I, Eigen::Vector2d::Zero(), I,
                                            Eigen::Vector2d::Zero(), 0.1 * I, W, std::nullopt)});
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(2);
  const HybridBelief b(Eigen::Vector2d(0.3, 0.7), {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 1)},
                       {I, 2.0 * I}, Eigen::VectorXd::Ones(1));
  const Eigen::Vector2d u(0.5, -0.5), z(0.8, -0.2);
  HybridBelief next;
  update.Update(b, u, z, &ws, &next);
  auto lik = [&](const Eigen::Vector2d& mu, const Eigen::Matrix2d& P) {
    const Eigen::Matrix2d S = P + W;
    const Eigen::Vector2d r = z - mu;
    return std::exp(-0.5 * r.dot(S.inverse() * r)) /
           (2 * std::numbers::pi * std::sqrt(S.determinant()));
  };
  const double l0 = 0.3 * lik(Eigen::Vector2d(0.5, -0.5), I + 0.1 * I);
  const double l1 = 0.7 * lik(Eigen::Vector2d(3.5, 0.5), 2.0 * I + 0.1 * I);
  EXPECT_NEAR(next.weight(0), l0 / (l0 + l1), 1e-14);
  EXPECT_NEAR(next.weight(1), l1 / (l0 + l1), 1e-14);
  EXPECT_NO_THROW(next.Validate());
}

TEST(HybridBeliefUpdate, WalledDomainLocalizesAtTheLeftWall) {
  const HybridModel model = testing::MakeWalledModel();
  const int wall_left = model.FindMode("wall_left");
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  std::mt19937_64 rng(2018);
  std::normal_distribution<double> nd;
  Eigen::Vector2d x_true(0.0, 14.0);
  HybridBelief belief = HybridBelief::Gaussian(
      Eigen::Vector2d(0.6, 13.5), Eigen::Matrix2d::Identity(), Eigen::Vector4d(1, 0, 0, 0));
  const Eigen::Vector2d u(-0.5, -0.012);  // push into the wall while sliding down along it
  // Free-space Kalman filter (W = 15, V = 0, x-variance recursion independent of data).
  double kf_var = 1.0;
  int correct = 0;
  double wall_left_prob_sum = 0.0;
  double var_at_20 = 0.0, kf_at_20 = 0.0;
  const int steps = 1000;
  for (int t = 1; t <= steps; ++t) {
    x_true = testing::WalledPlantStep(x_true, u);
    const int q_true = model.ActiveMode(x_true);
    const Eigen::MatrixXd& W = model.mode(q_true).W;
    const Eigen::Vector2d z(x_true(0) + std::sqrt(W(0, 0)) * nd(rng),
                            x_true(1) + std::sqrt(W(1, 1)) * nd(rng));
    update.Update(belief, u, z, &ws, &belief);
    kf_var = kf_var * 15.0 / (kf_var + 15.0);
    ASSERT_TRUE(belief.mean(0).allFinite() && belief.covariance(0).allFinite()) << t;
    ASSERT_TRUE(belief.mode_probabilities().allFinite()) << t;
    if (belief.MostLikelyMode() == q_true) ++correct;
    if (t > 100) wall_left_prob_sum += belief.mode_probabilities()(wall_left);
    if (t == 20) {
      var_at_20 = belief.covariance(0)(0, 0);
      kf_at_20 = kf_var;
    }
  }
  std::cout << "walled: mode right in " << correct << "/" << steps << ", x-var at 20 " << var_at_20
            << " (free KF " << kf_at_20 << "), at " << steps << " " << belief.covariance(0)(0, 0)
            << " (free KF " << kf_var << "); y error " << belief.mean(0)(1) - x_true(1)
            << ", y-var " << belief.covariance(0)(1, 1) << " (relative to free KF "
            << belief.covariance(0)(1, 1) / kf_var - 1 << ")\n";
  EXPECT_EQ(model.ActiveMode(x_true), wall_left);
  EXPECT_GE(correct, 950) << "most likely mode right in " << correct << " of " << steps;
  EXPECT_GT(wall_left_prob_sum / (steps - 100), 0.95);
  EXPECT_LT(var_at_20, 0.1 * kf_at_20) << var_at_20 << " vs " << kf_at_20;
  EXPECT_LT(belief.covariance(0)(0, 0), 0.1 * kf_var)
      << belief.covariance(0)(0, 0) << " vs " << kf_var;
  // The x error against the belief's own standard deviation (4 sigma; 0.016 here).
  EXPECT_NEAR(belief.mean(0)(0), x_true(0), 4.0 * std::sqrt(belief.covariance(0)(0, 0)));
  // Along the wall every mode reads y with W = 15 and moves it by u_y, so the y-part is the free
  // Kalman filter: its variance is kf_var up to the small x-y cross-covariance (measured relative
  // difference below 1e-6; 1e-4 asserted), and its error is N(0, kf_var) for a consistent filter,
  // so 4 standard deviations (0.49; exceeded with probability 6e-5) bound it.
  EXPECT_NEAR(belief.covariance(0)(1, 1), kf_var, 1e-4 * kf_var);
  EXPECT_NEAR(belief.mean(0)(1), x_true(1), 4.0 * std::sqrt(kf_var));
}

TEST(HybridBeliefUpdate, UnreachableModeGetsEpsilon) {
  const HybridModel model = testing::MakeWalledModel();
  const int wall_left = model.FindMode("wall_left"), goal = model.FindMode("goal");
  BeliefUpdateOptions opt;
  opt.transition.epsilon = 1e-6;
  const HybridBeliefUpdate update(model, opt);
  auto ws = update.MakeWorkspace(1);
  Eigen::Vector4d bq = Eigen::Vector4d::Zero();
  bq(wall_left) = 1.0;
  const HybridBelief b = HybridBelief::Gaussian(
      Eigen::Vector2d(-2, 5), Eigen::Vector2d(1e-4, 1).asDiagonal().toDenseMatrix(), bq);
  HybridBelief next;
  update.Update(b, Eigen::Vector2d(-0.5, 0), Eigen::Vector2d(0, 0), &ws, &next);
  const double p = ws.prior.mode_probabilities()(goal);
  EXPECT_GT(p, 0.0);
  EXPECT_NEAR(p, ws.transition_matrix(wall_left, goal), 1e-18);
  // Row wall_left: masses (wall_left ~1, rest ~0) plus epsilon for goal, normalized.
  EXPECT_NEAR(p / 1e-6, 1.0, 1e-3);
  EXPECT_TRUE(next.mode_probabilities().allFinite());
  EXPECT_NEAR(next.mode_probabilities().sum(), 1.0, 1e-12);
  EXPECT_GT(next.mode_probabilities()(goal), 0.0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(ws.transition_matrix.row(i).sum(), 1.0, 1e-14);
}

TEST(HybridBeliefUpdate, FarAwayBeliefFallsBackWithoutNaN) {
  // No default mode: a belief far outside both regions has zero mass everywhere; eq. (4) falls back
  // to the self-loop rows and the mode belief is carried over.
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  std::vector<ModeSpec> modes;
  modes.push_back(
      ModeSpec::Affine("left", I, I, zero, I, zero, 0.0 * I, I,
                       GuardSet::Box(Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(0, kInf))));
  modes.push_back(
      ModeSpec::Affine("right", I, I, zero, I, zero, 0.0 * I, 2.0 * I,
                       GuardSet::Box(Eigen::Vector2d(0, -kInf), Eigen::Vector2d(1, kInf))));
  const HybridModel model(2, 2, 2, std::move(modes));
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  const HybridBelief b =
      HybridBelief::Gaussian(Eigen::Vector2d(1e3, 0), 0.01 * I, Eigen::Vector2d(0.3, 0.7));
  HybridBelief next;
  update.Update(b, zero, Eigen::Vector2d(1e3, 0), &ws, &next);
  EXPECT_EQ(ws.transition_fallback_rows, 2);
  EXPECT_NEAR(ws.prior.mode_probabilities()(0), 0.3, 1e-6);
  EXPECT_TRUE(next.mode_probabilities().allFinite());
  EXPECT_TRUE(next.mean(0).allFinite());
  // A wildly far observation: the likelihoods underflow in linear space (exp(-1e16)) but the
  // log-space normalization still gives a proper distribution.
  const HybridModel walled = testing::MakeWalledModel();
  const HybridBeliefUpdate u2(walled);
  auto ws2 = u2.MakeWorkspace(1);
  const HybridBelief b2 =
      HybridBelief::Gaussian(Eigen::Vector2d(5, 5), I, Eigen::Vector4d(1, 0, 0, 0));
  HybridBelief n2;
  u2.Update(b2, zero, Eigen::Vector2d(1e8, -1e8), &ws2, &n2);
  EXPECT_TRUE(n2.mode_probabilities().allFinite());
  EXPECT_NEAR(n2.mode_probabilities().sum(), 1.0, 1e-12);
  EXPECT_TRUE(n2.mean(0).allFinite());
  EXPECT_THROW(u2.Update(b2, zero, Eigen::Vector2d(std::nan(""), 0), &ws2, &n2),
               std::invalid_argument);
  EXPECT_THROW(u2.Update(b2, zero, Eigen::Vector3d::Zero(), &ws2, &n2), std::invalid_argument);
}

TEST(HybridBeliefUpdate, EstimatorsAgreeAndMonteCarloNeedsSeed) {
  const HybridModel model = testing::MakeWalledModel();
  const HybridBelief b = HybridBelief::Gaussian(
      Eigen::Vector2d(-1.7, -1.6), Eigen::Vector2d(0.09, 0.16).asDiagonal().toDenseMatrix(),
      Eigen::Vector4d(0.7, 0.1, 0.2, 0.0));
  const Eigen::Vector2d u(-0.1, -0.1), z(-1.9, -1.8);
  Eigen::MatrixXd Pi[3];
  int i = 0;
  for (MassEstimator est :
       {MassEstimator::kExact, MassEstimator::kFixedSamples, MassEstimator::kMonteCarlo}) {
    BeliefUpdateOptions opt;
    opt.transition.mass.estimator = est;
    opt.transition.mass.num_samples = 20000;
    const HybridBeliefUpdate update(model, opt);
    auto ws = update.MakeWorkspace(1);
    HybridBelief next;
    std::mt19937_64 rng(3);
    if (est == MassEstimator::kMonteCarlo) {
      EXPECT_THROW(update.Update(b, u, z, &ws, &next), std::invalid_argument);
    }
    update.Update(b, u, z, &ws, &next, &rng);
    Pi[i++] = ws.transition_matrix;
    EXPECT_NO_THROW(next.Validate(1e-9));
  }
  // The moment-matched prior is correlated (the modes move it differently): (b) integrates one
  // dimension with 20000 fixed points.
  EXPECT_LT((Pi[0] - Pi[1]).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((Pi[0] - Pi[2]).cwiseAbs().maxCoeff(), 0.015);  // 20000 samples: se <= 0.0035
}

TEST(HybridBeliefUpdate, PosteriorCombinationIsTheMixtureMoments) {
  // CalcPosterior on a given prior (mode probabilities = b_q_hat): per-mode Kalman updates written
  // here, combined with p(q | z) ∝ b_q_hat[q] N(z; mu, P + W_q) (default) or with b_q_hat (eq. (6)
  // option).
  const HybridModel model = testing::MakeWalledModel();
  Eigen::Matrix2d P;
  P << 0.2, 0.03, 0.03, 0.5;
  const Eigen::Vector2d mu(-1.8, -1.7), z(-1.5, -1.95);
  const Eigen::Vector4d bq_hat(0.3, 0.3, 0.35, 0.05);
  const HybridBelief prior = HybridBelief::Gaussian(mu, P, bq_hat);
  Eigen::Vector2d means[4];
  Eigen::Matrix2d covs[4];
  double post[4], total = 0.0;
  for (int q = 0; q < 4; ++q) {
    const Eigen::Matrix2d W = model.mode(q).W;
    const Eigen::Matrix2d S = P + W;
    const Eigen::Matrix2d K = P * S.inverse();
    means[q] = mu + K * (z - mu);
    covs[q] = (Eigen::Matrix2d::Identity() - K) * P;
    const Eigen::Vector2d r = z - mu;
    post[q] = bq_hat(q) * std::exp(-0.5 * r.dot(S.inverse() * r)) / std::sqrt(S.determinant());
    total += post[q];
  }
  for (auto combine : {BeliefUpdateOptions::Combine::kPosteriorModeWeights,
                       BeliefUpdateOptions::Combine::kPriorModeWeights}) {
    BeliefUpdateOptions opt;
    opt.combine = combine;
    const HybridBeliefUpdate update(model, opt);
    auto ws = update.MakeWorkspace(1);
    HybridBelief next;
    update.CalcPosterior(prior, z, &ws, &next);
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
    double w[4];
    for (int q = 0; q < 4; ++q) {
      w[q] = combine == BeliefUpdateOptions::Combine::kPosteriorModeWeights ? post[q] / total
                                                                            : bq_hat(q);
      m += w[q] * means[q];
    }
    for (int q = 0; q < 4; ++q) C += w[q] * (covs[q] + (means[q] - m) * (means[q] - m).transpose());
    EXPECT_LT((next.mean(0) - m).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((next.covariance(0) - C).cwiseAbs().maxCoeff(), 1e-12);
    for (int q = 0; q < 4; ++q) EXPECT_NEAR(next.mode_probabilities()(q), post[q] / total, 1e-12);
  }
}

TEST(HybridBeliefUpdate, InPlaceUpdateEqualsOutOfPlace) {
  const HybridModel model = testing::MakeWalledModel();
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(2);
  HybridBelief b(Eigen::Vector2d(0.4, 0.6), {Eigen::Vector2d(-1.8, 3), Eigen::Vector2d(1, 1)},
                 {Eigen::Matrix2d::Identity(), 0.5 * Eigen::Matrix2d::Identity()},
                 Eigen::Vector4d(0.5, 0.3, 0.1, 0.1));
  HybridBelief out;
  update.Update(b, Eigen::Vector2d(-0.2, 0.1), Eigen::Vector2d(-1.5, 2.0), &ws, &out);
  update.Update(b, Eigen::Vector2d(-0.2, 0.1), Eigen::Vector2d(-1.5, 2.0), &ws, &b);
  for (int l = 0; l < 2; ++l) {
    EXPECT_EQ(out.mean(l), b.mean(l));
    EXPECT_EQ(out.covariance(l), b.covariance(l));
  }
  EXPECT_EQ(out.mode_probabilities(), b.mode_probabilities());
  EXPECT_EQ(out.weights(), b.weights());
}

}  // namespace
}  // namespace hpomdp

namespace hpomdp {
namespace {

// With a domain the mode masses of eq. (4) are those of the prior conditioned on it: the mass of
// N(-1.74, 0.39) beyond the wall at x = -2 is not contact with the wall. The prior is diagonal, so
// the conditioned Gaussian is N(truncated mean, truncated variance) in x (moments by quadrature)
// and wall_left's mass is Phi((-1.9 - mean) / sd) of it; without the domain it would be 0.399.
TEST(HybridBeliefUpdate, DomainMassesAreTakenInsideTheDomain) {
  const HybridModel model = testing::MakeWalledModel();
  BeliefUpdateOptions options;
  options.domain_lower = Eigen::Vector2d(-2, -2);
  options.domain_upper = Eigen::Vector2d(15, 15);
  const HybridBeliefUpdate with_domain(model, options);
  const HybridBeliefUpdate without(model);
  const HybridBelief prior = HybridBelief::Gaussian(
      Eigen::Vector2d(-1.74, 5.0), Eigen::Vector2d(0.39, 1.0).asDiagonal().toDenseMatrix(),
      Eigen::Vector4d(0.7, 0.1, 0.1, 0.1));
  BeliefUpdateWorkspace ws = with_domain.MakeWorkspace();
  with_domain.CalcTransitionMatrix(prior, &ws);
  const auto [mean, variance] = testing::SimpsonTruncatedMoments(-1.74, 0.39, -2.0, 15.0);
  const double want = 0.5 * std::erfc((mean + 1.9) / std::sqrt(2.0 * variance));
  EXPECT_NEAR(ws.mode_masses(1), want, 1e-9);
  BeliefUpdateWorkspace ws_free = without.MakeWorkspace();
  without.CalcTransitionMatrix(prior, &ws_free);
  EXPECT_NEAR(ws_free.mode_masses(1), 0.5 * std::erfc(0.16 / std::sqrt(2.0 * 0.39)), 1e-12);
  EXPECT_GT(ws_free.mode_masses(1) - ws.mode_masses(1), 0.1);
  // The prior itself is not changed by the masses' conditioning.
  EXPECT_EQ(prior.mean(0), Eigen::VectorXd(Eigen::Vector2d(-1.74, 5.0)));

  BeliefUpdateOptions bad = options;
  bad.domain_upper = Eigen::Vector3d(1, 2, 3);
  try {
    HybridBeliefUpdate update(model, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("domain_upper"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hpomdp

namespace hpomdp {
namespace {

// Consistency of the filter on a linear-Gaussian model (one mode, 3 states, 2 outputs, random
// A, C, V, W): the true start is drawn from the initial belief and process and observation noise
// from V and W (DrawStandardNormals, seeded), so the NEES (x - mu)' Sigma^-1 (x - mu) at a fixed
// step is chi-square(3) for each of 2000 independent runs. Its mean over the runs is then
// chi-square(6000) / 2000: 3 +- 3.29 sqrt(6000) / 2000 = [2.873, 3.127] holds with probability
// 99.9 %. Checked at steps 1, 5 and 20 (a wrong gain or covariance update shifts all of them).
TEST(HybridBeliefUpdate, LinearGaussianNeesIsChiSquare) {
  std::mt19937_64 model_rng(7);
  const int n = 3, m = 1, k = 2;
  const Eigen::MatrixXd A =
      0.9 * Eigen::MatrixXd::Identity(n, n) + RandomMatrix(n, n, &model_rng, 0.1);
  const Eigen::MatrixXd B = RandomMatrix(n, m, &model_rng, 1.0);
  const Eigen::MatrixXd C = RandomMatrix(k, n, &model_rng, 1.0);
  const Eigen::MatrixXd V = RandomSpd(n, &model_rng, 0.05);
  const Eigen::MatrixXd W = RandomSpd(k, &model_rng, 0.5);
  const HybridModel model(n, m, k,
                          {ModeSpec::Affine("only", A, B, Eigen::VectorXd::Zero(n), C,
                                            Eigen::VectorXd::Zero(k), V, W, std::nullopt)});
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  const Eigen::MatrixXd LV = V.llt().matrixL(), LW = W.llt().matrixL();
  const Eigen::MatrixXd P0 = Eigen::MatrixXd::Identity(n, n);
  const int runs = 2000;
  double sum1 = 0, sum5 = 0, sum20 = 0;
  std::mt19937_64 rng(2026);
  Eigen::VectorXd xi_n(n), xi_k(k);
  for (int r = 0; r < runs; ++r) {
    HybridBelief belief =
        HybridBelief::Gaussian(Eigen::VectorXd::Zero(n), P0, Eigen::VectorXd::Ones(1));
    DrawStandardNormals(&rng, xi_n);
    Eigen::VectorXd x = xi_n;  // P0 = I
    for (int t = 1; t <= 20; ++t) {
      const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, std::sin(t));
      DrawStandardNormals(&rng, xi_n);
      x = A * x + B * u + LV * xi_n;
      DrawStandardNormals(&rng, xi_k);
      const Eigen::VectorXd z = C * x + LW * xi_k;
      update.Update(belief, u, z, &ws, &belief);
      const Eigen::VectorXd e = x - belief.mean(0);
      const double nees = e.dot(belief.covariance(0).llt().solve(e));
      if (t == 1) sum1 += nees;
      if (t == 5) sum5 += nees;
      if (t == 20) sum20 += nees;
    }
  }
  std::cout << "linear-Gaussian mean NEES over " << runs << " runs: step 1 " << sum1 / runs
            << ", step 5 " << sum5 / runs << ", step 20 " << sum20 / runs << "\n";
  for (const double mean : {sum1 / runs, sum5 / runs, sum20 / runs}) {
    EXPECT_GT(mean, 2.873);
    EXPECT_LT(mean, 3.127);
  }
}

}  // namespace
}  // namespace hpomdp
