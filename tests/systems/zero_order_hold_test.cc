#include "hpomdp/systems/zero_order_hold.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/framework/vector_log_sink.h"
#include "hpomdp/systems/adder.h"
#include "hpomdp/systems/constant_vector_source.h"
#include "hpomdp/systems/gain.h"
#include "hpomdp/systems/pass_through.h"

namespace hpomdp {
namespace {

// y = t, from the context's time alone.
class TimeSource final : public LeafSystem {
 public:
  TimeSource() { DeclareVectorOutputPort("t", 1, &TimeSource::Calc, kTimeTicket); }

 private:
  void Calc(const Context& context, Eigen::VectorXd* y) const { (*y)(0) = context.get_time(); }
};

// x' = 1 from x(0) = 0, so x(t) = t; output y = x.
class Ramp final : public LeafSystem {
 public:
  Ramp() {
    DeclareContinuousState(1);
    DeclareVectorOutputPort("x", 1, &Ramp::Calc, kContinuousStateTicket);
  }

 private:
  void DoCalcTimeDerivatives(const Context&, Eigen::VectorXd* xdot) const override {
    (*xdot)(0) = 1.0;
  }
  void Calc(const Context& context, Eigen::VectorXd* y) const {
    *y = context.get_continuous_state_vector();
  }
};

TEST(ZeroOrderHoldTest, HoldsTheSampleBetweenUpdates) {
  const ZeroOrderHold zoh(0.5, 2);
  EXPECT_FALSE(zoh.HasDirectFeedthrough(0, 0));
  auto context = zoh.CreateDefaultContext();
  zoh.input().FixValue(context.get(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(zoh.output().Eval(*context), Eigen::Vector2d::Zero());  // initial held value
  zoh.SetHeldValue(context.get(), Eigen::Vector2d(-1.0, 3.0));
  EXPECT_EQ(zoh.output().Eval(*context), Eigen::Vector2d(-1.0, 3.0));
  EXPECT_THROW(zoh.SetHeldValue(context.get(), Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(ZeroOrderHoldTest, SamplesAtExactlyKTimesPeriodWithoutDrift) {
  DiagramBuilder builder;
  auto* clock = builder.AddNamedSystem<TimeSource>("clock");
  const double period = 0.1;
  auto* zoh = builder.AddNamedSystem<ZeroOrderHold>("zoh", period, 1);
  builder.Connect(*clock, *zoh);
  auto* logger = LogVectorOutput(zoh->output(), &builder, period);
  auto diagram = builder.Build("sampled_clock");
  Simulator simulator(*diagram);
  const int steps = 1000;
  simulator.AdvanceTo(steps * period);
  const VectorLog& log =
      logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  // A periodic publish with the hold's period records at t = 0 and at the end
  // of every step; every step ends at a sample time k * period.
  ASSERT_EQ(log.num_samples(), steps + 1);
  EXPECT_EQ(log.values[0](0), 0.0);
  for (int k = 1; k <= steps; ++k) {
    // Sample times are computed as k * period, never accumulated: exact.
    EXPECT_EQ(log.times[k], static_cast<double>(k) * period) << "k = " << k;
    // The sample taken at the start of the step (t = (k - 1) * period).
    EXPECT_EQ(log.values[k](0), static_cast<double>(k - 1) * period) << "k = " << k;
  }
  EXPECT_EQ(simulator.num_discrete_updates(), steps);  // t = 0, ..., (steps - 1) * period
}

TEST(ZeroOrderHoldTest, SamplesAContinuousSignalAtOffsetPlusKPeriods) {
  DiagramBuilder builder;
  auto* ramp = builder.AddNamedSystem<Ramp>("ramp");
  auto* zoh = builder.AddNamedSystem<ZeroOrderHold>("zoh", 0.25, 1, 0.1);
  builder.Connect(*ramp, *zoh);
  auto diagram = builder.Build("sampled_ramp");
  Simulator simulator(*diagram);
  for (int k = 0; k < 12; ++k) {
    // Just after the sample at 0.1 + k * 0.25 the hold shows x(0.1 + k 0.25).
    const double t_sample = 0.1 + static_cast<double>(k) * 0.25;
    simulator.AdvanceTo(t_sample + 0.125);
    const Context& zoh_context = diagram->GetSubsystemContext(*zoh, simulator.get_context());
    EXPECT_NEAR(zoh->output().Eval(zoh_context)(0), t_sample, 1e-9) << "k = " << k;
  }
  EXPECT_EQ(simulator.num_discrete_updates(), 12);
}

TEST(ZeroOrderHoldTest, HoldInAFeedbackLoopIsNotAnAlgebraicLoop) {
  // x[k+1] = 0.5 x[k] + 1, x[0] = 0, so x[k] = 2 (1 - 0.5^k).
  DiagramBuilder builder;
  auto* one = builder.AddNamedSystem<ConstantVectorSource>("one", Eigen::VectorXd::Ones(1));
  auto* adder = builder.AddNamedSystem<Adder>("adder", 2, 1);
  auto* half = builder.AddNamedSystem<Gain>("half", 0.5, 1);
  auto* pass = builder.AddNamedSystem<PassThrough>("pass", 1);
  auto* zoh = builder.AddNamedSystem<ZeroOrderHold>("zoh", 0.1, 1);
  builder.Connect(zoh->output(), half->input());
  builder.Connect(half->output(), adder->get_input_port(0));
  builder.Connect(one->output(), adder->get_input_port(1));
  builder.Connect(adder->output(), pass->input());
  builder.Connect(pass->output(), zoh->input());
  auto diagram = builder.Build("loop");  // must not throw
  Simulator simulator(*diagram);
  for (int k = 1; k <= 10; ++k) {
    simulator.AdvanceTo(static_cast<double>(k) * 0.1);
    // Updates at 0, 0.1, ..., (k - 1) 0.1 have happened: k of them.
    const Context& zoh_context = diagram->GetSubsystemContext(*zoh, simulator.get_context());
    EXPECT_DOUBLE_EQ(zoh->output().Eval(zoh_context)(0), 2.0 * (1.0 - std::pow(0.5, k)))
        << "k = " << k;
  }
}

TEST(ZeroOrderHoldTest, BadArgumentsThrow) {
  EXPECT_THROW(ZeroOrderHold(0.0, 1), std::invalid_argument);
  EXPECT_THROW(ZeroOrderHold(-1.0, 1), std::invalid_argument);
  EXPECT_THROW(ZeroOrderHold(std::nan(""), 1), std::invalid_argument);
  EXPECT_THROW(ZeroOrderHold(0.1, 0), std::invalid_argument);
  EXPECT_THROW(ZeroOrderHold(0.1, 1, -0.5), std::invalid_argument);
  try {
    ZeroOrderHold(0.0, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ZeroOrderHold"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'period'"), std::string::npos);
  }
}

}  // namespace
}  // namespace hpomdp
