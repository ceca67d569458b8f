#pragma once

#include <limits>

#include "estimators/guard_set.h"
#include "estimators/hybrid_model.h"

namespace hpomdp {

// The walled domain of the paper (section 5.1) as modeled for the planner
// tests: z = x + w; free (default): A = B = I, W = 15 I; wall_left (x <= -1.9):
// B = diag(0, 1), W = diag(0.01, 15); wall_bottom (x > -1.9, y <= -1.9):
// B = diag(1, 0), W = diag(15, 0.01); goal [-0.2, 0.2]^2 like free; V = 0.
inline HybridModel MakeWalledModel() {
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  const Eigen::MatrixXd V = Eigen::MatrixXd::Zero(2, 2);
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("free", I, I, zero, I, zero, V, 15.0 * I, std::nullopt));
  modes.push_back(ModeSpec::Affine("wall_left", I, Eigen::Vector2d(0, 1).asDiagonal(), zero, I,
                                   zero, V, Eigen::Vector2d(0.01, 15).asDiagonal(),
                                   GuardSet::Box(Eigen::Vector2d(-inf, -inf),
                                                 Eigen::Vector2d(-1.9, inf))));
  modes.push_back(ModeSpec::Affine("wall_bottom", I, Eigen::Vector2d(1, 0).asDiagonal(), zero, I,
                                   zero, V, Eigen::Vector2d(15, 0.01).asDiagonal(),
                                   GuardSet::Box(Eigen::Vector2d(-1.9, -inf),
                                                 Eigen::Vector2d(inf, -1.9))));
  modes.push_back(ModeSpec::Affine("goal", I, I, zero, I, zero, V, 15.0 * I,
                                   GuardSet::Box(Eigen::Vector2d(-0.2, -0.2),
                                                 Eigen::Vector2d(0.2, 0.2))));
  return HybridModel(2, 2, 2, std::move(modes));
}

}  // namespace hpomdp
