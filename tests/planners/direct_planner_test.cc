#include "hpomdp/planners/direct_planner.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/direct_transcription.h"
#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "hpomdp/planners/ipopt/child_process_pool.h"
#include "hpomdp/planners/linear_gaussian_belief_dynamics.h"
#include "tests/planners/linear_model.h"
#include "tests/planners/walled_model.h"

namespace hpomdp {
namespace {

using testing::MakeLinear2d;

DirectPlannerOptions Options2d(int horizon, int segments) {
  DirectPlannerOptions o;
  o.problem.horizon = horizon;
  o.problem.num_segments = segments;
  o.problem.Q = Eigen::Vector2d(0.5, 0.3).asDiagonal();
  o.problem.R = Eigen::Vector2d(1.0, 2.0).asDiagonal();
  o.problem.Q_T = Eigen::MatrixXd::Constant(1, 1, 50.0);
  o.problem.Lambda = Eigen::MatrixXd::Constant(1, 1, 3.0);
  o.solver.tolerance = 1e-10;
  o.solver.constraint_tolerance = 1e-10;
  return o;
}

// Independent solution of the linear-quadratic problem: the knot means are
// affine in the stacked controls U, mu = G U + h, so the optimum solves the
// normal equations (G' Qb G + Rb) U = G' Qb (goal - h). The covariance term is
// a constant (the Kalman covariance does not depend on the controls).
struct LqOptimum {
  std::vector<Eigen::VectorXd> u;
  double cost;
};

LqOptimum SolveLinearQuadratic(const LinearGaussianBeliefDynamics& dyn,
                               const DirectPlannerOptions& o, const Eigen::VectorXd& mu0,
                               const Eigen::MatrixXd& P0, const Eigen::VectorXd& goal) {
  const int n = 2, m = 2, M = o.problem.num_segments,
            d = o.problem.horizon / o.problem.num_segments;
  Eigen::MatrixXd Ad = Eigen::MatrixXd::Identity(n, n), Bd = Eigen::MatrixXd::Zero(n, m);
  Eigen::VectorXd cd = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < d; ++k) {  // segment map: mu' = Ad mu + Bd u + cd
    Bd = dyn.A() * Bd + dyn.B();
    cd = dyn.A() * cd + dyn.c();
    Ad = dyn.A() * Ad;
  }
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n * M, m * M);
  Eigen::VectorXd h(n * M);
  Eigen::VectorXd prev = mu0;
  for (int i = 0; i < M; ++i) {
    h.segment(n * i, n) = Ad * prev + cd;
    prev = h.segment(n * i, n);
    for (int j = 0; j <= i; ++j) {
      Eigen::MatrixXd blk = Bd;
      for (int l = j + 1; l <= i; ++l) blk = Ad * blk;
      G.block(n * i, m * j, n, m) = blk;
    }
  }
  Eigen::MatrixXd Qb = Eigen::MatrixXd::Zero(n * M, n * M),
                  Rb = Eigen::MatrixXd::Zero(m * M, m * M);
  for (int i = 0; i < M; ++i) {
    Qb.block(n * i, n * i, n, n) = o.problem.Q;
    Rb.block(m * i, m * i, m, m) = o.problem.R;
  }
  Qb.block(n * (M - 1), n * (M - 1), n, n) += o.problem.Q_T(0, 0) * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd gb(n * M);
  for (int i = 0; i < M; ++i) gb.segment(n * i, n) = goal;
  const Eigen::VectorXd U =
      (G.transpose() * Qb * G + Rb).ldlt().solve(G.transpose() * Qb * (gb - h));
  const Eigen::VectorXd e = G * U + h - gb;
  double cost = e.dot(Qb * e) + U.dot(Rb * U);
  // Final covariance by the Kalman recursion, cost Lambda * ||Sigma_T||_F^2.
  Eigen::MatrixXd P = P0;
  for (int t = 0; t < o.problem.horizon; ++t) {
    const Eigen::MatrixXd Pp = dyn.A() * P * dyn.A().transpose() + dyn.V();
    const Eigen::MatrixXd K =
        Pp * dyn.C().transpose() * (dyn.C() * Pp * dyn.C().transpose() + dyn.W()).inverse();
    P = (Eigen::MatrixXd::Identity(n, n) - K * dyn.C()) * Pp;
  }
  cost += o.problem.Lambda(0, 0) * P.squaredNorm();
  LqOptimum opt;
  for (int i = 0; i < M; ++i) opt.u.push_back(U.segment(m * i, m));
  opt.cost = cost;
  return opt;
}

