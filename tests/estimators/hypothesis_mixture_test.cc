#include "hpomdp/estimators/hypothesis_mixture.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "tests/estimators/truncated_moments.h"

namespace hpomdp {
namespace {

TEST(HypothesisMixtureTest, TheSummaryIsEachHypothesisTruncatedGaussian) {
  HypothesisMixture mixture(1, 3, 1);
  Hypothesis& h = mixture.mutable_hypothesis(0);
  h.weight = 0.25;
  h.mode = 1;
  h.mean = Eigen::VectorXd::Constant(1, 0.3);
  h.covariance = Eigen::MatrixXd::Constant(1, 1, 2.0);
  h.lower = Eigen::VectorXd::Constant(1, -0.5);
  h.upper = Eigen::VectorXd::Constant(1, 1.0);
  Hypothesis& g = mixture.mutable_hypothesis(2);
  g.weight = 0.75;
  g.mode = 0;
  g.mean = Eigen::VectorXd::Constant(1, 4.0);
  g.covariance = Eigen::MatrixXd::Constant(1, 1, 0.5);
  mixture.mutable_hypothesis(0).weight = 0.25;
  mixture.Validate(2);
  HybridBelief summary;
  mixture.CalcSummary(2, &summary);
  ASSERT_TRUE(summary.is_mode_conditioned());
  EXPECT_EQ(summary.component_modes()[0], 1);
  EXPECT_EQ(summary.mode_probabilities(), Eigen::Vector2d(0.75, 0.25));
  const auto [mean, var] = testing::SimpsonTruncatedMoments(0.3, 2.0, -0.5, 1.0);
  EXPECT_NEAR(summary.mean(0)(0), mean, 1e-10);
  EXPECT_NEAR(summary.covariance(0)(0, 0), var, 1e-10);
  EXPECT_EQ(summary.mean(2)(0), 4.0);  // unbounded: the Gaussian itself
  summary.Validate();
}

TEST(HypothesisMixtureTest, BadHypothesesAreNamed) {
  HypothesisMixture mixture(1, 2, 2);
  mixture.mutable_hypothesis(1).mode = 5;
  try {
    mixture.Validate(2);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hypothesis 1's mode 5 is not in [0, 2)"),
              std::string::npos)
        << e.what();
  }
  mixture.mutable_hypothesis(1).mode = 0;
  mixture.mutable_hypothesis(1).weight = 0.5;  // weights sum to 1.5
  EXPECT_THROW(mixture.Validate(2), std::invalid_argument);
  EXPECT_THROW(HypothesisMixture(0, 2, 2), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
