#include "hpomdp/estimators/imm_belief_update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/estimators/hypothesis_mixture.h"
#include "hpomdp/estimators/mode_transition.h"
#include "tests/estimators/scripted_sequences.h"
#include "tests/estimators/truncated_moments.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One mode, linear-Gaussian with correlated process noise: x+ = A x + B u + c + v, z = C x + d + w.
struct LinearGaussian {
  Eigen::Matrix2d A{{1.0, 0.1}, {0.0, 0.95}};
  Eigen::Vector2d B{0.005, 0.1};
  Eigen::Vector2d c{0.01, -0.02};
  Eigen::RowVector2d C{1.0, 0.5};
  double d = 0.3;
  Eigen::Matrix2d V{{0.01, 0.002}, {0.002, 0.02}};
  double W = 0.5;

  HybridModel Model() const {
    std::vector<ModeSpec> modes;
    modes.push_back(ModeSpec::Affine("only", A, B, c, C, Eigen::VectorXd::Constant(1, d), V,
                                     Eigen::MatrixXd::Constant(1, 1, W), std::nullopt));
    return HybridModel(2, 1, 1, std::move(modes));
  }
};

HybridBelief Summary(const HypothesisMixture& mixture, int num_modes) {
  HybridBelief summary;
  mixture.CalcSummary(num_modes, &summary);
  return summary;
}

// The component of a summary with positive weight in mode q (the test's mixtures have one).
int ComponentOfMode(const HybridBelief& summary, int q) {
  for (int l = 0; l < summary.num_components(); ++l) {
    if (summary.component_modes()[l] == q && summary.weight(l) > 0.0) return l;
  }
  ADD_FAILURE() << "no component of mode " << q;
  return 0;
}

TEST(ImmBeliefUpdateTest, OneModeWithoutWallsIsTheTextbookKalmanFilter) {
  const LinearGaussian s;
  const ImmBeliefUpdate update(s.Model());
  Eigen::Vector2d x(1.0, -0.5);
  Eigen::Matrix2d P{{2.0, 0.3}, {0.3, 1.0}};
  HypothesisMixture b = update.MakeMixture(HybridBelief::Gaussian(x, P, Eigen::VectorXd::Ones(1)));
  ImmWorkspace ws = update.MakeWorkspace(1);
  const std::vector<double> controls = {1.0, -0.5, 0.25, 2.0, 0.0, -1.5};
  const std::vector<double> measurements = {1.7, 0.4, -0.9, 2.2, 1.1, 0.0};
  for (std::size_t k = 0; k < controls.size(); ++k) {
    update.Update(b, Eigen::VectorXd::Constant(1, controls[k]),
                  Eigen::VectorXd::Constant(1, measurements[k]), &ws, &b);
    x = s.A * x + s.B * controls[k] + s.c;
    P = s.A * P * s.A.transpose() + s.V;
    const double S = (s.C * P * s.C.transpose())(0, 0) + s.W;
    const Eigen::Vector2d K = P * s.C.transpose() / S;
    x += K * (measurements[k] - (s.C * x)(0) - s.d);
    P = (Eigen::Matrix2d::Identity() - K * s.C) * P;
    const HybridBelief summary = Summary(b, 1);
    EXPECT_LT((summary.MixtureMean() - x).lpNorm<Eigen::Infinity>(), 1e-12) << "step " << k;
    EXPECT_LT((summary.MixtureCovariance() - P).lpNorm<Eigen::Infinity>(), 1e-12) << "step " << k;
  }
}

TEST(ImmBeliefUpdateTest, AHypothesisOnItsSupportIsNotCutAgainWhileNothingMoves) {
  // 1-D, a hypothesis N(0, 1) truncated to [0.5, 15] (free beside a band at -1.9), standing
  // still with a measurement that says nothing (huge noise is not allowed, so predict only): its
  // summary stays the truncated moments, step after step, and no mass leaks into the band.
  const HybridModel model = testing::MakeOneDimensionalWallModel();
  ImmBeliefUpdateOptions options;
  options.domain_lower = Eigen::VectorXd::Constant(1, -2);
  options.domain_upper = Eigen::VectorXd::Constant(1, 15);
  const ImmBeliefUpdate update(model, options);
  HypothesisMixture b(1, update.hypotheses_per_group(), 1);
  Hypothesis& h = b.mutable_hypothesis(0);
  h.weight = 1.0;
  h.mode = 0;
  h.mean = Eigen::VectorXd::Zero(1);
  h.covariance = Eigen::MatrixXd::Identity(1, 1);
  h.lower = Eigen::VectorXd::Constant(1, 0.5);
  h.upper = Eigen::VectorXd::Constant(1, 15);
  ImmWorkspace ws = update.MakeWorkspace(1);
  const auto [mean, var] = testing::SimpsonTruncatedMoments(0.0, 1.0, 0.5, 15.0);
  for (int k = 0; k < 10; ++k) {
    update.Predict(b, Eigen::VectorXd::Zero(1), &ws, &b);
    const HybridBelief summary = Summary(b, model.num_modes());
    EXPECT_NEAR(summary.MixtureMean()(0), mean, 1e-9) << "step " << k;
    EXPECT_NEAR(summary.MixtureCovariance()(0, 0), var, 1e-9) << "step " << k;
    EXPECT_EQ(summary.mode_probabilities()(1), 0.0) << "step " << k;
  }
}