class DirectPlannerLq
    : public ::testing::TestWithParam<std::tuple<int, int, DirectPlannerHessian>> {};

TEST_P(DirectPlannerLq, SolvesLinearQuadraticProblemToTheNormalEquationsOptimum) {
  const auto [T, M, hessian] = GetParam();
  auto dyn = MakeLinear2d();
  DirectPlannerOptions o = Options2d(T, M);
  o.solver.hessian = hessian;
  const bool lbfgs = hessian == DirectPlannerHessian::kLimitedMemory;
  if (lbfgs) o.solver.tolerance = 1e-6;  // quasi-Newton stalls near 1e-6 to 1e-7 here
  DirectPlanner planner(dyn, o);
  const Eigen::Vector2d mu0(5.0, 4.0), goal(0.0, -1.0);
  const Eigen::Matrix2d P0 = Eigen::Vector2d(11.5, 6.0).asDiagonal();
  const BeliefPlan plan = planner.Plan(mu0, P0, goal);
  const LqOptimum ref = SolveLinearQuadratic(*dyn, o, mu0, P0, goal);
  if (lbfgs) {
    EXPECT_TRUE(plan.stats.status == "Solve_Succeeded" ||
                plan.stats.status == "Solved_To_Acceptable_Level")
        << plan.stats.status;
  } else {
    EXPECT_EQ(plan.stats.status, "Solve_Succeeded");
  }
  ASSERT_EQ(static_cast<int>(plan.segment_controls.size()), M);
  for (int i = 0; i < M; ++i) {
    EXPECT_LT((plan.segment_controls[i] - ref.u[i]).norm(), lbfgs ? 1e-3 : 1e-6) << "segment " << i;
  }
  EXPECT_NEAR(plan.cost, ref.cost, (lbfgs ? 1e-6 : 1e-10) * ref.cost);
  // The per-step nominal holds each segment's control and ends at the knots.
  ASSERT_EQ(plan.horizon(), T);
  ASSERT_EQ(static_cast<int>(plan.means.size()), T + 1);
  for (int t = 0; t < T; ++t) EXPECT_EQ(plan.controls[t], plan.segment_controls[t / (T / M)]);
  for (int i = 0; i <= M; ++i) {
    EXPECT_LT((plan.means[i * (T / M)] - plan.knot_beliefs[i].head(2)).norm(), 1e-6);
  }
  EXPECT_LT(plan.stats.max_constraint_violation, 1e-8);
  EXPECT_GT(plan.stats.iterations, 0);
  EXPECT_GT(plan.stats.constraint_evaluations, 0);
  EXPECT_GT(plan.stats.jacobian_evaluations, 0);
  EXPECT_EQ(plan.mode_weights.back()(0), 1.0);
}

INSTANTIATE_TEST_SUITE_P(SegmentsAndHessians, DirectPlannerLq,
                         ::testing::Combine(::testing::Values(12, 24),
                                            ::testing::Values(1, 3, 4, 12),
                                            ::testing::Values(DirectPlannerHessian::kGaussNewton,
                                                              DirectPlannerHessian::kLimitedMemory,
                                                              DirectPlannerHessian::kSecondOrder)));

// With the second-order Hessian Ipopt's Newton steps are exact on the linear-quadratic problem:
// the knot means are affine in the controls and the knot covariances, rolled out from b0, start
// on their (control-independent) optimum. From a barrier parameter already at the tolerance
// (mu_init; the default 0.1 spends about four iterations shrinking it for the variance bounds),
// one or two iterations reach the normal equations' optimum.
TEST(DirectPlanner, SecondOrderSolvesTheLinearQuadraticProblemInOneOrTwoIterations) {
  auto dyn = MakeLinear2d();
  for (const auto& [T, M] : {std::pair{12, 3}, std::pair{24, 4}, std::pair{24, 12}}) {
    DirectPlannerOptions o = Options2d(T, M);
    o.solver.hessian = DirectPlannerHessian::kSecondOrder;
    o.solver.ipopt_options = "mu_init 1e-11\n";
    DirectPlanner planner(dyn, o);
    const Eigen::Vector2d mu0(5.0, 4.0), goal(0.0, -1.0);
    const Eigen::Matrix2d P0 = Eigen::Vector2d(11.5, 6.0).asDiagonal();
    const BeliefPlan plan = planner.Plan(mu0, P0, goal);
    const LqOptimum ref = SolveLinearQuadratic(*dyn, o, mu0, P0, goal);
    EXPECT_EQ(plan.stats.status, "Solve_Succeeded");
    EXPECT_LE(plan.stats.iterations, 2) << "T " << T << " M " << M;
    for (int i = 0; i < M; ++i) {
      EXPECT_LT((plan.segment_controls[i] - ref.u[i]).norm(), 1e-6) << "segment " << i;
    }
    EXPECT_NEAR(plan.cost, ref.cost, 1e-10 * ref.cost);
  }
}

