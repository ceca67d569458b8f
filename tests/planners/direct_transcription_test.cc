#include "hpomdp/planners/direct_transcription.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "hpomdp/planners/linear_gaussian_belief_dynamics.h"
#include "tests/planners/linear_model.h"
#include "tests/planners/walled_model.h"

namespace hpomdp {
namespace {

using testing::MakeLinear2d;

DirectPlannerOptions Options(int horizon, int segments, double lambda) {
  DirectPlannerOptions o;
  o.problem.horizon = horizon;
  o.problem.num_segments = segments;
  o.problem.Q = Eigen::Vector2d(0.5, 0.3).asDiagonal();
  o.problem.R = Eigen::Vector2d(1.0, 2.0).asDiagonal();
  o.problem.Q_T = Eigen::MatrixXd::Constant(1, 1, 50.0);
  o.problem.Lambda = Eigen::MatrixXd::Constant(1, 1, lambda);
  o.solver.hessian = DirectPlannerHessian::kSecondOrder;
  return o;
}

// The sparse lower triangle, assembled into a dense symmetric matrix (fails on a duplicate).
Eigen::MatrixXd DenseHessian(const DirectTranscription& problem, const Eigen::VectorXd& x,
                             double obj_factor, const Eigen::VectorXd& lambda,
                             DirectTranscription::Workspace* ws) {
  const int nnz = problem.lagrangian_hessian_nonzeros(), N = problem.num_variables();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> values(nnz);
  problem.LagrangianHessianStructure(rows.data(), cols.data());
  problem.FillLagrangianHessian(x.data(), obj_factor, lambda.data(), ws, values.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(N, N);
  Eigen::MatrixXi seen = Eigen::MatrixXi::Zero(N, N);
  for (int k = 0; k < nnz; ++k) {
    EXPECT_GE(rows[k], cols[k]) << "entry " << k << " is above the diagonal";
    EXPECT_EQ(seen(rows[k], cols[k])++, 0) << "duplicate " << rows[k] << "," << cols[k];
    H(rows[k], cols[k]) = H(cols[k], rows[k]) = values[k];
  }
  return H;
}

// Exact gradient of the Lagrangian obj_factor f + lambda' g: obj_factor grad f + J' lambda.
Eigen::VectorXd LagrangianGradient(const DirectTranscription& problem, const Eigen::VectorXd& x,
                                   double obj_factor, const Eigen::VectorXd& lambda,
                                   DirectTranscription::Workspace* ws) {
  const int N = problem.num_variables(), nnz = problem.jacobian_nonzeros();
  Eigen::VectorXd grad(N);
  problem.CalcObjectiveGradient(x.data(), ws, grad.data());
  grad *= obj_factor;
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> values(nnz);
  problem.JacobianStructure(rows.data(), cols.data());
  problem.CalcSegments(x.data(), /*derivatives=*/true, ws);
  problem.FillJacobian(*ws, values.data());
  for (int k = 0; k < nnz; ++k) grad(cols[k]) += values[k] * lambda(rows[k]);
  return grad;
}

// Random knots around a mean box, covariances L L' with L's diagonal in [d0, d0 + 0.5].
Eigen::VectorXd RandomPoint(const DirectTranscription& problem, double lo, double hi, double d0,
                            std::mt19937_64* rng) {
  std::uniform_real_distribution<double> pos(lo, hi), ctl(-1.0, 1.0), diag(d0, d0 + 0.5);
  Eigen::VectorXd x(problem.num_variables());
  for (int i = 0; i < problem.num_segments(); ++i) {
    x.segment(problem.control_index(i), 2) << ctl(*rng), ctl(*rng);
    Eigen::Matrix2d L;
    L << diag(*rng), 0.0, 0.3 * ctl(*rng), diag(*rng);
    x.segment(problem.knot_index(i + 1), 5) =
        MakeBeliefVector(Eigen::Vector2d(pos(*rng), pos(*rng)), Eigen::Matrix2d(L * L.transpose()));
  }
  return x;
}

// Central differences (step h) of the exact Lagrangian gradient against FillLagrangianHessian at
// random points and multipliers; returns the largest entry error relative to the largest entry.
double WorstRelativeError(const DirectTranscription& problem, const Eigen::VectorXd& b0, double lo,
                          double hi, double d0, double h, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  auto ws = problem.MakeWorkspace(b0, Eigen::Vector2d(0.5, -0.5));
  double worst = 0.0;
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd x = RandomPoint(problem, lo, hi, d0, &rng);
    Eigen::VectorXd lambda(problem.num_constraints());
    for (int k = 0; k < lambda.size(); ++k) lambda(k) = 10.0 * N(rng);
    const double obj_factor = 0.7;
    const Eigen::MatrixXd H = DenseHessian(problem, x, obj_factor, lambda, &ws);
    Eigen::MatrixXd Hfd(x.size(), x.size());
    for (int k = 0; k < x.size(); ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      Hfd.col(k) = (LagrangianGradient(problem, xp, obj_factor, lambda, &ws) -
                    LagrangianGradient(problem, xm, obj_factor, lambda, &ws)) /
                   (2 * h);
    }
    // Entries outside the structure are zero in H, so they are checked against zero.
    worst = std::max(worst, (H - Hfd).cwiseAbs().maxCoeff() / Hfd.cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(DirectTranscription, LagrangianHessianStructureCountsTheBlocks) {
  DirectTranscription problem(MakeLinear2d(), Options(12, 3, 3.0));
  // u_0: 3, two [b_i; u_i] blocks of 7: 28 each, b_3: 15.
  EXPECT_EQ(problem.lagrangian_hessian_nonzeros(), 3 + 2 * 28 + 15);
}

// Linear-Gaussian (closed-form step Hessian): worst entry error below 1e-8 of the largest entry
// (measured 7.9e-12).
TEST(DirectTranscription, LinearGaussianLagrangianHessianMatchesCentralDifferences) {
  DirectTranscription problem(MakeLinear2d(), Options(12, 3, 3.0));
  const Eigen::VectorXd b0 = MakeBeliefVector(
      Eigen::Vector2d(2.0, 1.0), Eigen::Matrix2d(Eigen::Vector2d(3.0, 2.0).asDiagonal()));
  EXPECT_LT(WorstRelativeError(problem, b0, -1.0, 1.0, 0.8, 1e-5, 3), 1e-8);
}

// The walled model (the paper's wall dynamics), knots in and near the walls: the step Hessian is
// the exact SecondOrderAutoDiff pass (HybridBeliefDynamics::has_exact_hessian()), so what is left
// is the central differences' own error: below 1e-8 of the largest entry (measured 5.1e-10; it
// was 2.2e-7 with the forward differences of the Jacobians the exact pass replaced).
TEST(DirectTranscription, WalledLagrangianHessianMatchesCentralDifferences) {
  DirectTranscription problem(std::make_shared<HybridBeliefDynamics>(MakeWalledModel()),
                              Options(8, 2, 3.0));
  const Eigen::VectorXd b0 = MakeBeliefVector(
      Eigen::Vector2d(-1.0, 0.5), Eigen::Matrix2d(Eigen::Vector2d(1.0, 0.8).asDiagonal()));
  EXPECT_LT(WorstRelativeError(problem, b0, -2.5, 2.0, 0.5, 1e-5, 4), 1e-8);
}

// The second-order data kept by the Jacobian pass: FillLagrangianHessian right after CalcSegments
// at the same x (reusing them) equals FillLagrangianHessian at x from scratch (after a pass at
// another point), and the Jacobians of that pass (the SecondOrderAutoDiff gradients) equal those
// of the first-order AutoDiff pass (a kLimitedMemory transcription), both to 1e-12 relative.
TEST(DirectTranscription, HessianAfterTheJacobianPassReusesItsSecondOrderData) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = Options(8, 2, 3.0);
  DirectTranscription problem(dyn, o);
  o.solver.hessian = DirectPlannerHessian::kLimitedMemory;
  DirectTranscription first_order(dyn, o);
  const Eigen::VectorXd b0 = MakeBeliefVector(
      Eigen::Vector2d(-1.0, 0.5), Eigen::Matrix2d(Eigen::Vector2d(1.0, 0.8).asDiagonal()));
  const Eigen::Vector2d goal(0.5, -0.5);
  auto ws = problem.MakeWorkspace(b0, goal);
  auto ws1 = first_order.MakeWorkspace(b0, goal);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  const int nnz = problem.lagrangian_hessian_nonzeros();
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = RandomPoint(problem, -2.5, 2.0, 0.5, &rng);
    const Eigen::VectorXd other = RandomPoint(problem, -2.5, 2.0, 0.5, &rng);
    Eigen::VectorXd lambda(problem.num_constraints());
    for (int k = 0; k < lambda.size(); ++k) lambda(k) = 10.0 * N(rng);
    Eigen::VectorXd reused(nnz), fresh(nnz);
    problem.CalcSegments(other.data(), /*derivatives=*/true, &ws);
    problem.FillLagrangianHessian(x.data(), 0.7, lambda.data(), &ws, fresh.data());
    problem.CalcSegments(x.data(), /*derivatives=*/true, &ws);
    problem.FillLagrangianHessian(x.data(), 0.7, lambda.data(), &ws, reused.data());
    EXPECT_LT((reused - fresh).cwiseAbs().maxCoeff(), 1e-12 * fresh.cwiseAbs().maxCoeff()) << trial;
    first_order.CalcSegments(x.data(), /*derivatives=*/true, &ws1);
    for (int i = 0; i < problem.num_segments(); ++i) {
      EXPECT_LT((ws.phi[i] - ws1.phi[i]).cwiseAbs().maxCoeff(), 1e-12) << trial << " " << i;
      EXPECT_LT((ws.phi_b[i] - ws1.phi_b[i]).cwiseAbs().maxCoeff(),
                1e-12 * (1 + ws1.phi_b[i].cwiseAbs().maxCoeff()))
          << trial << " " << i;
      EXPECT_LT((ws.phi_u[i] - ws1.phi_u[i]).cwiseAbs().maxCoeff(),
                1e-12 * (1 + ws1.phi_u[i].cwiseAbs().maxCoeff()))
          << trial << " " << i;
    }
  }
}

}  // namespace
}  // namespace hpomdp
