#include "hpomdp/systems/gain.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace hpomdp {
namespace {

TEST(GainTest, ScalarGain) {
  const Gain gain(2.5, 3);
  auto context = gain.CreateDefaultContext();
  gain.input().FixValue(context.get(), Eigen::Vector3d(1.0, -2.0, 0.4));
  EXPECT_EQ(gain.output().Eval(*context), Eigen::Vector3d(2.5, -5.0, 1.0));
  EXPECT_TRUE(gain.HasDirectFeedthrough(0, 0));
}

TEST(GainTest, ElementwiseGainFollowsTheInput) {
  const Gain gain(Eigen::Vector2d(3.0, -0.5));
  auto context = gain.CreateDefaultContext();
  gain.input().FixValue(context.get(), Eigen::Vector2d(2.0, 8.0));
  EXPECT_EQ(gain.output().Eval(*context), Eigen::Vector2d(6.0, -4.0));
  gain.input().FixValue(context.get(), Eigen::Vector2d(-1.0, 1.0));
  EXPECT_EQ(gain.output().Eval(*context), Eigen::Vector2d(-3.0, -0.5));
}

TEST(GainTest, BadArgumentsThrow) {
  EXPECT_THROW(Gain(1.0, 0), std::invalid_argument);
  EXPECT_THROW(Gain(std::numeric_limits<double>::infinity(), 2), std::invalid_argument);
  EXPECT_THROW(Gain(Eigen::VectorXd()), std::invalid_argument);
  try {
    Gain(1.0, -4);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Gain"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'size'"), std::string::npos);
  }
}

}  // namespace
}  // namespace hpomdp