// The same linear-quadratic problem through the hybrid path: a one-mode HybridModel of the same
// system in HybridBeliefDynamics, whose Hessian is the exact SecondOrderAutoDiff pass of the MLO
// step (not the closed form of LinearGaussianBeliefDynamics): one or two iterations as well, and
// the normal equations' optimum.
TEST(DirectPlanner, SecondOrderSolvesTheLinearQuadraticProblemThroughTheHybridStep) {
  auto hybrid = testing::MakeLinear2dHybrid();
  ASSERT_TRUE(hybrid->has_exact_hessian());
  for (const auto& [T, M] : {std::pair{12, 3}, std::pair{24, 4}, std::pair{24, 12}}) {
    DirectPlannerOptions o = Options2d(T, M);
    o.solver.hessian = DirectPlannerHessian::kSecondOrder;
    o.solver.ipopt_options = "mu_init 1e-11\n";
    DirectPlanner planner(hybrid, o);
    const Eigen::Vector2d mu0(5.0, 4.0), goal(0.0, -1.0);
    const Eigen::Matrix2d P0 = Eigen::Vector2d(11.5, 6.0).asDiagonal();
    const BeliefPlan plan = planner.Plan(mu0, P0, goal);
    const LqOptimum ref = SolveLinearQuadratic(*MakeLinear2d(), o, mu0, P0, goal);
    EXPECT_EQ(plan.stats.status, "Solve_Succeeded");
    EXPECT_LE(plan.stats.iterations, 2) << "T " << T << " M " << M;
    for (int i = 0; i < M; ++i) {
      EXPECT_LT((plan.segment_controls[i] - ref.u[i]).norm(), 1e-6) << "segment " << i;
    }
    EXPECT_NEAR(plan.cost, ref.cost, 1e-9 * ref.cost);
  }
}

// 1-D: x+ = x + u, one segment of one step, cost (Q + Q_T) (x1 - g)^2 + R u^2.
// Unconstrained u* = (Q + Q_T)(g - x0) / (R + Q + Q_T); with |u| <= 0.5 below
// that, the convex 1-D optimum is the bound.
TEST(DirectPlanner, ActiveControlBoundIsTheOptimum) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  auto dyn = std::make_shared<LinearGaussianBeliefDynamics>(one, one, Eigen::VectorXd::Zero(1), one,
                                                            one, 0.0 * one);
  DirectPlannerOptions o;
  o.problem.horizon = 1;
  o.problem.num_segments = 1;
  o.problem.Q = one;
  o.problem.R = 2.0 * one;
  o.problem.Q_T = 3.0 * one;
  o.problem.Lambda = 0.0 * one;
  o.solver.tolerance = 1e-10;
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(1), g = Eigen::VectorXd::Constant(1, 2.0);
  const BeliefPlan free_plan = DirectPlanner(dyn, o).Plan(x0, one, g);
  EXPECT_NEAR(free_plan.controls[0](0), 4.0 * 2.0 / 6.0, 1e-7);
  o.problem.u_lower = Eigen::VectorXd::Constant(1, -0.5);
  o.problem.u_upper = Eigen::VectorXd::Constant(1, 0.5);
  const BeliefPlan bounded = DirectPlanner(dyn, o).Plan(x0, one, g);
  EXPECT_NEAR(bounded.controls[0](0), 0.5, 1e-7);
  EXPECT_NEAR(bounded.cost, 4.0 * 1.5 * 1.5 + 2.0 * 0.25, 1e-6);
}

