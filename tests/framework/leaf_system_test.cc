#include "hpomdp/framework/leaf_system.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hpomdp {
namespace {

using ::testing::HasSubstr;

// A damped oscillator p' = v, v' = -k p - c v + u with parameters [k, c], a
// discrete counter (group 0) and the last sampled input (group 1) updated every
// 0.5 s from t = 0.25, an abstract log of sample times and a per-context
// scratch counter. Output "energy" = (k p^2 + v^2) / 2 (state and parameters);
// output "log_size" (abstract state only); output "scaled_u" = 2 u.
class Oscillator final : public LeafSystem {
 public:
  Oscillator() {
    DeclareVectorInputPort("u", 1);
    DeclareContinuousState(Eigen::Vector2d(1.0, 0.0));
    counter_group_ = DeclareDiscreteState(Eigen::VectorXd::Zero(1));
    sample_group_ = DeclareDiscreteState(Eigen::VectorXd::Constant(1, -1.0));
    log_index_ = DeclareAbstractState(std::vector<double>{});
    DeclareNumericParameter(Eigen::Vector2d(4.0, 0.5));
    scratch_index_ = DeclareCacheEntry(0);
    DeclareVectorOutputPort("energy", 1, &Oscillator::CalcEnergy,
                            kContinuousStateTicket | kParametersTicket);
    DeclareAbstractOutputPort("log_size", 0, &Oscillator::CalcLogSize, kAbstractStateTicket);
    DeclareVectorOutputPort("scaled_u", 1, &Oscillator::CalcScaledU, kInputsTicket);
    DeclarePeriodicDiscreteUpdateEvent(0.5, 0.25, &Oscillator::Sample);
    DeclarePeriodicUnrestrictedUpdateEvent(0.5, 0.25, &Oscillator::Log);
  }

  int counter_group() const { return counter_group_; }
  int sample_group() const { return sample_group_; }
  int log_index() const { return log_index_; }
  // Bumps and returns the per-context scratch counter.
  int BumpScratch(const Context& context) const {
    return ++get_mutable_cache_value<int>(context, scratch_index_);
  }
  mutable int energy_calls = 0;

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    const Eigen::VectorXd& x = context.get_continuous_state_vector();
    const Eigen::VectorXd& kc = context.get_numeric_parameter(0);
    (*xdot)(0) = x(1);
    (*xdot)(1) = -kc(0) * x(0) - kc(1) * x(1) + get_input_port().Eval(context)(0);
  }
  void CalcEnergy(const Context& context, Eigen::VectorXd* e) const {
    ++energy_calls;
    const Eigen::VectorXd& x = context.get_continuous_state_vector();
    (*e)(0) = 0.5 * (context.get_numeric_parameter(0)(0) * x(0) * x(0) + x(1) * x(1));
  }
  void CalcLogSize(const Context& context, int* size) const {
    *size = static_cast<int>(context.get_abstract_state<std::vector<double>>(log_index_).size());
  }
  void CalcScaledU(const Context& context, Eigen::VectorXd* y) const {
    *y = 2.0 * get_input_port().Eval(context);
  }
  EventStatus Sample(const Context& context, DiscreteValues* next) const {
    next->get_mutable_value(counter_group_)(0) = context.get_discrete_state(counter_group_)(0) + 1;
    next->get_mutable_value(sample_group_) = get_input_port().Eval(context);
    return EventStatus::Succeeded();
  }
  EventStatus Log(const Context& context, State* state) const {
    state->get_mutable_abstract_state<std::vector<double>>(log_index_)
        .push_back(context.get_time());
    return EventStatus::Succeeded();
  }

  int counter_group_ = -1, sample_group_ = -1, log_index_ = -1, scratch_index_ = -1;
};

