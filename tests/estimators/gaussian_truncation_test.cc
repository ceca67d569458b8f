#include "hpomdp/estimators/gaussian_truncation.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Moments of the standard normal on [a, b] by composite Simpson quadrature of t^k exp(-a t - t^2/2)
// over t = x - a in [0, b - a] (the factor phi(a) cancels, so nothing underflows however far out
// a is), for 0 <= a < b. Independent of the closed forms under test.
TruncatedNormalMoments QuadratureMoments(double a, double b) {
  const double width = std::min(b - a, 60.0 / std::max(a, 1.0));
  const int N = 200000;
  const double h = width / N;
  double s0 = 0, s1 = 0, s2 = 0;
  for (int k = 0; k <= N; ++k) {
    const double t = k * h;
    const double w = (k == 0 || k == N) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double f = w * std::exp(-a * t - 0.5 * t * t);
    s0 += f;
    s1 += f * t;
    s2 += f * t * t;
  }
  const double mean_t = s1 / s0;
  TruncatedNormalMoments m;
  m.mean = a + mean_t;
  m.variance = s2 / s0 - mean_t * mean_t;
  m.log_mass = -0.5 * a * a - 0.5 * std::log(2 * std::numbers::pi) + std::log(s0 * h / 3);
  return m;
}

TEST(StandardTruncatedNormalMomentsTest, MatchQuadratureInsideAndInTheTails) {
  struct Case {
    double a, b;
  };
  // Straddling, one-sided, two-sided in the tail, narrow, and mirrored into the lower tail.
  for (const Case c : {Case{0.0, 3.0}, Case{0.5, 2.0}, Case{1.0, kInf}, Case{3.0, 3.5},
                       Case{5.0, kInf}, Case{8.0, 25.0}, Case{12.0, 12.1}, Case{40.0, kInf}}) {
    const TruncatedNormalMoments want = QuadratureMoments(c.a, c.b);
    const TruncatedNormalMoments got = StandardTruncatedNormalMoments(c.a, c.b);
    SCOPED_TRACE(::testing::Message() << "[" << c.a << ", " << c.b << "]");
    EXPECT_NEAR(got.mean, want.mean, 1e-9 * std::max(1.0, std::abs(want.mean)));
    EXPECT_NEAR(got.variance, want.variance, 1e-7 * want.variance);
    EXPECT_NEAR(got.log_mass, want.log_mass, 1e-8 * std::max(1.0, std::abs(want.log_mass)));
    const TruncatedNormalMoments mirrored = StandardTruncatedNormalMoments(-c.b, -c.a);
    EXPECT_DOUBLE_EQ(mirrored.mean, -got.mean);
    EXPECT_DOUBLE_EQ(mirrored.variance, got.variance);
  }
}

TEST(StandardTruncatedNormalMomentsTest, StraddlingIntervalMatchesTextbookFormula) {
  // [-1, 2]: mean (phi(-1) - phi(2)) / Z, variance 1 + (-phi(-1) - 2 phi(2)) / Z - mean^2.
  const auto phi = [](double x) {
    return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi);
  };
  const auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  const double Z = Phi(2) - Phi(-1);
  const double mean = (phi(-1) - phi(2)) / Z;
  const double var = 1 + (-phi(-1) - 2 * phi(2)) / Z - mean * mean;
  const TruncatedNormalMoments m = StandardTruncatedNormalMoments(-1, 2);
  EXPECT_NEAR(m.mean, mean, 1e-14);
  EXPECT_NEAR(m.variance, var, 1e-14);
  EXPECT_NEAR(m.log_mass, std::log(Z), 1e-14);
}

TEST(StandardTruncatedNormalMomentsTest, FarTailFollowsTheAsymptoticSeries) {
  // One-sided [a, inf): mean a + 1/a - 2/a^3 + 10/a^5 - ..., variance 1/a^2 - 6/a^4 + 50/a^6 - ...;
  // the error of the truncated series is of the order of the next term, below 1e3/a^7 and 1e3/a^8.
  for (double a = 10; a <= 40; a += 5) {
    const TruncatedNormalMoments m = StandardTruncatedNormalMoments(a, kInf);
    EXPECT_NEAR(m.mean, a + 1 / a - 2 / std::pow(a, 3) + 10 / std::pow(a, 5), 1e3 / std::pow(a, 7));
    EXPECT_NEAR(m.variance, 1 / (a * a) - 6 / std::pow(a, 4) + 50 / std::pow(a, 6),
                1e3 / std::pow(a, 8));
    EXPECT_GT(m.variance, 0.0);
  }
}

