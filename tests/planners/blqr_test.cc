#include "hpomdp/planners/blqr.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace hpomdp {
namespace {

// Scalar a = b = q = r = 1, P_T = 0: P_{T-k} = F_{2k} / F_{2k-1} (Fibonacci:
// 1, 3/2, 8/5, 21/13, ...) and K = P / (1 + P); the limit is the golden ratio,
// the positive root of the DARE p^2 - p - 1 = 0.
TEST(Blqr, ScalarRecursionMatchesHandComputedFibonacciRatios) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  Blqr lqr(one, one, Eigen::MatrixXd::Zero(1, 1));
  const int T = 40;
  BlqrGains gains;
  lqr.ComputeGains(std::vector<Eigen::MatrixXd>(T, one), std::vector<Eigen::MatrixXd>(T, one),
                   &gains);
  ASSERT_EQ(gains.horizon(), T);
  ASSERT_EQ(static_cast<int>(gains.P.size()), T + 1);
  EXPECT_DOUBLE_EQ(gains.P[T](0, 0), 0.0);
  EXPECT_DOUBLE_EQ(gains.P[T - 1](0, 0), 1.0);
  EXPECT_DOUBLE_EQ(gains.K[T - 1](0, 0), 0.0);
  EXPECT_DOUBLE_EQ(gains.P[T - 2](0, 0), 1.5);
  EXPECT_DOUBLE_EQ(gains.K[T - 2](0, 0), 0.5);
  EXPECT_NEAR(gains.P[T - 3](0, 0), 8.0 / 5.0, 1e-15);
  EXPECT_NEAR(gains.K[T - 3](0, 0), 0.6, 1e-15);
  EXPECT_NEAR(gains.P[T - 4](0, 0), 21.0 / 13.0, 1e-15);
  const double golden = (1.0 + std::sqrt(5.0)) / 2.0;
  EXPECT_NEAR(gains.P[0](0, 0), golden, 1e-14);
  EXPECT_NEAR(gains.K[0](0, 0), golden / (1.0 + golden), 1e-14);
}

