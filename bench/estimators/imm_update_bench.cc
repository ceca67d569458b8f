// One update of the imm estimator (ImmBeliefUpdate) on the shipped walled model, from the beliefs
// of a scripted sequence at chosen steps, so that the cost can be read against the number of
// hypotheses the belief holds (counter `hypotheses`); and the same sequence's updates on average
// (BM_ImmSequence), beside the gpb1 update of the same sequence. `allocs_per_iter` counts heap
// allocations in the timed loop (0: none per update).

#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/estimators/imm_belief_update.h"
#include "hpomdp/estimators/mode_transition.h"
#include "hpomdp/framework/benchmarking/allocation_counter.h"
#include "tests/estimators/consistency_harness.h"
#include "tests/estimators/scripted_sequences.h"

namespace hpomdp {
namespace {

// The sequence, its truth for seed 1, and the imm mixture before every step.
struct Recorded {
  testing::ScriptedSequence sequence;
  testing::TruePath truth;
  ImmBeliefUpdate update;
  std::vector<HypothesisMixture> before;
};

ImmBeliefUpdateOptions Options(const testing::ScriptedSequence& s) {
  ImmBeliefUpdateOptions options;
  options.domain_lower = s.domain_lower;
  options.domain_upper = s.domain_upper;
  return options;
}

const Recorded& Record(const std::string& name) {
  static std::vector<std::unique_ptr<Recorded>> cache;
  for (const auto& r : cache) {
    if (r->sequence.name == name) return *r;
  }
  testing::ScriptedSequence s = testing::FindScriptedSequence(name);
  testing::TruePath truth = testing::SimulateTruth(s, 1);
  ImmBeliefUpdate update(s.model, Options(s));
  auto r = std::make_unique<Recorded>(Recorded{s, truth, update, {}});
  HypothesisMixture b = r->update.MakeMixture(testing::SequenceStartBelief(s));
  ImmWorkspace ws = r->update.MakeWorkspace(b.num_groups());
  for (std::size_t t = 0; t < s.controls.size(); ++t) {
    r->before.push_back(b);
    r->update.Update(b, s.controls[t], truth.measurements[t], &ws, &b);
  }
  cache.push_back(std::move(r));
  return *cache.back();
}

int Active(const HypothesisMixture& b) {
  int n = 0;
  for (int c = 0; c < b.size(); ++c) n += b.hypothesis(c).weight > 0.0 ? 1 : 0;
  return n;
}

void BM_ImmStep(benchmark::State& state, const std::string& name) {
  const Recorded& r = Record(name);
  const int t = static_cast<int>(state.range(0));
  const HypothesisMixture& before = r.before.at(t);
  ImmWorkspace ws = r.update.MakeWorkspace(before.num_groups());
  HypothesisMixture next = before;
  HybridBelief summary;
  r.update.Update(before, r.sequence.controls[t], r.truth.measurements[t], &ws, &next);
  next.CalcSummary(r.update.model().num_modes(), &summary);  // warm-up: sizes the summary
  benchmarking::AllocationCounter allocations;
  for (auto _ : state) {
    r.update.Update(before, r.sequence.controls[t], r.truth.measurements[t], &ws, &next);
    next.CalcSummary(r.update.model().num_modes(), &summary);
    benchmark::DoNotOptimize(summary.mean(0).data());
  }
  state.counters["hypotheses"] = Active(before);
  state.counters["allocs_per_iter"] =
      static_cast<double>(allocations.count()) / static_cast<double>(state.iterations());
}

void BM_ImmLeftWall(benchmark::State& s) {
  BM_ImmStep(s, "walled: push into the left wall hard, then slide down");
}
void BM_ImmFreeSpace(benchmark::State& s) { BM_ImmStep(s, "walled: free space out and back"); }
BENCHMARK(BM_ImmLeftWall)->DenseRange(0, 21, 3);
BENCHMARK(BM_ImmFreeSpace)->DenseRange(0, 19, 3);

// The whole sequence's updates, per update: imm, then gpb1 on the same controls and readings.
void BM_Sequence(benchmark::State& state, bool imm) {
  const Recorded& r = Record("walled: push into the left wall hard, then slide down");
  const testing::ScriptedSequence& s = r.sequence;
  const std::size_t T = s.controls.size();
  BeliefUpdateOptions gpb1_options;
  gpb1_options.domain_lower = s.domain_lower;
  gpb1_options.domain_upper = s.domain_upper;
  const HybridBeliefUpdate gpb1(s.model, gpb1_options);
  const HybridBelief start = testing::SequenceStartBelief(s);
  BeliefUpdateWorkspace gws = gpb1.MakeWorkspace(1);
  ImmWorkspace ws = r.update.MakeWorkspace(1);
  HypothesisMixture b = r.before[0];
  HybridBelief g = start, summary;
  for (auto _ : state) {
    if (imm) {
      b = r.before[0];
      for (std::size_t t = 0; t < T; ++t) {
        r.update.Update(b, s.controls[t], r.truth.measurements[t], &ws, &b);
        b.CalcSummary(s.model.num_modes(), &summary);
      }
      benchmark::DoNotOptimize(summary.mean(0).data());
    } else {
      g = start;
      for (std::size_t t = 0; t < T; ++t) {
        gpb1.Update(g, s.controls[t], r.truth.measurements[t], &gws, &g);
      }
      benchmark::DoNotOptimize(g.mean(0).data());
    }
  }
  state.counters["per_update"] =
      benchmark::Counter(static_cast<double>(T), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
void BM_ImmSequence(benchmark::State& s) { BM_Sequence(s, true); }
void BM_Gpb1Sequence(benchmark::State& s) { BM_Sequence(s, false); }
BENCHMARK(BM_ImmSequence);
BENCHMARK(BM_Gpb1Sequence);

}  // namespace
}  // namespace hpomdp
BENCHMARK_MAIN();
