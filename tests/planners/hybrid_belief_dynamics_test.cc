#include "hpomdp/planners/hybrid_belief_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hpomdp/framework/benchmarking/allocation_counter.h"
#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/direct_planner.h"
#include "hpomdp/planners/linear_gaussian_belief_dynamics.h"
#include "tests/planners/walled_model.h"

namespace hpomdp {
namespace {

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// With one (default, affine) mode the hybrid MLO step is the Kalman filter, so
// values and Jacobians equal the analytic linear-Gaussian dynamics.
TEST(HybridBeliefDynamics, SingleModeEqualsLinearGaussianDynamics) {
  Eigen::MatrixXd A(2, 2), B(2, 2), W(2, 2), V(2, 2);
  A << 1.0, 0.1, -0.05, 0.95;
  B << 1.0, 0.2, 0.0, 0.8;
  W << 2.0, 0.3, 0.3, 1.0;
  V << 0.01, 0.0, 0.0, 0.02;
  const Eigen::Vector2d c(0.05, -0.02);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Identity(2, 2);
  std::vector<ModeSpec> modes;
  modes.push_back(
      ModeSpec::Affine("only", A, B, c, C, Eigen::VectorXd::Zero(2), V, W, std::nullopt));
  HybridBeliefDynamics hybrid(HybridModel(2, 2, 2, std::move(modes)));
  LinearGaussianBeliefDynamics linear(A, B, c, C, W, V);
  ASSERT_EQ(hybrid.num_modes(), 1);
  EXPECT_EQ(hybrid.mode_name(0), "only");
  auto wh = hybrid.MakeWorkspace();
  auto wl = linear.MakeWorkspace();
  Eigen::Matrix2d S;
  S << 3.0, 0.4, 0.4, 1.5;
  const Eigen::VectorXd b = MakeBeliefVector(Eigen::Vector2d(1.0, -2.0), S);
  const Eigen::Vector2d u(0.3, -0.7);
  hybrid.CalcDiff(b, u, &wh);
  linear.CalcDiff(b, u, &wl);
  EXPECT_LT((wh.next - wl.next).norm(), 1e-12);
  EXPECT_LT((wh.Fb - wl.Fb).norm(), 1e-10);
  EXPECT_LT((wh.Fu - wl.Fu).norm(), 1e-10);
  EXPECT_NEAR(wh.mode_weights(0), 1.0, 1e-12);
  hybrid.Calc(b, u, &wh);
  EXPECT_LT((wh.next - wl.next).norm(), 1e-12);
}

// The AutoDiff Jacobians of the walled model match central differences of the
// double step at random beliefs, including beliefs straddling the walls.
TEST(HybridBeliefDynamics, WalledJacobiansMatchCentralDifferences) {
  HybridBeliefDynamics dyn(MakeWalledModel());
  auto ws = dyn.MakeWorkspace();
  auto wf = dyn.MakeWorkspace();
  std::mt19937_64 rng(2018);
  std::uniform_real_distribution<double> pos(-2.5, 3.0), var(0.05, 4.0), ctl(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double sx = var(rng), sy = var(rng);
    Eigen::Matrix2d S;
    S << sx, 0.3 * std::sqrt(sx * sy) * ctl(rng), 0.0, sy;
    S(1, 0) = S(0, 1);
    const Eigen::VectorXd b = MakeBeliefVector(Eigen::Vector2d(pos(rng), pos(rng)), S);
    const Eigen::Vector2d u(ctl(rng), ctl(rng));
    dyn.CalcDiff(b, u, &ws);
    dyn.Calc(b, u, &wf);
    EXPECT_LT((ws.next - wf.next).norm(), 1e-12 * (1 + wf.next.norm()));
    EXPECT_LT((ws.mode_weights - wf.mode_weights).norm(), 1e-12);
    EXPECT_NEAR(wf.mode_weights.sum(), 1.0, 1e-12);
    const double h = 1e-6;
    for (int k = 0; k < dyn.belief_size() + dyn.control_size(); ++k) {
      Eigen::VectorXd bp = b, bm = b;
      Eigen::VectorXd up = u, um = u;
      if (k < dyn.belief_size()) {
        bp(k) += h;
        bm(k) -= h;
      } else {
        up(k - dyn.belief_size()) += h;
        um(k - dyn.belief_size()) -= h;
      }
      dyn.Calc(bp, up, &wf);
      const Eigen::VectorXd fp = wf.next;
      dyn.Calc(bm, um, &wf);
      const Eigen::VectorXd fd = (fp - wf.next) / (2 * h);
      const Eigen::VectorXd ad = k < dyn.belief_size()
                                     ? Eigen::VectorXd(ws.Fb.col(k))
                                     : Eigen::VectorXd(ws.Fu.col(k - dyn.belief_size()));
      EXPECT_LT((fd - ad).norm(), 2e-6 * (1 + fd.norm())) << "trial " << trial << " input " << k;
    }
  }
}

// The walled step's weighted Hessian (the exact SecondOrderAutoDiff pass) against second
// differences of the double values w' f (independent of both AutoDiff paths), at random beliefs in
// and near the walls: largest entry error below 1e-5 of the largest entry (measured 0.7e-7 to
// 3.5e-7: the second differences' own error at h = 1e-4).
TEST(HybridBeliefDynamics, WalledWeightedHessianMatchesSecondDifferencesOfTheValues) {
  HybridBeliefDynamics dyn(MakeWalledModel());
  EXPECT_TRUE(dyn.has_exact_hessian());
  auto ws = dyn.MakeWorkspace();
  auto wf = dyn.MakeWorkspace();
  std::mt19937_64 rng(2019);
  std::uniform_real_distribution<double> pos(-2.5, 3.0), var(0.2, 4.0), ctl(-1.0, 1.0);
  std::normal_distribution<double> N(0.0, 1.0);
  const int nb = dyn.belief_size(), nz = nb + dyn.control_size();
  for (int trial = 0; trial < 6; ++trial) {
    const double sx = var(rng), sy = var(rng);
    Eigen::Matrix2d S;
    S << sx, 0.3 * std::sqrt(sx * sy) * ctl(rng), 0.0, sy;
    S(1, 0) = S(0, 1);
    Eigen::VectorXd z(nz), w(nb);
    z << MakeBeliefVector(Eigen::Vector2d(pos(rng), pos(rng)), S), ctl(rng), ctl(rng);
    for (int i = 0; i < nb; ++i) w(i) = N(rng);
    auto value = [&](const Eigen::VectorXd& zz) {
      dyn.Calc(zz.head(nb), zz.tail(nz - nb), &wf);
      return w.dot(wf.next);
    };
    dyn.CalcWeightedHessian(z.head(nb), z.tail(nz - nb), w, &ws);
    const double h = 1e-4;
    Eigen::MatrixXd Hfd(nz, nz);
    for (int i = 0; i < nz; ++i) {
      for (int j = 0; j < nz; ++j) {
        const Eigen::VectorXd ei = h * Eigen::VectorXd::Unit(nz, i);
        const Eigen::VectorXd ej = h * Eigen::VectorXd::Unit(nz, j);
        Hfd(i, j) =
            (value(z + ei + ej) - value(z + ei - ej) - value(z - ei + ej) + value(z - ei - ej)) /
            (4 * h * h);
      }
    }
    EXPECT_LT((ws.hessian - Hfd).cwiseAbs().maxCoeff() / Hfd.cwiseAbs().maxCoeff(), 1e-5)
        << "trial " << trial << "\n"
        << ws.hessian << "\n\n"
        << Hfd;
  }
}

// CalcModeWeights gives the region masses of N(mu, Sigma), here for a diagonal
// covariance as products of normal CDFs computed independently.
TEST(HybridBeliefDynamics, ModeWeightsOfABeliefAreItsRegionMasses) {
  HybridBeliefDynamics dyn(MakeWalledModel());
  const Eigen::Vector2d mu(-1.5, -1.0);
  const double sx = 0.6, sy = 1.3;  // standard deviations
  const Eigen::VectorXd b =
      MakeBeliefVector(mu, Eigen::Matrix2d(Eigen::Vector2d(sx * sx, sy * sy).asDiagonal()));
  Eigen::VectorXd w;
  dyn.CalcModeWeights(b, &w);
  ASSERT_EQ(w.size(), 4);
  const double left = Phi((-1.9 - mu(0)) / sx);
  const double bottom = (1.0 - Phi((-1.9 - mu(0)) / sx)) * Phi((-1.9 - mu(1)) / sy);
  const double goal = (Phi((0.2 - mu(0)) / sx) - Phi((-0.2 - mu(0)) / sx)) *
                      (Phi((0.2 - mu(1)) / sy) - Phi((-0.2 - mu(1)) / sy));
  EXPECT_NEAR(w(1), left, 1e-12);
  EXPECT_NEAR(w(2), bottom, 1e-12);
  EXPECT_NEAR(w(3), goal, 1e-12);
  EXPECT_NEAR(w(0), 1.0 - left - bottom - goal, 1e-12);
  EXPECT_EQ(dyn.mode_name(2), "wall_bottom");
}

// The first direct plan on the walled domain (paper section 5.1 costs) is a
// converged, feasible plan whose final covariance beats what the walls-free
// model can reach in 20 steps (1 / (1/11.5 + 20/15) = 0.704 per axis, the
// information bound with W = 15 everywhere), so it uses wall contact.
TEST(HybridBeliefDynamics, WalledDirectPlanUsesTheWallsToShrinkTheCovariance) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions();
  const DirectPlanner planner(dyn, o);
  const BeliefPlan plan =
      planner.Plan(Eigen::Vector2d(5, 5), Eigen::Matrix2d(Eigen::Vector2d(11.5, 11.5).asDiagonal()),
                   Eigen::Vector2d(0, 0));
  EXPECT_TRUE(plan.stats.status == "Solve_Succeeded" ||
              plan.stats.status == "Solved_To_Acceptable_Level")
      << plan.stats.status;
  EXPECT_LT(plan.stats.max_constraint_violation, 1e-6);
  const double no_wall_bound = 1.0 / (1.0 / 11.5 + 20.0 / 15.0);
  const double final_max_var =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(plan.covariances.back())
          .eigenvalues()
          .maxCoeff();
  EXPECT_LT(final_max_var, 0.5 * no_wall_bound);
  // Some step is most likely in a wall mode.
  bool wall = false;
  for (int t = 0; t <= 20; ++t) {
    const std::string& name = plan.mode_names[plan.MostLikelyMode(t)];
    wall = wall || name == "wall_left" || name == "wall_bottom";
  }
  EXPECT_TRUE(wall);
  // The reported cost is the transcription's objective at the solver's knots (docs/planners.md),
  // recomputed here: sum_{i=1..M} e_i' Q e_i + sum_{i<M} u_i' R u_i + e_M' Q_T e_M +
  // Lambda |vec(Sigma_M)|^2, e_i = mu_i - goal (goal 0). Round-off only: 1e-9 relative. (The
  // plan's means and covariances are the rollout, which differs from the knots by the constraint
  // violation; with Lambda = 1e7 that moves the cost by about 2e-9 relative.)
  ASSERT_EQ(plan.segment_controls.size(), 5u);
  ASSERT_EQ(plan.knot_beliefs.size(), 6u);
  double cost = 0.0;
  Eigen::VectorXd mu;
  Eigen::MatrixXd Sigma;
  for (int i = 0; i < 5; ++i) {
    const Eigen::VectorXd& u = plan.segment_controls[i];
    UnpackBelief<double>(plan.knot_beliefs[i + 1], 2, &mu, &Sigma);
    cost += u.dot(o.problem.R * u) + mu.dot(o.problem.Q * mu);
  }
  cost += 1e4 * mu.squaredNorm() + 1e7 * Sigma.squaredNorm();
  EXPECT_NEAR(plan.cost, cost, 1e-9 * cost);
  // The per-step controls are the segments' held controls (zero-order hold, 4 steps each).
  for (int t = 0; t < 20; ++t) EXPECT_EQ(plan.controls[t], plan.segment_controls[t / 4]) << t;
}

// The workspace is a value: a copy computes the same step independently of the original; a
// workspace of another model type, or an empty one, is a wiring error, not a silent cast.
TEST(HybridBeliefDynamics, WorkspaceIsACheckedValue) {
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("only", I2, I2, Eigen::VectorXd::Zero(2), I2,
                                   Eigen::VectorXd::Zero(2), 0.01 * I2, I2, std::nullopt));
  HybridBeliefDynamics hybrid(HybridModel(2, 2, 2, std::move(modes)));
  LinearGaussianBeliefDynamics linear(I2, I2, Eigen::VectorXd::Zero(2), I2, I2, 0.01 * I2);
  const Eigen::VectorXd b = MakeBeliefVector(Eigen::Vector2d(1.0, -2.0), 0.5 * I2);
  const Eigen::Vector2d u(0.3, -0.7);
  BeliefDynamicsWorkspace ws = hybrid.MakeWorkspace();
  hybrid.CalcDiff(b, u, &ws);
  BeliefDynamicsWorkspace copy = ws;
  hybrid.CalcDiff(2.0 * b, u, &ws);
  hybrid.CalcDiff(b, u, &copy);
  BeliefDynamicsWorkspace fresh = hybrid.MakeWorkspace();
  hybrid.CalcDiff(b, u, &fresh);
  EXPECT_EQ(copy.next, fresh.next);
  EXPECT_EQ(copy.Fb, fresh.Fb);
  EXPECT_NE(ws.next, fresh.next);

