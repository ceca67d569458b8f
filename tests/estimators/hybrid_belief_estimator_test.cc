#include "hpomdp/estimators/hybrid_belief_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/framework/simulator.h"
#include "tests/estimators/truncated_moments.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

// One mode, linear-Gaussian: x+ = A x + B u + c + v, z = C x + d + w (n = 2, m = 1, k = 1).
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

// The textbook Kalman filter, written out: predict, then update with the standard form
// P = (I - K C) P (the block uses the Joseph form; both are exact in exact arithmetic).
void KalmanStep(const LinearGaussian& s, double u, double z, Eigen::Vector2d* x,
                Eigen::Matrix2d* P) {
  *x = s.A * *x + s.B * u + s.c;
  *P = s.A * *P * s.A.transpose() + s.V;
  const double S = (s.C * *P * s.C.transpose())(0, 0) + s.W;
  const Eigen::Vector2d K = *P * s.C.transpose() / S;
  *x += K * (z - (s.C * *x)(0) - s.d);
  *P = (Eigen::Matrix2d::Identity() - K * s.C) * *P;
}

HybridBelief InitialBelief() {
  return HybridBelief::Gaussian(Eigen::Vector2d(1.0, -0.5), Eigen::Matrix2d{{2.0, 0.3}, {0.3, 1.0}},
                                Eigen::VectorXd::Ones(1));
}

TEST(HybridBeliefEstimatorTest, EqualsATextbookKalmanFilterInASimulator) {
  const LinearGaussian s;
  BeliefEstimatorOptions options;
  options.period = 1.0;
  options.offset = 0.5;
  HybridBeliefEstimator estimator(s.Model(), InitialBelief(), options);
  Simulator simulator(estimator);
  Eigen::Vector2d x(1.0, -0.5);
  Eigen::Matrix2d P{{2.0, 0.3}, {0.3, 1.0}};
  const std::vector<double> controls = {1.0, -0.5, 0.25, 2.0, 0.0, -1.5};
  const std::vector<double> measurements = {1.7, 0.4, -0.9, 2.2, 1.1, 0.0};
  for (size_t k = 0; k < controls.size(); ++k) {
    Context& context = simulator.get_mutable_context();
    estimator.control_input().FixValue(&context, Eigen::VectorXd::Constant(1, controls[k]));
    estimator.measurement_input().FixValue(&context, Eigen::VectorXd::Constant(1, measurements[k]));
    simulator.AdvanceTo(0.5 + static_cast<double>(k) + 0.25);  // the update at 0.5 + k is done
    KalmanStep(s, controls[k], measurements[k], &x, &P);
    const HybridBelief& b = estimator.GetBelief(simulator.get_context());
    ASSERT_EQ(b.num_components(), 1);
    EXPECT_NEAR((b.mean(0) - x).lpNorm<Eigen::Infinity>(), 0.0, 1e-12) << "step " << k;
    EXPECT_NEAR((b.covariance(0) - P).lpNorm<Eigen::Infinity>(), 0.0, 1e-12) << "step " << k;
    EXPECT_NEAR(b.mode_probabilities()(0), 1.0, 1e-15);
    EXPECT_NEAR(b.weight(0), 1.0, 1e-15);
  }
}

TEST(HybridBeliefEstimatorTest, UpdatesExactlyAtOffsetPlusMultiplesOfThePeriod) {
  const LinearGaussian s;
  BeliefEstimatorOptions options;
  options.period = 2.0;
  options.offset = 0.5;
  HybridBeliefEstimator estimator(s.Model(), InitialBelief(), options);
  Simulator simulator(estimator);
  estimator.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Ones(1));
  estimator.measurement_input().FixValue(&simulator.get_mutable_context(),
                                         Eigen::VectorXd::Constant(1, 2.0));
  Eigen::Vector2d x(1.0, -0.5);
  Eigen::Matrix2d P{{2.0, 0.3}, {0.3, 1.0}};
  auto mean = [&] { return Eigen::Vector2d(estimator.GetBelief(simulator.get_context()).mean(0)); };

  simulator.AdvanceTo(0.5 - 1e-9);  // just before the first update: the initial belief
  EXPECT_EQ(mean(), Eigen::Vector2d(1.0, -0.5));
  simulator.AdvanceTo(0.5 + 1e-9);
  KalmanStep(s, 1.0, 2.0, &x, &P);
  EXPECT_NEAR((mean() - x).norm(), 0.0, 1e-12);
  // A measurement fixed between updates is only read at the next one, t = 2.5.
  estimator.measurement_input().FixValue(&simulator.get_mutable_context(),
                                         Eigen::VectorXd::Constant(1, -3.0));
  simulator.AdvanceTo(2.5 - 1e-9);
  EXPECT_NEAR((mean() - x).norm(), 0.0, 1e-12);
  simulator.AdvanceTo(2.5 + 1e-9);
  KalmanStep(s, 1.0, -3.0, &x, &P);
  EXPECT_NEAR((mean() - x).norm(), 0.0, 1e-12);
  simulator.AdvanceTo(6.0);  // updates at 4.5 only
  KalmanStep(s, 1.0, -3.0, &x, &P);
  EXPECT_NEAR((mean() - x).norm(), 0.0, 1e-12);
  EXPECT_EQ(simulator.num_unrestricted_updates(), 3);
}