TEST(TruncateGaussianToBoxTest, OneDimensionalFarOutsideLandsInsideWithTheTruncatedMoments) {
  // N(-10, 1) on [-2, 15]: 8 sigma out. The truncated normal: mean -2 + 1/8-ish, variance ~1/64.
  Eigen::VectorXd mean(1), lower(1), upper(1);
  Eigen::MatrixXd cov(1, 1);
  mean << -10;
  cov << 1;
  lower << -2;
  upper << 15;
  ASSERT_EQ(TruncateGaussianToBox(lower, upper, &mean, &cov), 1);
  const TruncatedNormalMoments want = QuadratureMoments(8.0, 25.0);
  EXPECT_NEAR(mean(0), -10 + want.mean, 1e-9);
  EXPECT_NEAR(cov(0, 0), want.variance, 1e-9);
  EXPECT_GT(mean(0), -2.0);

  // N(-6, 0.1): 12.6 sigma out; the variance stays positive.
  mean << -6;
  cov << 0.1;
  TruncateGaussianToBox(lower, upper, &mean, &cov);
  const double a = 4.0 / std::sqrt(0.1);
  const TruncatedNormalMoments far = QuadratureMoments(a, 21.0 / std::sqrt(0.1));
  EXPECT_GT(cov(0, 0), 0.0);
  EXPECT_NEAR(cov(0, 0), 0.1 * far.variance, 1e-7 * 0.1 * far.variance);
  EXPECT_NEAR(mean(0), -6 + std::sqrt(0.1) * far.mean, 1e-10);
}

// Draws n-dimensional N(mean, cov) samples with Box-Muller normals from a seeded generator and
// returns the mean and covariance of those inside the box.
void MonteCarloTruncated(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, int samples,
                         Eigen::VectorXd* m, Eigen::MatrixXd* c, int* kept) {
  std::mt19937_64 rng(20261214);
  const auto uniform = [&rng]() { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  const Eigen::MatrixXd L = cov.llt().matrixL();
  const int n = static_cast<int>(mean.size());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n), z(n);
  Eigen::MatrixXd outer = Eigen::MatrixXd::Zero(n, n);
  *kept = 0;
  for (int s = 0; s < samples; ++s) {
    for (int i = 0; i < n; ++i) {
      z(i) = std::sqrt(-2 * std::log(uniform())) * std::cos(2 * std::numbers::pi * uniform());
    }
    const Eigen::VectorXd x = mean + L * z;
    if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) continue;
    sum += x;
    outer += x * x.transpose();
    ++*kept;
  }
  *m = sum / *kept;
  *c = outer / *kept - *m * m->transpose();
}

// With one coordinate truncated the method is the exact conditional: compare with 10^6 samples,
// within 5 standard errors (sd / sqrt(kept) for a mean, sqrt((s_jj s_kk + s_jk^2) / kept) for a
// covariance entry).
void ExpectMatchesMonteCarlo(const Eigen::VectorXd& mean0, const Eigen::MatrixXd& cov0,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  Eigen::VectorXd mean = mean0;
  Eigen::MatrixXd cov = cov0;
  ASSERT_EQ(TruncateGaussianToBox(lower, upper, &mean, &cov), 1);
  Eigen::VectorXd mc_mean;
  Eigen::MatrixXd mc_cov;
  int kept = 0;
  MonteCarloTruncated(mean0, cov0, lower, upper, 1000000, &mc_mean, &mc_cov, &kept);
  ASSERT_GT(kept, 100000);
  for (int j = 0; j < mean.size(); ++j) {
    EXPECT_NEAR(mean(j), mc_mean(j), 5 * std::sqrt(mc_cov(j, j) / kept)) << "mean " << j;
    for (int k = 0; k < mean.size(); ++k) {
      const double se =
          std::sqrt((mc_cov(j, j) * mc_cov(k, k) + mc_cov(j, k) * mc_cov(j, k)) / kept);
      EXPECT_NEAR(cov(j, k), mc_cov(j, k), 5 * se) << "cov " << j << "," << k;
    }
  }
}

