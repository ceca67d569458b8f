#include "hpomdp/systems/multiplexer.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hpomdp {
namespace {

TEST(MultiplexerTest, ConcatenatesInPortOrder) {
  const Multiplexer mux(std::vector<int>{2, 1, 3});
  ASSERT_EQ(mux.num_input_ports(), 3);
  EXPECT_EQ(mux.output().size(), 6);
  auto context = mux.CreateDefaultContext();
  mux.get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1, 2));
  mux.get_input_port(1).FixValue(context.get(), Eigen::VectorXd::Constant(1, 3));
  mux.get_input_port(2).FixValue(context.get(), Eigen::Vector3d(4, 5, 6));
  Eigen::VectorXd expected(6);
  expected << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(mux.output().Eval(*context), expected);
  EXPECT_TRUE(mux.HasDirectFeedthrough(1, 0));
}

TEST(MultiplexerTest, ScalarInputs) {
  const Multiplexer mux(2);
  auto context = mux.CreateDefaultContext();
  mux.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, -1.0));
  mux.get_input_port(1).FixValue(context.get(), Eigen::VectorXd::Constant(1, 9.0));
  EXPECT_EQ(mux.output().Eval(*context), Eigen::Vector2d(-1.0, 9.0));
}

TEST(MultiplexerTest, BadArgumentsThrow) {
  EXPECT_THROW(Multiplexer(0), std::invalid_argument);
  EXPECT_THROW(Multiplexer(std::vector<int>{}), std::invalid_argument);
  try {
    Multiplexer(std::vector<int>{2, 0});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'input_sizes'[1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hpomdp
