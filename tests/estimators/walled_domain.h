#pragma once

// The walled domain (paper section 5.1) as used by the estimators' tests and benchmarks:
// 2-D state, 2-D control, z = x + w. free (default): B = I, W = 15 I; wall_left: x <= -1.9,
// B = diag(0, 1), W = diag(0.01, 15); wall_bottom: x >= -1.9, y <= -1.9, B = diag(1, 0),
// W = diag(15, 0.01); goal: [-0.2, 0.2]^2, like free. V = 0 everywhere. The true plant clamps to
// [-2, 15]^2.

#include <algorithm>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp::testing {

inline HybridModel MakeWalledModel() {
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  const Eigen::Matrix2d V = Eigen::Matrix2d::Zero();
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("free", I, I, zero, I, zero, V, 15.0 * I, std::nullopt));
  modes.push_back(
      ModeSpec::Affine("wall_left", I, Eigen::Vector2d(0, 1).asDiagonal(), zero, I, zero, V,
                       Eigen::Vector2d(0.01, 15).asDiagonal(),
                       GuardSet::Box(Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(-1.9, inf))));
  modes.push_back(
      ModeSpec::Affine("wall_bottom", I, Eigen::Vector2d(1, 0).asDiagonal(), zero, I, zero, V,
                       Eigen::Vector2d(15, 0.01).asDiagonal(),
                       GuardSet::Box(Eigen::Vector2d(-1.9, -inf), Eigen::Vector2d(inf, -1.9))));
  modes.push_back(
      ModeSpec::Affine("goal", I, I, zero, I, zero, V, 15.0 * I,
                       GuardSet::Box(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2))));
  return HybridModel(2, 2, 2, std::move(modes));
}

// The true walled plant: x+ = clamp(x + u + v) to [-2, 15]^2 (V = 0 here, so v = 0).
inline Eigen::Vector2d WalledPlantStep(const Eigen::Vector2d& x, const Eigen::Vector2d& u) {
  Eigen::Vector2d next = x + u;
  for (int i = 0; i < 2; ++i) next(i) = std::clamp(next(i), -2.0, 15.0);
  return next;
}

}  // namespace hpomdp::testing