TEST(TruncateGaussianToBoxTest, OneActiveCoordinateIsTheExactConditionalIn2D) {
  Eigen::Vector2d mean(1.0, 2.0), lower(0.5, -kInf), upper(kInf, kInf);
  Eigen::Matrix2d cov;
  cov << 2.0, 0.8, 0.8, 1.5;  // non-unit, correlated
  ExpectMatchesMonteCarlo(mean, cov, lower, upper);
}

TEST(TruncateGaussianToBoxTest, OneActiveCoordinateIsTheExactConditionalIn3D) {
  Eigen::Vector3d mean(0.0, 1.0, -1.0), lower(-kInf, -kInf, -1.5), upper(kInf, kInf, 0.0);
  Eigen::Matrix3d cov;
  cov << 4.0, 1.2, -0.6, 1.2, 2.0, 0.3, -0.6, 0.3, 0.5;  // positive definite (det 1.768)
  ExpectMatchesMonteCarlo(mean, cov, lower, upper);
}

TEST(TruncateGaussianToBoxTest, DiagonalCovarianceTruncatesEachCoordinateExactly) {
  Eigen::VectorXd mean = Eigen::Vector2d(-1.0, 3.0);
  const Eigen::VectorXd lower = Eigen::Vector2d(0.0, -1.0), upper = Eigen::Vector2d(2.0, 2.5);
  Eigen::MatrixXd cov = Eigen::Vector2d(4.0, 0.25).asDiagonal();
  TruncateGaussianToBox(lower, upper, &mean, &cov);
  const TruncatedNormalMoments x = QuadratureMoments(0.5, 1.5);  // (0 - -1)/2, (2 - -1)/2
  const TruncatedNormalMoments y = StandardTruncatedNormalMoments(-8.0, -1.0);  // mirrored tail
  const TruncatedNormalMoments y_want = QuadratureMoments(1.0, 8.0);
  EXPECT_NEAR(mean(0), -1.0 + 2.0 * x.mean, 1e-9);
  EXPECT_NEAR(cov(0, 0), 4.0 * x.variance, 1e-8);
  EXPECT_NEAR(y.mean, -y_want.mean, 1e-9);
  EXPECT_NEAR(mean(1), 3.0 + 0.5 * y.mean, 1e-9);
  EXPECT_NEAR(cov(1, 1), 0.25 * y_want.variance, 1e-9);
  EXPECT_EQ(cov(0, 1), 0.0);
}

TEST(TruncateGaussianToBoxTest, CorrelatedCorrectionNeverPushesAMeanBackOut) {
  // y is 7 sigma below the box; its correction moves x (correlation -1/sqrt(3)) far below x's
  // bound. The result must satisfy every bound.
  Eigen::VectorXd mean = Eigen::Vector2d(1.0, -9.0);
  const Eigen::VectorXd lower = Eigen::Vector2d(-2.0, -2.0), upper = Eigen::Vector2d(15.0, 15.0);
  Eigen::MatrixXd cov(2, 2);
  cov << 3.0, -1.0, -1.0, 1.0;
  const Eigen::MatrixXd prior = cov;
  TruncateGaussianToBox(lower, upper, &mean, &cov);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(mean(i), lower(i));
    EXPECT_LE(mean(i), upper(i));
    EXPECT_GT(cov(i, i), 0.0);
    EXPECT_LT(cov(i, i), prior(i, i));
  }
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov).eigenvalues().minCoeff(), 0.0);
}

