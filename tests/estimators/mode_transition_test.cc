#include "hpomdp/estimators/mode_transition.h"

#include <cmath>

#include <gtest/gtest.h>

#include "hpomdp/estimators/normal_distribution.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

TEST(ModeTransition, EquationFourByHand) {
  const HybridModel model = testing::MakeWalledModel();
  const ModeTransition tr(model);
  auto ws = tr.MakeWorkspace<double>();
  // Diagonal Gaussian: masses are products of 1-D normal CDF differences, computed here directly.
  const Eigen::VectorXd mu = Eigen::Vector2d(-1.7, -1.5);
  const Eigen::MatrixXd P = Eigen::Vector2d(0.04, 0.25).asDiagonal();
  Eigen::VectorXd m(4);
  tr.CalcModeMasses(mu, P, &ws, &m);
  const double left = NormalCdf((-1.9 + 1.7) / 0.2);
  const double bottom = (1 - left) * NormalCdf((-1.9 + 1.5) / 0.5);
  const double goal = (NormalCdf((0.2 + 1.7) / 0.2) - NormalCdf((-0.2 + 1.7) / 0.2)) *
                      (NormalCdf((0.2 + 1.5) / 0.5) - NormalCdf((-0.2 + 1.5) / 0.5));
  EXPECT_NEAR(m(1), left, 1e-15);
  EXPECT_NEAR(m(2), bottom, 1e-15);
  EXPECT_NEAR(m(3), goal, 1e-18);
  EXPECT_NEAR(m(0), 1 - left - bottom - goal, 1e-15);
  Eigen::MatrixXd Pi(4, 4);
  EXPECT_EQ(tr.CalcTransitionMatrix(m, &Pi), 0);
  const double eps = 1e-6;
  // Row wall_left: free, wall_left, wall_bottom by mass, goal epsilon (no edge).
  const double eta = m(0) + m(1) + m(2) + eps;
  EXPECT_NEAR(Pi(1, 3), eps / eta, 1e-20);
  EXPECT_NEAR(Pi(1, 1), m(1) / eta, 1e-15);
  // Row free: every edge exists, the row is just the masses.
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(Pi(0, j), m(j), 1e-15);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(Pi.row(i).sum(), 1.0, 1e-15);
}

TEST(ModeTransition, AutoDiffAgreesWithDouble) {
  const HybridModel model = testing::MakeWalledModel();
  const ModeTransition tr(model);
  auto wd = tr.MakeWorkspace<double>();
  auto wa = tr.MakeWorkspace<AutoDiff>();
  const Eigen::Vector2d mu(-1.8, -1.6);
  Eigen::Matrix2d P;
  P << 0.1, 0.03, 0.03, 0.2;
  VectorX<AutoDiff> mua(2);
  mua << AutoDiff(mu(0), 2, 0), AutoDiff(mu(1), 2, 1);
  const MatrixX<AutoDiff> Pa = P.cast<AutoDiff>();
  Eigen::VectorXd m(4);
  VectorX<AutoDiff> ma(4);
  tr.CalcModeMasses(Eigen::VectorXd(mu), Eigen::MatrixXd(P), &wd, &m);
  tr.CalcModeMasses(mua, Pa, &wa, &ma);
  MatrixX<AutoDiff> Pia(4, 4);
  tr.CalcTransitionMatrix(ma, &Pia);
  const double h = 1e-6;
  for (int d = 0; d < 2; ++d) {
    Eigen::VectorXd mp = mu, mm = mu, fp(4), fm(4);
    mp(d) += h;
    mm(d) -= h;
    tr.CalcModeMasses(mp, Eigen::MatrixXd(P), &wd, &fp);
    tr.CalcModeMasses(mm, Eigen::MatrixXd(P), &wd, &fm);
    Eigen::MatrixXd Pp(4, 4), Pm(4, 4);
    tr.CalcTransitionMatrix(fp, &Pp);
    tr.CalcTransitionMatrix(fm, &Pm);
    for (int q = 0; q < 4; ++q) {
      EXPECT_NEAR(ma(q).value(), m(q), 1e-15);
      EXPECT_NEAR(ma(q).derivatives()(d), (fp(q) - fm(q)) / (2 * h), 1e-7);
      for (int j = 0; j < 4; ++j) {
        EXPECT_NEAR(Pia(q, j).derivatives()(d), (Pp(q, j) - Pm(q, j)) / (2 * h), 1e-7);
      }
    }
  }
}

TEST(ModeTransition, FallbackRowIsTheNormalizedSelfLoop) {
  // Every mass zero: the free row (edges to every mode) has sum 0 and becomes the self-loop row
  // (1, eps, eps, eps) / (1 + 3 eps). The other rows reach a non-edge (goal and the walls are
  // positively separated), so their sum is eps and they are the normalized eq. (4) rows.
  const HybridModel model = testing::MakeWalledModel();
  const ModeTransition tr(model);
  const double eps = 1e-6;
  Eigen::MatrixXd Pi(4, 4);
  EXPECT_EQ(tr.CalcTransitionMatrix(Eigen::VectorXd::Zero(4).eval(), &Pi), 1);
  EXPECT_DOUBLE_EQ(Pi(0, 0), 1.0 / (1.0 + 3.0 * eps));
  for (int j = 1; j < 4; ++j) EXPECT_DOUBLE_EQ(Pi(0, j), eps / (1.0 + 3.0 * eps));
  // wall_left: only goal is not adjacent, so the row is (0, 0, 0, eps) / eps.
  EXPECT_DOUBLE_EQ(Pi(1, 3), 1.0);
  EXPECT_DOUBLE_EQ(Pi(1, 0), 0.0);
}

TEST(ModeTransition, AsymmetricGraphUsesTheEdgeFromTheRowMode) {
  // Remove free -> goal but keep goal -> free: row free gets epsilon for goal, row goal keeps the
  // mass of free.
  HybridModel model = testing::MakeWalledModel();
  model.SetEdge(0, 3, false);
  ASSERT_FALSE(model.HasEdge(0, 3));
  ASSERT_TRUE(model.HasEdge(3, 0));
  const ModeTransition tr(model);
  const double eps = 1e-6;
  const Eigen::VectorXd m = Eigen::Vector4d(0.5, 0.2, 0.2, 0.1);
  Eigen::MatrixXd Pi(4, 4);
  EXPECT_EQ(tr.CalcTransitionMatrix(m, &Pi), 0);
  const double eta_free = 0.5 + 0.2 + 0.2 + eps;
  EXPECT_DOUBLE_EQ(Pi(0, 3), eps / eta_free);
  EXPECT_DOUBLE_EQ(Pi(0, 0), 0.5 / eta_free);
  const double eta_goal = 0.5 + eps + eps + 0.1;  // goal -> walls: no edge
  EXPECT_DOUBLE_EQ(Pi(3, 0), 0.5 / eta_goal);
  EXPECT_DOUBLE_EQ(Pi(3, 1), eps / eta_goal);
}

TEST(ModeTransition, BadEpsilonIsRejected) {
  TransitionOptions opt;
  opt.epsilon = 1.5;
  EXPECT_THROW(ModeTransition(testing::MakeWalledModel(), opt), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
