// Framework overhead: the cost of one periodic discrete step of a diagram of
// trivial blocks, of a CVODE simulation with witness-located events, and of one
// CalcTimeDerivatives.
//
//   build-sys/bench/framework/framework_bench

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "hpomdp/framework/benchmarking/system_benchmark.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/framework/simulator.h"
#include "tests/systems/accumulator_loop.h"

namespace hpomdp {
namespace {

// 1. An accumulator x[k+1] = u[k] + 1 fed back through a chain of N
// PassThrough blocks (period 1, so one simulator step per unit of time), timed
// by hpomdp::benchmarking. Counters: time per step, time per block per step
// (N + 1 blocks), heap allocations per step in the timed steady-state steps.
void BM_DiscreteStep(benchmark::State& state) {
  const int num_pass_through = static_cast<int>(state.range(0));
  const int size = static_cast<int>(state.range(1));
  test::AccumulatorLoop loop = test::MakeAccumulatorLoop(num_pass_through, size);
  Simulator simulator(*loop.diagram);
  const int64_t steps = benchmarking::BenchmarkPeriodicSteps(state, &simulator);
  // The loop computes what it should: x counts the updates, one per step.
  const Context& context =
      loop.diagram->GetSubsystemContext(*loop.accumulator, simulator.get_context());
  if (context.get_discrete_state(0)(0) != simulator.get_context().get_time()) {
    state.SkipWithError("accumulator count is wrong");
  }
  using benchmark::Counter;
  state.counters["per_block_step"] = Counter(static_cast<double>(steps) * (num_pass_through + 1),
                                             Counter::kIsRate | Counter::kInvert);
}
BENCHMARK(BM_DiscreteStep)
    ->ArgNames({"N", "size"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({5, 1})
    ->Args({20, 1})
    ->Args({20, 8})
    ->Unit(benchmark::kMicrosecond);

// 2. A ball dropped from 1 m: continuous state [height, velocity], gravity
// 9.81, a witness on the height (positive-then-nonpositive) whose reset sets
// v <- -e v with e = 0.8. Discrete state: [bounces, time of the last bounce].
class BouncingBall final : public LeafSystem {
 public:
  static constexpr double kGravity = 9.81;
  static constexpr double kRestitution = 0.8;

  explicit BouncingBall(double height) {
    DeclareContinuousState(Eigen::Vector2d(height, 0.0));
    DeclareDiscreteState(Eigen::Vector2d::Zero());
    touchdown_ = MakeWitnessFunction("touchdown", WitnessDirection::kPositiveThenNonPositive,
                                     &BouncingBall::Height, &BouncingBall::Bounce);
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    (*xdot)(0) = context.get_continuous_state_vector()(1);
    (*xdot)(1) = -kGravity;
  }
  void DoGetWitnessFunctions(const Context&,
                             std::vector<const WitnessFunction*>* witnesses) const override {
    witnesses->push_back(touchdown_.get());
  }
  double Height(const Context& context) const { return context.get_continuous_state_vector()(0); }
  EventStatus Bounce(const Context& context, State* state) const {
    Eigen::VectorXd& x = state->get_mutable_continuous_state();
    x(0) = 0.0;
    x(1) = -kRestitution * x(1);
    Eigen::VectorXd& bounces = state->get_mutable_discrete_state(0);
    bounces(0) += 1.0;
    bounces(1) = context.get_time();
    return EventStatus::Succeeded();
  }

  std::unique_ptr<WitnessFunction> touchdown_;
};

void BM_BouncingBallTenBounces(benchmark::State& state) {
  const double h0 = 1.0;
  const double e = BouncingBall::kRestitution;
  // Closed form: first impact at t1 = sqrt(2 h0 / g); flight k (after impact
  // k) lasts 2 e^k t1, so t_k = t1 (1 + 2 sum_{j=1}^{k-1} e^j).
  const double t1 = std::sqrt(2.0 * h0 / BouncingBall::kGravity);
  const double t10 = t1 * (1.0 + 2.0 * (e - std::pow(e, 10)) / (1.0 - e));
  const double t_end = t10 + std::pow(e, 10) * t1;  // the apex after bounce 10
  const BouncingBall ball(h0);
  double bounces = 0.0;
  double last_bounce = 0.0;
  int64_t steps = 0;
  for (auto _ : state) {
    Simulator simulator(ball);
    simulator.AdvanceTo(t_end);
    const Eigen::VectorXd& d = simulator.get_context().get_discrete_state(0);
    bounces = d(0);
    last_bounce = d(1);
    steps = simulator.num_steps_taken();
  }
  if (bounces != 10.0) state.SkipWithError("expected 10 bounces");
  state.counters["bounces"] = bounces;
  state.counters["t10_error"] = std::abs(last_bounce - t10);
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_BouncingBallTenBounces)->Unit(benchmark::kMicrosecond);

// 3. One CalcTimeDerivatives of the ball (the framework's overhead around a
// two-line derivative), with its allocations per call.
void BM_BouncingBallDerivatives(benchmark::State& state) {
  const BouncingBall ball(1.0);
  const std::unique_ptr<Context> context = ball.CreateDefaultContext();
  benchmarking::BenchmarkTimeDerivatives(state, ball, *context);
}
BENCHMARK(BM_BouncingBallDerivatives);

}  // namespace
}  // namespace hpomdp

BENCHMARK_MAIN();
