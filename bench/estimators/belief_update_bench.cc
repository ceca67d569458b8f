// One hybrid belief update on the walled domain (2-D, 4 modes, L = 1) with the three transition
// estimators, and the templated MLO step in double and AutoDiff.
//
// Heap allocations are counted by replacing malloc & co. in this binary (glibc): each benchmark
// reports `allocs_per_iter` = allocations inside the timed loop / iterations (0 means no allocation
// per update).

#include <atomic>
#include <cstdlib>
#include <random>

#include <benchmark/benchmark.h>

#include "estimators/hybrid_belief_update.h"
#include "estimators/mlo_belief_step.h"
#include "tests/estimators/walled_domain.h"

// Eigen allocates with std::malloc and libstdc++'s operator new calls malloc, so counting malloc
// (glibc: forward to the __libc_* entry points) counts both.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* p) noexcept;

void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) noexcept { __libc_free(p); }
}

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
  const long before = g_allocations.load();
  for (auto _ : state) {
    update.Update(belief, u, z, &ws, &next, &rng);
    benchmark::DoNotOptimize(next.mean(0).data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(g_allocations.load() - before) / static_cast<double>(state.iterations());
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
  const long before = g_allocations.load();
  for (auto _ : state) {
    update.CalcPosterior(belief, z, &ws, &next);
    benchmark::DoNotOptimize(next.mean(0).data());
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(g_allocations.load() - before) / static_cast<double>(state.iterations());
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
  const long before = g_allocations.load();
  for (auto _ : state) {
    step.Calc(mu, cov, u, &ws);
    benchmark::DoNotOptimize(ws.next_mean.data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs_per_iter"] =
      static_cast<double>(g_allocations.load() - before) / static_cast<double>(state.iterations());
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
