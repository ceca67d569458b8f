// One hybrid belief update on the walled domain (2-D, 4 modes, L = 1) with the three transition
// estimators, and the templated MLO step in double and AutoDiff.
//
// Heap allocations are counted by hpomdp::benchmarking's AllocationCounter (malloc & co. replaced
// on glibc): each benchmark reports `allocs_per_iter` = allocations inside the timed loop /
// iterations (0 means no allocation per update).

#include <random>

#include <benchmark/benchmark.h>

#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/estimators/mlo_belief_step.h"
#include "hpomdp/framework/benchmarking/allocation_counter.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

HybridBelief NearWallBelief() {
  // Near the bottom-left corner: every region but the goal has mass.
  return HybridBelief::Gaussian(Eigen::Vector2d(-1.7, -1.5),
                                Eigen::Vector2d(0.1, 0.3).asDiagonal().toDenseMatrix(),
                                Eigen::Vector4d(0.4, 0.3, 0.3, 0.0));
}

void RunUpdate(benchmark::State& state, MassEstimator est, int samples) {
  BeliefUpdateOptions opt;
  opt.transition.mass.estimator = est;
  opt.transition.mass.num_samples = samples;
  const HybridBeliefUpdate update(testing::MakeWalledModel(), opt);
  auto ws = update.MakeWorkspace(1);
  const HybridBelief belief = NearWallBelief();
  HybridBelief next = belief;
  const Eigen::VectorXd u = Eigen::Vector2d(-0.3, -0.2);
  const Eigen::VectorXd z = Eigen::Vector2d(-1.95, -1.7);
  std::mt19937_64 rng(1);
  update.Update(belief, u, z, &ws, &next, &rng);  // warm-up
  benchmarking::AllocationCounter allocations;
  for (auto _ : state) {
    update.Update(belief, u, z, &ws, &next, &rng);
    benchmark::DoNotOptimize(next.mean(0).data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(allocations.count()) / static_cast<double>(state.iterations());
}

void BM_BeliefUpdate_Exact(benchmark::State& s) { RunUpdate(s, MassEstimator::kExact, 100); }
void BM_BeliefUpdate_FixedSamples100(benchmark::State& s) {
  RunUpdate(s, MassEstimator::kFixedSamples, 100);
}
void BM_BeliefUpdate_MonteCarlo100(benchmark::State& s) {
  RunUpdate(s, MassEstimator::kMonteCarlo, 100);
}
void BM_BeliefUpdate_MonteCarlo50(benchmark::State& s) {
  RunUpdate(s, MassEstimator::kMonteCarlo, 50);
}
BENCHMARK(BM_BeliefUpdate_Exact);
BENCHMARK(BM_BeliefUpdate_FixedSamples100);
BENCHMARK(BM_BeliefUpdate_MonteCarlo100);
BENCHMARK(BM_BeliefUpdate_MonteCarlo50);

// Only the posterior (EKF bank + mode update), to separate the transition-matrix cost.
void BM_Posterior(benchmark::State& state) {
  const HybridBeliefUpdate update(testing::MakeWalledModel());
  auto ws = update.MakeWorkspace(1);
  const HybridBelief belief = NearWallBelief();
  HybridBelief next = belief;
  const Eigen::VectorXd z = Eigen::Vector2d(-1.95, -1.7);
  update.CalcPosterior(belief, z, &ws, &next);
  benchmarking::AllocationCounter allocations;
  for (auto _ : state) {
    update.CalcPosterior(belief, z, &ws, &next);
    benchmark::DoNotOptimize(next.mean(0).data());
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(allocations.count()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Posterior);

template <class Scalar>
void RunMlo(benchmark::State& state, MassEstimator est) {
  MloOptions opt;
  opt.transition.mass.estimator = est;
  const MloBeliefStep step(testing::MakeWalledModel(), opt);
  auto ws = step.template MakeWorkspace<Scalar>();
  // Belief vector layout of a planner: mean (2), covariance lower triangle (3), control (2): 7
  // derivative directions for AutoDiff.
  const double p[7] = {-1.7, -1.5, 0.1, 0.01, 0.3, -0.3, -0.2};
  VectorX<Scalar> mu(2), u(2);
  MatrixX<Scalar> cov(2, 2);
  auto seed = [](double v, int i) {
    if constexpr (std::is_same_v<Scalar, double>) {
      (void)i;
      return v;
    } else {
      return AutoDiff(v, 7, i);
    }
  };
  mu << seed(p[0], 0), seed(p[1], 1);
  cov << seed(p[2], 2), seed(p[3], 3), seed(p[3], 3), seed(p[4], 4);
  u << seed(p[5], 5), seed(p[6], 6);
  step.Calc(mu, cov, u, &ws);  // warm-up
  benchmarking::AllocationCounter allocations;
  for (auto _ : state) {
    step.Calc(mu, cov, u, &ws);
    benchmark::DoNotOptimize(ws.next_mean.data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(allocations.count()) / static_cast<double>(state.iterations());
}
void BM_Mlo_Double_Exact(benchmark::State& s) { RunMlo<double>(s, MassEstimator::kExact); }
void BM_Mlo_AutoDiff7_Exact(benchmark::State& s) { RunMlo<AutoDiff>(s, MassEstimator::kExact); }
void BM_Mlo_Double_FixedSamples100(benchmark::State& s) {
  RunMlo<double>(s, MassEstimator::kFixedSamples);
}
void BM_Mlo_AutoDiff7_FixedSamples100(benchmark::State& s) {
  RunMlo<AutoDiff>(s, MassEstimator::kFixedSamples);
}
BENCHMARK(BM_Mlo_Double_Exact);
BENCHMARK(BM_Mlo_AutoDiff7_Exact);
BENCHMARK(BM_Mlo_Double_FixedSamples100);
BENCHMARK(BM_Mlo_AutoDiff7_FixedSamples100);

}  // namespace
}  // namespace hpomdp

BENCHMARK_MAIN();
