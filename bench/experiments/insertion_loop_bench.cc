// One insertion run end to end (localization closed loop with the direct or the hierarchical
// planner, then the insertion) against the Bullet scene's share of it: after each run the same
// hand motions are replayed on a scene alone from the same start, which gives the same Bullet
// updates. Counters, from this thread's CPU time (the machine may be shared; the reported Time is
// the run's wall time): `bullet_share`, the replay's CPU time over the run's; `sim_per_cpu`,
// simulated seconds (steps times the step) per CPU second of the run; `sim_per_wall` the same per
// wall second; `steps`, `seated`.

#include <benchmark/benchmark.h>

#include <chrono>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/insertion_plant_kind.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/episode.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/framework/thread_cpu_time.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/insertion_plant_format.h"

namespace hpomdp {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The scene alone, driven by the run's recorded motions.
void Replay(const ClosedLoop& loop, const EpisodeResult& run) {
  const InsertionScene& scene = InsertionPlantKind::Scene(loop.plant);
  Simulator simulator(scene);
  Context& context = simulator.get_mutable_context();
  scene.SetGearPosition(&context, scene.options().initial_position);
  for (std::size_t k = 1; k < run.trajectory.size(); ++k) {
    const Eigen::Vector3d motion = InsertionStepValues::Of(run.trajectory[k]).motion;
    scene.motion_input().FixValue(&context, Eigen::VectorXd(motion));
    simulator.AdvanceTo(context.get_time() + loop.period);
  }
  benchmark::DoNotOptimize(scene.pose_output().Eval(context).data());
}

void RunInsertion(benchmark::State& state, bool hierarchical) {
  const Scenario s = MakeScenario("insertion");
  std::shared_ptr<const BeliefPlanner> planner;
  if (hierarchical) {
    planner = MakeHierarchicalPlanner(s);
  } else {
    planner = MakeDirectPlanner(s);
  }
  const ClosedLoop loop = BuildClosedLoop(s, planner);
  double run_time = 0.0, run_cpu = 0.0, bullet_cpu = 0.0, simulated = 0.0;
  int seated = 0, steps = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const double c0 = ThreadCpuSeconds();
    const EpisodeResult run = RunEpisode(s, loop, seed++);
    const double c1 = ThreadCpuSeconds();
    const Clock::time_point t1 = Clock::now();
    Replay(loop, run);
    const double c2 = ThreadCpuSeconds();
    state.SetIterationTime(Seconds(t0, t1));
    run_time += Seconds(t0, t1);
    run_cpu += c1 - c0;
    bullet_cpu += c2 - c1;
    simulated += run.steps * loop.period;
    seated += run.success ? 1 : 0;
    steps += run.steps;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["bullet_share"] = bullet_cpu / run_cpu;
  state.counters["sim_per_cpu"] = simulated / run_cpu;
  state.counters["sim_per_wall"] = simulated / run_time;
  state.counters["steps"] = steps / n;
  state.counters["seated"] = seated / n;
}

void BM_InsertionRun_Direct(benchmark::State& s) { RunInsertion(s, false); }
void BM_InsertionRun_Hierarchical(benchmark::State& s) { RunInsertion(s, true); }

BENCHMARK(BM_InsertionRun_Direct)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_InsertionRun_Hierarchical)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace hpomdp

BENCHMARK_MAIN();
