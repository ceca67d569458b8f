#include "hpomdp/estimators/mlo_belief_step.h"

#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "hpomdp/estimators/hybrid_belief_update.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

TEST(MloBeliefStep, SingleModeIsTheKalmanRiccatiRecursion) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> nd;
  const int n = 3, m = 1, k = 2;
  Eigen::MatrixXd A(n, n), B(n, m), C(k, n);
  for (int i = 0; i < A.size(); ++i) A.data()[i] = 0.2 * nd(rng);
  A += 0.8 * Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < B.size(); ++i) B.data()[i] = nd(rng);
  for (int i = 0; i < C.size(); ++i) C.data()[i] = nd(rng);
  const Eigen::Vector3d c(0.1, -0.2, 0.05);
  const Eigen::Vector2d d(0.3, 0.0);
  const Eigen::MatrixXd V = 0.05 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd W = Eigen::Vector2d(0.4, 1.5).asDiagonal();
  const HybridModel model(n, m, k, {ModeSpec::Affine("only", A, B, c, C, d, V, W, std::nullopt)});
  const MloBeliefStep step(model);
  auto ws = step.MakeWorkspace<double>();
  Eigen::VectorXd mu = Eigen::Vector3d(1, -1, 0.5);
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n);
  for (int t = 0; t < 30; ++t) {
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, std::sin(t));
    step.Calc<double>(mu, P, u, &ws);
    const Eigen::VectorXd mu_next = A * mu + B * u + c;  // MLO: zero innovation
    const Eigen::MatrixXd Pp = A * P * A.transpose() + V;
    const Eigen::MatrixXd K = Pp * C.transpose() * (C * Pp * C.transpose() + W).inverse();
    const Eigen::MatrixXd P_next = (Eigen::MatrixXd::Identity(n, n) - K * C) * Pp;
    ASSERT_LT((ws.next_mean - mu_next).cwiseAbs().maxCoeff(), 1e-12) << t;
    ASSERT_LT((ws.next_covariance - P_next).cwiseAbs().maxCoeff(), 1e-12) << t;
    ASSERT_EQ(ws.mode_posterior(0), 1.0);
    mu = ws.next_mean;
    P = ws.next_covariance;
  }
}

