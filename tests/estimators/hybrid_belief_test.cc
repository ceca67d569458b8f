#include "hpomdp/estimators/hybrid_belief.h"

#include <gtest/gtest.h>

namespace hpomdp {
namespace {

TEST(HybridBelief, MixtureMomentsByHand) {
  // Two 1-D components: 0.25 N(0, 1) + 0.75 N(4, 2): mean 3, variance 0.25*1 + 0.75*2 + 0.25*9 +
  // 0.75*1 = 4.75.
  HybridBelief b(Eigen::Vector2d(0.25, 0.75),
                 {Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 4.0)},
                 {Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Constant(1, 1, 2.0)},
                 Eigen::Vector3d(0.2, 0.5, 0.3));
  EXPECT_DOUBLE_EQ(b.MixtureMean()(0), 3.0);
  EXPECT_DOUBLE_EQ(b.MixtureCovariance()(0, 0), 4.75);
  EXPECT_EQ(b.MostLikelyMode(), 1);
  EXPECT_EQ(b.MostLikelyComponent(), 1);
  HybridBelief copy = b;
  copy.mutable_mean(0)(0) = 7.0;
  EXPECT_EQ(b.mean(0)(0), 0.0);
}

TEST(HybridBelief, ValidateNamesTheField) {
  auto expect = [](auto f, const std::string& frag) {
    try {
      f();
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
    }
  };
  Eigen::Matrix2d asym;
  asym << 1, 0.2, 0.0, 1;
  expect([&] { HybridBelief::Gaussian(Eigen::Vector2d::Zero(), asym, Eigen::Vector2d(0.5, 0.5)); },
         "covariance 0 is not symmetric");
  expect(
      [&] {
        HybridBelief::Gaussian(Eigen::Vector2d::Zero(), -Eigen::Matrix2d::Identity(),
                               Eigen::Vector2d(0.5, 0.5));
      },
      "covariance 0 is not positive semi-definite");
  expect(
      [&] {
        HybridBelief::Gaussian(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(),
                               Eigen::Vector2d(0.5, 0.6));
      },
      "mode probabilities");
  expect(
      [&] {
        HybridBelief::Gaussian(Eigen::Vector2d::Zero(), Eigen::Matrix3d::Identity(),
                               Eigen::Vector2d(0.5, 0.5));
      },
      "covariance 0 is 3x3, expected 2x2");
  // PSD (a pinned coordinate) is a legal belief.
  EXPECT_NO_THROW(HybridBelief::Gaussian(Eigen::Vector2d::Zero(),
                                         Eigen::Vector2d(0.0, 1.0).asDiagonal().toDenseMatrix(),
                                         Eigen::Vector2d(1.0, 0.0)));
}

}  // namespace
}  // namespace hpomdp
