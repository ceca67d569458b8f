#include "hpomdp/framework/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/framework/vector_log_sink.h"
#include "hpomdp/systems/bouncing_ball.h"
#include "tests/framework/test_systems.h"

namespace hpomdp {
namespace {

// Closed form, written here independently of the block: dropped from h with
// zero speed, first impact at t1 = sqrt(2h/g) with speed g t1; after bounce j
// the flight lasts 2 e^j t1.
std::vector<double> AnalyticBounceTimes(double h, double e, double g, int count) {
  std::vector<double> times;
  const double t1 = std::sqrt(2.0 * h / g);
  double t = t1;
  for (int k = 0; k < count; ++k) {
    times.push_back(t);
    t += 2.0 * std::pow(e, k + 1) * t1;
  }
  return times;
}

double MaxBounceError(IntegratorType type, double fixed_step, double* first = nullptr) {
  BouncingBall ball(1.0, 0.8);
  SimulatorConfig config;
  config.integrator = type;
  config.fixed_step_size = fixed_step;
  Simulator simulator(ball, nullptr, config);
  const auto expected = AnalyticBounceTimes(1.0, 0.8, 9.81, 10);
  simulator.AdvanceTo(expected.back() + 0.2);
  const auto& got = ball.impact_times(simulator.get_context());
  EXPECT_GE(got.size(), 10u);
  double worst = 0;
  if (first != nullptr && !got.empty()) *first = std::abs(got[0] - expected[0]);
  for (int k = 0; k < 10 && k < static_cast<int>(got.size()); ++k) {
    worst = std::max(worst, std::abs(got[k] - expected[k]));
  }
  return worst;
}

TEST(SimulatorTest, BouncingBallCvodeMatchesClosedForm) {
  EXPECT_LT(MaxBounceError(IntegratorType::kCvodeBdf, 0), 1e-8);
  EXPECT_LT(MaxBounceError(IntegratorType::kCvodeAdams, 0), 1e-8);
}

TEST(SimulatorTest, BouncingBallFixedStepIsLateByUpToAStep) {
  // The fixed-step integrator reports a crossing at the end of the step in
  // which it happened: the error is of the order of the step, far worse than
  // CVODE's located roots. This documents the difference.
  // Each late bounce also delays the ones after it.
  const double h = 1e-3;
  double first = 0;
  const double error = MaxBounceError(IntegratorType::kRungeKutta4, h, &first);
  EXPECT_GT(first, 0.0);
  EXPECT_LE(first, h);
  EXPECT_GT(error, 1e-5);
  EXPECT_LT(error, 50 * h);
  EXPECT_GT(error, 100 * MaxBounceError(IntegratorType::kCvodeBdf, 0));
}

TEST(SimulatorTest, LinearSystemMatchesMatrixExponential) {
  Eigen::Matrix3d A;
  A << -0.3, 1.0, 0.0, -2.0, -0.3, 0.5, 0.0, -0.5, -1.0;
  const Eigen::Vector3d x0(1.0, -0.5, 2.0);
  const Eigen::Vector3d expected = (A * 10.0).exp() * x0;
  for (IntegratorType type : {IntegratorType::kCvodeBdf, IntegratorType::kCvodeAdams}) {
    test::LinearOde ode(A, x0);
    SimulatorConfig config;
    config.integrator = type;
    config.relative_tolerance = 1e-12;
    config.absolute_tolerance = 1e-14;
    Simulator simulator(ode, nullptr, config);
    simulator.AdvanceTo(10.0);
    const Eigen::VectorXd x = simulator.get_context().get_continuous_state_vector();
    EXPECT_LT((x - expected).norm() / expected.norm(), 1e-8);
    EXPECT_EQ(simulator.get_context().get_time(), 10.0);
  }
}

// Counts its periodic updates and the worst |t - k * period|.
class PeriodicCounter final : public LeafSystem {
 public:
  explicit PeriodicCounter(double period) : period_(period) {
    DeclareDiscreteState(Eigen::Vector2d::Zero());  // [count, max time error]
    DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &PeriodicCounter::Update);
  }

