#pragma once

/// @file
/// The timed loop of a one-step benchmark of HybridBeliefDynamics, shared by the walled and the
/// insertion step benchmarks: state.range(0) chooses values (double, 0), Jacobians (AutoDiff, 1)
/// or the weighted Hessian (the exact SecondOrderAutoDiff pass, 2) of one step from belief vector
/// b under control u, with Hessian weights evenly spaced in [-1, 1].

#include <benchmark/benchmark.h>

#include <cstdint>

#include <Eigen/Core>

#include "hpomdp/planners/hybrid_belief_dynamics.h"

namespace hpomdp {

inline void TimeBeliefStep(benchmark::State& state, const HybridBeliefDynamics& dyn,
                           const Eigen::VectorXd& b, const Eigen::VectorXd& u) {
  auto ws = dyn.MakeWorkspace();
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(dyn.belief_size(), -1.0, 1.0);
  const int64_t what = state.range(0);
  for (auto _ : state) {
    if (what == 2) {
      dyn.CalcWeightedHessian(b, u, w, &ws);
    } else if (what == 1) {
      dyn.CalcDiff(b, u, &ws);
    } else {
      dyn.Calc(b, u, &ws);
    }
    benchmark::DoNotOptimize(ws.next.data());
    benchmark::DoNotOptimize(ws.hessian.data());
  }
}

}  // namespace hpomdp
