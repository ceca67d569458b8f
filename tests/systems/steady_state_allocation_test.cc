// Counts heap allocations in the framework's steady-state simulation step.
// A count, not a timing: deterministic for a given build.

#include <gtest/gtest.h>

#include <memory>

#include "hpomdp/framework/benchmarking/allocation_counter.h"
#include "hpomdp/framework/simulator.h"
#include "tests/systems/accumulator_loop.h"

namespace hpomdp {
namespace {

class SteadyStateAllocationTest : public ::testing::TestWithParam<int> {};

TEST_P(SteadyStateAllocationTest, ThousandDiscreteStepsAllocateNothing) {
  const int num_pass_through = GetParam();
  test::AccumulatorLoop loop = test::MakeAccumulatorLoop(num_pass_through, 3);
  Simulator simulator(*loop.diagram);
  simulator.AdvanceTo(10.0);  // warm-up: initialization and first steps
  int64_t allocations = 0;
  {
    benchmarking::AllocationCounter counter;
    simulator.AdvanceTo(1010.0);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0) << "over 1000 steady-state steps";
  EXPECT_EQ(simulator.num_steps_taken(), 1010);
  // The loop computed what it should: updates at t = 0, ..., 1009 counted up.
  const Context& context =
      loop.diagram->GetSubsystemContext(*loop.accumulator, simulator.get_context());
  EXPECT_EQ(context.get_discrete_state(0), Eigen::Vector3d::Constant(1010.0));
}

INSTANTIATE_TEST_SUITE_P(ChainLengths, SteadyStateAllocationTest, ::testing::Values(0, 1, 5, 20));

TEST(AllocationCounterTest, CountsOperatorNewAndEigenAllocations) {
  // The counter itself must see allocations, or the test above proves nothing.
  int64_t allocations = 0;
  {
    benchmarking::AllocationCounter counter;
    auto p = std::make_unique<int>(3);
    allocations = counter.count();
    EXPECT_EQ(*p, 3);
  }
  EXPECT_EQ(allocations, 1);
  if (!benchmarking::CountsMalloc()) {
    GTEST_SKIP() << "malloc is not counted in this build (AddressSanitizer or not glibc); "
                    "Eigen's allocations are invisible to the steady-state test here";
  }
  {
    benchmarking::AllocationCounter counter;
    Eigen::VectorXd v(1000);  // Eigen allocates with std::malloc
    v.setZero();
    allocations = counter.count();
    EXPECT_EQ(v.size(), 1000);
  }
  EXPECT_EQ(allocations, 1);
}

}  // namespace
}  // namespace hpomdp