TEST(ImmBeliefUpdateTest, AModeWithoutAnEdgeGetsEpsilonNeverTheRowsWeight) {
  // Walled: a goal hypothesis of weight 1e-6 beside a wall_left one, pushed 3 to the left: its
  // prediction lands in wall_left, which has no edge from goal, and its row's edges (free, goal)
  // carry no mass. Eq. (4) normalized over the row would hand its weight to wall_left and
  // wall_bottom half and half; here wall_bottom gets nothing and wall_left epsilon of it.
  const HybridModel model = testing::MakeShippedWalledModel(0.0);
  ImmBeliefUpdateOptions options;
  std::tie(options.domain_lower, options.domain_upper) = testing::WalledDomain();
  const double eps = options.transition.epsilon;
  const ImmBeliefUpdate update(model, options);
  HypothesisMixture b(1, update.hypotheses_per_group(), 2);
  Hypothesis& wall = b.mutable_hypothesis(0);
  wall.mode = 1;
  wall.weight = 1.0 - 1e-6;
  wall.mean = Eigen::Vector2d(-2, 5);
  wall.covariance = Eigen::Vector2d(0, 1).asDiagonal();
  wall.lower = Eigen::Vector2d(-2, -2);
  wall.upper = Eigen::Vector2d(-2, 15);
  Hypothesis& goal = b.mutable_hypothesis(1);
  goal.mode = 3;
  goal.weight = 1e-6;
  goal.mean = Eigen::Vector2d(0, 0);
  goal.covariance = 0.01 * Eigen::Matrix2d::Identity();
  goal.lower = Eigen::Vector2d(-0.2, -0.2);
  goal.upper = Eigen::Vector2d(0.2, 0.2);
  ImmWorkspace ws = update.MakeWorkspace(1);
  update.Predict(b, Eigen::Vector2d(-3, 0), &ws, &ws.prior);
  EXPECT_EQ(ws.fallback_rows, 1);
  EXPECT_DOUBLE_EQ(ws.transition(1, 1), eps);  // goal -> wall_left
  EXPECT_DOUBLE_EQ(ws.transition(1, 2), eps);  // goal -> wall_bottom
  EXPECT_DOUBLE_EQ(ws.transition(1, 3), 1.0 - 2 * eps);
  const HybridBelief prior = Summary(ws.prior, model.num_modes());
  EXPECT_EQ(prior.mode_probabilities()(2), 0.0);
  EXPECT_NEAR(prior.mode_probabilities()(3), 0.0, 1e-300);
  EXPECT_NEAR(prior.mode_probabilities()(1), 1.0, 1e-12);
  // Along the graph's edges the row is the masses: the pinned wall hypothesis stays.
  EXPECT_NEAR(ws.transition(0, 1), 1.0 - eps, 1e-15);  // wall_left -> wall_left (goal no edge)
}

TEST(ImmBeliefUpdateTest, AMixtureKeepsTheBeliefsModeProbabilitiesAndItsMomentsInsideTheWalls) {
  const HybridModel model = testing::MakeShippedWalledModel(0.0);
  ImmBeliefUpdateOptions options;
  std::tie(options.domain_lower, options.domain_upper) = testing::WalledDomain();
  const ImmBeliefUpdate update(model, options);
  const Eigen::Vector4d modes(0.7, 0.2, 0.05, 0.05);
  const HybridBelief start =
      HybridBelief::Gaussian(Eigen::Vector2d(5, 5), 0.5 * Eigen::Matrix2d::Identity(), modes);
  const HypothesisMixture mixture = update.MakeMixture(start);
  mixture.Validate(model.num_modes());
  EXPECT_EQ(mixture.num_groups(), 1);
  const HybridBelief summary = Summary(mixture, model.num_modes());
  EXPECT_LT((summary.mode_probabilities() - modes).lpNorm<Eigen::Infinity>(), 1e-15);
  // The walls are 10 sd away: the moments are the Gaussian's.
  EXPECT_LT((summary.MixtureMean() - Eigen::Vector2d(5, 5)).norm(), 1e-12);
  EXPECT_LT((summary.MixtureCovariance() - 0.5 * Eigen::Matrix2d::Identity()).norm(), 1e-12);
}

