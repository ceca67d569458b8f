#include "hpomdp/estimators/filter_math.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "hpomdp/framework/math/cholesky.h"

namespace hpomdp {
namespace {

Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937_64* rng) {
  std::normal_distribution<double> nd;
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < M.size(); ++i) M.data()[i] = nd(*rng);
  return M;
}

Eigen::MatrixXd RandomSpd(int n, double floor, std::mt19937_64* rng) {
  const Eigen::MatrixXd F = RandomMatrix(n, n, rng);
  return F * F.transpose() + floor * Eigen::MatrixXd::Identity(n, n);
}

// Against the textbook Kalman update with an explicit inverse: K = P H' S^-1, mean mu + K r,
// covariance (I - K H) P (the Joseph form equals it for the optimal gain).
TEST(FilterMath, JosephUpdateIsTheTextbookKalmanUpdate) {
  std::mt19937_64 rng(11);
  const int n = 4, k = 3;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd P = RandomSpd(n, 0.1, &rng), W = RandomSpd(k, 0.2, &rng);
    const Eigen::MatrixXd H = RandomMatrix(k, n, &rng);
    const Eigen::VectorXd mu = RandomMatrix(n, 1, &rng), r = RandomMatrix(k, 1, &rng);
    FilterWorkspace<double> fw(n, k);
    ASSERT_TRUE(FactorInnovationCovariance<double>(H, P, W, &fw));
    fw.innov = r;
    Eigen::VectorXd mean(n);
    Eigen::MatrixXd cov(n, n);
    JosephUpdate<double>(mu, P, H, W, &fw, &mean, &cov);
    const Eigen::MatrixXd S = H * P * H.transpose() + W;
    const Eigen::MatrixXd K = P * H.transpose() * S.inverse();
    const Eigen::MatrixXd cov_ref = (Eigen::MatrixXd::Identity(n, n) - K * H) * P;
    EXPECT_LT((fw.S - S).norm(), 1e-12 * S.norm()) << trial;
    EXPECT_LT((mean - (mu + K * r)).norm(), 1e-10 * (1 + mean.norm())) << trial;
    EXPECT_LT((cov - cov_ref).norm(), 1e-10 * (1 + cov_ref.norm())) << trial;
  }
}

// Against log N(r; 0, S) from the explicit inverse and determinant; the constant-free form differs
// by exactly the constant 0.5 k log 2 pi.
TEST(FilterMath, LogLikelihoodIsTheGaussianLogDensity) {
  std::mt19937_64 rng(12);
  const int n = 3, k = 3;
  const Eigen::MatrixXd P = RandomSpd(n, 0.1, &rng), W = RandomSpd(k, 0.3, &rng);
  const Eigen::MatrixXd H = RandomMatrix(k, n, &rng);
  const Eigen::VectorXd r = RandomMatrix(k, 1, &rng);
  FilterWorkspace<double> fw(n, k);
  ASSERT_TRUE(FactorInnovationCovariance<double>(H, P, W, &fw));
  fw.innov = r;
  const double normalized = GaussianLogLikelihood(LogLikelihoodForm::kNormalized, &fw);
  const double without = GaussianLogLikelihood(LogLikelihoodForm::kWithoutConstant, &fw);
  const Eigen::MatrixXd S = H * P * H.transpose() + W;
  const double ref = -0.5 * (r.dot(S.inverse() * r) + std::log(S.determinant()) +
                             k * std::log(2.0 * std::numbers::pi));
  EXPECT_NEAR(normalized, ref, 1e-11 * (1 + std::abs(ref)));
  EXPECT_NEAR(without - normalized, 0.5 * k * std::log(2.0 * std::numbers::pi), 1e-11);
  EXPECT_LT((fw.S_chol.triangularView<Eigen::Lower>().solve(r) - fw.y).norm(), 1e-12);
}

// Against the moments of a two-component 1-D mixture written out by hand; a skipped component
// (weight 0) with a NaN mean leaves no trace under both rules.
TEST(FilterMath, MomentMatchGivesTheMixtureMoments) {
  const std::vector<Eigen::VectorXd> means = {Eigen::VectorXd::Constant(1, -1.0),
                                              Eigen::VectorXd::Constant(1, 2.0),
                                              Eigen::VectorXd::Constant(1, std::nan(""))};
  const std::vector<Eigen::MatrixXd> covs = {Eigen::MatrixXd::Constant(1, 1, 0.5),
                                             Eigen::MatrixXd::Constant(1, 1, 2.0),
                                             Eigen::MatrixXd::Constant(1, 1, std::nan(""))};
  const Eigen::Vector3d w(0.3, 0.7, 0.0);
  const double mean_ref = 0.3 * -1.0 + 0.7 * 2.0;
  const double var_ref =
      0.3 * (0.5 + std::pow(-1.0 - mean_ref, 2)) + 0.7 * (2.0 + std::pow(2.0 - mean_ref, 2));
  for (ZeroWeightRule rule : {ZeroWeightRule::kSkipNonPositive, ZeroWeightRule::kSkipExactlyZero}) {
    FilterWorkspace<double> fw(1, 1);
    Eigen::VectorXd mean(1);
    Eigen::MatrixXd cov(1, 1);
    MomentMatch<double>(rule, w, means, covs, &fw, &mean, &cov);
    EXPECT_NEAR(mean(0), mean_ref, 1e-15);
    EXPECT_NEAR(cov(0, 0), var_ref, 1e-14);
  }
}

