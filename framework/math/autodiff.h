#pragma once

/// @file
/// The automatic-differentiation scalar used across hpomdp, and small helpers to move between it
/// and double. The derivative vector has a fixed capacity of 32 directions and lives inline (no
/// heap allocation per scalar). Including it also brings SecondOrderAutoDiff (exact second
/// derivatives, second_order_autodiff.h) and its overloads of the helpers below.

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "hpomdp/framework/math/second_order_autodiff.h"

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

/// Size of the derivative vector (0 for double).
inline int DerivativeSize(double) { return 0; }
inline int DerivativeSize(const AutoDiff& x) { return static_cast<int>(x.derivatives().size()); }

/// Largest derivative size among the entries of m (0 for double matrices).
template <class Derived>
int MaxDerivativeSize(const Eigen::MatrixBase<Derived>& m) {
  int d = 0;
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) d = std::max(d, DerivativeSize(m(i, j)));
  return d;
}

/// Gives an entry with an empty derivative vector zeros of size D (Eigen's AutoDiff needs coherent
/// derivative sizes inside compound expressions). No-op for double. Throws std::invalid_argument if
/// the entry has a different non-zero size.
inline void MakeCoherent(double*, int) {}
inline void MakeCoherent(AutoDiff* x, int D) {
  const auto size = x->derivatives().size();
  if (size == D) return;
  if (size != 0) {
    throw std::invalid_argument("AutoDiff: derivative vectors of sizes " + std::to_string(size) +
                                " and " + std::to_string(D) + " are mixed");
  }
  x->derivatives().setZero(D);
}
/// MakeCoherent on every entry of a matrix.
template <class Derived>
void MakeCoherentAll(Eigen::MatrixBase<Derived>* m, int D) {
  for (Eigen::Index j = 0; j < m->cols(); ++j)
    for (Eigen::Index i = 0; i < m->rows(); ++i) MakeCoherent(&m->derived().coeffRef(i, j), D);
}

/// *r -= a * b, exactly as written (SecondOrderAutoDiff overloads it with an in-place form).
template <class Scalar>
void SubtractProduct(const Scalar& a, const Scalar& b, Scalar* r) {
  *r -= a * b;
}
/// *r += a * b, exactly as written (SecondOrderAutoDiff overloads it with an in-place form).
template <class Scalar>
void AddProduct(const Scalar& a, const Scalar& b, Scalar* r) {
  *r += a * b;
}

/// Copies the values of a matrix of Scalar into a double matrix of the same size (no resize if
/// sizes already match).
template <class Derived>
void ValuesOf(const Eigen::MatrixBase<Derived>& m, Eigen::MatrixXd* out) {
  out->resize(m.rows(), m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) (*out)(i, j) = ValueOf(m(i, j));
}

}  // namespace hpomdp