// From x0 = 0 with |u| <= 0.1 no knot can reach the domain x >= 5.
TEST(DirectPlanner, InfeasibleStateBoundThrowsNamingIpoptStatus) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  auto dyn = std::make_shared<LinearGaussianBeliefDynamics>(one, one, Eigen::VectorXd::Zero(1), one,
                                                            one, 0.0 * one);
  DirectPlannerOptions o;
  o.problem.horizon = 4;
  o.problem.num_segments = 2;
  o.problem.Q = one;
  o.problem.R = one;
  o.problem.Q_T = one;
  o.problem.Lambda = one;
  o.problem.u_lower = Eigen::VectorXd::Constant(1, -0.1);
  o.problem.u_upper = Eigen::VectorXd::Constant(1, 0.1);
  o.problem.x_lower = Eigen::VectorXd::Constant(1, 5.0);
  o.problem.x_upper = Eigen::VectorXd::Constant(1, 10.0);
  DirectPlanner planner(dyn, o);
  try {
    planner.Plan(Eigen::VectorXd::Zero(1), one, Eigen::VectorXd::Constant(1, 6.0));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Ipopt failed with status Infeasible_Problem_Detected"), std::string::npos)
        << what;
  }
}

TEST(DirectPlanner, BadOptionsAreRejectedWithTheirNames) {
  auto dyn = MakeLinear2d();
  auto expect_message = [&](DirectPlannerOptions o, const std::string& needle) {
    try {
      DirectPlanner planner(dyn, o);
      FAIL() << "expected std::invalid_argument containing " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  DirectPlannerOptions o = Options2d(20, 3);
  expect_message(o, "horizon (20) must be a positive multiple of num_segments (3)");
  o = Options2d(20, 5);
  o.problem.Q = Eigen::MatrixXd::Identity(3, 3);
  expect_message(o, "option Q is 3x3, expected 2x2");
  o = Options2d(20, 5);
  o.problem.Lambda = Eigen::MatrixXd::Identity(3, 3);
  expect_message(o, "option Lambda (or 1x1) is 3x3, expected 4x4");
  o = Options2d(20, 5);
  o.problem.x_lower = Eigen::Vector2d(0, 0);
  o.problem.x_upper = Eigen::Vector2d(1, -1);
  expect_message(o, "x_lower(1) = 0.000000 exceeds x_upper(1)");
  o = Options2d(20, 5);
  o.solver.warm_start_mu_init = 0.0;
  expect_message(o, "option warm_start_mu_init must be > 0");
  o = Options2d(20, 5);
  o.solver.mumps_mem_percent = -1;
  expect_message(o, "option mumps_mem_percent must be >= 0");
  DirectPlanner planner(dyn, Options2d(20, 5));
  EXPECT_THROW(planner.Plan(Eigen::VectorXd::Zero(4), Eigen::Vector2d(0, 0)),
               std::invalid_argument);
}

// The objective matches an independent evaluation, with Lambda as a scalar
// (lambda ||Sigma_M||_F^2) and as the equivalent n^2 x n^2 matrix, and its
// gradient and the sparse constraint Jacobian match central differences.
TEST(DirectTranscription, ObjectiveGradientAndJacobianMatchCentralDifferences) {
  auto dyn = MakeLinear2d();
  DirectPlannerOptions o = Options2d(12, 3);
  DirectTranscription problem(dyn, o);
  o.problem.Lambda = 3.0 * Eigen::MatrixXd::Identity(4, 4);
  o.problem.Lambda(1, 2) = o.problem.Lambda(2, 1) = 0.5;  // couples Sigma(1,0) and Sigma(0,1)
  DirectTranscription problem_matrix(dyn, o);
  const int N = problem.num_variables(), C = problem.num_constraints();
  EXPECT_EQ(N, 3 * 7);
  EXPECT_EQ(C, 3 * 5);
  EXPECT_EQ(problem.jacobian_nonzeros(), 3 * (5 * 2 + 5) + 2 * 25);

  std::mt19937_64 rng(3);
  std::normal_distribution<double> Nd(0.0, 1.0);
  const Eigen::Vector2d goal(0.5, -0.5);
  const Eigen::VectorXd b0 = MakeBeliefVector(
      Eigen::Vector2d(2.0, 1.0), Eigen::Matrix2d(Eigen::Vector2d(3.0, 2.0).asDiagonal()));
  auto ws = problem.MakeWorkspace(b0, goal);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd x(N);
    for (int i = 0; i < 3; ++i) {
      x.segment(problem.control_index(i), 2) << Nd(rng), Nd(rng);
      Eigen::Matrix2d L;
      L << 1.0 + 0.3 * std::abs(Nd(rng)), 0.0, 0.3 * Nd(rng), 1.0 + 0.3 * std::abs(Nd(rng));
      x.segment(problem.knot_index(i + 1), 5) =
          MakeBeliefVector(Eigen::Vector2d(Nd(rng), Nd(rng)), Eigen::Matrix2d(L * L.transpose()));
    }
    // Objective, independently.
    double f = 0.0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::VectorXd u = x.segment(problem.control_index(i), 2);
      const Eigen::VectorXd e = x.segment(problem.knot_index(i + 1), 2) - goal;
      f += e.dot(o.problem.Q * e) + u.dot(o.problem.R * u);
    }
    Eigen::VectorXd mu;
    Eigen::MatrixXd S;
    UnpackBelief<double>(x.segment(problem.knot_index(3), 5), 2, &mu, &S);
    const Eigen::VectorXd e = mu - goal;
    f += 50.0 * e.squaredNorm();
    Eigen::Map<const Eigen::VectorXd> s(S.data(), 4);
    EXPECT_NEAR(problem.CalcObjective(x.data(), &ws), f + 3.0 * S.squaredNorm(), 1e-10 * f);
    EXPECT_NEAR(problem_matrix.CalcObjective(x.data(), &ws), f + s.dot(o.problem.Lambda * s),
                1e-10 * f);

    Eigen::VectorXd grad(N);
    problem_matrix.CalcObjectiveGradient(x.data(), &ws, grad.data());
    const double h = 1e-6;
    for (int k = 0; k < N; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      const double fd = (problem_matrix.CalcObjective(xp.data(), &ws) -
                         problem_matrix.CalcObjective(xm.data(), &ws)) /
                        (2 * h);
      EXPECT_NEAR(grad(k), fd, 1e-5 * (1 + std::abs(fd))) << "variable " << k;
    }

    // Sparse Jacobian assembled densely vs central differences of g.
    std::vector<int> rows(problem.jacobian_nonzeros()), cols(problem.jacobian_nonzeros());
    std::vector<double> vals(problem.jacobian_nonzeros());
    problem.JacobianStructure(rows.data(), cols.data());
    problem.CalcSegments(x.data(), true, &ws);
    problem.FillJacobian(ws, vals.data());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(C, N);
    for (std::size_t k = 0; k < vals.size(); ++k) {
      ASSERT_EQ(J(rows[k], cols[k]), 0.0) << "duplicate entry " << rows[k] << "," << cols[k];
      J(rows[k], cols[k]) = vals[k];
    }
    Eigen::MatrixXd Jfd(C, N);
    Eigen::VectorXd gp(C), gm(C);
    for (int k = 0; k < N; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      problem.CalcSegments(xp.data(), false, &ws);
      problem.FillConstraints(xp.data(), ws, gp.data());
      problem.CalcSegments(xm.data(), false, &ws);
      problem.FillConstraints(xm.data(), ws, gm.data());
      Jfd.col(k) = (gp - gm) / (2 * h);
    }
    EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-6 * (1 + Jfd.cwiseAbs().maxCoeff()));
  }
}

