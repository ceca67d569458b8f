#include "hpomdp/systems/pass_through.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/systems/adder.h"
#include "hpomdp/systems/constant_vector_source.h"

namespace hpomdp {
namespace {

TEST(PassThroughTest, OutputEqualsInput) {
  const PassThrough pass(3);
  auto context = pass.CreateDefaultContext();
  pass.input().FixValue(context.get(), Eigen::Vector3d(1.0, -2.0, 3.5));
  EXPECT_EQ(pass.output().Eval(*context), Eigen::Vector3d(1.0, -2.0, 3.5));
  pass.input().FixValue(context.get(), Eigen::Vector3d(0.0, 0.0, -1.0));
  EXPECT_EQ(pass.output().Eval(*context), Eigen::Vector3d(0.0, 0.0, -1.0));
  EXPECT_TRUE(pass.HasDirectFeedthrough(0, 0));
}

TEST(PassThroughTest, ChainInADiagramCarriesTheSourceValue) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<ConstantVectorSource>("source", Eigen::Vector2d(4, 5));
  const System* previous = source;
  for (int i = 0; i < 5; ++i) {
    auto* pass = builder.AddNamedSystem<PassThrough>("pass" + std::to_string(i), 2);
    builder.Connect(*previous, *pass);
    previous = pass;
  }
  builder.ExportOutput(previous->get_output_port(), "y");
  auto diagram = builder.Build("chain");
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(4, 5));
  source->SetSourceValue(&diagram->GetMutableSubsystemContext(*source, context.get()),
                         Eigen::Vector2d(-1, 0.5));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(-1, 0.5));
}

TEST(PassThroughTest, LoopOfPassThroughsIsAnAlgebraicLoopListingThePorts) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem<PassThrough>("pass_a", 1);
  auto* b = builder.AddNamedSystem<PassThrough>("pass_b", 1);
  builder.Connect(*a, *b);
  builder.Connect(*b, *a);
  try {
    builder.Build("loop");
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("algebraic loop"), std::string::npos) << message;
    EXPECT_NE(message.find("output port 'y' of system ::pass_a"), std::string::npos) << message;
    EXPECT_NE(message.find("output port 'y' of system ::pass_b"), std::string::npos) << message;
  }
}

TEST(PassThroughTest, LoopThroughAnAdderIsAnAlgebraicLoop) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<ConstantVectorSource>("one", Eigen::VectorXd::Ones(1));
  auto* adder = builder.AddNamedSystem<Adder>("adder", 2, 1);
  auto* pass = builder.AddNamedSystem<PassThrough>("pass", 1);
  builder.Connect(source->output(), adder->get_input_port(0));
  builder.Connect(adder->output(), pass->input());
  builder.Connect(pass->output(), adder->get_input_port(1));
  try {
    builder.Build("loop");
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("output port 'sum' of system ::adder"), std::string::npos) << message;
    EXPECT_NE(message.find("output port 'y' of system ::pass"), std::string::npos) << message;
  }
}

TEST(PassThroughTest, BadArgumentsThrow) { EXPECT_THROW(PassThrough(0), std::invalid_argument); }

}  // namespace
}  // namespace hpomdp
