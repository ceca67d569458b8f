#include "hpomdp/estimators/gaussian_region_mass.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "hpomdp/estimators/normal_distribution.h"

namespace hpomdp {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

struct McResult {
  double p;
  double se;  // standard error sqrt(p (1 - p) / N)
};

// Independent reference: N plain Monte-Carlo samples through a symmetric square root (eigen
// decomposition, works for PSD), counted with GuardSet::Contains.
McResult ReferenceMonteCarlo(const GuardSet& g, const Eigen::VectorXd& mean,
                             const Eigen::MatrixXd& cov, int N, std::uint64_t seed) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  const Eigen::MatrixXd root =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd xi(mean.size());
  long inside = 0;
  for (int s = 0; s < N; ++s) {
    for (Eigen::Index i = 0; i < xi.size(); ++i) xi(i) = normal(rng);
    if (g.Contains(mean + root * xi)) ++inside;
  }
  const double p = static_cast<double>(inside) / N;
  return {p, std::sqrt(std::max(p * (1 - p), 1e-12) / N)};
}

Eigen::MatrixXd Cov2(double s1, double s2, double rho) {
  Eigen::Matrix2d c;
  c << s1 * s1, rho * s1 * s2, rho * s1 * s2, s2 * s2;
  return c;
}

TEST(GaussianRegionMass, ExactDiagonalBoxMatchesMonteCarloAndClosedForm) {
  GaussianRegionMass mass(2);
  auto ws = mass.MakeWorkspace<double>();
  const GuardSet box = GuardSet::Box(Eigen::Vector2d(-1.9, -kInf), Eigen::Vector2d(kInf, -1.9));
  const Eigen::Vector2d mu(-1.5, -1.0);
  const Eigen::MatrixXd cov = Cov2(0.8, 1.3, 0.0);
  const double p = mass.Mass(box, Eigen::VectorXd(mu), cov, &ws);
  const double closed = (1.0 - NormalCdf((-1.9 + 1.5) / 0.8)) * NormalCdf((-1.9 + 1.0) / 1.3);
  EXPECT_NEAR(p, closed, 1e-15);
  const McResult mc = ReferenceMonteCarlo(box, mu, cov, 1000000, 1);
  EXPECT_NEAR(p, mc.p, 4 * mc.se);
}

TEST(GaussianRegionMass, ExactCorrelated2dMatchesMonteCarlo) {
  GaussianRegionMass mass(2);
  auto ws = mass.MakeWorkspace<double>();
  const GuardSet goal = GuardSet::Box(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2));
  const GuardSet bottom = GuardSet::Box(Eigen::Vector2d(-1.9, -kInf), Eigen::Vector2d(kInf, -1.9));
  for (double rho : {-0.9, -0.3, 0.5, 0.97}) {
    const Eigen::Vector2d mu(0.1, -0.05);
    const Eigen::MatrixXd cov = Cov2(0.3, 0.2, rho);
    const double p = mass.Mass(goal, Eigen::VectorXd(mu), cov, &ws);
    const McResult mc = ReferenceMonteCarlo(goal, mu, cov, 1000000, 2);
    EXPECT_NEAR(p, mc.p, 4 * mc.se) << rho;
    const Eigen::Vector2d mu2(-1.0, -1.5);
    const Eigen::MatrixXd cov2 = Cov2(1.0, 0.7, rho);
    const double p2 = mass.Mass(bottom, Eigen::VectorXd(mu2), cov2, &ws);
    const McResult mc2 = ReferenceMonteCarlo(bottom, mu2, cov2, 1000000, 3);
    EXPECT_NEAR(p2, mc2.p, 4 * mc2.se) << rho;
  }
}