// Warm-starting from the optimum converges to it again in fewer iterations.
TEST(DirectPlanner, WarmStartFromThePreviousPlanReconvergesFaster) {
  auto dyn = MakeLinear2d();
  DirectPlanner planner(dyn, Options2d(20, 5));
  const Eigen::VectorXd b0 = MakeBeliefVector(
      Eigen::Vector2d(5.0, 4.0), Eigen::Matrix2d(Eigen::Vector2d(11.5, 6.0).asDiagonal()));
  const Eigen::Vector2d goal(0.0, -1.0);
  const BeliefPlan cold = planner.Plan(b0, goal);
  const BeliefPlan warm = planner.WarmStart(b0, goal, cold, 0);
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT((warm.segment_controls[i] - cold.segment_controls[i]).norm(), 1e-5);
  }
  EXPECT_LT(warm.stats.iterations, cold.stats.iterations);
}

// A replan after k executed steps, warm-started from the first plan (its remaining controls, a
// small barrier), reaches the optimum of a cold (straight-line) plan from the same belief: the
// nominal belief of the first plan at step k. Linear-Gaussian (one optimum), second-order Hessian.
TEST(DirectPlanner, WarmStartedReplanReachesTheColdStartOptimum) {
  auto dyn = MakeLinear2d();
  DirectPlannerOptions o = Options2d(20, 5);
  o.solver.hessian = DirectPlannerHessian::kSecondOrder;
  o.solver.warm_start_mu_init = 1e-3;
  const Eigen::Vector2d goal(0.0, -1.0);
  for (bool duals : {false, true}) {  // with duals: multipliers shifted after k = 4, 8
    o.solver.warm_start_duals = duals;
    DirectPlanner planner(dyn, o);
    const BeliefPlan first = planner.Plan(
        Eigen::Vector2d(5.0, 4.0), Eigen::Matrix2d(Eigen::Vector2d(11.5, 6.0).asDiagonal()), goal);
    EXPECT_EQ(first.constraint_multipliers.size(), 5 * 5);
    EXPECT_EQ(first.lower_bound_multipliers.size(), 5 * 7);
    for (int k : {1, 3, 4, 8}) {
      const Eigen::VectorXd bk = MakeBeliefVector(first.means[k], first.covariances[k]);
      const BeliefPlan warm = planner.WarmStart(bk, goal, first, k);
      const BeliefPlan cold = planner.Plan(bk, goal);
      EXPECT_EQ(warm.stats.status, "Solve_Succeeded") << "k " << k << " duals " << duals;
      EXPECT_NEAR(warm.cost, cold.cost, 1e-9 * cold.cost) << "k " << k << " duals " << duals;
      for (int i = 0; i < 5; ++i) {
        EXPECT_LT((warm.segment_controls[i] - cold.segment_controls[i]).norm(), 1e-6)
            << "k " << k << " duals " << duals << " segment " << i;
      }
    }
  }
}

