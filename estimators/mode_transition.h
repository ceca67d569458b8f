#pragma once

/// @file
/// Mode masses of a Gaussian and the state-dependent mode transition matrix (paper eq. (4)).

#include <random>

#include <Eigen/Core>

#include "hpomdp/estimators/gaussian_region_mass.h"
#include "hpomdp/framework/math/autodiff.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of the transition matrix.
struct TransitionOptions {
  /// Region-mass estimator: (a) exact, (b) fixed samples, (c) Monte Carlo.
  RegionMassOptions mass;
  /// Probability given to transitions without an edge, before row normalization (eq. (4)).
  double epsilon = 1e-6;
};

/// Mode masses and the transition matrix of a HybridModel. Immutable; copies the model's regions
/// and graph.
///
/// Mode mass: m_q = P(x in region(q)) under N(mean, cov); the default mode gets 1 - sum of the
/// others, clamped at 0 (the regions are disjoint; the clamp only absorbs estimator error).
/// Transition matrix (eq. (4)): raw(i, j) = m_j if the edge i -> j exists, else epsilon; each row
/// is divided by its sum (eta). Fallback: a row whose sum is not positive (every mass underflowed
/// to 0, which needs a model without a default mode and a Gaussian far outside every region)
/// becomes the self-loop row (1 on the diagonal, epsilon elsewhere, normalized), i.e. the mode
/// belief is carried over; the functions report it.
class ModeTransition {
 public:
  /// Throws std::invalid_argument if epsilon is not in [0, 1) or the mass options are bad.
  ModeTransition(const HybridModel& model, TransitionOptions options = {});

  const TransitionOptions& options() const { return options_; }
  const GaussianRegionMass& region_mass() const { return mass_; }
  int num_modes() const { return static_cast<int>(regions_.size()); }

  template <class Scalar>
  RegionMassWorkspace<Scalar> MakeWorkspace() const {
    return mass_.MakeWorkspace<Scalar>();
  }

  /// (*masses)(q) = mass of N(mean, cov) in region(q) with the deterministic estimator (a) or (b)
  /// of the options (with kMonteCarlo configured this uses (b); call CalcModeMassesMonteCarlo for
  /// (c)). Instantiated for double and AutoDiff. masses must have size num_modes (not resized).
  template <class Scalar>
  void CalcModeMasses(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                      RegionMassWorkspace<Scalar>* ws, VectorX<Scalar>* masses) const;

  /// Same with the Monte-Carlo estimator (c) and the caller's seeded generator.
  void CalcModeMassesMonteCarlo(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                std::mt19937_64* rng, RegionMassWorkspace<double>* ws,
                                Eigen::VectorXd* masses) const;

  /// Eq. (4) from mode masses into *Pi (num_modes x num_modes, not resized). Returns the number of
  /// rows that used the self-loop fallback (0 normally). Instantiated for double and AutoDiff.
  template <class Scalar>
  int CalcTransitionMatrix(const VectorX<Scalar>& masses, MatrixX<Scalar>* Pi) const;

 private:
  TransitionOptions options_;
  GaussianRegionMass mass_;
  std::vector<std::optional<GuardSet>> regions_;
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> adjacency_;
  int default_mode_{-1};
};

}  // namespace hpomdp