TEST(TruncateGaussianToBoxTest, RandomGaussiansAndBoxesKeepEveryGuarantee) {
  // 3-D Gaussians with scales from 1e-3 to 1e3, correlations up to 0.95 and means up to 40 sigma
  // outside: the mean ends inside, variances positive and not above the prior's, covariance PSD.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 5000; ++trial) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    const double rho = 0.95 * (2 * unit(rng) - 1);
    R(0, 1) = R(1, 0) = rho;
    R(1, 2) = R(2, 1) = 0.9 * std::sqrt(1 - rho * rho) * (2 * unit(rng) - 1);  // keeps R PD
    const Eigen::Vector3d sd(std::pow(10.0, 6 * unit(rng) - 3), std::pow(10.0, 6 * unit(rng) - 3),
                             std::pow(10.0, 6 * unit(rng) - 3));
    Eigen::MatrixXd cov = sd.asDiagonal() * R * sd.asDiagonal();
    Eigen::VectorXd lower(3), upper(3), mean(3);
    for (int i = 0; i < 3; ++i) {
      lower(i) = -1.0;
      upper(i) = 1.0 + 10 * unit(rng);
      mean(i) = lower(i) + sd(i) * (80 * unit(rng) - 40);
    }
    const Eigen::MatrixXd prior = cov;
    TruncateGaussianToBox(lower, upper, &mean, &cov);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " mean " << mean.transpose()
                                      << " cov " << cov << " prior " << prior);
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(std::isfinite(mean(i)));
      ASSERT_GE(mean(i), lower(i));
      ASSERT_LE(mean(i), upper(i));
      ASSERT_GT(cov(i, i), 0.0);
      ASSERT_LE(cov(i, i), prior(i, i) * (1 + 1e-12));
    }
    const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov).eigenvalues()(0);
    ASSERT_GE(min_eig, -1e-9 * cov.diagonal().maxCoeff());
  }
}

TEST(TruncateGaussianToBoxTest, InsideMassLeavesTheGaussianAlone) {
  Eigen::VectorXd mean = Eigen::Vector2d(5.0, 5.0);
  const Eigen::VectorXd lower = Eigen::Vector2d(-2.0, -2.0), upper = Eigen::Vector2d(15.0, 15.0);
  Eigen::MatrixXd cov = 0.01 * Eigen::Matrix2d::Identity();
  EXPECT_EQ(TruncateGaussianToBox(lower, upper, &mean, &cov), 0);
  EXPECT_EQ(mean, Eigen::VectorXd(Eigen::Vector2d(5.0, 5.0)));
}

TEST(TruncateGaussianToBoxTest, BadArgumentsAreNamed) {
  Eigen::VectorXd mean = Eigen::Vector2d(0, 0), lower = Eigen::Vector2d(-1, -1);
  Eigen::VectorXd upper = Eigen::Vector3d(1, 1, 1);
  Eigen::MatrixXd cov = Eigen::Matrix2d::Identity();
  EXPECT_THROW(TruncateGaussianToBox(lower, upper, &mean, &cov), std::invalid_argument);
  upper = Eigen::Vector2d(1, -2);
  EXPECT_THROW(TruncateGaussianToBox(lower, upper, &mean, &cov), std::invalid_argument);
  upper = Eigen::Vector2d(1, 1);
  cov(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TruncateGaussianToBox(lower, upper, &mean, &cov), std::runtime_error);
  EXPECT_THROW(StandardTruncatedNormalMoments(1.0, 0.0), std::invalid_argument);
}

// A coordinate pinned at a wall (V = 0 and a precise reading every step) reaches a variance of
// 5e-324 while the push into the wall puts its mean 0.1 outside: dividing by that variance made the
// other coordinate's variance NaN. Such a coordinate is a point and is projected onto the box.
TEST(TruncateGaussianToBoxTest, APointOutsideIsProjectedWithoutNaN) {
  const Eigen::VectorXd lower = Eigen::Vector2d(-2, -2), upper = Eigen::Vector2d(15, 15);
  for (double tiny : {4.94066e-324, 1e-300, 1e-30, 0.0}) {
    Eigen::VectorXd mean = Eigen::Vector2d(3.0, -2.1);  // x 8 sigma inside: left alone
    Eigen::MatrixXd cov = Eigen::Vector2d(0.3715, tiny).asDiagonal();
    EXPECT_EQ(TruncateGaussianToBox(lower, upper, &mean, &cov), 1) << tiny;
    EXPECT_EQ(mean, Eigen::VectorXd(Eigen::Vector2d(3.0, -2.0))) << tiny;
    EXPECT_EQ(cov, Eigen::MatrixXd(Eigen::Vector2d(0.3715, 0.0).asDiagonal())) << tiny;
  }
  // Inside, a point is left alone.
  Eigen::VectorXd mean = Eigen::Vector2d(3.0, -2.0);
  Eigen::MatrixXd cov = Eigen::Vector2d(0.3715, 1e-300).asDiagonal();
  const Eigen::MatrixXd before = cov;
  EXPECT_EQ(TruncateGaussianToBox(lower, upper, &mean, &cov), 0);
  EXPECT_EQ(cov, before);
}

}  // namespace
}  // namespace hpomdp
