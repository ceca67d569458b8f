#include "hpomdp/systems/matrix_gain.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hpomdp {
namespace {

TEST(MatrixGainTest, ProductWithARectangularMatrix) {
  Eigen::MatrixXd D(2, 3);
  D << 1, 2, 3, -1, 0, 0.5;
  const MatrixGain gain(D);
  EXPECT_EQ(gain.input().size(), 3);
  EXPECT_EQ(gain.output().size(), 2);
  auto context = gain.CreateDefaultContext();
  gain.input().FixValue(context.get(), Eigen::Vector3d(1.0, 1.0, 2.0));
  // [1 + 2 + 6, -1 + 0 + 1]
  EXPECT_EQ(gain.output().Eval(*context), Eigen::Vector2d(9.0, 0.0));
  EXPECT_TRUE(gain.HasDirectFeedthrough(0, 0));
}

TEST(MatrixGainTest, IdentityOfASize) {
  const MatrixGain gain(2);
  auto context = gain.CreateDefaultContext();
  gain.input().FixValue(context.get(), Eigen::Vector2d(4.0, -5.0));
  EXPECT_EQ(gain.output().Eval(*context), Eigen::Vector2d(4.0, -5.0));
}

TEST(MatrixGainTest, BadArgumentsThrow) {
  EXPECT_THROW(MatrixGain(Eigen::MatrixXd(0, 2)), std::invalid_argument);
  EXPECT_THROW(MatrixGain(0), std::invalid_argument);
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(2, 2);
  D(1, 0) = std::nan("");
  EXPECT_THROW(MatrixGain{D}, std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
