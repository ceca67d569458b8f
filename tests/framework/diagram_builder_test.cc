#include "hpomdp/framework/diagram_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hpomdp/framework/simulator.h"
#include "tests/framework/test_systems.h"

namespace hpomdp {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Expects `statement` to throw E with a message containing every substring.
#define EXPECT_THROW_WITH(statement, E, matcher) \
  try {                                          \
    statement;                                   \
    ADD_FAILURE() << "expected " #E;             \
  } catch (const E& e) {                         \
    EXPECT_THAT(std::string(e.what()), matcher); \
  }

TEST(DiagramBuilderTest, ThreeBlocksMatchHandMath) {
  const Eigen::Vector2d c1(1.0, 2.0);
  const Eigen::Vector3d c2(3.0, -4.0, 0.5);
  Eigen::MatrixXd D(3, 2);
  D << 1, 2, 3, 4, 5, 6;
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<test::Constant>("source", c1);
  auto* offset = builder.AddNamedSystem<test::Constant>("offset", c2);
  auto* gain = builder.AddNamedSystem<test::MatrixGain>("gain", D);
  auto* adder = builder.AddNamedSystem<test::Adder2>("adder", 3);
  builder.Connect(*source, *gain);
  builder.Connect(gain->get_output_port(), adder->get_input_port(0));
  builder.Connect(offset->get_output_port(), adder->get_input_port(1));
  builder.ExportOutput(adder->get_output_port(), "y");
  auto diagram = builder.Build("loop");
  auto context = diagram->CreateDefaultContext();
  const Eigen::VectorXd y = diagram->get_output_port(0).Eval(*context);
  const Eigen::VectorXd expected = D * c1 + c2;
  EXPECT_EQ(y, expected);
  EXPECT_EQ(adder->GetSystemPathname(), "::loop::adder");
}

TEST(DiagramBuilderTest, NestedDiagramWithExportedInput) {
  Eigen::MatrixXd D = 2.0 * Eigen::MatrixXd::Identity(2, 2);
  DiagramBuilder inner_builder;
  auto* gain = inner_builder.AddNamedSystem<test::MatrixGain>("gain", D);
  inner_builder.ExportInput(gain->get_input_port(), "u");
  inner_builder.ExportOutput(gain->get_output_port(), "y");
  auto inner = inner_builder.Build("inner");
  EXPECT_TRUE(inner->HasDirectFeedthrough(0, 0));

  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<test::Constant>("source", Eigen::Vector2d(1, -1));
  auto* sub = builder.AddSystem(std::move(inner));
  builder.Connect(*source, *sub);
  builder.ExportOutput(sub->get_output_port(0));
  auto outer = builder.Build("outer");
  auto context = outer->CreateDefaultContext();
  EXPECT_EQ(outer->get_output_port(0).Eval(*context), Eigen::Vector2d(2, -2));
  EXPECT_EQ(gain->GetSystemPathname(), "::outer::inner::gain");
  // The gain's context is found inside the tree.
  const Context& gain_context = outer->GetSubsystemContext(*gain, *context);
  EXPECT_EQ(&gain_context.get_system(), gain);
}

TEST(DiagramBuilderTest, OutputsAreCachedUntilSomethingTheyDependOnChanges) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<test::Constant>("source", Eigen::Vector2d(1, 2));
  auto* gain = builder.AddNamedSystem<test::MatrixGain>("gain", Eigen::MatrixXd::Identity(2, 2));
  auto* a = builder.AddNamedSystem<test::Through>("a", 2);
  auto* b = builder.AddNamedSystem<test::Through>("b", 2);
  builder.Connect(*source, *gain);
  builder.Connect(*gain, *a);
  builder.Connect(*gain, *b);
  builder.ExportOutput(a->get_output_port());
  builder.ExportOutput(b->get_output_port());
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  diagram->get_output_port(0).Eval(*context);
  diagram->get_output_port(1).Eval(*context);
  EXPECT_EQ(gain->calls.load(), 1);  // both consumers share one evaluation
  diagram->get_output_port(1).Eval(*context);
  EXPECT_EQ(gain->calls.load(), 1);
  context->SetTime(1.0);  // anything changing invalidates input-dependent values
  diagram->get_output_port(0).Eval(*context);
  EXPECT_EQ(gain->calls.load(), 2);
}