// The two rules differ for a weight whose value is 0 but whose derivative is not: only the MLO
// step's rule keeps it (it moves the Jacobian).
TEST(FilterMath, ZeroWeightRules) {
  const AutoDiff zero_value(0.0, AutoDiffDerivatives::Unit(2, 0));
  const AutoDiff exact_zero(0.0, AutoDiffDerivatives::Zero(2));
  EXPECT_TRUE(SkipsWeight(ZeroWeightRule::kSkipNonPositive, zero_value));
  EXPECT_FALSE(SkipsWeight(ZeroWeightRule::kSkipExactlyZero, zero_value));
  EXPECT_TRUE(SkipsWeight(ZeroWeightRule::kSkipExactlyZero, exact_zero));
  EXPECT_TRUE(SkipsWeight(ZeroWeightRule::kSkipNonPositive, -1e-300));
  EXPECT_FALSE(SkipsWeight(ZeroWeightRule::kSkipExactlyZero, -1e-300));
  EXPECT_TRUE(SkipsWeight(ZeroWeightRule::kSkipNonPositive, std::nan("")));
}

// Prediction against A mu + B u + c and F Sigma F' + V written with Eigen's products.
TEST(FilterMath, PredictionIsTheAffineEkfPrediction) {
  std::mt19937_64 rng(13);
  const int n = 3, m = 2;
  const Eigen::MatrixXd A = RandomMatrix(n, n, &rng), B = RandomMatrix(n, m, &rng);
  const Eigen::VectorXd c = RandomMatrix(n, 1, &rng), mu = RandomMatrix(n, 1, &rng);
  const Eigen::VectorXd u = RandomMatrix(m, 1, &rng);
  const Eigen::MatrixXd Sigma = RandomSpd(n, 0.1, &rng), V = RandomSpd(n, 0.0, &rng);
  FilterWorkspace<double> fw(n, 1);
  Eigen::VectorXd x(n);
  Eigen::MatrixXd P(n, n);
  PredictAffineMean<double>(A, B, c, mu, u, &x);
  PredictCovariance<double>(A, Sigma, V, &fw, &P);
  EXPECT_LT((x - (A * mu + B * u + c)).norm(), 1e-13);
  EXPECT_LT((P - (A * Sigma * A.transpose() + V)).norm(), 1e-12);
}

// A singular innovation covariance (W = 0, H Sigma H' of rank 1) is reported, not factored.
TEST(FilterMath, NonPositiveDefiniteInnovationIsReported) {
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd Sigma = Eigen::MatrixXd::Zero(2, 2);
  Sigma(0, 0) = 1.0;
  FilterWorkspace<double> fw(2, 2);
  EXPECT_FALSE(FactorInnovationCovariance<double>(H, Sigma, Eigen::MatrixXd::Zero(2, 2), &fw));
  EXPECT_TRUE(FactorInnovationCovariance<double>(H, Sigma, Eigen::MatrixXd::Identity(2, 2), &fw));
}

// The second-order pass (SecondOrderAutoDiff) of the filter functions, which accumulates products
// in place, against the same formulas written as Eigen expressions (lazyProduct, the outer
// product): equal bit for bit, signed zeros included, in every value and derivative.
using Jet = SecondOrderAutoDiff;

bool BitEqual(const Jet& a, const Jet& b) {
  auto same = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  if (!same(a.value(), b.value()) || a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (!same(a.gradient(i), b.gradient(i))) return false;
    for (int j = 0; j <= i; ++j) {
      if (!same(a.hessian(i, j), b.hessian(i, j))) return false;
    }
  }
  return true;
}

template <class M>
bool BitEqual(const M& a, const M& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!BitEqual(a.data()[i], b.data()[i])) return false;
  }
  return true;
}

// A matrix of jets in 8 directions: entry (i, j) = M(i, j) + sum_d D(d) z_d + products z_d z_e.
MatrixX<Jet> JetMatrix(const Eigen::MatrixXd& M, std::mt19937_64* rng) {
  std::normal_distribution<double> nd;
  MatrixX<Jet> out(M.rows(), M.cols());
  for (Eigen::Index i = 0; i < M.size(); ++i) {
    Jet x(M.data()[i]);
    for (int d = 0; d < 8; ++d) x += 0.1 * nd(*rng) * Jet::Variable(0.0, 8, d);
    x += 0.1 * nd(*rng) * (Jet::Variable(0.0, 8, i % 8) * Jet::Variable(0.0, 8, (3 * i) % 8));
    out.data()[i] = x;
  }
  return out;
}

