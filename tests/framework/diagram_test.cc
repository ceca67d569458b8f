#include "hpomdp/framework/diagram.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/leaf_system.h"
#include "tests/framework/test_systems.h"

namespace hpomdp {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// y = x (discrete state, counting its evaluations): an output that does not
// depend on the inputs.
class Held final : public LeafSystem {
 public:
  explicit Held(double x) {
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, x));
    DeclareVectorOutputPort("y", 1, &Held::Calc, kDiscreteStateTicket);
  }
  mutable int calls = 0;

 private:
  void Calc(const Context& context, Eigen::VectorXd* y) const {
    ++calls;
    *y = context.get_discrete_state(0);
  }
};

// outer: Held(2) and Held(5) feed the inner diagram's exported inputs u0 and
// u1; inner: u0 -> gain (3) -> adder.a, u1 -> adder.b, y = 3 u0 + u1.
struct Nested {
  std::unique_ptr<Diagram> outer;
  const Diagram* inner = nullptr;
  const Held* held = nullptr;
  const Held* other = nullptr;
  const test::MatrixGain* gain = nullptr;
  const test::Adder2* adder = nullptr;
};

Nested MakeNested() {
  Nested n;
  DiagramBuilder inner_builder;
  n.gain =
      inner_builder.AddNamedSystem<test::MatrixGain>("gain", Eigen::MatrixXd::Constant(1, 1, 3.0));
  n.adder = inner_builder.AddNamedSystem<test::Adder2>("adder", 1);
  inner_builder.ExportInput(n.gain->get_input_port(), "u0");
  inner_builder.ExportInput(n.adder->get_input_port(1), "u1");
  inner_builder.Connect(n.gain->get_output_port(), n.adder->get_input_port(0));
  inner_builder.ExportOutput(n.adder->get_output_port(), "y");
  auto inner = inner_builder.Build("inner");

  DiagramBuilder builder;
  n.held = builder.AddNamedSystem<Held>("held", 2.0);
  n.inner = builder.AddSystem(std::move(inner));
  n.other = builder.AddNamedSystem<Held>("other", 5.0);
  builder.Connect(n.held->get_output_port(), n.inner->get_input_port(0));
  builder.Connect(n.other->get_output_port(), n.inner->get_input_port(1));
  builder.ExportOutput(n.inner->get_output_port(0), "y");
  builder.ExportOutput(n.other->get_output_port(), "other");
  n.outer = builder.Build("outer");
  return n;
}

TEST(DiagramTest, OutputThroughANestedDiagramMatchesHandMath) {
  const Nested n = MakeNested();
  auto context = n.outer->CreateDefaultContext();
  EXPECT_EQ(n.outer->get_output_port(0).Eval(*context)(0), 11.0);  // 3 (2) + 5
  EXPECT_EQ(n.outer->num_input_ports(), 0);
  EXPECT_TRUE(n.inner->HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(n.inner->HasDirectFeedthrough(1, 0));
}

TEST(DiagramTest, SubcontextsMirrorTheSubsystems) {
  const Nested n = MakeNested();
  auto context = n.outer->CreateDefaultContext();
  ASSERT_EQ(context->num_subcontexts(), n.outer->num_subsystems());
  for (int i = 0; i < n.outer->num_subsystems(); ++i) {
    EXPECT_EQ(&context->get_subcontext(i).get_system(), &n.outer->get_subsystem(i));
    EXPECT_EQ(context->get_subcontext(i).get_parent(), context.get());
  }
  const Context& inner_context = n.outer->GetSubsystemContext(*n.inner, *context);
  EXPECT_EQ(&inner_context, &context->get_subcontext(1));
  EXPECT_EQ(inner_context.num_subcontexts(), 2);
  // A nested subsystem's context is found from the outer diagram's context.
  const Context& gain_context = n.outer->GetSubsystemContext(*n.gain, *context);
  EXPECT_EQ(&gain_context.get_system(), n.gain);
  EXPECT_EQ(gain_context.get_parent(), &inner_context);
  EXPECT_EQ(&n.outer->GetSubsystemByName("other"), n.other);
  EXPECT_EQ(n.outer->GetSubsystemIndex(*n.other), 2);
  EXPECT_EQ(n.outer->GetSubsystemIndex(*n.gain), -1);  // not a direct subsystem
  EXPECT_EQ(n.gain->GetSystemPathname(), "::outer::inner::gain");

  Held stranger(0.0);
  stranger.set_name("stranger");
  try {
    n.outer->GetSubsystemContext(stranger, *context);
    ADD_FAILURE() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("stranger"), HasSubstr("outer")));
  }
  EXPECT_THROW(n.outer->GetSubsystemByName("nobody"), std::exception);
}