TEST(LeafSystemTest, DeclarationsSizeTheSystemAndItsDefaultContext) {
  const Oscillator osc;
  EXPECT_EQ(osc.num_continuous_states(), 2);
  EXPECT_EQ(osc.num_discrete_state_groups(), 2);
  EXPECT_EQ(osc.num_abstract_states(), 1);
  EXPECT_EQ(osc.counter_group(), 0);
  EXPECT_EQ(osc.sample_group(), 1);
  EXPECT_EQ(osc.log_index(), 0);
  EXPECT_EQ(osc.num_input_ports(), 1);
  EXPECT_EQ(osc.num_output_ports(), 3);
  EXPECT_EQ(osc.GetOutputPort("log_size").get_index(), 1);
  auto context = osc.CreateDefaultContext();
  EXPECT_EQ(context->get_continuous_state_vector(), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(context->get_discrete_state(1), Eigen::VectorXd::Constant(1, -1.0));
  EXPECT_TRUE(context->get_abstract_state<std::vector<double>>(0).empty());
  EXPECT_EQ(context->get_numeric_parameter(0), Eigen::Vector2d(4.0, 0.5));
}

TEST(LeafSystemTest, TimeDerivativesMatchTheOscillatorByHand) {
  const Oscillator osc;
  auto context = osc.CreateDefaultContext();
  context->get_mutable_continuous_state_vector() = Eigen::Vector2d(0.5, -2.0);
  osc.get_input_port().FixValue(context.get(), Eigen::VectorXd::Constant(1, 3.0));
  Eigen::VectorXd xdot;  // sized by CalcTimeDerivatives
  osc.CalcTimeDerivatives(*context, &xdot);
  // p' = v = -2; v' = -4 (0.5) - 0.5 (-2) + 3 = 2.
  EXPECT_EQ(xdot, Eigen::Vector2d(-2.0, 2.0));
  context->get_mutable_numeric_parameter(0) = Eigen::Vector2d(1.0, 0.0);
  osc.CalcTimeDerivatives(*context, &xdot);
  EXPECT_EQ(xdot, Eigen::Vector2d(-2.0, 2.5));  // -1 (0.5) + 3
}

TEST(LeafSystemTest, OutputsRecomputeOnlyWhenTheirPrerequisitesChange) {
  const Oscillator osc;
  auto context = osc.CreateDefaultContext();
  EXPECT_EQ(osc.get_output_port(0).Eval(*context)(0), 2.0);  // 4 (1)^2 / 2
  osc.get_output_port(0).Eval(*context);
  EXPECT_EQ(osc.energy_calls, 1);
  context->get_mutable_discrete_state(0)(0) = 5.0;  // not a prerequisite
  context->SetTime(3.0);                            // nor this
  context->get_mutable_abstract_state<std::vector<double>>(0).push_back(1.0);
  EXPECT_EQ(osc.get_output_port(0).Eval(*context)(0), 2.0);
  EXPECT_EQ(osc.energy_calls, 1);
  EXPECT_EQ(osc.get_output_port(1).Eval<int>(*context), 1);
  context->get_mutable_numeric_parameter(0)(0) = 6.0;
  EXPECT_EQ(osc.get_output_port(0).Eval(*context)(0), 3.0);
  EXPECT_EQ(osc.energy_calls, 2);
  context->get_mutable_continuous_state_vector() = Eigen::Vector2d(1.0, 2.0);
  EXPECT_EQ(osc.get_output_port(0).Eval(*context)(0), 5.0);  // (6 + 4) / 2
  EXPECT_EQ(osc.energy_calls, 3);
}

TEST(LeafSystemTest, DirectFeedthroughFollowsTheInputsTicket) {
  const Oscillator osc;
  EXPECT_FALSE(osc.HasDirectFeedthrough(0, 0));
  EXPECT_FALSE(osc.HasDirectFeedthrough(0, 1));
  EXPECT_TRUE(osc.HasDirectFeedthrough(0, 2));
  EXPECT_THROW(osc.HasDirectFeedthrough(1, 0), std::exception);
}

TEST(LeafSystemTest, PeriodicEventsAreDeclaredAndComputeTheirUpdates) {
  const Oscillator osc;
  ASSERT_EQ(osc.events().size(), 2u);
  const Event& sample = osc.events()[0];
  EXPECT_EQ(sample.kind, EventKind::kDiscreteUpdate);
  EXPECT_EQ(sample.trigger, TriggerType::kPeriodic);
  EXPECT_EQ(sample.period, 0.5);
  EXPECT_EQ(sample.offset, 0.25);
  EXPECT_EQ(osc.events()[1].kind, EventKind::kUnrestrictedUpdate);

  auto context = osc.CreateDefaultContext();
  osc.get_input_port().FixValue(context.get(), Eigen::VectorXd::Constant(1, 7.0));
  DiscreteValues next = context->get_state().get_discrete_state();
  ASSERT_EQ(sample.discrete_update(*context, &next).severity(), EventStatus::kSucceeded);
  EXPECT_EQ(next.get_value(0)(0), 1.0);
  EXPECT_EQ(next.get_value(1)(0), 7.0);
  EXPECT_EQ(context->get_discrete_state(0)(0), 0.0);  // the update wrote `next` only

  context->SetTime(0.75);
  State state = context->get_state();
  ASSERT_EQ(osc.events()[1].unrestricted_update(*context, &state).severity(),
            EventStatus::kSucceeded);
  EXPECT_EQ(state.get_abstract_state<std::vector<double>>(0), std::vector<double>{0.75});
}

TEST(LeafSystemTest, SetDefaultStateRestoresTheDeclaredState) {
  const Oscillator osc;
  auto context = osc.CreateDefaultContext();
  context->get_mutable_continuous_state_vector()(0) = 9.0;
  context->get_mutable_discrete_state(1)(0) = 9.0;
  context->get_mutable_abstract_state<std::vector<double>>(0).push_back(9.0);
  context->get_mutable_numeric_parameter(0)(0) = 9.0;
  osc.SetDefaultState(context.get());
  EXPECT_EQ(context->get_continuous_state_vector(), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(context->get_discrete_state(1)(0), -1.0);
  EXPECT_TRUE(context->get_abstract_state<std::vector<double>>(0).empty());
  EXPECT_EQ(context->get_numeric_parameter(0)(0), 9.0);  // parameters are not state
}

TEST(LeafSystemTest, CacheEntriesArePerContext) {
  const Oscillator osc;
  auto a = osc.CreateDefaultContext();
  auto b = osc.CreateDefaultContext();
  EXPECT_EQ(osc.BumpScratch(*a), 1);
  EXPECT_EQ(osc.BumpScratch(*a), 2);
  EXPECT_EQ(osc.BumpScratch(*b), 1);
  auto c = a->Clone();
  EXPECT_EQ(osc.BumpScratch(*c), 3);
  EXPECT_EQ(osc.BumpScratch(*a), 3);
}

TEST(LeafSystemTest, DeclarationMistakesNameTheSystem) {
  class NoDerivatives final : public LeafSystem {
   public:
    NoDerivatives() { DeclareContinuousState(1); }
  };
  NoDerivatives none;
  none.set_name("none");
  auto context = none.CreateDefaultContext();
  Eigen::VectorXd xdot;
  try {
    none.CalcTimeDerivatives(*context, &xdot);
    ADD_FAILURE() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("none"));
    EXPECT_THAT(e.what(), HasSubstr("DoCalcTimeDerivatives"));
  }

  class Twice final : public LeafSystem {
   public:
    Twice() {
      DeclareContinuousState(1);
      DeclareContinuousState(2);
    }
  };
  EXPECT_THROW(Twice{}, std::logic_error);

  class BadPeriod final : public LeafSystem {
   public:
    BadPeriod() { DeclarePeriodicPublishEvent(0.0, 0.0, &BadPeriod::Publish); }
    EventStatus Publish(const Context&) const { return EventStatus::Succeeded(); }
  };
  try {
    BadPeriod bad;
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("period > 0"));
    // Named by its type: a block declares its events before it has a name. The blocks with a
    // period option (HybridPlant, NoisySensor, BlqrController, PlannerBlock) leave this check to
    // LeafSystem.
    EXPECT_THAT(e.what(), HasSubstr("BadPeriod"));
  }
}

TEST(LeafSystemTest, ContinuousStateOfAStatelessSystemIsEmpty) {
  class Stateless final : public LeafSystem {};
  const Stateless s;
  auto context = s.CreateDefaultContext();
  Eigen::VectorXd xdot = Eigen::VectorXd::Ones(3);
  s.CalcTimeDerivatives(*context, &xdot);  // no DoCalcTimeDerivatives needed
  EXPECT_EQ(xdot.size(), 0);
}

}  // namespace
}  // namespace hpomdp
