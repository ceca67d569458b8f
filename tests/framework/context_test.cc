#include "hpomdp/framework/context.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/leaf_system.h"
#include "tests/framework/test_systems.h"

namespace hpomdp {
namespace {

// One output per dependency ticket, each counting its evaluations. Holds one
// continuous, discrete and abstract state, a numeric and an abstract parameter
// and an input.
class TicketProbe final : public LeafSystem {
 public:
  enum Output { kTime, kContinuous, kDiscrete, kAbstract, kParameters, kInputs, kNothing, kCount };

  TicketProbe() {
    DeclareVectorInputPort("u", 1);
    DeclareContinuousState(Eigen::VectorXd::Constant(1, 1.0));
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, 2.0));
    DeclareAbstractState(std::string("three"));
    DeclareNumericParameter(Eigen::VectorXd::Constant(1, 4.0));
    DeclareAbstractParameter(5);
    DeclareVectorOutputPort("time", 1, &TicketProbe::CalcTime, kTimeTicket);
    DeclareVectorOutputPort("continuous", 1, &TicketProbe::CalcContinuous, kContinuousStateTicket);
    DeclareVectorOutputPort("discrete", 1, &TicketProbe::CalcDiscrete, kDiscreteStateTicket);
    DeclareVectorOutputPort("abstract", 1, &TicketProbe::CalcAbstract, kAbstractStateTicket);
    DeclareVectorOutputPort("parameters", 1, &TicketProbe::CalcParameters, kParametersTicket);
    DeclareVectorOutputPort("inputs", 1, &TicketProbe::CalcInputs, kInputsTicket);
    DeclareVectorOutputPort("nothing", 1, &TicketProbe::CalcNothing, kNothingTicket);
  }

  mutable int calls[kCount] = {};

  // Evaluates every output once; returns the evaluation counts so far.
  std::array<int, kCount> EvalAll(const Context& context) const {
    std::array<int, kCount> counts{};
    for (int i = 0; i < kCount; ++i) {
      get_output_port(i).Eval(context);
      counts[i] = calls[i];
    }
    return counts;
  }

 private:
  void CalcTime(const Context& c, Eigen::VectorXd* y) const {
    ++calls[kTime];
    (*y)(0) = c.get_time();
  }
  void CalcContinuous(const Context& c, Eigen::VectorXd* y) const {
    ++calls[kContinuous];
    *y = c.get_continuous_state_vector();
  }
  void CalcDiscrete(const Context& c, Eigen::VectorXd* y) const {
    ++calls[kDiscrete];
    *y = c.get_discrete_state(0);
  }
  void CalcAbstract(const Context& c, Eigen::VectorXd* y) const {
    ++calls[kAbstract];
    (*y)(0) = static_cast<double>(c.get_abstract_state<std::string>(0).size());
  }
  void CalcParameters(const Context& c, Eigen::VectorXd* y) const {
    ++calls[kParameters];
    (*y)(0) = c.get_numeric_parameter(0)(0) + c.get_abstract_parameter<int>(0);
  }
  void CalcInputs(const Context& c, Eigen::VectorXd* y) const {
    ++calls[kInputs];
    *y = get_input_port().Eval(c);
  }
  void CalcNothing(const Context&, Eigen::VectorXd* y) const {
    ++calls[kNothing];
    (*y)(0) = 7.0;
  }
};

using Counts = std::array<int, TicketProbe::kCount>;

// Counts after one change, given the counts before: +1 for the outputs in `recomputed`.
Counts Plus(Counts before, std::initializer_list<TicketProbe::Output> recomputed) {
  for (auto o : recomputed) ++before[o];
  return before;
}

class ContextTicketTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = probe_.CreateDefaultContext();
    probe_.get_input_port().FixValue(context_.get(), Eigen::VectorXd::Constant(1, 6.0));
    base_ = probe_.EvalAll(*context_);
    ASSERT_EQ(base_, Counts({1, 1, 1, 1, 1, 1, 1}));
    ASSERT_EQ(probe_.EvalAll(*context_), base_) << "nothing changed: all cached";
  }
  TicketProbe probe_;
  std::unique_ptr<Context> context_;
  Counts base_{};
};

// kInputsTicket follows every change, so the input-dependent output is
// recomputed after any of them; the others only after their own ticket.
using P = TicketProbe;

