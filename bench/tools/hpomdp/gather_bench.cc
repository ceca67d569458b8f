// The gather of `mpirun -n K hpomdp run` (docs/scaling.md): rank 0 receives the other ranks'
// finished runs and writes every run's CSV log. Runs under mpirun (rank 1 and up only send):
//   mpirun -n 2 build/release/bench/diagrams/gather_bench
// Each "run" is the same real walled run (direct planner, seed 1, run 0; its record and CSV
// log, made once before the benchmarks) under N different run indices, so that only the gather
// is timed: DistributedRuns::Run with no episode to compute, rank r emitting its runs i % K == r
// at once. Iterations are fixed so that every rank makes the same calls.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/scenario/scenario_file.h"
#include "tools/hpomdp/distributed_runs.h"
#include "tools/hpomdp/output_folder.h"
#include "tools/hpomdp/run_distribution.h"
#include "tools/hpomdp/run_message.h"

namespace hpomdp {
namespace {

RunDistribution* g_distribution = nullptr;
const RunMessage* g_run = nullptr;

RunMessage OneRealRun() {
  const Scenario scenario = ResolveScenario("walled");
  ExperimentOptions options;
  options.runs = 1;
  PlannerRuns runs = RunPlanner(scenario, MakeDirectPlanner(scenario), options);
  const EpisodeResult& r = runs.runs.at(0);
  return {0, RecordFields(r), TrajectoryCsv(scenario, r), ""};
}

void BM_Gather(benchmark::State& state) {
  const int runs = static_cast<int>(state.range(0));
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "hpomdp_gather_bench";
  std::optional<OutputFolder> folder;
  if (g_distribution->rank() == 0) folder.emplace(OutputFolder::Prepare(out, true));
  const RankRuns emit_all = [](const ExperimentOptions& options, const EmitRun& emit) {
    PlannerRuns own;
    for (int i : RunsOfRank(options.runs, options.rank, options.ranks)) {
      RunMessage m = *g_run;
      m.record.run = i;
      emit(std::move(m));
    }
    return own;
  };
  const WriteRun write = [&folder](const RunMessage& m) {
    folder->Write("direct_run" + std::to_string(m.record.run) + ".csv", m.csv);
  };
  // One experiment of as many "planners" as iterations: a rank may start the next before rank 0
  // is done with this one, and a planner's index tells their runs apart.
  DistributedRuns distributed(g_distribution, nullptr);
  int index = 0;
  for (auto _ : state) {
    ExperimentOptions options;
    options.runs = runs;
    benchmark::DoNotOptimize(distributed.Run(index++, "direct", options, emit_all, write));
  }
  const GatherStats& total = distributed.gather();
  const double n = static_cast<double>(state.iterations());
  state.counters["received"] = total.messages / n;
  state.counters["received_MB"] = total.bytes / n / 1e6;
  state.counters["handling_s"] = total.seconds / n;
  state.counters["per_run_s"] = benchmark::Counter(
      static_cast<double>(runs) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Gather)->Arg(40)->Arg(400)->Arg(4000)->Iterations(5)->UseRealTime()->Unit(
    benchmark::kMillisecond);

}  // namespace
}  // namespace hpomdp

int main(int argc, char** argv) {
  hpomdp::RunDistribution distribution;
  hpomdp::g_distribution = &distribution;
  const hpomdp::RunMessage run = hpomdp::OneRealRun();
  hpomdp::g_run = &run;
  // One report: rank 0's.
  if (distribution.rank() != 0) std::freopen("/dev/null", "w", stdout);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