TEST(DiagramTest, LeavesAreListedDepthFirst) {
  const Nested n = MakeNested();
  auto context = n.outer->CreateDefaultContext();
  std::vector<std::pair<const LeafSystem*, Context*>> leaves;
  n.outer->GetLeafSystems(context.get(), &leaves);
  ASSERT_EQ(leaves.size(), 4u);
  EXPECT_EQ(leaves[0].first, n.held);
  EXPECT_EQ(leaves[1].first, n.gain);
  EXPECT_EQ(leaves[2].first, n.adder);
  EXPECT_EQ(leaves[3].first, n.other);
  EXPECT_EQ(leaves[1].second, &n.outer->GetMutableSubsystemContext(*n.gain, context.get()));
}

TEST(DiagramTest, ChangingALeafStateRecomputesOnlyWhatDependsOnIt) {
  const Nested n = MakeNested();
  auto context = n.outer->CreateDefaultContext();
  n.outer->get_output_port(0).Eval(*context);
  n.outer->get_output_port(1).Eval(*context);
  EXPECT_EQ(n.held->calls, 1);
  EXPECT_EQ(n.other->calls, 1);
  EXPECT_EQ(n.gain->calls.load(), 1);
  n.outer->get_output_port(0).Eval(*context);
  EXPECT_EQ(n.gain->calls.load(), 1);  // nothing changed: cached

  n.outer->GetMutableSubsystemContext(*n.held, context.get()).get_mutable_discrete_state(0)(0) =
      4.0;
  EXPECT_EQ(n.outer->get_output_port(0).Eval(*context)(0), 17.0);  // 3 (4) + 5
  EXPECT_EQ(n.held->calls, 2);
  EXPECT_EQ(n.gain->calls.load(), 2);
  n.outer->get_output_port(1).Eval(*context);
  EXPECT_EQ(n.other->calls, 1) << "'other' depends on its own state only";
}

TEST(DiagramTest, FixedValuesOnExportedAndSubsystemInputs) {
  DiagramBuilder builder;
  auto* gain =
      builder.AddNamedSystem<test::MatrixGain>("gain", Eigen::MatrixXd::Constant(1, 1, 3.0));
  auto* through = builder.AddNamedSystem<test::Through>("through", 1);
  builder.ExportInput(gain->get_input_port(), "u");
  builder.Connect(*gain, *through);
  builder.ExportOutput(through->get_output_port(), "y");
  auto diagram = builder.Build("d");
  auto context = diagram->CreateDefaultContext();
  EXPECT_FALSE(diagram->get_input_port(0).HasValue(*context));
  EXPECT_THROW(diagram->get_output_port(0).Eval(*context), std::logic_error);

  // A value fixed on the diagram's input reaches the subsystem it is exported from.
  diagram->get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_TRUE(diagram->get_input_port(0).HasValue(*context));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)(0), 6.0);
  diagram->get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Constant(1, -1.0));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)(0), -3.0);

  // A value fixed in a subsystem's own context overrides its connection.
  Context& through_context = diagram->GetMutableSubsystemContext(*through, context.get());
  through->get_input_port().FixValue(&through_context, Eigen::VectorXd::Constant(1, 10.0));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)(0), 10.0);
  EXPECT_THROW(through->get_input_port().FixValue(context.get(), Eigen::VectorXd::Zero(1)),
               std::logic_error)
      << "the diagram's context is not the subsystem's";
}

TEST(DiagramTest, ClonedDiagramContextIsIndependent) {
  const Nested n = MakeNested();
  auto context = n.outer->CreateDefaultContext();
  EXPECT_EQ(n.outer->get_output_port(0).Eval(*context)(0), 11.0);
  auto copy = context->Clone();
  n.outer->GetMutableSubsystemContext(*n.other, copy.get()).get_mutable_discrete_state(0)(0) = -5.0;
  EXPECT_EQ(n.outer->get_output_port(0).Eval(*copy)(0), 1.0);      // 3 (2) - 5
  EXPECT_EQ(n.outer->get_output_port(0).Eval(*context)(0), 11.0);  // the original is unchanged
}

}  // namespace
}  // namespace hpomdp
