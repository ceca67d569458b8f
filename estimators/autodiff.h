#pragma once

/// @file
/// The automatic-differentiation scalar used across hpomdp, and small helpers to move between it and
/// double. The derivative vector has a fixed capacity of 32 directions and lives inline (no heap
/// allocation per scalar).

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace hpomdp {

/// Derivative storage of AutoDiff: a dynamic-size vector with inline capacity 32.
using AutoDiffDerivatives = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 32, 1>;

/// Forward-mode AutoDiff scalar with up to 32 derivative directions, no heap allocation.
using AutoDiff = Eigen::AutoDiffScalar<AutoDiffDerivatives>;

/// Maximum number of derivative directions of AutoDiff.
inline constexpr int kMaxAutoDiffDirections = 32;

/// Dynamic-size column vector of Scalar.
template <class Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// Dynamic-size matrix of Scalar.
template <class Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

/// The value part of a scalar (identity for double).
inline double ValueOf(double x) { return x; }
/// The value part of a scalar (drops the derivatives).
inline double ValueOf(const AutoDiff& x) { return x.value(); }

/// True when the scalar is exactly zero, derivatives included (a double: x == 0).
inline bool IsExactlyZero(double x) { return x == 0.0; }
/// True when the value and every derivative are exactly zero.
inline bool IsExactlyZero(const AutoDiff& x) {
  return x.value() == 0.0 && (x.derivatives().size() == 0 || x.derivatives().isZero(0.0));
}

/// A scalar with the value of x and the derivative d * dx (chain rule for a scalar function whose
/// derivative at x.value() is d). For double, just returns f.
inline double ApplyChainRule(double f, double /*d*/, double /*x*/) { return f; }
/// AutoDiff version: value f, derivatives d * x.derivatives().
inline AutoDiff ApplyChainRule(double f, double d, const AutoDiff& x) {
  return AutoDiff(f, d * x.derivatives());
}

/// Copies the values of a matrix of Scalar into a double matrix of the same size (no resize if sizes
/// already match).
template <class Derived>
void ValuesOf(const Eigen::MatrixBase<Derived>& m, Eigen::MatrixXd* out) {
  out->resize(m.rows(), m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) (*out)(i, j) = ValueOf(m(i, j));
}

}  // namespace hpomdp
