#pragma once

/// @file
/// A scenario's start as the closed loop uses it: the start belief (one Gaussian or a mixture,
/// its mode probabilities given or derived from the regions), and the boxes the true plant and
/// the estimator hold the state in (docs/scenario-format.md, `start`, `plant`, `estimator`).

#include <utility>

#include <Eigen/Core>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The true plant's walls: scenario.plant_lower/upper, or the domain when they are empty.
std::pair<Eigen::VectorXd, Eigen::VectorXd> PlantWalls(const Scenario& scenario);

/// The estimator's hard limits: scenario.estimator_lower/upper, or the domain when empty.
std::pair<Eigen::VectorXd, Eigen::VectorXd> EstimatorLimits(const Scenario& scenario);

/// The start belief's components: belief_components with their weights divided by their sum, or
/// the one Gaussian N(belief_mean, belief_covariance); uniform mode probabilities (a placeholder:
/// StartBelief sets them). Cheap: no region masses.
HybridBelief StartComponents(const Scenario& scenario);

/// The start belief: the components (belief_components with their weights divided by their sum,
/// or the one Gaussian N(belief_mean, belief_covariance)) and the mode probabilities:
/// start_mode_probabilities divided by their sum when given, else derived: the mixture's masses
/// in the mode regions, sum_l alpha_l m_q(l), divided by their sum, taken with the exact
/// region-mass estimator (whatever the estimator's own choice) and without the estimator's limits.
/// Throws std::invalid_argument when the probabilities do not have a positive sum.
HybridBelief StartBelief(const Scenario& scenario);

/// The Gaussian mass of the start belief inside the box [lower, upper] (exact region masses).
double StartMassInBox(const Scenario& scenario, const Eigen::VectorXd& lower,
                      const Eigen::VectorXd& upper);

}  // namespace hpomdp
