// One update of the insertion scene (one paper step: 500 Bullet steps of 1 ms at the defaults),
// free and sliding along an edge, and the Bullet part alone (Reset and the same number of raw
// steps of the scratch world). `sim_per_wall` is simulated seconds per CPU second;
// `allocs_per_iter` counts heap allocations inside the timed loop
// (hpomdp/framework/benchmarking/allocation_counter.h), the input's FixValue aside.

#include <benchmark/benchmark.h>

#include "hpomdp/framework/benchmarking/allocation_counter.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {
namespace {

// Free: the gear moves back and forth in the localization plane. Sliding: it is pushed against
// the edge x = 4.5 while moving along it, up and down.
void RunUpdate(benchmark::State& state, bool sliding) {
  const InsertionScene scene;
  Simulator simulator(scene);
  Context& context = simulator.get_mutable_context();
  const double x0 = sliding ? 4.0 : 0.0;
  scene.SetGearPosition(&context, Eigen::Vector3d(x0, 0.0, -0.5));
  Eigen::VectorXd u = Eigen::Vector3d(sliding ? 1.0 : 0.5, 0.8, 0.0);
  scene.motion_input().FixValue(&context, u);
  const double period = scene.options().step_period;
  simulator.AdvanceTo(context.get_time() + period);  // warm-up: the world is built lazily
  int k = 0;
  int64_t input_allocations = 0;  // FixValue copies the value: the bench's, not the block's
  benchmarking::AllocationCounter allocations;
  for (auto _ : state) {
    u(0) = sliding ? 1.0 : ((k % 2 == 0) ? -0.5 : 0.5);
    u(1) = ((k / 4) % 2 == 0) ? -0.8 : 0.8;
    const int64_t before = allocations.count();
    scene.motion_input().FixValue(&context, u);
    input_allocations += allocations.count() - before;
    simulator.AdvanceTo(context.get_time() + period);
    benchmark::DoNotOptimize(scene.pose_output().Eval(context).data());
    ++k;
  }
  state.counters["allocs_per_iter"] = static_cast<double>(allocations.count() - input_allocations) /
                                      static_cast<double>(state.iterations());
  state.counters["sim_per_wall"] = benchmark::Counter(
      period * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contact"] = scene.contact_output().Eval(context)(0);
}

void BM_InsertionSceneUpdate_Free(benchmark::State& s) { RunUpdate(s, false); }
void BM_InsertionSceneUpdate_Sliding(benchmark::State& s) { RunUpdate(s, true); }

// Bullet alone: Reset, then as many fixed steps as one update, with the hand's force replaced by
// a constant push into the edge (sliding) or none (free).
void RunBullet(benchmark::State& state, bool sliding) {
  const InsertionScene scene;
  InsertionWorld world(scene.world_description());
  const Eigen::Vector3d tip(sliding ? 4.25 : 0.0, 0.0, -0.5);
  const Eigen::Vector3d com = tip + Eigen::Vector3d(0.0, 0.0, 0.5 * scene.options().gear_height);
  const double m = scene.options().gear_mass;
  const Eigen::Vector3d force =
      -m * scene.world_description().gravity + Eigen::Vector3d(sliding ? 126.0 : 0.0, 0.0, 0.0);
  world.Reset(com, Eigen::Vector3d(0.0, 5.0, 0.0));
  const int n = scene.internal_steps_per_update();
  benchmarking::AllocationCounter allocations;
  for (auto _ : state) {
    world.Reset(com, Eigen::Vector3d(0.0, 5.0, 0.0));
    for (int i = 0; i < n; ++i) world.Step(force);
    Eigen::Vector3d p, v;
    world.GetGear(&p, &v);
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(allocations.count()) / static_cast<double>(state.iterations());
}

void BM_InsertionBulletSteps_Free(benchmark::State& s) { RunBullet(s, false); }
void BM_InsertionBulletSteps_Sliding(benchmark::State& s) { RunBullet(s, true); }

BENCHMARK(BM_InsertionSceneUpdate_Free)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InsertionSceneUpdate_Sliding)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InsertionBulletSteps_Free)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InsertionBulletSteps_Sliding)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hpomdp

BENCHMARK_MAIN();
