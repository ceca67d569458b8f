#include "hpomdp/systems/adder.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hpomdp {
namespace {

TEST(AdderTest, SumsThreeInputs) {
  const Adder adder(3, 2);
  ASSERT_EQ(adder.num_input_ports(), 3);
  EXPECT_EQ(adder.get_input_port(2).get_name(), "u2");
  auto context = adder.CreateDefaultContext();
  adder.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1.0, 2.0));
  adder.get_input_port(1).FixValue(context.get(), Eigen::Vector2d(10.0, -20.0));
  adder.get_input_port(2).FixValue(context.get(), Eigen::Vector2d(0.5, 0.25));
  EXPECT_EQ(adder.output().Eval(*context), Eigen::Vector2d(11.5, -17.75));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(adder.HasDirectFeedthrough(i, 0));
}

TEST(AdderTest, OneInputIsIdentity) {
  const Adder adder(1, 1);
  auto context = adder.CreateDefaultContext();
  adder.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, -3.0));
  EXPECT_EQ(adder.output().Eval(*context)(0), -3.0);
}

TEST(AdderTest, UnconnectedInputThrowsNamingThePort) {
  const Adder adder(2, 1);
  auto context = adder.CreateDefaultContext();
  adder.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 1.0));
  try {
    adder.output().Eval(*context);
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'u1'"), std::string::npos) << e.what();
  }
}

TEST(AdderTest, BadArgumentsThrow) {
  EXPECT_THROW(Adder(0, 2), std::invalid_argument);
  EXPECT_THROW(Adder(2, 0), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