TEST(GaussianRegionMass, ExactCorrelated3dSovAccuracy) {
  GaussianRegionMass mass(3);
  auto ws = mass.MakeWorkspace<double>();
  // Block-diagonal covariance: the exact answer is BVN x Phi (computed here by other routines).
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.topLeftCorner<2, 2>() = Cov2(1.0, 2.0, 0.6);
  cov(2, 2) = 0.5;
  const GuardSet box = GuardSet::Box(Eigen::Vector3d(-1, -kInf, 0), Eigen::Vector3d(1, 1.5, 2));
  const Eigen::Vector3d mu(0.2, -0.3, 0.4);
  const double p = mass.Mass(box, Eigen::VectorXd(mu), Eigen::MatrixXd(cov), &ws);
  const double bvn = BivariateNormalCdf(0.8, 0.9, 0.6) - BivariateNormalCdf(-1.2, 0.9, 0.6);
  const double phi = NormalCdf(1.6 / std::sqrt(0.5)) - NormalCdf(-0.4 / std::sqrt(0.5));
  EXPECT_NEAR(p, bvn * phi, 2e-4);
  // Fully correlated 3-D against Monte Carlo.
  Eigen::Matrix3d c3;
  c3 << 1.0, 0.5, -0.3, 0.5, 2.0, 0.4, -0.3, 0.4, 0.8;
  const GuardSet box3 =
      GuardSet::Box(Eigen::Vector3d(-0.5, -1, -kInf), Eigen::Vector3d(1.5, 2, 0.5));
  const double p3 = mass.Mass(box3, Eigen::VectorXd(mu), Eigen::MatrixXd(c3), &ws);
  const McResult mc = ReferenceMonteCarlo(box3, mu, c3, 1000000, 4);
  EXPECT_NEAR(p3, mc.p, 4 * mc.se + 2e-4);
}

TEST(GaussianRegionMass, HalfSpaceIsExactAndPolytopeMatchesMonteCarlo) {
  GaussianRegionMass mass(2, {}, 3);
  auto ws = mass.MakeWorkspace<double>();
  const Eigen::Vector2d a(1.0, -2.0);
  const GuardSet h = GuardSet::HalfSpace(a, 0.7);
  const Eigen::Vector2d mu(0.3, 0.1);
  const Eigen::MatrixXd cov = Cov2(1.0, 0.5, 0.4);
  const double p = mass.Mass(h, Eigen::VectorXd(mu), cov, &ws);
  EXPECT_NEAR(p, NormalCdf((0.7 - a.dot(mu)) / std::sqrt(a.dot(cov * a))), 1e-15);
  Eigen::Matrix<double, 3, 2> A;
  A << -1, 0, 0, -1, 1, 1;  // triangle x, y >= 0, x + y <= 1 (3 rows in 2-D: singular 3x3)
  const GuardSet tri = GuardSet::Polytope(A, Eigen::Vector3d(0, 0, 1));
  const double pt = mass.Mass(tri, Eigen::VectorXd(mu), cov, &ws);
  const McResult mc = ReferenceMonteCarlo(tri, mu, cov, 1000000, 5);
  EXPECT_NEAR(pt, mc.p, 4 * mc.se + 1e-3);
  // Two rows (a wedge): exact through the bivariate CDF.
  const GuardSet wedge = GuardSet::Polytope(A.topRows<2>(), Eigen::Vector2d(0, 0));
  const double pw = mass.Mass(wedge, Eigen::VectorXd(mu), cov, &ws);
  const McResult mcw = ReferenceMonteCarlo(wedge, mu, cov, 1000000, 6);
  EXPECT_NEAR(pw, mcw.p, 4 * mcw.se);
}

