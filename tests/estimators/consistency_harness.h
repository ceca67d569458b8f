#pragma once

// The consistency harness: runs scripted sequences (scripted_sequences.h) over many seeds with the
// true plant and sensor, a reference filter (ExactPosterior without process noise, ParticleFilter
// with it) and estimator blocks of registered kinds (estimator_kinds.h), and judges every belief
// against the truth at every step. consistency_summary.h condenses the records.
//
// Randomness of seed s: a generator g = std::mt19937_64(s) draws the true start from the start
// belief restricted to the domain (each attempt DrawStandardNormals of n values, x = mean + L xi
// with L the covariance's Cholesky factor, until x is inside); then three raw outputs of g seed, in
// this order, the plant's process noise (HybridPlant), the sensor's noise (NoisySensor) and the
// particle filter (used only with process noise). The estimator blocks get SetSeed(s).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/estimators/estimator_kinds.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "tests/estimators/exact_posterior.h"
#include "tests/estimators/particle_filter.h"
#include "tests/estimators/scripted_sequences.h"

namespace hpomdp::testing {

/// How the harness runs.
struct ConsistencyOptions {
  int num_seeds = 200;
  uint64_t first_seed = 1;
  ExactPosteriorOptions exact;
  ParticleFilterOptions particle_filter{4000, 0.5};
};

/// One seed's truth: x_0..x_T, its modes q_0..q_T, and z_1..z_T (measurements[t - 1] = z_t).
struct TruePath {
  std::vector<Eigen::VectorXd> states;
  std::vector<int> modes;
  std::vector<Eigen::VectorXd> measurements;
  /// The seed the particle filter draws from (see the stream layout above).
  uint64_t reference_seed = 0;
};

/// The true start, plant and sensor of seed `seed` (stream layout above): the blocks HybridPlant
/// (offset 0.4, the sequence's walls) and NoisySensor (offset 0.6) of the closed loop, driven by
/// the sequence's controls.
TruePath SimulateTruth(const ScriptedSequence& sequence, uint64_t seed);

/// The estimator options the closed loop gives a scenario of this model (MakeEstimatorOptions in
/// diagrams/closed_loop.cc): period 1, offset 0.8, epsilon 1e-6, exact region masses, the
/// sequence's walls as limits.
BeliefEstimatorOptions SequenceEstimatorOptions(const ScriptedSequence& sequence);

/// The start belief N(start_mean, start_covariance) with the mode probabilities of a scenario's
/// derived start (StartBelief in diagrams/scenario_start.cc): its exact masses in the regions.
HybridBelief SequenceStartBelief(const ScriptedSequence& sequence);

/// NEES (x - mean)' covariance^-1 (x - mean), computed on the correlation scale so that a variance
/// of 1e-30 beside one of 10 is still inverted accurately. A coordinate of variance <= 0 adds 0 if
/// the truth's error along it is within 1e-12, else +inf; so does a direction of the correlation
/// matrix with eigenvalue <= 1e-14 for errors within 1e-6 of the other coordinates' sds. `dof`, if
/// given, receives the NEES's degrees of freedom: the directions that count (the error's size for
/// +inf).
double Nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& covariance, int* dof = nullptr);

/// The chi-square 99 % quantile with n = 1, 2 or 3 degrees of freedom (std::invalid_argument
/// otherwise).
double ChiSquare99(int n);

/// One belief at one seed and step judged against the truth.
struct BeliefRecord {
  /// The estimator threw at this step or an earlier one of the seed (or gave a non-finite belief);
  /// the rest is then unset.
  bool failed = false;
  double nees = 0.0;
  /// nees <= ChiSquare99(n): the truth is inside the belief's 99 % ellipse.
  bool inside = false;
  /// The truth minus the belief's mean, and the standard deviation of each axis.
  Eigen::VectorXd error;
  Eigen::VectorXd sd;
  /// The belief's mode probabilities, and the one it gives the true mode.
  Eigen::VectorXd mode_probabilities;
  double true_mode_probability = 0.0;
  /// The true mode.
  int true_mode = 0;
};

/// Everything one sequence gave: records [seed][step] for steps t = 1..T.
struct SequenceRun {
  std::string sequence;
  /// "exact" or "particle filter (N particles)".
  std::string reference_name;
  int num_states = 0;
  std::vector<std::string> kinds;
  std::vector<std::vector<BeliefRecord>> reference;
  /// [seed][step]: the particle filter's effective sample size after the step's measurement
  /// (+inf for the exact posterior).
  std::vector<std::vector<double>> reference_ess;
  /// [kind][seed][step].
  std::vector<std::vector<std::vector<BeliefRecord>>> estimates;
  /// [kind]: "seed s, step t: message" of every failure.
  std::vector<std::vector<std::string>> failures;
};

/// Runs `sequence` for options.num_seeds seeds from options.first_seed with the estimator kinds
/// named in `kinds` (made by FindEstimatorKind(kind).make with SequenceStartBelief and
/// SequenceEstimatorOptions, driven through BeliefEstimator's ports in a Simulator: u_k and z_{k+1}
/// fixed, the update at k + 0.8). An exception in an update is a recorded failure of that seed from
/// that step on. Throws std::invalid_argument for an unknown kind.
SequenceRun RunSequence(const ScriptedSequence& sequence, const std::vector<std::string>& kinds,
                        const ConsistencyOptions& options);

/// The same with the kinds given whole (e.g. a kind of a test's own).
SequenceRun RunSequence(const ScriptedSequence& sequence, const std::vector<EstimatorKind>& kinds,
                        const ConsistencyOptions& options);

}  // namespace hpomdp::testing