// Same on walled-constrained (the paper's wall dynamics, M = 5) after one and most of one
// segment: the warm replan ends at the cold plan's local optimum (cost within 1e-6, final mean
// within 1e-4). (After a single step the two starts reach different local optima; that case is
// in bench/README.md.)
TEST(DirectPlanner, WalledWarmStartedReplanReachesTheColdStartOptimum) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions();
  o.solver.hessian = DirectPlannerHessian::kSecondOrder;
  o.solver.warm_start_mu_init = 1e-3;
  const Eigen::Vector2d goal(0.0, 0.0);
  for (bool duals : {false, true}) {  // with duals: multipliers shifted after k = 4 (a segment)
    o.solver.warm_start_duals = duals;
    DirectPlanner planner(dyn, o);
    const BeliefPlan first = planner.Plan(
        Eigen::Vector2d(5.0, 5.0), Eigen::Matrix2d(Eigen::Vector2d(11.5, 11.5).asDiagonal()), goal);
    for (int k : {3, 4}) {
      const Eigen::VectorXd bk = MakeBeliefVector(first.means[k], first.covariances[k]);
      const BeliefPlan warm = planner.WarmStart(bk, goal, first, k);
      const BeliefPlan cold = planner.Plan(bk, goal);
      EXPECT_EQ(warm.stats.status, "Solve_Succeeded") << "k " << k << " duals " << duals;
      EXPECT_NEAR(warm.cost, cold.cost, 1e-6 * cold.cost) << "k " << k << " duals " << duals;
      EXPECT_LT((warm.means.back() - cold.means.back()).norm(), 1e-4)
          << "k " << k << " duals " << duals;
    }
  }
}

// Two components 2 apart along x with equal weights: by hand the mixture mean is
// (5, 4) and the mixture covariance diag(7.5, 6) + diag(2^2, 0) = diag(11.5, 6).
HybridBelief TwoComponentBelief() {
  const Eigen::MatrixXd S = Eigen::Vector2d(7.5, 6.0).asDiagonal();
  return HybridBelief(Eigen::Vector2d(0.5, 0.5),
                      {Eigen::Vector2d(3.0, 4.0), Eigen::Vector2d(7.0, 4.0)}, {S, S},
                      Eigen::VectorXd::Ones(1));
}