  BeliefDynamicsWorkspace other = linear.MakeWorkspace();
  EXPECT_THROW(hybrid.Calc(b, u, &other), std::logic_error);
  EXPECT_THROW(linear.CalcDiff(b, u, &ws), std::logic_error);
  BeliefDynamicsWorkspace empty;
  EXPECT_THROW(linear.Calc(b, u, &empty), std::logic_error);
}

// Zero allocation per call with the value workspace (its buffers sit in the std::any, made once):
// 100 Calc and 100 CalcDiff of the walled model after one warm-up call each.
TEST(HybridBeliefDynamics, StepsAllocateNothing) {
  if (!benchmarking::CountsMalloc()) GTEST_SKIP() << "malloc is not counted in this build";
  HybridBeliefDynamics dyn(MakeWalledModel());
  BeliefDynamicsWorkspace ws = dyn.MakeWorkspace();
  Eigen::Matrix2d S;
  S << 0.3, 0.01, 0.01, 0.2;
  const Eigen::VectorXd b = MakeBeliefVector(Eigen::Vector2d(-1.7, -1.5), S);
  const Eigen::Vector2d u(-0.3, -0.2);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(dyn.belief_size(), -1.0, 1.0);
  dyn.Calc(b, u, &ws);
  dyn.CalcDiff(b, u, &ws);
  dyn.CalcWeightedHessian(b, u, w, &ws);
  int64_t allocations = 0;
  {
    benchmarking::AllocationCounter counter;
    for (int i = 0; i < 100; ++i) {
      dyn.Calc(b, u, &ws);
      dyn.CalcDiff(b, u, &ws);
      dyn.CalcWeightedHessian(b, u, w, &ws);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(ws.next.allFinite());
}

}  // namespace
}  // namespace hpomdp
