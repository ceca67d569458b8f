#pragma once

/// @file
/// Algorithm 1 of the paper: a continuous-state goal for each mode, the point where a belief is
/// most confidently in that mode.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/planners/belief_dynamics.h"

namespace hpomdp {

/// How a mode's cost map is built before its global minimization.
enum class ModeGoalMethod {
  /// The exact confidence at every point DE asks for (no samples, no interpolation): the default.
  kExactConfidence,
  /// The paper's path: the confidence at `samples` uniformly drawn points, interpolated with
  /// Gaussian radial basis functions (RbfInterpolant), the interpolant minimized.
  kSampledInterpolated,
};

/// Options of Algorithm 1 (ComputeModeGoal).
struct ModeGoalOptions {
  ModeGoalMethod method = ModeGoalMethod::kExactConfidence;
  /// The confidence of a point x is the mode distribution of N(x, confidence_covariance) (the
  /// belief dynamics' CalcModeWeights). n x n, symmetric positive definite; empty means identity.
  Eigen::MatrixXd confidence_covariance;
  /// The search box (finite, size n each): the state domain.
  Eigen::VectorXd lower, upper;
  /// Flat minima (a wall's mode is equally confident anywhere along the wall) are resolved toward
  /// this point: from the minimizer, each coordinate in turn moves toward it as far as the cost
  /// stays within tie_tolerance of the minimum (two sweeps). Empty means the center of the box.
  Eigen::VectorXd tie_break_point;
  double tie_tolerance = 1e-3;
  /// Differential evolution (pagmo2's de, variant rand/1/exp, F = 0.8, CR = 0.9).
  int population = 20;
  int generations = 100;
  std::uint64_t seed = 20180101;
  /// kSampledInterpolated: the number of sampled points, the RBF shape (1 / length; 0 means half
  /// the inverse of the mean spacing h = (volume / samples)^(1/n), where the interpolant of a
  /// smooth map is accurate to about 1e-3 of its range) and the RBF smoothing. Along a direction
  /// in which the confidence is flat, the interpolant ripples by a few 1e-2: use a tie_tolerance
  /// above that with this method.
  int samples = 1000;
  double rbf_shape = 0.0;
  double rbf_smoothing = 1e-3;
};

/// One mode's continuous-state goal.
struct ModeGoal {
  int mode = -1;
  Eigen::VectorXd point;
  /// Hellinger distance of the confidence at `point` from the mode's one-hot vector (the exact
  /// confidence, whichever method found the point).
  double cost = 0.0;
  /// The mode's own confidence (its weight) at `point`.
  double confidence = 0.0;
};

/// Hellinger distance between a discrete distribution p (entries >= 0, summing to 1) and the
/// one-hot vector of entry q: sqrt(1 - sqrt(p_q)), in [0, 1].
double HellingerToOneHot(const Eigen::VectorXd& p, int q);

/// The confidence map's value at x for mode q: HellingerToOneHot(mode weights of N(x, cov), q).
double ModeConfidenceCost(const BeliefDynamics& dynamics, int q, const Eigen::VectorXd& x,
                          const Eigen::MatrixXd& cov);

/// Algorithm 1 for mode q: the global minimizer of q's confidence cost over the box (see
/// ModeGoalOptions). Deterministic for a given seed. Throws std::invalid_argument naming the
/// option when the box is missing, not finite or of the wrong size, or an option is out of range.
ModeGoal ComputeModeGoal(const BeliefDynamics& dynamics, int q, const ModeGoalOptions& options);

}  // namespace hpomdp