TEST(MloBeliefStep, EqualsTheFilterUnderTheExpectedObservation) {
  const HybridModel model = testing::MakeWalledModel();
  const MloBeliefStep step(model);
  // The MLO step combines the per-mode posteriors with b_q_hat (eq. (6)); the filter's default
  // combines them with the posterior mode weights, so compare against its eq. (6) option.
  BeliefUpdateOptions uopt;
  uopt.combine = BeliefUpdateOptions::Combine::kPriorModeWeights;
  const HybridBeliefUpdate update(model, uopt);
  auto ws = step.MakeWorkspace<double>();
  auto uws = update.MakeWorkspace(1);
  Eigen::Matrix2d P;
  P << 0.3, 0.05, 0.05, 0.4;
  const Eigen::VectorXd mu = Eigen::Vector2d(-1.6, -1.2), u = Eigen::Vector2d(-0.3, -0.4);
  step.Calc<double>(mu, Eigen::MatrixXd(P), u, &ws);
  // Same computation through the estimator's code path: belief with b_q = region masses.
  const HybridBelief b = HybridBelief::Gaussian(mu, P, ws.mode_weights);
  HybridBelief next;
  update.Update(b, u, ws.expected_observation, &uws, &next);
  EXPECT_LT((next.mean(0) - ws.next_mean).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((next.covariance(0) - ws.next_covariance).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((next.mode_probabilities() - ws.mode_posterior).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((uws.transition_matrix - ws.transition_matrix).cwiseAbs().maxCoeff(), 1e-14);
  // The walls matter here: mass in every region but the goal.
  EXPECT_GT(ws.mode_weights(1), 0.1);
  EXPECT_GT(ws.mode_weights(2), 0.05);
}

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Integral over x in [x0, x1] of N(x; mean(0), cov(0, 0)) times the conditional probability that
// y lies in [y0, y1] given x, by Simpson's rule (20000 intervals: error far below 1e-10).
double SimpsonBoxMass(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov, double x0, double x1,
                      double y0, double y1) {
  const double sx = std::sqrt(cov(0, 0)), r = cov(0, 1) / cov(0, 0);
  const double sy = std::sqrt(cov(1, 1) - cov(0, 1) * r);
  const int N = 20000;
  const double h = (x1 - x0) / N;
  double sum = 0;
  for (int i = 0; i <= N; ++i) {
    const double x = x0 + i * h, w = (i == 0 || i == N) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double density =
        std::exp(-0.5 * std::pow((x - mean(0)) / sx, 2)) / (sx * std::sqrt(2 * std::numbers::pi));
    const double my = mean(1) + r * (x - mean(0));
    sum += w * density * (Phi((y1 - my) / sy) - Phi((y0 - my) / sy));
  }
  return sum * h / 3;
}

// The MLO step's transition matrix against one computed by hand: the prior of eq. (5) (A = I and
// V = 0 in every mode, so mean mu + sum_q b_q B_q u and covariance P plus the spread of the mode
// means), its region masses by quadrature, and eq. (4) with the walled graph's edges (free is
// adjacent to all; wall_left - wall_bottom touch at x = -1.9; neither wall touches the goal).
TEST(MloBeliefStep, TransitionMatrixEqualsOneComputedByHand) {
  const HybridModel model = testing::MakeWalledModel();
  const MloBeliefStep step(model);
  auto ws = step.MakeWorkspace<double>();
  Eigen::Matrix2d P;
  P << 0.3, 0.05, 0.05, 0.4;
  const Eigen::Vector2d mu(-1.6, -1.2), u(-0.3, -0.4);
  step.Calc<double>(mu, Eigen::MatrixXd(P), u, &ws);
  const Eigen::Vector4d b = ws.mode_weights;
  const Eigen::Vector2d means[4] = {mu + u, mu + Eigen::Vector2d(0, u(1)),
                                    mu + Eigen::Vector2d(u(0), 0), mu + u};
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (int q = 0; q < 4; ++q) m += b(q) * means[q];
  Eigen::Matrix2d S = P;
  for (int q = 0; q < 4; ++q) S += b(q) * (means[q] - m) * (means[q] - m).transpose();
  EXPECT_LT((ws.prior_mean - m).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((ws.prior_covariance - S).cwiseAbs().maxCoeff(), 1e-14);
  const double inf_x = m(0) + 14 * std::sqrt(S(0, 0));
  const double left = Phi((-1.9 - m(0)) / std::sqrt(S(0, 0)));
  const double bottom = SimpsonBoxMass(m, S, -1.9, inf_x, -1e3, -1.9);
  const double goal = SimpsonBoxMass(m, S, -0.2, 0.2, -0.2, 0.2);
  const double free = 1 - left - bottom - goal, eps = 1e-6;
  Eigen::Matrix4d want;
  want << free, left, bottom, goal,  //
      free, left, bottom, eps,       //
      free, left, bottom, eps,       //
      free, eps, eps, goal;
  for (int i = 0; i < 4; ++i) want.row(i) /= want.row(i).sum();
  EXPECT_LT((ws.transition_matrix - want).cwiseAbs().maxCoeff(), 1e-9) << ws.transition_matrix;
  EXPECT_GT(bottom, 0.05);  // every entry is exercised
  EXPECT_GT(goal, 1e-5);    // 6.3e-5, far above the 1e-9 tolerance
}

// Derivatives of all outputs with respect to mean (2), covariance (3 independent entries) and
// control (2) against central differences of the double version.
void CheckDerivatives(MassEstimator est, double tol) {
  const HybridModel model = testing::MakeWalledModel();
  MloOptions opt;
  opt.transition.mass.estimator = est;
  const MloBeliefStep step(model, opt);
  auto wd = step.MakeWorkspace<double>();
  auto wa = step.MakeWorkspace<AutoDiff>();
  const Eigen::Vector2d mu0(-1.6, -1.2), u0(-0.3, -0.4);
  const Eigen::Vector3d s0(0.3, 0.05, 0.4);  // cov00, cov01, cov11
  const int D = 7;
  auto pack = [](const auto& ws, auto value) {
    Eigen::VectorXd out(2 + 4 + 4 + 4);
    for (int i = 0; i < 2; ++i) out(i) = value(ws.next_mean(i));
    for (int i = 0; i < 4; ++i) out(2 + i) = value(ws.next_covariance.data()[i]);
    for (int i = 0; i < 4; ++i) out(6 + i) = value(ws.mode_posterior(i));
    for (int i = 0; i < 4; ++i) out(10 + i) = value(ws.mode_prior(i));
    return out;
  };
  auto eval = [&](const Eigen::VectorXd& p) {
    Eigen::MatrixXd cov(2, 2);
    cov << p(2), p(3), p(3), p(4);
    step.Calc<double>(p.head(2), cov, p.tail(2), &wd);
    return pack(wd, [](double x) { return x; });
  };
  Eigen::VectorXd p0(D);
  p0 << mu0, s0, u0;
  VectorX<AutoDiff> mu(2), u(2);
  MatrixX<AutoDiff> cov(2, 2);
  for (int i = 0; i < 2; ++i) mu(i) = AutoDiff(p0(i), D, i);
  cov(0, 0) = AutoDiff(p0(2), D, 2);
  cov(0, 1) = AutoDiff(p0(3), D, 3);
  cov(1, 0) = AutoDiff(p0(3), D, 3);
  cov(1, 1) = AutoDiff(p0(4), D, 4);
  for (int i = 0; i < 2; ++i) u(i) = AutoDiff(p0(5 + i), D, 5 + i);
  step.Calc<AutoDiff>(mu, cov, u, &wa);
  const Eigen::VectorXd values = eval(p0);
  const Eigen::VectorXd ad_values = pack(wa, [](const AutoDiff& x) { return x.value(); });
  EXPECT_LT((values - ad_values).cwiseAbs().maxCoeff(), 1e-14);
  const double h = 1e-6;
  for (int j = 0; j < D; ++j) {
    Eigen::VectorXd pp = p0, pm = p0;
    pp(j) += h;
    pm(j) -= h;
    const Eigen::VectorXd fd = (eval(pp) - eval(pm)) / (2 * h);
    for (int i = 0; i < fd.size(); ++i) {
      double ad = 0.0;
      const AutoDiff* out[14];
      for (int r = 0; r < 2; ++r) out[r] = &wa.next_mean(r);
      for (int r = 0; r < 4; ++r) out[2 + r] = &wa.next_covariance.data()[r];
      for (int r = 0; r < 4; ++r) out[6 + r] = &wa.mode_posterior(r);
      for (int r = 0; r < 4; ++r) out[10 + r] = &wa.mode_prior(r);
      if (out[i]->derivatives().size() > 0) ad = out[i]->derivatives()(j);
      EXPECT_NEAR(ad, fd(i), tol * (1.0 + std::abs(fd(i)))) << "output " << i << " input " << j;
    }
  }
}

TEST(MloBeliefStep, AutoDiffMatchesCentralDifferencesExact) {
  CheckDerivatives(MassEstimator::kExact, 1e-6);
}

TEST(MloBeliefStep, AutoDiffMatchesCentralDifferencesFixedSamples) {
  CheckDerivatives(MassEstimator::kFixedSamples, 1e-6);
}

// The SecondOrderAutoDiff step against the AutoDiff step, on the walled model at beliefs in and
// near the walls with correlated covariances (so the bivariate normal CDF's second derivatives are
// exercised): values equal to the double step's, gradients equal to the AutoDiff Jacobian (both
// exact: 1e-12 relative), and every output's Hessian against central differences (h = 1e-6) of the
// AutoDiff Jacobian, worst entry below 1e-6 of the largest |entry| + 1 (the differences' own error
// is O(h^2) + O(eps / h), about 1e-9 here).
void CheckSecondOrder(MassEstimator est) {
  const HybridModel model = testing::MakeWalledModel();
  MloOptions opt;
  opt.transition.mass.estimator = est;
  const MloBeliefStep step(model, opt);
  auto wd = step.MakeWorkspace<double>();
  auto wa = step.MakeWorkspace<AutoDiff>();
  auto wj = step.MakeWorkspace<SecondOrderAutoDiff>();
  const int D = 7;
  // Outputs: next mean (2), next covariance (4 entries), mode posterior (4), mode prior (4).
  auto outputs = [](auto& ws) {
    using S = std::decay_t<decltype(ws.next_mean(0))>;
    std::vector<const S*> out;
    for (int r = 0; r < 2; ++r) out.push_back(&ws.next_mean(r));
    for (int r = 0; r < 4; ++r) out.push_back(&ws.next_covariance.data()[r]);
    for (int r = 0; r < 4; ++r) out.push_back(&ws.mode_posterior(r));
    for (int r = 0; r < 4; ++r) out.push_back(&ws.mode_prior(r));
    return out;
  };
  // Jacobian (outputs x D) of the AutoDiff step at p = [mu; cov00, cov01, cov11; u].
  auto jacobian = [&](const Eigen::VectorXd& p) {
    VectorX<AutoDiff> mu(2), u(2);
    MatrixX<AutoDiff> cov(2, 2);
    for (int i = 0; i < 2; ++i) mu(i) = AutoDiff(p(i), D, i);
    cov(0, 0) = AutoDiff(p(2), D, 2);
    cov(0, 1) = cov(1, 0) = AutoDiff(p(3), D, 3);
    cov(1, 1) = AutoDiff(p(4), D, 4);
    for (int i = 0; i < 2; ++i) u(i) = AutoDiff(p(5 + i), D, 5 + i);
    step.Calc<AutoDiff>(mu, cov, u, &wa);
    const auto out = outputs(wa);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(out.size(), D);
    for (size_t r = 0; r < out.size(); ++r) {
      if (out[r]->derivatives().size() > 0) J.row(r) = out[r]->derivatives().transpose();
    }
    return J;
  };
  const Eigen::Vector2d means[3] = {{-1.6, -1.2}, {-1.8, 0.4}, {0.1, -0.15}};
  const Eigen::Vector3d covs[3] = {{0.3, 0.05, 0.4}, {0.2, -0.08, 0.9}, {0.05, 0.01, 0.03}};
  const Eigen::Vector2d controls[3] = {{-0.3, -0.4}, {0.2, -0.5}, {0.1, 0.05}};
  for (int t = 0; t < 3; ++t) {
    Eigen::VectorXd p0(D);
    p0 << means[t], covs[t], controls[t];
    VectorX<SecondOrderAutoDiff> mu(2), u(2);
    MatrixX<SecondOrderAutoDiff> cov(2, 2);
    for (int i = 0; i < 2; ++i) mu(i) = SecondOrderAutoDiff::Variable(p0(i), D, i);
    cov(0, 0) = SecondOrderAutoDiff::Variable(p0(2), D, 2);
    cov(0, 1) = cov(1, 0) = SecondOrderAutoDiff::Variable(p0(3), D, 3);
    cov(1, 1) = SecondOrderAutoDiff::Variable(p0(4), D, 4);
    for (int i = 0; i < 2; ++i) u(i) = SecondOrderAutoDiff::Variable(p0(5 + i), D, 5 + i);
    step.Calc<SecondOrderAutoDiff>(mu, cov, u, &wj);
    Eigen::MatrixXd cd(2, 2);
    cd << p0(2), p0(3), p0(3), p0(4);
    step.Calc<double>(p0.head(2), cd, p0.tail(2), &wd);
    const auto jet = outputs(wj);
    const auto val = outputs(wd);
    const Eigen::MatrixXd J = jacobian(p0);
    const double h = 1e-6;
    std::vector<Eigen::MatrixXd> Hfd(jet.size(), Eigen::MatrixXd::Zero(D, D));
    for (int j = 0; j < D; ++j) {
      Eigen::VectorXd pp = p0, pm = p0;
      pp(j) += h;
      pm(j) -= h;
      const Eigen::MatrixXd dJ = (jacobian(pp) - jacobian(pm)) / (2 * h);
      for (size_t r = 0; r < jet.size(); ++r) Hfd[r].col(j) = dJ.row(r).transpose();
    }
    for (size_t r = 0; r < jet.size(); ++r) {
      EXPECT_NEAR(jet[r]->value(), *val[r], 1e-12 * (1 + std::abs(*val[r]))) << t << " " << r;
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(D, D);
      for (int i = 0; i < D; ++i) {
        const double g = jet[r]->size() > 0 ? jet[r]->gradient(i) : 0.0;
        EXPECT_NEAR(g, J(r, i), 1e-12 * (1 + std::abs(J(r, i)))) << t << " " << r << " " << i;
        for (int k = 0; k < D; ++k) H(i, k) = jet[r]->size() > 0 ? jet[r]->hessian(i, k) : 0.0;
      }
      EXPECT_LT((H - Hfd[r]).cwiseAbs().maxCoeff(), 1e-6 * (1 + Hfd[r].cwiseAbs().maxCoeff()))
          << "point " << t << " output " << r << "\n"
          << H << "\n\n"
          << Hfd[r];
    }
  }
}

TEST(MloBeliefStep, SecondOrderMatchesAutoDiffAndCentralDifferencesExact) {
  CheckSecondOrder(MassEstimator::kExact);
}

TEST(MloBeliefStep, SecondOrderMatchesAutoDiffAndCentralDifferencesFixedSamples) {
  CheckSecondOrder(MassEstimator::kFixedSamples);
}

TEST(MloBeliefStep, RejectsNonlinearModesAndMonteCarlo) {
  NonlinearDynamics f([](const auto& x, const auto& u) {
    auto out = x;
    out(0) = x(0) + u(0) * x(1);
    return out;
  });
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec{"bent", f,
                           AffineObservation{Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero()},
                           Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Identity(), std::nullopt});
  const HybridModel nl(2, 2, 2, std::move(modes));
  try {
    MloBeliefStep step(nl);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planning supports affine modes only: mode 'bent'"),
              std::string::npos)
        << e.what();
  }
  MloOptions opt;
  opt.transition.mass.estimator = MassEstimator::kMonteCarlo;
  EXPECT_THROW(MloBeliefStep(testing::MakeWalledModel(), opt), std::invalid_argument);
  const MloBeliefStep step(testing::MakeWalledModel());
  auto ws = step.MakeWorkspace<double>();
  EXPECT_THROW(step.Calc<double>(Eigen::Vector3d::Zero(), Eigen::Matrix2d::Identity(),
                                 Eigen::Vector2d::Zero(), &ws),
               std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
