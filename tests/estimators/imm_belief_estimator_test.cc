#include "hpomdp/estimators/imm_belief_estimator.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "hpomdp/framework/simulator.h"
#include "tests/estimators/scripted_sequences.h"

namespace hpomdp {
namespace {

BeliefEstimatorOptions WalledOptions() {
  BeliefEstimatorOptions options;
  options.offset = 0.5;
  std::tie(options.domain_lower, options.domain_upper) = testing::WalledDomain();
  options.has_measurement_valid_input = true;
  return options;
}

TEST(ImmBeliefEstimatorTest, ItsBeliefIsItsHypothesesSummaryAndAMissingMeasurementOnlyPredicts) {
  const HybridModel model = testing::MakeShippedWalledModel(0.0);
  const HybridBelief start = HybridBelief::Gaussian(
      Eigen::Vector2d(5, 5), Eigen::Matrix2d::Identity(), Eigen::Vector4d(1, 0, 0, 0));
  const ImmBeliefEstimator estimator(model, start, WalledOptions());
  EXPECT_EQ(estimator.kind(), "imm");
  Simulator simulator(estimator);
  Context& context = simulator.get_mutable_context();
  estimator.control_input().FixValue(&context, Eigen::VectorXd(Eigen::Vector2d(1, -0.5)));
  estimator.measurement_input().FixValue(&context, Eigen::VectorXd(Eigen::Vector2d(9, 0)));
  estimator.measurement_valid_input().FixValue(&context, Eigen::VectorXd::Zero(1));
  simulator.AdvanceTo(0.75);  // one update at 0.5, without its measurement
  const HybridBelief& predicted = estimator.GetBelief(simulator.get_context());
  // Far from every wall and region, the prediction is the Gaussian moved by u, no narrower.
  EXPECT_LT((predicted.MixtureMean() - Eigen::Vector2d(6, 4.5)).norm(), 1e-9);
  EXPECT_LT((predicted.MixtureCovariance() - Eigen::Matrix2d::Identity()).norm(), 1e-9);
  HybridBelief summary;
  estimator.GetHypotheses(simulator.get_context()).CalcSummary(model.num_modes(), &summary);
  EXPECT_EQ(summary.MixtureMean(), predicted.MixtureMean());
  // With the measurement: the update pulls toward z and narrows.
  estimator.measurement_valid_input().FixValue(&context, Eigen::VectorXd::Ones(1));
  simulator.AdvanceTo(1.75);
  const HybridBelief& updated = estimator.GetBelief(simulator.get_context());
  EXPECT_GT(updated.MixtureMean()(0), 7.0);
  EXPECT_LT(updated.MixtureCovariance()(0, 0), 2.0);
  // SetBelief converts a plain belief into hypotheses with the same mode probabilities.
  estimator.SetBelief(&simulator.get_mutable_context(), start);
  EXPECT_EQ(estimator.GetBelief(simulator.get_context()).mode_probabilities(),
            start.mode_probabilities());
}

}  // namespace
}  // namespace hpomdp
