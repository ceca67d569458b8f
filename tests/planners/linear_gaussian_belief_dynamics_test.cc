#include "hpomdp/planners/linear_gaussian_belief_dynamics.h"

#include <gtest/gtest.h>

#include <random>

#include "hpomdp/planners/belief_vector.h"

namespace hpomdp {
namespace {

// A random 3-state, 2-control, 2-observation system.
struct Problem {
  Eigen::MatrixXd A, B, C, W, V;
  Eigen::VectorXd c;
};

Eigen::MatrixXd RandomSpd(int n, std::mt19937_64* rng, double shift) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = N(*rng);
  return M * M.transpose() + shift * Eigen::MatrixXd::Identity(n, n);
}

Problem MakeProblem(std::mt19937_64* rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Problem p;
  p.A = Eigen::MatrixXd(3, 3);
  p.B = Eigen::MatrixXd(3, 2);
  p.C = Eigen::MatrixXd(2, 3);
  p.c = Eigen::VectorXd(3);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.A(i, j) = 0.4 * N(*rng);
    for (int j = 0; j < 2; ++j) p.B(i, j) = N(*rng);
    for (int j = 0; j < 2; ++j) p.C(j, i) = N(*rng);
    p.c(i) = N(*rng);
  }
  p.A += Eigen::MatrixXd::Identity(3, 3);
  p.W = RandomSpd(2, rng, 0.5);
  p.V = 0.1 * RandomSpd(3, rng, 0.1);
  return p;
}