 private:
  EventStatus Update(const Context& context, DiscreteValues* next) const {
    const Eigen::VectorXd& x = context.get_discrete_state(0);
    const double expected = x(0) * period_;  // k * period, from the integer k
    Eigen::VectorXd& out = next->get_mutable_value(0);
    out(0) = x(0) + 1;
    out(1) = std::max(x(1), std::abs(context.get_time() - expected));
    return EventStatus::Succeeded();
  }
  double period_;
};

TEST(SimulatorTest, PeriodicEventsDoNotDrift) {
  PeriodicCounter counter(0.1);
  Simulator simulator(counter);
  simulator.AdvanceTo(1e4);
  const Eigen::VectorXd& x = simulator.get_context().get_discrete_state(0);
  // Events at 0, 0.1, ..., 9999.9: the one at exactly 1e4 is due at the
  // start of the next step and has not happened yet.
  EXPECT_EQ(x(0), 1e5);
  EXPECT_EQ(x(1), 0.0);
  EXPECT_EQ(simulator.get_context().get_time(), 1e4);
}

// Records the order in which its handlers run.
class OrderRecorder final : public LeafSystem {
 public:
  OrderRecorder() {
    DeclareContinuousState(Eigen::VectorXd::Ones(1));
    DeclareDiscreteState(1);
    log_ = DeclareCacheEntry(std::string());
    DeclarePeriodicUnrestrictedUpdateEvent(1.0, 0.0, &OrderRecorder::Unrestricted);
    DeclarePeriodicDiscreteUpdateEvent(1.0, 0.0, &OrderRecorder::Discrete);
    DeclarePeriodicPublishEvent(1.0, 0.0, &OrderRecorder::Publish);
  }
  std::string& log(const Context& context) const {
    return get_mutable_cache_value<std::string>(context, log_);
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    (*xdot)(0) = -context.get_continuous_state_vector()(0);
  }
  EventStatus Unrestricted(const Context& context, State*) const {
    log(context) += "U";
    return EventStatus::Succeeded();
  }
  EventStatus Discrete(const Context& context, DiscreteValues*) const {
    log(context) += "D";
    return EventStatus::Succeeded();
  }
  EventStatus Publish(const Context& context) const {
    log(context) += "P";
    return EventStatus::Succeeded();
  }
  int log_ = 0;
};

TEST(SimulatorTest, EventOrderWithinAStep) {
  OrderRecorder recorder;
  Simulator simulator(recorder);
  simulator.set_monitor([&](const Context& context) {
    recorder.log(context) += "M|";
    return EventStatus::Succeeded();
  });
  simulator.Initialize();
  simulator.AdvanceTo(2.0);
  // Initialize publishes the t = 0 event; each step then runs the updates
  // due at its start, integrates, publishes and calls the monitor.
  EXPECT_EQ(recorder.log(simulator.get_context()), "PM|UDPM|UDPM|");
}

TEST(SimulatorTest, MonitorTerminatesCleanly) {
  BouncingBall ball(1.0, 0.5);
  Simulator simulator(ball);
  simulator.set_monitor([&](const Context& context) {
    if (ball.impact_times(context).size() >= 2) {
      return EventStatus::ReachedTermination("two bounces");
    }
    return EventStatus::DidNothing();
  });
  const SimulatorStatus status = simulator.AdvanceTo(100.0);
  EXPECT_TRUE(status.reached_termination());
  EXPECT_EQ(status.message, "two bounces");
  EXPECT_LT(status.time, 100.0);
  // The termination is sticky.
  EXPECT_TRUE(simulator.AdvanceTo(200.0).reached_termination());
}

TEST(SimulatorTest, MonitorFailureThrows) {
  test::LinearOde ode(-Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Ones(1));
  Simulator simulator(ode);
  simulator.set_monitor([](const Context& context) {
    return context.get_time() > 0.5 ? EventStatus::Failed("too late") : EventStatus::DidNothing();
  });
  SimulatorConfig config;
  try {
    simulator.AdvanceTo(1.0);
    FAIL() << "expected a failure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("too late"), std::string::npos);
  }
}

TEST(SimulatorTest, VectorLogSinkRecordsEveryStepOfADiagram) {
  DiagramBuilder builder;
  Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(1, 1);
  auto* ode = builder.AddNamedSystem<test::LinearOde>("ode", A, Eigen::VectorXd::Ones(1));
  auto* sink = LogVectorOutput(ode->get_output_port(), &builder, 0.25);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const auto& log = sink->GetLog(diagram->GetSubsystemContext(*sink, simulator.get_context()));
  ASSERT_EQ(log.num_samples(), 5);  // 0, 0.25, 0.5, 0.75, 1.0
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(log.times[i], 0.25 * i);
    EXPECT_NEAR(log.values[i](0), std::exp(-0.25 * i), 1e-8);
  }
}

