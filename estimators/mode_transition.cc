#include "hpomdp/estimators/mode_transition.h"

#include <stdexcept>
#include <string>

namespace hpomdp {

ModeTransition::ModeTransition(const HybridModel& model, TransitionOptions options)
    : options_(options),
      mass_(model.num_states(), options.mass, model.max_polytope_rows()),
      default_mode_(model.default_mode()) {
  if (!(options_.epsilon >= 0.0 && options_.epsilon < 1.0)) {
    throw std::invalid_argument("TransitionOptions: epsilon must be in [0, 1), got " +
                                std::to_string(options_.epsilon));
  }
  const int Q = model.num_modes();
  regions_.reserve(Q);
  adjacency_.resize(Q, Q);
  for (int i = 0; i < Q; ++i) {
    regions_.push_back(model.mode(i).region);
    for (int j = 0; j < Q; ++j) adjacency_(i, j) = model.HasEdge(i, j);
  }
}

template <class Scalar>
void ModeTransition::CalcModeMasses(const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                                    RegionMassWorkspace<Scalar>* ws,
                                    VectorX<Scalar>* masses) const {
  const MassEstimator est = options_.mass.estimator == MassEstimator::kMonteCarlo
                                ? MassEstimator::kFixedSamples
                                : options_.mass.estimator;
  Scalar sum(0.0);
  for (int q = 0; q < num_modes(); ++q) {
    if (q == default_mode_) continue;
    (*masses)(q) = mass_.Mass(est, *regions_[q], mean, cov, ws);
    sum += (*masses)(q);
  }
  if (default_mode_ >= 0) {
    // The default mode is the complement of the (disjoint) regions; clamp absorbs estimator error.
    const Scalar rest = 1.0 - sum;
    (*masses)(default_mode_) = ValueOf(rest) > 0.0 ? rest : Scalar(0.0);
  }
}

void ModeTransition::CalcModeMassesMonteCarlo(const Eigen::VectorXd& mean,
                                              const Eigen::MatrixXd& cov, std::mt19937_64* rng,
                                              RegionMassWorkspace<double>* ws,
                                              Eigen::VectorXd* masses) const {
  mass_.MonteCarloMasses(regions_, mean, cov, rng, ws, masses);
  if (default_mode_ >= 0) {
    const double rest = 1.0 - (masses->sum() - (*masses)(default_mode_));
    (*masses)(default_mode_) = rest > 0.0 ? rest : 0.0;
  }
}

template <class Scalar>
int ModeTransition::CalcTransitionMatrix(const VectorX<Scalar>& masses, MatrixX<Scalar>* Pi) const {
  const int Q = num_modes();
  const double eps = options_.epsilon;
  int fallback_rows = 0;
  for (int i = 0; i < Q; ++i) {
    Scalar row_sum(0.0);
    for (int j = 0; j < Q; ++j) {
      (*Pi)(i, j) = adjacency_(i, j) ? masses(j) : Scalar(eps);  // eq. (4)
      row_sum += (*Pi)(i, j);
    }
    if (!(ValueOf(row_sum) > 0.0)) {
      // Every mass underflowed: carry the mode over (self-loop), epsilon elsewhere.
      ++fallback_rows;
      for (int j = 0; j < Q; ++j) (*Pi)(i, j) = Scalar(i == j ? 1.0 : eps);
      row_sum = Scalar(1.0 + (Q - 1) * eps);
    }
    for (int j = 0; j < Q; ++j) (*Pi)(i, j) /= row_sum;  // eta
  }
  return fallback_rows;
}

#define HPOMDP_INSTANTIATE(S)                                                                  \
  template void ModeTransition::CalcModeMasses<S>(const VectorX<S>&, const MatrixX<S>&,        \
                                                  RegionMassWorkspace<S>*, VectorX<S>*) const; \
  template int ModeTransition::CalcTransitionMatrix<S>(const VectorX<S>&, MatrixX<S>*) const;

HPOMDP_INSTANTIATE(double)
HPOMDP_INSTANTIATE(AutoDiff)
HPOMDP_INSTANTIATE(SecondOrderAutoDiff)
#undef HPOMDP_INSTANTIATE

}  // namespace hpomdp