TEST(GaussianRegionMass, SemidefiniteCovariancesGiveNoNaN) {
  for (MassEstimator est : {MassEstimator::kExact, MassEstimator::kFixedSamples}) {
    RegionMassOptions opt;
    opt.estimator = est;
    GaussianRegionMass mass(2, opt);
    auto ws = mass.MakeWorkspace<double>();
    const GuardSet left = GuardSet::Box(Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(-1.9, kInf));
    const GuardSet goal = GuardSet::Box(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2));
    // x pinned exactly at the wall (variance 0).
    const Eigen::MatrixXd pinned = Eigen::Vector2d(0.0, 4.0).asDiagonal();
    EXPECT_EQ(mass.Mass(left, Eigen::VectorXd(Eigen::Vector2d(-2, 3)), pinned, &ws), 1.0);
    EXPECT_EQ(mass.Mass(left, Eigen::VectorXd(Eigen::Vector2d(-1.0, 3)), pinned, &ws), 0.0);
    const double pg = mass.Mass(goal, Eigen::VectorXd(Eigen::Vector2d(0.1, 0.0)), pinned, &ws);
    EXPECT_NEAR(pg, NormalCdf(0.1) - NormalCdf(-0.1), 1e-12);
    // Rank-1 covariance along x = y: P(-0.2 <= t <= 0.2) for t ~ N(0, 1).
    const Eigen::MatrixXd line = Eigen::Matrix2d::Ones();
    const double pl = mass.Mass(goal, Eigen::VectorXd(Eigen::Vector2d::Zero()), line, &ws);
    EXPECT_TRUE(std::isfinite(pl));
    // Exact for (b) too, whatever its samples: separation of variables integrates t's probability
    // analytically and y = t is then deterministic and inside, so no sampling error remains
    // (measured 4e-16).
    EXPECT_NEAR(pl, NormalCdf(0.2) - NormalCdf(-0.2), 1e-12);
    // All-zero covariance: an indicator.
    const Eigen::MatrixXd zero = Eigen::Matrix2d::Zero();
    EXPECT_EQ(mass.Mass(goal, Eigen::VectorXd(Eigen::Vector2d(0.1, 0.1)), zero, &ws), 1.0);
    EXPECT_EQ(mass.Mass(goal, Eigen::VectorXd(Eigen::Vector2d(0.3, 0.1)), zero, &ws), 0.0);
  }
}

TEST(GaussianRegionMass, FixedSamplesAreAccurateSmoothAndDifferentiable) {
  RegionMassOptions opt;
  opt.estimator = MassEstimator::kFixedSamples;
  opt.num_samples = 100;
  GaussianRegionMass fixed(2, opt);
  GaussianRegionMass exact(2);
  auto ws = fixed.MakeWorkspace<double>();
  auto wse = exact.MakeWorkspace<double>();
  const GuardSet goal = GuardSet::Box(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2));
  const Eigen::MatrixXd cov = Cov2(0.3, 0.25, 0.6);
  Eigen::VectorXd mu = Eigen::Vector2d(0.05, -0.1);
  const double p = fixed.Mass(goal, mu, cov, &ws);
  EXPECT_NEAR(p, exact.Mass(goal, mu, cov, &wse), 0.01);  // SOV with 100 points in 1 dimension
  // Deterministic: the same call gives the same bits.
  EXPECT_EQ(p, fixed.Mass(goal, mu, cov, &ws));
  // Continuous in the mean: a 1e-7 step changes the mass by O(1e-7) (an indicator average would
  // jump by multiples of 1/100 somewhere along a sweep; check a sweep of 2000 small steps).
  double prev = p, max_jump = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    Eigen::VectorXd m2 = mu;
    m2(0) += i * 1e-4;
    const double v = fixed.Mass(goal, m2, cov, &ws);
    max_jump = std::max(max_jump, std::abs(v - prev));
    prev = v;
  }
  EXPECT_LT(max_jump, 5e-4);  // |dp/dmu| <= ~2 here, times the 1e-4 step
  // AutoDiff derivative with respect to the mean and one covariance entry vs central differences.
  VectorX<AutoDiff> mu_ad(2);
  MatrixX<AutoDiff> cov_ad(2, 2);
  mu_ad(0) = AutoDiff(mu(0), 3, 0);
  mu_ad(1) = AutoDiff(mu(1), 3, 1);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) cov_ad(i, j) = AutoDiff(cov(i, j), AutoDiffDerivatives::Zero(3));
  cov_ad(0, 1).derivatives()(2) = 1.0;  // d/d(cov01) with cov10 tied
  cov_ad(1, 0).derivatives()(2) = 1.0;
  auto ws_ad = fixed.MakeWorkspace<AutoDiff>();
  const AutoDiff pad = fixed.Mass(goal, mu_ad, cov_ad, &ws_ad);
  EXPECT_NEAR(pad.value(), p, 1e-15);
  const double h = 1e-6;
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd mp = mu, mm = mu;
    Eigen::MatrixXd cp = cov, cm = cov;
    if (d < 2) {
      mp(d) += h;
      mm(d) -= h;
    } else {
      cp(0, 1) += h, cp(1, 0) += h, cm(0, 1) -= h, cm(1, 0) -= h;
    }
    const double fd = (fixed.Mass(goal, mp, cp, &ws) - fixed.Mass(goal, mm, cm, &ws)) / (2 * h);
    EXPECT_NEAR(pad.derivatives()(d), fd, 1e-6) << d;
  }
  // Same for the exact estimator (BVN with its analytic derivatives).
  auto wse_ad = exact.MakeWorkspace<AutoDiff>();
  const AutoDiff pe = exact.Mass(goal, mu_ad, cov_ad, &wse_ad);
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd mp = mu, mm = mu;
    Eigen::MatrixXd cp = cov, cm = cov;
    if (d < 2) {
      mp(d) += h;
      mm(d) -= h;
    } else {
      cp(0, 1) += h, cp(1, 0) += h, cm(0, 1) -= h, cm(1, 0) -= h;
    }
    const double fd = (exact.Mass(goal, mp, cp, &wse) - exact.Mass(goal, mm, cm, &wse)) / (2 * h);
    EXPECT_NEAR(pe.derivatives()(d), fd, 1e-7) << d;
  }
}