TEST(BeliefVector, PackUnpackRoundTripAndIndexing) {
  Eigen::Vector3d mu(1, 2, 3);
  Eigen::Matrix3d S;
  S << 4, 5, 6, 5, 7, 8, 6, 8, 9;
  Eigen::VectorXd b = MakeBeliefVector(mu, S);
  ASSERT_EQ(b.size(), BeliefVectorSize(3));
  ASSERT_EQ(b.size(), 9);
  // Column-major lower triangle: (0,0) (1,0) (2,0) (1,1) (2,1) (2,2).
  Eigen::VectorXd expected(9);
  expected << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  EXPECT_EQ(b, expected);
  EXPECT_EQ(CovarianceEntryIndex(3, 2, 1), 4);
  Eigen::VectorXd mu2;
  Eigen::MatrixXd S2;
  UnpackBelief<double>(b, 3, &mu2, &S2);
  EXPECT_EQ(mu2, Eigen::VectorXd(mu));
  EXPECT_EQ(S2, Eigen::MatrixXd(S));
  EXPECT_THROW(MakeBeliefVector(mu, Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
}

// The MLO covariance sequence is the Kalman filter's Riccati sequence, and the
// mean follows the noise-free dynamics; the reference is a textbook Kalman
// filter in Joseph form written here independently.
TEST(LinearGaussianBeliefDynamics, MloCovarianceSequenceIsKalmanRiccati) {
  std::mt19937_64 rng(7);
  const Problem p = MakeProblem(&rng);
  LinearGaussianBeliefDynamics dyn(p.A, p.B, p.c, p.C, p.W, p.V);
  auto ws = dyn.MakeWorkspace();

  Eigen::VectorXd mu(3);
  mu << 0.5, -1.0, 2.0;
  Eigen::MatrixXd P = RandomSpd(3, &rng, 1.0);
  Eigen::VectorXd b = MakeBeliefVector(mu, P);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int t = 0; t < 30; ++t) {
    Eigen::VectorXd u(2);
    u << N(rng), N(rng);
    dyn.Calc(b, u, &ws);
    b = ws.next;
    // Textbook filter.
    mu = p.A * mu + p.B * u + p.c;
    const Eigen::MatrixXd Pp = p.A * P * p.A.transpose() + p.V;
    const Eigen::MatrixXd S = p.C * Pp * p.C.transpose() + p.W;
    const Eigen::MatrixXd K = Pp * p.C.transpose() * S.inverse();
    const Eigen::MatrixXd IKC = Eigen::MatrixXd::Identity(3, 3) - K * p.C;
    P = IKC * Pp * IKC.transpose() + K * p.W * K.transpose();
    Eigen::VectorXd mu_b;
    Eigen::MatrixXd P_b;
    UnpackBelief<double>(b, 3, &mu_b, &P_b);
    EXPECT_LT((mu_b - mu).norm(), 1e-9 * (1 + mu.norm())) << "step " << t;
    EXPECT_LT((P_b - P).norm(), 1e-10 * (1 + P.norm())) << "step " << t;
    EXPECT_DOUBLE_EQ(ws.mode_weights(0), 1.0);
  }
}

// Scalar closed form: a = 1, c = 1, V = 0: 1/P+ = 1/P + 1/W.
TEST(LinearGaussianBeliefDynamics, ScalarInformationAddsUp) {
  LinearGaussianBeliefDynamics dyn(Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                   Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Ones(1, 1),
                                   15.0 * Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
  auto ws = dyn.MakeWorkspace();
  Eigen::VectorXd b(2);
  b << 5.0, 11.5;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, -0.25);
  for (int t = 1; t <= 20; ++t) {
    dyn.Calc(b, u, &ws);
    b = ws.next;
    EXPECT_NEAR(b(0), 5.0 - 0.25 * t, 1e-12);
    EXPECT_NEAR(b(1), 1.0 / (1.0 / 11.5 + t / 15.0), 1e-12);
  }
}

TEST(LinearGaussianBeliefDynamics, JacobiansMatchCentralDifferences) {
  std::mt19937_64 rng(11);
  const Problem p = MakeProblem(&rng);
  LinearGaussianBeliefDynamics dyn(p.A, p.B, p.c, p.C, p.W, p.V);
  auto ws = dyn.MakeWorkspace();
  auto ws_fd = dyn.MakeWorkspace();
  std::normal_distribution<double> N(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd mu(3), u(2);
    for (int i = 0; i < 3; ++i) mu(i) = N(rng);
    u << N(rng), N(rng);
    const Eigen::VectorXd b = MakeBeliefVector(mu, RandomSpd(3, &rng, 0.5));
    dyn.CalcDiff(b, u, &ws);
    dyn.Calc(b, u, &ws_fd);
    EXPECT_LT((ws_fd.next - ws.next).norm(), 1e-14 * (1 + ws.next.norm()));
    const double h = 1e-6;
    for (int k = 0; k < dyn.belief_size(); ++k) {
      Eigen::VectorXd bp = b, bm = b;
      bp(k) += h;
      bm(k) -= h;
      dyn.Calc(bp, u, &ws_fd);
      const Eigen::VectorXd fp = ws_fd.next;
      dyn.Calc(bm, u, &ws_fd);
      const Eigen::VectorXd fd = (fp - ws_fd.next) / (2 * h);
      EXPECT_LT((fd - ws.Fb.col(k)).norm(), 1e-6 * (1 + fd.norm())) << "belief entry " << k;
    }
    for (int k = 0; k < dyn.control_size(); ++k) {
      Eigen::VectorXd up = u, um = u;
      up(k) += h;
      um(k) -= h;
      dyn.Calc(b, up, &ws_fd);
      const Eigen::VectorXd fp = ws_fd.next;
      dyn.Calc(b, um, &ws_fd);
      const Eigen::VectorXd fd = (fp - ws_fd.next) / (2 * h);
      EXPECT_LT((fd - ws.Fu.col(k)).norm(), 1e-6 * (1 + fd.norm())) << "control entry " << k;
    }
  }
}

// The closed-form second derivatives against central differences of the exact gradient
// [Fb' w; Fu' w]: largest entry error below 1e-6 relative to the largest entry (the differences'
// truncation error at h = 1e-5 is about 1e-9 here).
TEST(LinearGaussianBeliefDynamics, WeightedHessianMatchesCentralDifferencesOfTheGradient) {
  std::mt19937_64 rng(12);
  const Problem p = MakeProblem(&rng);
  LinearGaussianBeliefDynamics dyn(p.A, p.B, p.c, p.C, p.W, p.V);
  EXPECT_TRUE(dyn.has_exact_hessian());
  auto ws = dyn.MakeWorkspace();
  auto ws_fd = dyn.MakeWorkspace();
  std::normal_distribution<double> N(0.0, 1.0);
  const int nb = dyn.belief_size(), m = dyn.control_size();
  auto gradient = [&](const Eigen::VectorXd& b, const Eigen::VectorXd& u,
                      const Eigen::VectorXd& w) {
    dyn.CalcDiff(b, u, &ws_fd);
    Eigen::VectorXd g(nb + m);
    g << ws_fd.Fb.transpose() * w, ws_fd.Fu.transpose() * w;
    return g;
  };
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd mu(3), u(2), w(nb);
    for (int i = 0; i < 3; ++i) mu(i) = N(rng);
    for (int i = 0; i < nb; ++i) w(i) = N(rng);
    u << N(rng), N(rng);
    const Eigen::VectorXd b = MakeBeliefVector(mu, RandomSpd(3, &rng, 0.5));
    dyn.CalcWeightedHessian(b, u, w, &ws);
    const Eigen::MatrixXd H = ws.hessian;
    EXPECT_LT((H - H.transpose()).norm(), 1e-12 * (1 + H.norm()));
    Eigen::MatrixXd Hfd(nb + m, nb + m);
    const double h = 1e-5;
    for (int k = 0; k < nb + m; ++k) {
      Eigen::VectorXd bp = b, bm = b, up = u, um = u;
      if (k < nb) {
        bp(k) += h;
        bm(k) -= h;
      } else {
        up(k - nb) += h;
        um(k - nb) -= h;
      }
      Hfd.col(k) = (gradient(bp, up, w) - gradient(bm, um, w)) / (2 * h);
    }
    EXPECT_GT(Hfd.cwiseAbs().maxCoeff(), 1e-3) << "trial " << trial << ": curvature expected";
    EXPECT_LT((H - Hfd).cwiseAbs().maxCoeff(), 1e-6 * Hfd.cwiseAbs().maxCoeff())
        << "trial " << trial;
  }
}

TEST(LinearGaussianBeliefDynamics, BadSizesAreRejectedWithNames) {
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
  try {
    LinearGaussianBeliefDynamics(I2, I2, Eigen::VectorXd::Zero(3), I2, I2, I2);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("c has size 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LinearGaussianBeliefDynamics(I2, I2, Eigen::VectorXd::Zero(2), I2, -I2, I2),
               std::invalid_argument);
  LinearGaussianBeliefDynamics dyn(I2, I2, Eigen::VectorXd::Zero(2), I2, I2, I2);
  auto ws = dyn.MakeWorkspace();
  try {
    dyn.Calc(Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(2), &ws);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("belief has size 4 (expected 5)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hpomdp
