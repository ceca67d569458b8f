#include "hpomdp/framework/benchmarking/system_benchmark.h"

#include <Eigen/Dense>
#include <stdexcept>

#include "hpomdp/framework/benchmarking/allocation_counter.h"

namespace hpomdp::benchmarking {

int64_t BenchmarkPeriodicSteps(benchmark::State& state, Simulator* simulator,
                               const PeriodicStepOptions& options) {
  if (!(options.period > 0) || options.warmup_steps < 0 || options.steps_per_iteration < 1) {
    throw std::invalid_argument(
        "BenchmarkPeriodicSteps: period must be > 0, warmup_steps >= 0 and "
        "steps_per_iteration >= 1");
  }
  const double start = simulator->get_context().get_time() + options.warmup_steps * options.period;
  if (simulator->AdvanceTo(start).reached_termination()) {
    state.SkipWithError("the simulation terminated during the warm-up");
    return 0;
  }
  const double span = options.steps_per_iteration * options.period;
  int64_t iterations = 0;
  AllocationCounter allocations;
  allocations.Pause();
  for (auto _ : state) {
    ++iterations;
    const double t = start + static_cast<double>(iterations) * span;
    allocations.Resume();
    const bool terminated = simulator->AdvanceTo(t).reached_termination();
    allocations.Pause();
    if (terminated) {
      state.SkipWithError("the simulation terminated while timed");
      break;
    }
  }
  const double steps = static_cast<double>(iterations) * options.steps_per_iteration;
  using benchmark::Counter;
  state.counters["per_step"] = Counter(steps, Counter::kIsRate | Counter::kInvert);
  state.counters["allocs_per_step"] =
      steps > 0 ? static_cast<double>(allocations.count()) / steps : 0.0;
  state.counters["malloc_counted"] = CountsMalloc() ? 1 : 0;
  return static_cast<int64_t>(steps);
}

void BenchmarkTimeDerivatives(benchmark::State& state, const LeafSystem& system,
                              const Context& context) {
  system.ValidateContext(context);
  Eigen::VectorXd derivatives(system.num_continuous_states());
  system.CalcTimeDerivatives(context, &derivatives);  // warm-up: inputs evaluated and cached
  int64_t calls = 0;
  AllocationCounter allocations;
  allocations.Pause();
  for (auto _ : state) {
    allocations.Resume();
    system.CalcTimeDerivatives(context, &derivatives);
    allocations.Pause();
    benchmark::DoNotOptimize(derivatives.data());
    benchmark::ClobberMemory();
    ++calls;
  }
  state.counters["allocs_per_call"] =
      calls > 0 ? static_cast<double>(allocations.count()) / static_cast<double>(calls) : 0.0;
  state.counters["malloc_counted"] = CountsMalloc() ? 1 : 0;
}

void BenchmarkTimeDerivatives(benchmark::State& state, const Diagram& diagram,
                              const LeafSystem& system, const Context& diagram_context) {
  BenchmarkTimeDerivatives(state, system, diagram.GetSubsystemContext(system, diagram_context));
}

}  // namespace hpomdp::benchmarking
