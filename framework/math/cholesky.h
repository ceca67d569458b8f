#pragma once

/// @file
/// Small dense factorizations shared by the plants, the estimators and the planners, for double and
/// AutoDiff scalars. No allocation: every output is written into a caller-sized matrix.

#include <Eigen/Core>

#include "hpomdp/framework/math/autodiff.h"

namespace hpomdp {

/// Semidefinite Cholesky factor L (lower triangular, L L' = S) of the leading r x r block of S into
/// the leading block of *L; a pivot <= 1e-14 * max diag (or <= 0) gives a zero column. Instantiated
/// for double and AutoDiff.
template <class Scalar>
void SemidefiniteCholesky(const MatrixX<Scalar>& S, int r, MatrixX<Scalar>* L);

/// Solves (L L') X = B in place for the leading k x k lower-triangular factor L (all pivots > 0),
/// every column of *B. Instantiated for double and AutoDiff.
template <class Scalar>
void CholeskySolveInPlace(const MatrixX<Scalar>& L, int k, MatrixX<Scalar>* B);

/// Replaces P by (P + P') / 2. Round-off makes A P A' and the Joseph form asymmetric in the last
/// bits; this restores exact symmetry. Instantiated for double and AutoDiff.
template <class Scalar>
void SymmetrizeInPlace(MatrixX<Scalar>* P);

/// A factor F with F F' = S for a symmetric positive semi-definite S (from its eigen-decomposition,
/// so a singular S is fine; round-off below zero in an eigenvalue is clamped). Allocates: for
/// set-up, not for a step.
Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& S);

}  // namespace hpomdp