TEST(DiagramBuilderTest, SizeMismatchNamesBothPorts) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<test::Constant>("source", Eigen::Vector2d(1, 2));
  auto* gain = builder.AddNamedSystem<test::MatrixGain>("gain", Eigen::MatrixXd::Ones(3, 3));
  EXPECT_THROW_WITH(builder.Connect(*source, *gain), std::logic_error,
                    AllOf(HasSubstr("size mismatch"), HasSubstr("output port 'y'"),
                          HasSubstr("source"), HasSubstr("input port 'u'"), HasSubstr("gain"),
                          HasSubstr("(size 2)"), HasSubstr("(size 3)")));
}

TEST(DiagramBuilderTest, InputConnectedTwice) {
  DiagramBuilder builder;
  auto* s1 = builder.AddNamedSystem<test::Constant>("s1", Eigen::Vector2d(1, 2));
  auto* s2 = builder.AddNamedSystem<test::Constant>("s2", Eigen::Vector2d(1, 2));
  auto* through = builder.AddNamedSystem<test::Through>("through", 2);
  builder.Connect(*s1, *through);
  EXPECT_THROW_WITH(
      builder.Connect(*s2, *through), std::logic_error,
      AllOf(HasSubstr("input port 'u'"), HasSubstr("through"), HasSubstr("already connected")));
  EXPECT_THROW_WITH(builder.ExportInput(through->get_input_port()), std::logic_error,
                    HasSubstr("already connected"));
}

TEST(DiagramBuilderTest, SystemFromAnotherBuilder) {
  DiagramBuilder builder, other;
  auto* mine = builder.AddNamedSystem<test::Through>("mine", 2);
  auto* theirs = other.AddNamedSystem<test::Constant>("theirs", Eigen::Vector2d(1, 2));
  EXPECT_THROW_WITH(builder.Connect(*theirs, *mine), std::logic_error,
                    AllOf(HasSubstr("theirs"), HasSubstr("not added to this builder")));
}

TEST(DiagramBuilderTest, DuplicateNames) {
  DiagramBuilder builder;
  builder.AddNamedSystem<test::Through>("twin", 2);
  EXPECT_THROW_WITH(builder.AddNamedSystem<test::Through>("twin", 2), std::logic_error,
                    AllOf(HasSubstr("twin"), HasSubstr("unique")));
  auto* a = builder.AddNamedSystem<test::Through>("a", 2);
  builder.ExportOutput(a->get_output_port(), "out");
  auto* b = builder.AddNamedSystem<test::Through>("b", 2);
  EXPECT_THROW_WITH(builder.ExportOutput(b->get_output_port(), "out"), std::logic_error,
                    AllOf(HasSubstr("output port named 'out'")));
}

class TwoSameInputs final : public LeafSystem {
 public:
  TwoSameInputs() {
    set_name("dup");
    DeclareVectorInputPort("u", 1);
    DeclareVectorInputPort("u", 1);
  }
};

TEST(DiagramBuilderTest, DuplicatePortNames) {
  EXPECT_THROW_WITH(TwoSameInputs(), std::logic_error,
                    AllOf(HasSubstr("dup"), HasSubstr("input port named 'u'")));
}

TEST(DiagramBuilderTest, AlgebraicLoopListsThePorts) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem<test::Through>("a", 2);
  auto* b = builder.AddNamedSystem<test::Through>("b", 2);
  builder.Connect(*a, *b);
  builder.Connect(*b, *a);
  EXPECT_THROW_WITH(builder.Build("looped"), std::logic_error,
                    AllOf(HasSubstr("algebraic loop"), HasSubstr("output port 'y' of system "),
                          HasSubstr("::a"), HasSubstr("::b"), HasSubstr(" -> ")));
}