TEST_F(ContextTicketTest, TimeRecomputesTimeDependents) {
  context_->SetTime(0.5);
  EXPECT_EQ(probe_.EvalAll(*context_), Plus(base_, {P::kTime, P::kInputs}));
  EXPECT_EQ(probe_.get_output_port(P::kTime).Eval(*context_)(0), 0.5);
}

TEST_F(ContextTicketTest, ContinuousStateRecomputesItsDependents) {
  context_->get_mutable_continuous_state_vector()(0) = -1.0;
  EXPECT_EQ(probe_.EvalAll(*context_), Plus(base_, {P::kContinuous, P::kInputs}));
  EXPECT_EQ(probe_.get_output_port(P::kContinuous).Eval(*context_)(0), -1.0);
}

TEST_F(ContextTicketTest, DiscreteStateRecomputesItsDependents) {
  context_->get_mutable_discrete_state(0)(0) = -2.0;
  EXPECT_EQ(probe_.EvalAll(*context_), Plus(base_, {P::kDiscrete, P::kInputs}));
  EXPECT_EQ(probe_.get_output_port(P::kDiscrete).Eval(*context_)(0), -2.0);
}

TEST_F(ContextTicketTest, AbstractStateRecomputesItsDependents) {
  context_->get_mutable_abstract_state<std::string>(0) = "three and more";
  EXPECT_EQ(probe_.EvalAll(*context_), Plus(base_, {P::kAbstract, P::kInputs}));
  EXPECT_EQ(probe_.get_output_port(P::kAbstract).Eval(*context_)(0), 14.0);
}

TEST_F(ContextTicketTest, ParametersRecomputeTheirDependents) {
  context_->get_mutable_numeric_parameter(0)(0) = 40.0;
  Counts expected = Plus(base_, {P::kParameters, P::kInputs});
  EXPECT_EQ(probe_.EvalAll(*context_), expected);
  EXPECT_EQ(probe_.get_output_port(P::kParameters).Eval(*context_)(0), 45.0);
  context_->get_mutable_abstract_parameter<int>(0) = 50;
  EXPECT_EQ(probe_.EvalAll(*context_), Plus(expected, {P::kParameters, P::kInputs}));
  EXPECT_EQ(probe_.get_output_port(P::kParameters).Eval(*context_)(0), 90.0);
}

TEST_F(ContextTicketTest, FixedInputRecomputesOnlyInputDependents) {
  probe_.get_input_port().FixValue(context_.get(), Eigen::VectorXd::Constant(1, -6.0));
  EXPECT_EQ(probe_.EvalAll(*context_), Plus(base_, {P::kInputs}));
  EXPECT_EQ(probe_.get_output_port(P::kInputs).Eval(*context_)(0), -6.0);
}

TEST_F(ContextTicketTest, WholeStateRecomputesEveryStateDependent) {
  context_->get_mutable_state();
  EXPECT_EQ(probe_.EvalAll(*context_),
            Plus(base_, {P::kContinuous, P::kDiscrete, P::kAbstract, P::kInputs}));
}

TEST(ContextTest, ChangeCountIncreasesWithEveryChange) {
  TicketProbe probe;
  auto context = probe.CreateDefaultContext();
  uint64_t last = context->change_count();
  context->SetTime(1.0);
  EXPECT_GT(context->change_count(), last);
  last = context->change_count();
  context->get_mutable_discrete_state(0);
  EXPECT_GT(context->change_count(), last);
  last = context->change_count();
  EXPECT_EQ(context->get_discrete_state(0)(0), 2.0);  // reading changes nothing
  EXPECT_EQ(context->change_count(), last);
}