// A long horizon's first cost-to-go solves the DARE: the residual vanishes, and
// it equals the stabilizing solution from the eigenvectors of the symplectic
// matrix (an independent method), P = U2 U1^-1 over the stable eigenvectors.
TEST(Blqr, LongHorizonConvergesToTheDareSolution) {
  Eigen::MatrixXd A(3, 3), B(3, 2), Q(3, 3), R(2, 2);
  A << 1.1, 0.2, 0.0, -0.1, 0.9, 0.3, 0.0, 0.1, 1.05;
  B << 1.0, 0.0, 0.3, 0.5, 0.0, 1.0;
  Q << 2.0, 0.1, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0, 0.5;
  R << 1.0, 0.2, 0.2, 3.0;
  Blqr lqr(Q, R, Eigen::MatrixXd::Identity(3, 3));
  const int T = 400;
  BlqrGains gains;
  lqr.ComputeGains(std::vector<Eigen::MatrixXd>(T, A), std::vector<Eigen::MatrixXd>(T, B), &gains);
  const Eigen::MatrixXd P = gains.P[0];
  const Eigen::MatrixXd residual =
      A.transpose() * P * A - P -
      A.transpose() * P * B * (R + B.transpose() * P * B).inverse() * B.transpose() * P * A + Q;
  EXPECT_LT(residual.norm(), 1e-10 * P.norm());

  // Symplectic pencil: Z = [A + G A^-T Q, -G A^-T; -A^-T Q, A^-T], G = B R^-1 B'.
  const Eigen::MatrixXd AinvT = A.inverse().transpose();
  const Eigen::MatrixXd G = B * R.inverse() * B.transpose();
  Eigen::MatrixXd Z(6, 6);
  Z << A + G * AinvT * Q, -G * AinvT, -AinvT * Q, AinvT;
  Eigen::EigenSolver<Eigen::MatrixXd> es(Z);
  Eigen::MatrixXcd stable(6, 3);
  int k = 0;
  for (int i = 0; i < 6; ++i) {
    if (std::abs(es.eigenvalues()(i)) < 1.0) stable.col(k++) = es.eigenvectors().col(i);
  }
  ASSERT_EQ(k, 3);
  const Eigen::MatrixXcd Pc = stable.bottomRows(3) * stable.topRows(3).inverse();
  EXPECT_LT(Pc.imag().norm(), 1e-9);
  EXPECT_LT((Pc.real() - P).norm(), 1e-9 * P.norm());
  // The steady gain stabilizes the loop.
  const Eigen::MatrixXd K = gains.K[0];
  EXPECT_LT((A - B * K).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

// Time-varying (A_t, B_t), e.g. a mode switch where B loses a column (a wall):
// the gains minimize the quadratic cost, checked against the cost of every
// perturbed feedback by simulating x_{t+1} = A_t x_t + B_t u_t: the optimal
// cost from x0 is x0' P_0 x0, and no perturbation of the gains does better.
TEST(Blqr, TimeVaryingGainsGiveTheOptimalCostToGo) {
  const int T = 6;
  std::vector<Eigen::MatrixXd> A(T, Eigen::MatrixXd::Identity(2, 2)), B(T);
  for (int t = 0; t < T; ++t) {
    B[t] = Eigen::MatrixXd::Identity(2, 2);
    if (t >= 3) B[t](0, 0) = 0.0;  // wall_left-like: x control has no effect
  }
  A[1](0, 1) = 0.3;
  const Eigen::MatrixXd Q = Eigen::Vector2d(0.5, 0.5).asDiagonal();
  const Eigen::MatrixXd R = Eigen::Vector2d(10.0, 10.0).asDiagonal();
  const Eigen::MatrixXd Qf = 100.0 * Eigen::MatrixXd::Identity(2, 2);
  Blqr lqr(Q, R, Qf);
  BlqrGains gains;
  lqr.ComputeGains(A, B, &gains);
  const Eigen::Vector2d x0(1.0, -2.0);
  auto cost_of = [&](const std::vector<Eigen::MatrixXd>& K) {
    Eigen::VectorXd x = x0;
    double J = 0.0;
    for (int t = 0; t < T; ++t) {
      const Eigen::VectorXd u = -K[t] * x;
      J += x.dot(Q * x) + u.dot(R * u);
      x = A[t] * x + B[t] * u;
    }
    return J + x.dot(Qf * x);
  };
  const double J_opt = cost_of(gains.K);
  EXPECT_NEAR(J_opt, x0.dot(gains.P[0] * x0), 1e-10 * J_opt);
  for (int t = 0; t < T; ++t) {
    for (int e = 0; e < 4; ++e) {
      std::vector<Eigen::MatrixXd> K = gains.K;
      K[t](e / 2, e % 2) += 1e-3;
      EXPECT_GT(cost_of(K), J_opt) << "step " << t << " entry " << e;
    }
  }
}

TEST(Blqr, FeedbackLawIsClampedToTheControlLimits) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  Blqr lqr(I, I, I, Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(1.0, 0.2));
  BlqrGains gains;
  lqr.ComputeGains({I, I}, {I, I}, &gains);
  Eigen::VectorXd u;
  const Eigen::Vector2d mu(0.3, -0.4), mu_nom(0.0, 0.0), u_nom(0.1, 0.0);
  lqr.CalcControl(gains, 0, mu, mu_nom, u_nom, &u);
  const Eigen::VectorXd raw = u_nom - gains.K[0] * (mu - mu_nom);
  EXPECT_NEAR(u(0), std::clamp(raw(0), -1.0, 1.0), 1e-15);
  EXPECT_NEAR(u(1), std::clamp(raw(1), -1.0, 0.2), 1e-15);
  EXPECT_GT(raw(1), 0.2);  // the clamp was active
  lqr.CalcControl(gains, 0, Eigen::Vector2d(50, -50), mu_nom, u_nom, &u);
  EXPECT_EQ(u, Eigen::Vector2d(-1.0, 0.2));
  EXPECT_THROW(lqr.CalcControl(gains, 2, mu, mu_nom, u_nom, &u), std::invalid_argument);
  EXPECT_THROW(Blqr(I, -I, I), std::invalid_argument);
  EXPECT_THROW(lqr.ComputeGains({I}, {I, I}, &gains), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