TEST(FilterMath, SecondOrderPassIsBitIdenticalToEigenExpressions) {
  std::mt19937_64 rng(21);
  const int n = 3, k = 2, Q = 3;
  for (int trial = 0; trial < 10; ++trial) {
    MatrixX<Jet> SigmaSym = JetMatrix(RandomSpd(n, 0.5, &rng), &rng);
    SymmetrizeInPlace(&SigmaSym);
    const MatrixX<Jet> F = RandomMatrix(n, n, &rng).cast<Jet>();  // model data: constants
    const MatrixX<Jet> V = RandomSpd(n, 0.1, &rng).cast<Jet>();
    const MatrixX<Jet> H = JetMatrix(RandomMatrix(k, n, &rng), &rng);
    const MatrixX<Jet> W = RandomSpd(k, 0.2, &rng).cast<Jet>();
    const VectorX<Jet> mu = JetMatrix(RandomMatrix(n, 1, &rng), &rng);
    FilterWorkspace<Jet> fw(n, k);

    MatrixX<Jet> P(n, n), P_ref(n, n);
    PredictCovariance<Jet>(F, SigmaSym, V, &fw, &P);
    P_ref.noalias() = MatrixX<Jet>(F.lazyProduct(SigmaSym)).lazyProduct(F.transpose());
    P_ref += V;
    ASSERT_TRUE(BitEqual(P, P_ref)) << trial;

    ASSERT_TRUE(FactorInnovationCovariance<Jet>(H, SigmaSym, W, &fw));
    MatrixX<Jet> HP_ref(k, n), S_ref(k, k);
    HP_ref.noalias() = H.lazyProduct(SigmaSym);
    S_ref.noalias() = HP_ref.lazyProduct(H.transpose());
    S_ref += W;
    SymmetrizeInPlace(&S_ref);
    ASSERT_TRUE(BitEqual(fw.HP, HP_ref)) << trial;
    ASSERT_TRUE(BitEqual(fw.S, S_ref)) << trial;

    fw.innov = JetMatrix(RandomMatrix(k, 1, &rng), &rng);
    MatrixX<Jet> Kt = fw.HP;
    CholeskySolveInPlace(fw.S_chol, k, &Kt);
    const MatrixX<Jet> K = Kt.transpose();
    VectorX<Jet> mean(n), mean_ref = mu;
    MatrixX<Jet> cov(n, n), cov_ref(n, n), IKH = MatrixX<Jet>::Identity(n, n);
    mean_ref.noalias() += K.lazyProduct(fw.innov);
    IKH.noalias() -= K.lazyProduct(H);
    cov_ref.noalias() = MatrixX<Jet>(IKH.lazyProduct(SigmaSym)).lazyProduct(IKH.transpose());
    cov_ref.noalias() += MatrixX<Jet>(K.lazyProduct(W)).lazyProduct(K.transpose());
    JosephUpdate<Jet>(mu, SigmaSym, H, W, &fw, &mean, &cov);
    ASSERT_TRUE(BitEqual(mean, mean_ref)) << trial;
    ASSERT_TRUE(BitEqual(cov, cov_ref)) << trial;

    // Moment matching of a bank with one weight exactly zero (skipped).
    VectorX<Jet> w = JetMatrix(Eigen::Vector3d(0.2, 0.0, 0.8), &rng);
    w(1) = Jet(0.0);
    std::vector<VectorX<Jet>> means(Q);
    std::vector<MatrixX<Jet>> covs(Q);
    for (int q = 0; q < Q; ++q) {
      means[q] = JetMatrix(RandomMatrix(n, 1, &rng), &rng);
      covs[q] = JetMatrix(RandomSpd(n, 0.1, &rng), &rng);
    }
    VectorX<Jet> mm(n), mm_ref = VectorX<Jet>::Zero(n);
    MatrixX<Jet> mc(n, n), mc_ref = MatrixX<Jet>::Zero(n, n);
    MomentMatch(ZeroWeightRule::kSkipExactlyZero, w, means, covs, &fw, &mm, &mc);
    for (int q = 0; q < Q; ++q) {
      if (q != 1) mm_ref += w(q) * means[q];
    }
    for (int q = 0; q < Q; ++q) {
      if (q == 1) continue;
      const VectorX<Jet> dev = means[q] - mm_ref;
      mc_ref += w(q) * covs[q];
      mc_ref.noalias() += w(q) * dev * dev.transpose();
    }
    SymmetrizeInPlace(&mc_ref);
    ASSERT_TRUE(BitEqual(mm, mm_ref)) << trial;
    ASSERT_TRUE(BitEqual(mc, mc_ref)) << trial;
  }
}

}  // namespace
}  // namespace hpomdp