TEST(ContextTest, DefaultContextHoldsTheDeclaredValues) {
  TicketProbe probe;
  auto context = probe.CreateDefaultContext();
  EXPECT_TRUE(context->is_root());
  EXPECT_EQ(&context->get_system(), &probe);
  EXPECT_EQ(context->get_time(), 0.0);
  EXPECT_EQ(context->get_continuous_state_vector(), Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(context->num_discrete_state_groups(), 1);
  EXPECT_EQ(context->get_discrete_state(0), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(context->num_abstract_states(), 1);
  EXPECT_EQ(context->get_abstract_state<std::string>(0), "three");
  EXPECT_EQ(context->num_numeric_parameters(), 1);
  EXPECT_EQ(context->get_numeric_parameter(0), Eigen::VectorXd::Constant(1, 4.0));
  EXPECT_EQ(context->get_abstract_parameter<int>(0), 5);
  EXPECT_EQ(context->num_subcontexts(), 0);
  EXPECT_THROW(context->get_abstract_state<int>(0), std::logic_error);
}

TEST(ContextTest, CloneIsDeepAndIndependent) {
  TicketProbe probe;
  auto context = probe.CreateDefaultContext();
  context->SetTime(2.5);
  context->get_mutable_continuous_state_vector()(0) = 10.0;
  context->get_mutable_discrete_state(0)(0) = 20.0;
  context->get_mutable_abstract_state<std::string>(0) = "thirty";
  context->get_mutable_numeric_parameter(0)(0) = 40.0;
  context->get_mutable_abstract_parameter<int>(0) = 50;
  probe.get_input_port().FixValue(context.get(), Eigen::VectorXd::Constant(1, 60.0));
  EXPECT_EQ(probe.get_output_port(P::kParameters).Eval(*context)(0), 90.0);

  std::unique_ptr<Context> copy = context->Clone();
  EXPECT_TRUE(copy->is_root());
  EXPECT_EQ(copy->get_time(), 2.5);
  EXPECT_EQ(copy->get_continuous_state_vector()(0), 10.0);
  EXPECT_EQ(copy->get_discrete_state(0)(0), 20.0);
  EXPECT_EQ(copy->get_abstract_state<std::string>(0), "thirty");
  EXPECT_EQ(copy->get_numeric_parameter(0)(0), 40.0);
  EXPECT_EQ(copy->get_abstract_parameter<int>(0), 50);
  EXPECT_EQ(probe.get_output_port(P::kInputs).Eval(*copy)(0), 60.0);

  // Changing the copy leaves the original alone, and the copy's cache follows the copy.
  copy->SetTime(9.0);
  copy->get_mutable_discrete_state(0)(0) = -20.0;
  copy->get_mutable_abstract_state<std::string>(0) = "x";
  probe.get_input_port().FixValue(copy.get(), Eigen::VectorXd::Constant(1, -60.0));
  EXPECT_EQ(probe.get_output_port(P::kDiscrete).Eval(*copy)(0), -20.0);
  EXPECT_EQ(probe.get_output_port(P::kInputs).Eval(*copy)(0), -60.0);
  EXPECT_EQ(context->get_time(), 2.5);
  EXPECT_EQ(context->get_discrete_state(0)(0), 20.0);
  EXPECT_EQ(context->get_abstract_state<std::string>(0), "thirty");
  EXPECT_EQ(probe.get_output_port(P::kDiscrete).Eval(*context)(0), 20.0);
  EXPECT_EQ(probe.get_output_port(P::kInputs).Eval(*context)(0), 60.0);
}

TEST(ContextTest, CloneOfADiagramContextSharesTimeInTheCopyOnly) {
  DiagramBuilder builder;
  auto* ode = builder.AddNamedSystem<test::LinearOde>("ode", Eigen::MatrixXd::Identity(1, 1),
                                                      Eigen::VectorXd::Constant(1, 3.0));
  builder.AddNamedSystem<test::Constant>("one", Eigen::VectorXd::Constant(1, 1.0));
  auto diagram = builder.Build("d");
  auto context = diagram->CreateDefaultContext();
  context->SetTime(1.0);
  diagram->GetMutableSubsystemContext(*ode, context.get())
      .get_mutable_continuous_state_vector()(0) = 4.0;

  auto copy = context->Clone();
  ASSERT_EQ(copy->num_subcontexts(), 2);
  const Context& ode_copy = diagram->GetSubsystemContext(*ode, *copy);
  EXPECT_EQ(ode_copy.get_parent(), copy.get());
  EXPECT_EQ(ode_copy.get_time(), 1.0);
  EXPECT_EQ(ode_copy.get_continuous_state_vector()(0), 4.0);
  copy->SetTime(7.0);
  EXPECT_EQ(ode_copy.get_time(), 7.0);
  EXPECT_EQ(diagram->GetSubsystemContext(*ode, *context).get_time(), 1.0);

  EXPECT_THROW(context->get_subcontext(0).Clone(), std::logic_error);
}

}  // namespace
}  // namespace hpomdp
