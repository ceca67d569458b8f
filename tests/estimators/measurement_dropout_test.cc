// HybridBeliefEstimator with the "z_valid" input (BeliefEstimatorOptions::
// has_measurement_valid_input) and HybridBeliefUpdate::Predict: a missing measurement is a Kalman
// prediction, checked against the textbook one (docs/faults.md, "Sensor dropout").

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "hpomdp/estimators/hybrid_belief_estimator.h"
#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

// One linear-Gaussian mode: x+ = A x + B u + c + v, z = C x + w (n = 2, m = 1, k = 1).
const Eigen::Matrix2d kA{{1.0, 0.1}, {0.0, 0.95}};
const Eigen::Vector2d kB{0.005, 0.1}, kc{0.01, -0.02};
const Eigen::RowVector2d kC{1.0, 0.5};
const Eigen::Matrix2d kV{{0.01, 0.002}, {0.002, 0.02}};
constexpr double kW = 0.5;

HybridModel Model() {
  return HybridModel(2, 1, 1,
                     {ModeSpec::Affine("only", kA, kB, kc, kC, Eigen::VectorXd::Zero(1), kV,
                                       Eigen::MatrixXd::Constant(1, 1, kW), std::nullopt)});
}

HybridBelief Start() {
  return HybridBelief::Gaussian(Eigen::Vector2d(1.0, -0.5), Eigen::Matrix2d{{2.0, 0.3}, {0.3, 1.0}},
                                Eigen::VectorXd::Ones(1));
}

TEST(MeasurementDropoutTest, PredictIsTheKalmanPrediction) {
  const HybridBeliefUpdate update(Model());
  auto ws = update.MakeWorkspace(1);
  HybridBelief b = Start();
  Eigen::Vector2d x = b.mean(0);
  Eigen::Matrix2d P = b.covariance(0);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.5 * k - 1.0);
    update.Predict(b, u, &ws, &b);
    x = kA * x + kB * u(0) + kc;
    P = kA * P * kA.transpose() + kV;
    EXPECT_LT((b.mean(0) - x).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
    EXPECT_LT((b.covariance(0) - P).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
  }
}

// In the block: updates at t = 0.5, 1.5, ...; z_valid = 0 at the second and third update, where a
// NaN measurement is ignored; the others are Kalman updates.
TEST(MeasurementDropoutTest, EstimatorPredictsOnlyWhileTheMeasurementIsMissing) {
  BeliefEstimatorOptions options;
  options.offset = 0.5;
  options.has_measurement_valid_input = true;
  HybridBeliefEstimator estimator(Model(), Start(), options);
  Simulator simulator(estimator);
  Eigen::Vector2d x = Start().mean(0);
  Eigen::Matrix2d P = Start().covariance(0);
  const std::vector<double> z = {1.7, 0.4, -0.9, 2.2};
  const std::vector<bool> valid = {true, false, false, true};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < z.size(); ++k) {
    Context& context = simulator.get_mutable_context();
    estimator.control_input().FixValue(&context, Eigen::VectorXd::Constant(1, 0.25));
    estimator.measurement_input().FixValue(&context,
                                           Eigen::VectorXd::Constant(1, valid[k] ? z[k] : nan));
    estimator.measurement_valid_input().FixValue(&context,
                                                 Eigen::VectorXd::Constant(1, valid[k] ? 1 : 0));
    simulator.AdvanceTo(0.75 + static_cast<double>(k));
    x = kA * x + kB * 0.25 + kc;
    P = kA * P * kA.transpose() + kV;
    if (valid[k]) {
      const double S = (kC * P * kC.transpose())(0, 0) + kW;
      const Eigen::Vector2d K = P * kC.transpose() / S;
      x += K * (z[k] - (kC * x)(0));
      P = (Eigen::Matrix2d::Identity() - K * kC) * P;
    }
    const HybridBelief& b = estimator.GetBelief(simulator.get_context());
    EXPECT_LT((b.mean(0) - x).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
    EXPECT_LT((b.covariance(0) - P).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
  }
}

TEST(MeasurementDropoutTest, WithoutTheOptionThereIsNoValidInputAndNaNIsAnError) {
  HybridBeliefEstimator estimator(Model(), Start());
  EXPECT_EQ(estimator.num_input_ports(), 2);
  EXPECT_THROW(estimator.measurement_valid_input(), std::logic_error);
  Simulator simulator(estimator);
  estimator.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Zero(1));
  estimator.measurement_input().FixValue(
      &simulator.get_mutable_context(),
      Eigen::VectorXd::Constant(1, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_THROW(simulator.AdvanceTo(0.5), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