TEST(HybridBeliefEstimatorTest, OutputPortCarriesTheBelief) {
  const LinearGaussian s;
  HybridBeliefEstimator estimator(s.Model(), InitialBelief());
  Simulator simulator(estimator);
  estimator.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Zero(1));
  estimator.measurement_input().FixValue(&simulator.get_mutable_context(),
                                         Eigen::VectorXd::Constant(1, 0.7));
  const auto& before = estimator.belief_output().Eval<HybridBelief>(simulator.get_context());
  EXPECT_EQ(before.mean(0), InitialBelief().mean(0));
  EXPECT_EQ(before.covariance(0), InitialBelief().covariance(0));
  simulator.AdvanceTo(3.5);  // updates at 0, 1, 2, 3
  const HybridBelief& state = estimator.GetBelief(simulator.get_context());
  const auto& out = estimator.belief_output().Eval<HybridBelief>(simulator.get_context());
  EXPECT_EQ(out.mean(0), state.mean(0));
  EXPECT_EQ(out.covariance(0), state.covariance(0));
  EXPECT_EQ(out.mode_probabilities(), state.mode_probabilities());
  Eigen::Vector2d x(1.0, -0.5);
  Eigen::Matrix2d P{{2.0, 0.3}, {0.3, 1.0}};
  for (int k = 0; k < 4; ++k) KalmanStep(s, 0.0, 0.7, &x, &P);
  EXPECT_NEAR((out.mean(0) - x).norm(), 0.0, 1e-12);
  EXPECT_NEAR((out.covariance(0) - P).norm(), 0.0, 1e-12);

  // After SetBelief the output follows the new belief (the cache sees the state change).
  const HybridBelief replaced = HybridBelief::Gaussian(
      Eigen::Vector2d(-4.0, 4.0), Eigen::Matrix2d::Identity(), Eigen::VectorXd::Ones(1));
  estimator.SetBelief(&simulator.get_mutable_context(), replaced);
  EXPECT_EQ(estimator.belief_output().Eval<HybridBelief>(simulator.get_context()).mean(0),
            replaced.mean(0));
}

TEST(HybridBeliefEstimatorTest, SetBeliefValidatesSizes) {
  const LinearGaussian s;
  HybridBeliefEstimator estimator(s.Model(), InitialBelief());
  auto context = estimator.CreateDefaultContext();
  const HybridBelief three_states = HybridBelief::Gaussian(
      Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::VectorXd::Ones(1));
  try {
    estimator.SetBelief(context.get(), three_states);
    FAIL() << "a 3-state belief was accepted by a 2-state model";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("3 states"), std::string::npos) << what;
    EXPECT_NE(what.find("2 and 1"), std::string::npos) << what;
  }
  const HybridBelief two_modes = HybridBelief::Gaussian(
      Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.5, 0.5));
  try {
    estimator.SetBelief(context.get(), two_modes);
    FAIL() << "a 2-mode belief was accepted by a 1-mode model";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 modes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(HybridBeliefEstimator(s.Model(), three_states), std::invalid_argument);
  // The rejected beliefs left the context's belief alone.
  EXPECT_EQ(estimator.GetBelief(*context).mean(0), InitialBelief().mean(0));
  // A belief of the right sizes is accepted.
  const HybridBelief good = HybridBelief::Gaussian(
      Eigen::Vector2d(3.0, 1.0), 0.5 * Eigen::Matrix2d::Identity(), Eigen::VectorXd::Ones(1));
  estimator.SetBelief(context.get(), good);
  EXPECT_EQ(estimator.GetBelief(*context).mean(0), good.mean(0));
  // A context of another system is a wiring error.
  HybridBeliefEstimator other(s.Model(), InitialBelief());
  EXPECT_THROW(estimator.SetBelief(other.CreateDefaultContext().get(), good), std::logic_error);
}

