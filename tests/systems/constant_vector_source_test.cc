#include "hpomdp/systems/constant_vector_source.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hpomdp {
namespace {

TEST(ConstantVectorSourceTest, OutputsTheValue) {
  const ConstantVectorSource source(Eigen::Vector3d(1.5, -2.0, 0.25));
  auto context = source.CreateDefaultContext();
  EXPECT_EQ(source.output().size(), 3);
  EXPECT_EQ(source.get_output_port().get_name(), "y0");
  EXPECT_EQ(source.output().Eval(*context), Eigen::Vector3d(1.5, -2.0, 0.25));
  EXPECT_FALSE(source.output().Eval(*context).hasNaN());
}

TEST(ConstantVectorSourceTest, ValueIsAPerContextParameter) {
  const ConstantVectorSource source(Eigen::Vector2d(1.0, 2.0));
  auto a = source.CreateDefaultContext();
  auto b = source.CreateDefaultContext();
  EXPECT_EQ(source.output().Eval(*a), Eigen::Vector2d(1.0, 2.0));  // cached now
  source.SetSourceValue(a.get(), Eigen::Vector2d(-3.0, 4.0));
  // The cached output follows the parameter; the other context is untouched.
  EXPECT_EQ(source.output().Eval(*a), Eigen::Vector2d(-3.0, 4.0));
  EXPECT_EQ(source.get_source_value(*a), Eigen::Vector2d(-3.0, 4.0));
  EXPECT_EQ(source.output().Eval(*b), Eigen::Vector2d(1.0, 2.0));
  // Direct parameter access works the same way.
  a->get_mutable_numeric_parameter(0)(1) = 7.0;
  EXPECT_EQ(source.output().Eval(*a), Eigen::Vector2d(-3.0, 7.0));
}

TEST(ConstantVectorSourceTest, OutputDependsOnNothingButTheParameter) {
  const ConstantVectorSource source(Eigen::VectorXd::Constant(1, 5.0));
  auto context = source.CreateDefaultContext();
  const Eigen::VectorXd* first = &source.output().Eval(*context);
  context->SetTime(10.0);
  EXPECT_EQ(&source.output().Eval(*context), first);
  EXPECT_EQ(source.output().Eval(*context)(0), 5.0);
}

TEST(ConstantVectorSourceTest, BadArgumentsThrow) {
  EXPECT_THROW(ConstantVectorSource(Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(ConstantVectorSource(Eigen::Vector2d(1.0, std::nan(""))), std::invalid_argument);
  const ConstantVectorSource source(Eigen::Vector2d(1.0, 2.0));
  auto context = source.CreateDefaultContext();
  try {
    source.SetSourceValue(context.get(), Eigen::Vector3d::Zero());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("size 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("size 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hpomdp