// As a BeliefPlanner, the first plan is made from the belief's mixture moments:
// it is the normal-equations optimum of the LQ problem from N((5, 4), diag(11.5, 6)).
TEST(DirectPlanner, AsABeliefPlannerPlansFromTheMixtureMoments) {
  auto dyn = MakeLinear2d();
  DirectPlannerOptions o = Options2d(12, 3);
  o.solver.hessian = DirectPlannerHessian::kGaussNewton;
  const auto planner = std::make_shared<const DirectPlanner>(dyn, o);
  const BeliefPlanner& as_belief_planner = *planner;
  EXPECT_EQ(as_belief_planner.name(), "direct");
  const Eigen::Vector2d goal(0.0, -1.0);
  const BeliefPlan plan = as_belief_planner.Plan(TwoComponentBelief(), goal, nullptr, 0);
  const LqOptimum ref = SolveLinearQuadratic(*dyn, o, Eigen::Vector2d(5.0, 4.0),
                                             Eigen::Vector2d(11.5, 6.0).asDiagonal(), goal);
  ASSERT_EQ(plan.segment_controls.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((plan.segment_controls[i] - ref.u[i]).norm(), 1e-6) << "segment " << i;
  }
  EXPECT_NEAR(plan.cost, ref.cost, 1e-10 * ref.cost);
  EXPECT_LT((plan.means[0] - Eigen::Vector2d(5.0, 4.0)).norm(), 1e-12);
  EXPECT_LT((plan.covariances[0] - Eigen::Matrix2d(Eigen::Vector2d(11.5, 6.0).asDiagonal())).norm(),
            1e-12);
}

// Given the previous plan, the BeliefPlanner call is WarmStart from the
// belief's moments with the previous plan's remaining controls.
TEST(DirectPlanner, AsABeliefPlannerWarmStartsFromThePreviousPlan) {
  auto dyn = MakeLinear2d();
  const DirectPlanner planner(dyn, Options2d(20, 5));
  const BeliefPlanner& as_belief_planner = planner;
  const Eigen::Vector2d goal(0.0, -1.0);
  const HybridBelief belief = TwoComponentBelief();
  const Eigen::Matrix2d cov = Eigen::Vector2d(11.5, 6.0).asDiagonal();
  const Eigen::VectorXd b0 = MakeBeliefVector(Eigen::Vector2d(5.0, 4.0), cov);
  const BeliefPlan cold = as_belief_planner.Plan(belief, goal, nullptr, 0);
  const BeliefPlan warm = as_belief_planner.Plan(belief, goal, &cold, 0);
  const BeliefPlan by_hand = planner.WarmStart(b0, goal, cold, 0);
  EXPECT_EQ(warm.stats.iterations, by_hand.stats.iterations);
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT((warm.segment_controls[i] - by_hand.segment_controls[i]).norm(), 1e-12);
    EXPECT_LT((warm.segment_controls[i] - cold.segment_controls[i]).norm(), 1e-5);
  }
  EXPECT_LT(warm.stats.iterations, cold.stats.iterations);
  // Past the old plan's end there is no guess left: the same as from zero controls.
  const BeliefPlan late = as_belief_planner.Plan(belief, goal, &cold, 20);
  const BeliefPlan from_zero = planner.PlanFromControls(b0, goal, {});
  EXPECT_EQ(late.stats.iterations, from_zero.stats.iterations);
}

void ExpectSamePlan(const BeliefPlan& a, const BeliefPlan& b, const std::string& what) {
  ASSERT_EQ(a.controls.size(), b.controls.size()) << what;
  for (std::size_t t = 0; t < a.controls.size(); ++t) {
    EXPECT_EQ(a.controls[t], b.controls[t]) << what << ", step " << t;
    EXPECT_EQ(a.covariances[t + 1], b.covariances[t + 1]) << what << ", step " << t;
  }
  EXPECT_EQ(a.cost, b.cost) << what;
  EXPECT_EQ(a.constraint_multipliers, b.constraint_multipliers) << what;
  EXPECT_EQ(a.stats.iterations, b.stats.iterations) << what;
  EXPECT_EQ(a.stats.status, b.stats.status) << what;
}

const DirectPlannerProcess kEveryProcess[] = {DirectPlannerProcess::kAuto,
                                              DirectPlannerProcess::kThisProcess,
                                              DirectPlannerProcess::kChildProcess};