TEST(SimulatorTest, PerStepLogRecordsEachStepOnce) {
  // A per-step log records at initialization and after each step, once each.
  test::LinearOde ode(-Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Ones(1));
  DiagramBuilder builder;
  auto* sys = builder.AddNamedSystem<test::LinearOde>("ode", -Eigen::MatrixXd::Identity(1, 1),
                                                      Eigen::VectorXd::Ones(1));
  auto* sink = LogVectorOutput(sys->get_output_port(), &builder);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.Initialize();
  const auto& log = sink->GetLog(diagram->GetSubsystemContext(*sink, simulator.get_context()));
  EXPECT_EQ(log.num_samples(), 1);
  simulator.AdvanceTo(1.0);  // no timed events: one step
  EXPECT_EQ(log.num_samples(), 2);
  EXPECT_EQ(log.times.back(), 1.0);
}

// x <- x + 1 at t = 0, 1, 2, ...; a witness on x - 2.5 records when it fires,
// and an update asks to terminate once x reaches 5.
class DiscreteCounter final : public LeafSystem {
 public:
  DiscreteCounter() {
    DeclareDiscreteState(Eigen::VectorXd::Zero(1));
    DeclarePeriodicDiscreteUpdateEvent(1.0, 0.0, &DiscreteCounter::Count);
    crossing_ = MakeWitnessFunction("x reaches 2.5", WitnessDirection::kNegativeThenNonNegative,
                                    &DiscreteCounter::Witness, &DiscreteCounter::Record);
    log_ = DeclareCacheEntry(std::vector<double>{});
  }
  const std::vector<double>& fired(const Context& context) const {
    return get_mutable_cache_value<std::vector<double>>(context, log_);
  }

 private:
  EventStatus Count(const Context& context, DiscreteValues* next) const {
    const double x = context.get_discrete_state(0)(0);
    if (x >= 5) return EventStatus::ReachedTermination("x reached 5");
    next->get_mutable_value(0)(0) = x + 1;
    return EventStatus::Succeeded();
  }
  void DoGetWitnessFunctions(const Context&,
                             std::vector<const WitnessFunction*>* w) const override {
    w->push_back(crossing_.get());
  }
  double Witness(const Context& context) const { return context.get_discrete_state(0)(0) - 2.5; }
  EventStatus Record(const Context& context) const {
    get_mutable_cache_value<std::vector<double>>(context, log_).push_back(context.get_time());
    return EventStatus::Succeeded();
  }
  std::unique_ptr<WitnessFunction> crossing_;
  int log_ = 0;
};

TEST(SimulatorTest, DiscreteUpdatesTriggerWitnessesAtTheirTime) {
  DiscreteCounter counter;
  Simulator simulator(counter);
  simulator.AdvanceTo(3.5);
  // x becomes 3 by the update at t = 2 (x: 1 at t=0, 2 at t=1, 3 at t=2).
  ASSERT_EQ(counter.fired(simulator.get_context()).size(), 1u);
  EXPECT_EQ(counter.fired(simulator.get_context())[0], 2.0);
}

TEST(SimulatorTest, TerminationFromAnUpdateEndsTheRunAtItsTime) {
  DiscreteCounter counter;
  Simulator simulator(counter);
  const SimulatorStatus status = simulator.AdvanceTo(100.0);
  ASSERT_TRUE(status.reached_termination());
  EXPECT_EQ(status.time, 5.0);  // x = 5 after the update at t = 4; the one at t = 5 stops
  EXPECT_EQ(status.message, "x reached 5");
  EXPECT_EQ(simulator.get_context().get_time(), 5.0);
}

TEST(SimulatorTest, AdvanceBackwardsIsAnError) {
  test::LinearOde ode(-Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Ones(1));
  Simulator simulator(ode);
  simulator.AdvanceTo(1.0);
  EXPECT_THROW(simulator.AdvanceTo(0.5), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