TEST(HybridBeliefEstimatorTest, DomainLimitsTruncateTheBelief) {
  // 1-D: x+ = x + u + v (V = 0.5), z = x + w (W = 2); walls at [-1, 1].
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("only", Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                   Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Ones(1, 1),
                                   Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Constant(1, 1, 0.5),
                                   Eigen::MatrixXd::Constant(1, 1, 2.0), std::nullopt));
  const HybridModel model(1, 1, 1, std::move(modes));
  BeliefEstimatorOptions options;
  options.domain_lower = Eigen::VectorXd::Constant(1, -1.0);
  options.domain_upper = Eigen::VectorXd::Constant(1, 1.0);
  const HybridBelief start =
      HybridBelief::Gaussian(Eigen::VectorXd::Constant(1, 0.2),
                             Eigen::MatrixXd::Constant(1, 1, 1.5), Eigen::VectorXd::Ones(1));
  HybridBeliefEstimator estimator(model, start, options);
  Simulator simulator(estimator);
  estimator.control_input().FixValue(&simulator.get_mutable_context(),
                                     Eigen::VectorXd::Constant(1, 0.6));
  estimator.measurement_input().FixValue(&simulator.get_mutable_context(),
                                         Eigen::VectorXd::Constant(1, 1.4));
  simulator.AdvanceTo(0.5);
  // Kalman step by hand: prior 0.8, 2.0; gain 2 / 4 = 0.5; posterior 0.8 + 0.5 * 0.6 = 1.1, 1.0.
  const auto [mean, variance] = testing::SimpsonTruncatedMoments(1.1, 1.0, -1.0, 1.0);
  const HybridBelief& b = estimator.GetBelief(simulator.get_context());
  EXPECT_NEAR(b.mean(0)(0), mean, 1e-10);
  EXPECT_NEAR(b.covariance(0)(0, 0), variance, 1e-10);
  EXPECT_LT(b.mean(0)(0), 1.0);  // inside the walls although the filter's mean was outside

  BeliefEstimatorOptions bad = options;
  bad.domain_upper = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(HybridBeliefEstimator(model, start, bad), std::invalid_argument);
}

// The Monte-Carlo region masses draw from the context's generator: SetSeed(s) gives the update of
// an estimator constructed with seed s, another seed another update.
TEST(HybridBeliefEstimatorTest, SetSeedRestartsTheMonteCarloGenerator) {
  auto belief_after_one_update = [](uint64_t constructed, const uint64_t* reseed) {
    BeliefEstimatorOptions options;
    options.transition.mass.estimator = MassEstimator::kMonteCarlo;
    options.transition.mass.num_samples = 50;
    options.seed = constructed;
    const HybridBelief start = HybridBelief::Gaussian(
        Eigen::Vector2d(-1.8, 3.0), Eigen::Matrix2d::Identity(), Eigen::Vector4d(1, 0, 0, 0));
    HybridBeliefEstimator estimator(testing::MakeWalledModel(), start, options);
    Simulator simulator(estimator);
    Context* context = &simulator.get_mutable_context();
    if (reseed != nullptr) estimator.SetSeed(context, *reseed);
    estimator.control_input().FixValue(context, Eigen::Vector2d(-0.2, 0.0));
    estimator.measurement_input().FixValue(context, Eigen::Vector2d(-1.9, 3.0));
    simulator.AdvanceTo(0.5);
    return estimator.GetBelief(simulator.get_context()).mode_probabilities();
  };
  const uint64_t seven = 7, eight = 8;
  const Eigen::VectorXd reference = belief_after_one_update(7, nullptr);
  EXPECT_EQ(belief_after_one_update(0, &seven), reference);
  EXPECT_NE(belief_after_one_update(0, &eight), reference);
}

}  // namespace
}  // namespace hpomdp
