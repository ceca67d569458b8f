#pragma once

// Scripted open-loop sequences on contact models, for judging hybrid belief estimators against a
// reference filter (consistency_harness.h): the models, their walls, the start beliefs and the
// controls.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp::testing {

/// Walled as shipped (scenarios/walled.yaml, docs/scenarios.md): 2-D, every mode x+ = x + u
/// (A = B = I), z = x + w, V = 0 (or `process_noise` I); free (default) W = 15 I; wall_left
/// x <= -1.9, W = diag(0.01, 15); wall_bottom x >= -1.9, y <= -1.9, W = diag(15, 0.01); goal
/// [-0.2, 0.2]^2, W = 15 I. The plant clamps to WalledDomain().
HybridModel MakeShippedWalledModel(double process_noise = 0.0);
/// Walled's domain [-2, 15]^2 (lower, upper).
std::pair<Eigen::VectorXd, Eigen::VectorXd> WalledDomain();

/// 1-D walled: x+ = x + u, z = x + w, V = 0; free (default) W = 15; contact x <= -1.9, W = 0.01.
/// Domain [-2, 15].
HybridModel MakeOneDimensionalWallModel();

/// A narrow strip of precise sensing and no wall: 2-D, x+ = x + u, z = x + w, V = 0; free
/// (default) W = 15 I; strip 3.85 <= x <= 4.15 (any y), W = diag(0.01, 15). Its domain,
/// [-100, 100]^2, is never met by the sequences.
HybridModel MakePreciseStripModel();

/// One scripted sequence: the model (the plant's, the estimator's and the reference's), the
/// plant's walls, the start belief N(start_mean, start_covariance) (the true start is drawn from
/// it restricted to the walls) and the controls u_0..u_{T-1}.
struct ScriptedSequence {
  std::string name;
  HybridModel model;
  Eigen::VectorXd domain_lower, domain_upper;
  Eigen::VectorXd start_mean;
  Eigen::MatrixXd start_covariance;
  std::vector<Eigen::VectorXd> controls;
};

/// Every scripted sequence, in a fixed order: walled (7), 1-D walled (3), the strip (2), walled
/// with process noise V = 0.01 I (2).
std::vector<ScriptedSequence> ScriptedSequences();

/// The sequence named `name`; throws std::invalid_argument listing the names.
ScriptedSequence FindScriptedSequence(const std::string& name);

}  // namespace hpomdp::testing
