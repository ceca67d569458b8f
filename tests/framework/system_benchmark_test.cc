#include "hpomdp/framework/benchmarking/system_benchmark.h"

#include <benchmark/benchmark.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "hpomdp/framework/benchmarking/allocation_counter.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/simulator.h"
#include "tests/framework/test_systems.h"
#include "tests/systems/accumulator_loop.h"

namespace hpomdp {
namespace {

// Keeps the counters of every run, for the tests to read.
class CounterReporter final : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) errors[run.benchmark_name()] = run.error_message;
      for (const auto& [name, counter] : run.counters) {
        counters[run.benchmark_name()][name] = counter.value;
      }
    }
  }
  std::map<std::string, std::map<std::string, double>> counters;
  std::map<std::string, std::string> errors;
};

// Runs the benchmarks registered under `prefix` for 3 iterations each.
CounterReporter RunBenchmarks(const std::string& prefix) {
  CounterReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter, "^" + prefix);
  return reporter;
}

// x[k+1] = A x[k] with A x evaluated through an Eigen temporary: exactly one
// heap allocation per step.
class AllocatingStep final : public LeafSystem {
 public:
  AllocatingStep() : A_(Eigen::MatrixXd::Identity(2, 2)) {
    DeclareDiscreteState(Eigen::VectorXd::Ones(2));
    DeclarePeriodicDiscreteUpdateEvent(0.5, 0.0, &AllocatingStep::Update);
  }

 private:
  EventStatus Update(const Context& context, DiscreteValues* next) const {
    next->get_mutable_value(0) = A_ * context.get_discrete_state(0);  // no noalias(): a temporary
    return EventStatus::Succeeded();
  }
  Eigen::MatrixXd A_;
};

TEST(SystemBenchmarkTest, PeriodicStepsAreCountedAndTimedFromTheWarmUp) {
  test::AccumulatorLoop loop = test::MakeAccumulatorLoop(3, 2);
  Simulator simulator(*loop.diagram);
  int64_t steps = 0;
  benchmark::RegisterBenchmark("SystemBenchmarkTest/accumulator", [&](benchmark::State& state) {
    steps = benchmarking::BenchmarkPeriodicSteps(state, &simulator);
  })->Iterations(3);
  const CounterReporter reporter = RunBenchmarks("SystemBenchmarkTest/accumulator");
  EXPECT_TRUE(reporter.errors.empty());
  // 10 warm-up steps, then 3 iterations of 1000: the accumulator counted every update.
  EXPECT_EQ(steps, 3000);
  EXPECT_EQ(simulator.get_context().get_time(), 3010.0);
  EXPECT_EQ(loop.diagram->GetSubsystemContext(*loop.accumulator, simulator.get_context())
                .get_discrete_state(0),
            Eigen::Vector2d::Constant(3010.0));
  const auto& counters = reporter.counters.at("SystemBenchmarkTest/accumulator/iterations:3");
  EXPECT_EQ(counters.at("allocs_per_step"), 0.0);
  EXPECT_EQ(counters.at("malloc_counted"), benchmarking::CountsMalloc() ? 1.0 : 0.0);
  EXPECT_GT(counters.at("per_step"), 0.0);
}

TEST(SystemBenchmarkTest, AnAllocatingStepIsCountedOncePerStep) {
  if (!benchmarking::CountsMalloc()) GTEST_SKIP() << "Eigen's malloc is not counted here";
  const AllocatingStep system;
  Simulator simulator(system);
  benchmarking::PeriodicStepOptions options;
  options.period = 0.5;
  options.steps_per_iteration = 10;
  benchmark::RegisterBenchmark("SystemBenchmarkTest/allocating", [&](benchmark::State& state) {
    benchmarking::BenchmarkPeriodicSteps(state, &simulator, options);
  })->Iterations(3);
  const CounterReporter reporter = RunBenchmarks("SystemBenchmarkTest/allocating");
  EXPECT_EQ(simulator.get_context().get_time(), 0.5 * (10 + 30));
  EXPECT_EQ(
      reporter.counters.at("SystemBenchmarkTest/allocating/iterations:3").at("allocs_per_step"),
      1.0);
}

TEST(SystemBenchmarkTest, TimeDerivativesOfALeafInADiagram) {
  // LinearOde computes xdot = A x through an Eigen temporary: one allocation per call.
  DiagramBuilder builder;
  auto* ode = builder.AddNamedSystem<test::LinearOde>("ode", Eigen::MatrixXd::Identity(2, 2),
                                                      Eigen::Vector2d(1.0, 2.0));
  auto diagram = builder.Build("d");
  auto context = diagram->CreateDefaultContext();
  benchmark::RegisterBenchmark("SystemBenchmarkTest/derivatives", [&](benchmark::State& state) {
    benchmarking::BenchmarkTimeDerivatives(state, *diagram, *ode, *context);
  })->Iterations(5);
  const CounterReporter reporter = RunBenchmarks("SystemBenchmarkTest/derivatives");
  EXPECT_TRUE(reporter.errors.empty());
  const auto& counters = reporter.counters.at("SystemBenchmarkTest/derivatives/iterations:5");
  EXPECT_EQ(counters.at("allocs_per_call"), benchmarking::CountsMalloc() ? 1.0 : 0.0);
}

TEST(SystemBenchmarkTest, BadOptionsAreRejected) {
  test::AccumulatorLoop loop = test::MakeAccumulatorLoop(0, 1);
  Simulator simulator(*loop.diagram);
  bool threw = false;
  benchmarking::PeriodicStepOptions options;
  options.period = 0.0;
  benchmark::RegisterBenchmark("SystemBenchmarkTest/bad", [&](benchmark::State& state) {
    try {
      benchmarking::BenchmarkPeriodicSteps(state, &simulator, options);
    } catch (const std::invalid_argument&) {
      threw = true;
      state.SkipWithError("rejected");
    }
  })->Iterations(1);
  RunBenchmarks("SystemBenchmarkTest/bad");
  EXPECT_TRUE(threw);
}

}  // namespace
}  // namespace hpomdp
