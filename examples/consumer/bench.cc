// Microbenchmarks of the user's own blocks (damped_oscillator.h) with
// hpomdp::benchmarking: one CalcTimeDerivatives of the continuous oscillator
// inside a diagram, and the periodic step of a diagram of sampled oscillators.
// Each reports heap allocations per call or step (0 is the goal).
//   consumer_bench --benchmark_min_time=0.01
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "damped_oscillator.h"
#include "hpomdp/framework/benchmarking/system_benchmark.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/framework/simulator.h"

namespace {

// A constant force u = 0.5.
class Force final : public hpomdp::LeafSystem {
 public:
  Force() { DeclareVectorOutputPort("u", 1, &Force::Calc, hpomdp::kNothingTicket); }

 private:
  void Calc(const hpomdp::Context&, Eigen::VectorXd* u) const { (*u)(0) = 0.5; }
};

void BM_OscillatorDerivatives(benchmark::State& state) {
  hpomdp::DiagramBuilder builder;
  auto* force = builder.AddNamedSystem<Force>("force");
  auto* oscillator = builder.AddNamedSystem<consumer::DampedOscillator>("oscillator", 2.0, 0.1);
  builder.Connect(*force, *oscillator);
  auto diagram = builder.Build("driven_oscillator");
  auto context = diagram->CreateDefaultContext();
  hpomdp::benchmarking::BenchmarkTimeDerivatives(state, *diagram, *oscillator, *context);
}
BENCHMARK(BM_OscillatorDerivatives);

// N sampled oscillators (period 1 ms) driven by one force.
void BM_SampledOscillatorsStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  hpomdp::DiagramBuilder builder;
  auto* force = builder.AddNamedSystem<Force>("force");
  for (int i = 0; i < n; ++i) {
    auto* oscillator = builder.AddNamedSystem<consumer::SampledOscillator>(
        "oscillator" + std::to_string(i), 2.0 + i, 0.1, 1e-3);
    builder.Connect(*force, *oscillator);
  }
  auto diagram = builder.Build("sampled_oscillators");
  hpomdp::Simulator simulator(*diagram);
  hpomdp::benchmarking::PeriodicStepOptions options;
  options.period = 1e-3;
  hpomdp::benchmarking::BenchmarkPeriodicSteps(state, &simulator, options);
}
BENCHMARK(BM_SampledOscillatorsStep)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