TEST(GaussianRegionMass, ExactDiagonalDerivativeSeesCorrelation) {
  // At zero correlation the product shortcut must not drop d/d(cov01) = phi2 * ... : the exact path
  // keeps it when the off-diagonal carries a derivative.
  GaussianRegionMass exact(2);
  auto ws = exact.MakeWorkspace<AutoDiff>();
  auto wsd = exact.MakeWorkspace<double>();
  const GuardSet q1 = GuardSet::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(kInf, kInf));
  VectorX<AutoDiff> mu(2);
  mu << AutoDiff(0.0), AutoDiff(0.0);
  MatrixX<AutoDiff> cov(2, 2);
  cov << AutoDiff(1.0), AutoDiff(0.0, 1, 0), AutoDiff(0.0, 1, 0), AutoDiff(1.0);
  const AutoDiff p = exact.Mass(q1, mu, cov, &ws);
  EXPECT_NEAR(p.value(), 0.25, 1e-15);
  // P(X > 0, Y > 0) = 1/4 + asin(rho)/(2 pi): derivative 1/(2 pi) at rho = 0.
  EXPECT_NEAR(p.derivatives()(0), 1.0 / (2 * M_PI), 1e-12);
}

TEST(GaussianRegionMass, PredicateUsesFixedSamplesAndMonteCarloIsSeeded) {
  RegionMassOptions opt;
  opt.num_samples = 20000;
  GaussianRegionMass mass(2, opt);
  auto ws = mass.MakeWorkspace<double>();
  const GuardSet disk = GuardSet::Predicate(
      2, [](const Eigen::VectorXd& x) { return x.squaredNorm() <= 1.0; }, "unit disk");
  const Eigen::VectorXd mu = Eigen::Vector2d::Zero();
  const Eigen::MatrixXd cov = Eigen::Matrix2d::Identity();
  // P(|x|^2 <= 1) for a standard 2-D normal = 1 - exp(-1/2) (chi-square with 2 dof).
  const double exact = 1.0 - std::exp(-0.5);
  const double se = std::sqrt(exact * (1 - exact) / opt.num_samples);
  EXPECT_NEAR(mass.Mass(disk, mu, cov, &ws), exact, 4 * se);
  std::vector<std::optional<GuardSet>> regions{disk, std::nullopt};
  Eigen::VectorXd m1(2), m2(2);
  std::mt19937_64 r1(7), r2(7);
  mass.MonteCarloMasses(regions, mu, cov, &r1, &ws, &m1);
  mass.MonteCarloMasses(regions, mu, cov, &r2, &ws, &m2);
  EXPECT_EQ(m1(0), m2(0));  // same seed, same answer
  EXPECT_EQ(m1(1), 0.0);
  EXPECT_NEAR(m1(0), exact, 4 * se);
  EXPECT_THROW(mass.MonteCarloMasses(regions, mu, cov, nullptr, &ws, &m1), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