TEST(DiagramBuilderTest, LoopThroughStateIsNotAlgebraic) {
  // The ODE's output depends only on its state, which breaks the loop.
  DiagramBuilder builder;
  auto* ode = builder.AddNamedSystem<test::LinearOde>("ode", -Eigen::MatrixXd::Identity(1, 1),
                                                      Eigen::VectorXd::Ones(1));
  auto* a = builder.AddNamedSystem<test::Through>("a", 1);
  builder.Connect(*ode, *a);
  builder.ExportOutput(a->get_output_port());
  EXPECT_NO_THROW(builder.Build());
}

TEST(DiagramBuilderTest, EvaluatingAnUnconnectedInput) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem<test::Through>("a", 2);
  builder.ExportOutput(a->get_output_port());
  auto diagram = builder.Build("d");
  auto context = diagram->CreateDefaultContext();
  EXPECT_THROW_WITH(
      diagram->get_output_port(0).Eval(*context), std::logic_error,
      AllOf(HasSubstr("input port 'u' of system ::d::a"), HasSubstr("not connected")));
}

TEST(DiagramBuilderTest, FixedInputValueIsUsedAndChecked) {
  test::Through through(2);
  auto context = through.CreateDefaultContext();
  through.get_input_port().FixValue(context.get(), Eigen::Vector2d(3, 4));
  EXPECT_EQ(through.get_output_port().Eval(*context), Eigen::Vector2d(3, 4));
  EXPECT_THROW_WITH(through.get_input_port().FixValue(context.get(), Eigen::Vector3d(1, 2, 3)),
                    std::logic_error, AllOf(HasSubstr("size 2"), HasSubstr("size 3")));
}

TEST(DiagramBuilderTest, WrongContextIsRejected) {
  test::Through a(2), b(2);
  a.set_name("a");
  b.set_name("b");
  auto context = a.CreateDefaultContext();
  EXPECT_THROW_WITH(b.get_output_port().Eval(*context), std::logic_error,
                    AllOf(HasSubstr("::a"), HasSubstr("::b")));
}

TEST(DiagramBuilderTest, AbstractTypeMismatch) {
  class AbstractOut final : public LeafSystem {
   public:
    AbstractOut() { DeclareAbstractOutputPort("s", std::string(), &AbstractOut::Calc); }
    void Calc(const Context&, std::string* s) const { *s = "hello"; }
  };
  class AbstractIn final : public LeafSystem {
   public:
    AbstractIn() { DeclareAbstractInputPort("n", 0); }
  };
  DiagramBuilder builder;
  auto* out = builder.AddNamedSystem<AbstractOut>("out");
  auto* in = builder.AddNamedSystem<AbstractIn>("in");
  EXPECT_THROW_WITH(builder.Connect(*out, *in), std::logic_error,
                    AllOf(HasSubstr("type mismatch"), HasSubstr("std::string"), HasSubstr("int")));
  auto context = out->CreateDefaultContext();
  EXPECT_EQ(out->get_output_port().Eval<std::string>(*context), "hello");
}

TEST(DiagramBuilderTest, GraphvizShowsSystemsAndEdges) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<test::Constant>("source", Eigen::Vector2d(1, 2));
  auto* a = builder.AddNamedSystem<test::Through>("a", 2);
  builder.Connect(*source, *a);
  auto diagram = builder.Build("g");
  const std::string dot = diagram->GetGraphvizString();
  EXPECT_THAT(dot, AllOf(HasSubstr("digraph"), HasSubstr("source"), HasSubstr("|a|"),
                         HasSubstr(":y0 -> "), HasSubstr(":u0")));
}

}  // namespace
}  // namespace hpomdp
