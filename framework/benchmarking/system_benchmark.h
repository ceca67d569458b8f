#pragma once

#include <benchmark/benchmark.h>

#include <cstdint>

#include "hpomdp/framework/context.h"
#include "hpomdp/framework/diagram.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/framework/simulator.h"

namespace hpomdp::benchmarking {

/// Options of BenchmarkPeriodicSteps.
struct PeriodicStepOptions {
  /// Period of the system's periodic events (seconds): one simulator step each.
  double period = 1.0;
  /// Untimed steps before the timed ones (initialization, first evaluations).
  int warmup_steps = 10;
  /// Steps per benchmark iteration (one AdvanceTo over this many periods).
  int steps_per_iteration = 1000;
};

/// Times the steady-state periodic steps of the system `simulator` runs, from
/// its context's current time: `warmup_steps` untimed steps, then per
/// benchmark iteration one AdvanceTo over `steps_per_iteration` periods.
/// Counters: "per_step" (seconds per step), "allocs_per_step" (heap
/// allocations per step inside AdvanceTo, from AllocationCounter) and
/// "malloc_counted" (1 when CountsMalloc()). Stops with SkipWithError if the
/// simulation terminates. Returns the number of timed steps.
int64_t BenchmarkPeriodicSteps(benchmark::State& state, Simulator* simulator,
                               const PeriodicStepOptions& options = {});

/// Times one LeafSystem::CalcTimeDerivatives of `system` in its `context`.
/// Inputs are evaluated (and cached) once before timing, so this times the
/// block's own derivative, not what feeds it. Counters: "allocs_per_call"
/// and "malloc_counted".
void BenchmarkTimeDerivatives(benchmark::State& state, const LeafSystem& system,
                              const Context& context);

/// The same for a leaf `system` of `diagram`, found in `diagram_context`.
void BenchmarkTimeDerivatives(benchmark::State& state, const Diagram& diagram,
                              const LeafSystem& system, const Context& diagram_context);

}  // namespace hpomdp::benchmarking