// A solve in a child process is the same computation on a copy of this process: the walled plan
// (hybrid dynamics, exact second order), its multipliers and Ipopt's counts are the same bit for
// bit as in this process, and the stats say where it ran.
TEST(DirectPlanner, EveryProcessChoiceGivesTheSamePlanBitForBit) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions();
  const Eigen::Matrix2d P0 = Eigen::Vector2d(11.5, 11.5).asDiagonal();
  const Eigen::Vector2d start(5.0, 5.0), goal(0.0, 0.0);
  o.solver.solver_process = DirectPlannerProcess::kThisProcess;
  const BeliefPlan here = DirectPlanner(dyn, o).Plan(start, P0, goal);
  EXPECT_EQ(here.stats.child_process_solves, 0);
  o.solver.solver_process = DirectPlannerProcess::kChildProcess;
  const DirectPlanner in_child(dyn, o);
  const BeliefPlan child = in_child.Plan(start, P0, goal);
  EXPECT_EQ(child.stats.child_process_solves, 1);
  ExpectSamePlan(here, child, "first plan");
  EXPECT_EQ(here.stats.hessian_evaluations, child.stats.hessian_evaluations);
  EXPECT_GT(child.stats.derivatives_time_s, 0.0);         // the child's callback times come back
  o.solver.solver_process = DirectPlannerProcess::kAuto;  // alone: in this process
  EXPECT_EQ(DirectPlanner(dyn, o).Plan(start, P0, goal).stats.child_process_solves, 0);
  const Eigen::VectorXd b3 = MakeBeliefVector(here.means[3], here.covariances[3]);
  o.solver.solver_process = DirectPlannerProcess::kThisProcess;
  ExpectSamePlan(DirectPlanner(dyn, o).WarmStart(b3, goal, here, 3),
                 in_child.WarmStart(b3, goal, child, 3), "warm replan");
  EXPECT_EQ(in_child.worker_processes(), 1);  // one worker, kept for the replan
}

// A failed solve reports the same error from a child process as from this one.
TEST(DirectPlanner, AFailedSolveInAChildProcessThrowsTheSameError) {
  auto dyn = std::make_shared<HybridBeliefDynamics>(MakeWalledModel());
  DirectPlannerOptions o = WalledPlannerOptions();
  o.solver.max_iterations = 2;
  std::string messages[2];
  for (int child = 0; child < 2; ++child) {
    o.solver.solver_process =
        child ? DirectPlannerProcess::kChildProcess : DirectPlannerProcess::kThisProcess;
    try {
      DirectPlanner(dyn, o).Plan(Eigen::Vector2d(5.0, 5.0),
                                 Eigen::Matrix2d(Eigen::Vector2d(11.5, 11.5).asDiagonal()),
                                 Eigen::Vector2d(0.0, 0.0));
      FAIL() << "expected std::runtime_error";
    } catch (const std::runtime_error& e) {
      messages[child] = e.what();
    }
  }
  EXPECT_NE(messages[0].find("Maximum_Iterations_Exceeded after 2 iterations"), std::string::npos)
      << messages[0];
  EXPECT_EQ(messages[0], messages[1]);
}

// One planner used from two threads on different problems gives the same plans as serial calls,
// wherever the solves run (with kAuto the second solve to start goes to a worker, or waits for the
// lock in a sanitized build).
TEST(DirectPlanner, ConcurrentPlansOnOnePlannerMatchSerialPlans) {
  auto dyn = MakeLinear2d();
  const Eigen::MatrixXd P0 = Eigen::Vector2d(4.0, 9.0).asDiagonal();
  const Eigen::Vector2d start_a(5.0, 4.0), start_b(-3.0, 2.0), goal(0.0, 0.0);
  DirectPlannerOptions o = Options2d(20, 10);
  o.solver.solver_process = DirectPlannerProcess::kThisProcess;
  const DirectPlanner serial(dyn, o);
  const BeliefPlan serial_a = serial.Plan(start_a, P0, goal);
  const BeliefPlan serial_b = serial.Plan(start_b, P0, goal);
  for (DirectPlannerProcess where : kEveryProcess) {
    if (where == DirectPlannerProcess::kChildProcess &&
        !ChildProcessPool::ForkIsSafeBesideOtherThreads()) {
      continue;  // a fork while the other thread allocates could deadlock under the sanitizer
    }
    o.solver.solver_process = where;
    const DirectPlanner planner(dyn, o);
    BeliefPlan par_a, par_b;
    std::thread ta([&] { par_a = planner.Plan(start_a, P0, goal); });
    std::thread tb([&] { par_b = planner.Plan(start_b, P0, goal); });
    ta.join();
    tb.join();
    const std::string what = "solver_process " + std::to_string(static_cast<int>(where));
    ExpectSamePlan(par_a, serial_a, what + ", a");
    ExpectSamePlan(par_b, serial_b, what + ", b");
    if (where == DirectPlannerProcess::kThisProcess) {
      EXPECT_EQ(par_a.stats.child_process_solves + par_b.stats.child_process_solves, 0);
    }
  }
}

}  // namespace
}  // namespace hpomdp