TEST(ImmBeliefUpdateTest, AHypothesisMovesByAnotherModesDynamicsWithEpsilon) {
  // 1-D: "stuck" (B = 0, x <= 0) beside "free" (B = 1). A stuck hypothesis N(-3, 0.04) under
  // u = 5 stays at -3 with 1 - epsilon and moves by the free dynamics to N(2, 0.04) with
  // epsilon (the paper's epsilon for a motion the model does not foresee). A reading z = 0 of
  // noise 1 weighs the two by their predictive densities N(0; -3, 1.04) and N(0; 2, 1.04); the
  // moved hypothesis is then the Kalman posterior of N(2, 0.04). Its box [0, inf) is 10 sd away.
  const auto mode = [](const char* name, double B, std::optional<GuardSet> region) {
    const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
    return ModeSpec::Affine(name, one, Eigen::MatrixXd::Constant(1, 1, B), Eigen::VectorXd::Zero(1),
                            one, Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 1), one,
                            std::move(region));
  };
  std::vector<ModeSpec> modes;
  modes.push_back(mode("free", 1.0, std::nullopt));
  modes.push_back(
      mode("stuck", 0.0,
           GuardSet::Box(Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, 0.0))));
  const HybridModel model(1, 1, 1, std::move(modes));
  ImmBeliefUpdateOptions options;
  options.domain_lower = Eigen::VectorXd::Constant(1, -100);
  options.domain_upper = Eigen::VectorXd::Constant(1, 100);
  const double eps = options.transition.epsilon;
  const ImmBeliefUpdate update(model, options);
  HypothesisMixture b(1, update.hypotheses_per_group(), 1);
  Hypothesis& h = b.mutable_hypothesis(0);
  h.mode = 1;
  h.weight = 1.0;
  h.mean = Eigen::VectorXd::Constant(1, -3.0);
  h.covariance = Eigen::MatrixXd::Constant(1, 1, 0.04);
  h.lower = Eigen::VectorXd::Constant(1, -kInf);
  h.upper = Eigen::VectorXd::Constant(1, 0.0);
  ImmWorkspace ws = update.MakeWorkspace(1);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 5.0);
  update.Predict(b, u, &ws, &ws.prior);
  const HybridBelief prior = Summary(ws.prior, 2);
  EXPECT_NEAR(prior.mode_probabilities()(0), eps, 1e-15);
  EXPECT_NEAR(prior.mean(ComponentOfMode(prior, 0))(0), 2.0, 1e-12);
  EXPECT_NEAR(prior.mean(ComponentOfMode(prior, 1))(0), -3.0, 1e-12);
  HypothesisMixture posterior = b;
  update.Update(b, u, Eigen::VectorXd::Zero(1), &ws, &posterior);
  const double moved = eps * std::exp(-4.0 / 2.08);
  const double stayed = (1.0 - eps) * std::exp(-9.0 / 2.08);
  const HybridBelief summary = Summary(posterior, 2);
  EXPECT_NEAR(summary.mode_probabilities()(0), moved / (moved + stayed), 1e-12);
  const int moved_component = ComponentOfMode(summary, 0);
  EXPECT_NEAR(summary.mean(moved_component)(0), 2.0 - 0.04 / 1.04 * 2.0, 1e-12);
  EXPECT_NEAR(summary.covariance(moved_component)(0, 0), 0.04 - 0.04 * 0.04 / 1.04, 1e-12);
  EXPECT_NEAR(summary.mean(ComponentOfMode(summary, 1))(0), -3.0 + 0.04 / 1.04 * 3.0, 1e-12);
}

TEST(ImmBeliefUpdateTest, BadInputIsNamed) {
  const HybridModel model = testing::MakeShippedWalledModel(0.0);
  ImmBeliefUpdateOptions options;
  options.transition.mass.estimator = MassEstimator::kMonteCarlo;
  EXPECT_THROW(ImmBeliefUpdate(model, options), std::invalid_argument);
  options = {};
  options.transition.epsilon = 0.5;  // 3 epsilons off the edges of a row: more than 1
  EXPECT_THROW(ImmBeliefUpdate(model, options), std::invalid_argument);
  options = {};
  options.max_hypotheses = 3;  // fewer than the 4 modes
  EXPECT_THROW(ImmBeliefUpdate(model, options), std::invalid_argument);
  const ImmBeliefUpdate update(model);
  const HypothesisMixture b = update.MakeMixture(HybridBelief::Gaussian(
      Eigen::Vector2d(5, 5), Eigen::Matrix2d::Identity(), Eigen::Vector4d(1, 0, 0, 0)));
  ImmWorkspace ws = update.MakeWorkspace(1);
  HypothesisMixture next = b;
  try {
    update.Update(b, Eigen::Vector2d(0, 0), Eigen::Vector3d(0, 0, 0), &ws, &next);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("observation z has 3 entries, expected 2"),
              std::string::npos)
        << e.what();
  }
  ImmWorkspace two = update.MakeWorkspace(2);
  EXPECT_THROW(update.Predict(b, Eigen::Vector2d(0, 0), &two, &next), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
