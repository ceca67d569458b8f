#include "hpomdp/framework/math/cholesky.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include <Eigen/Eigenvalues>

namespace hpomdp {
namespace {

// Relative pivot threshold of the semidefinite Cholesky factor.
constexpr double kPivotTol = 1e-14;

}  // namespace

template <class Scalar>
void SemidefiniteCholesky(const MatrixX<Scalar>& S, int r, MatrixX<Scalar>* L) {
  using std::sqrt;
  double max_diag = 0.0;
  for (int i = 0; i < r; ++i) max_diag = std::max(max_diag, ValueOf(S(i, i)));
  const double tol = kPivotTol * max_diag;
  for (int j = 0; j < r; ++j) {
    for (int i = 0; i < j; ++i) (*L)(i, j) = Scalar(0.0);
    Scalar d = S(j, j);
    for (int k = 0; k < j; ++k) SubtractProduct((*L)(j, k), (*L)(j, k), &d);
    if (!(ValueOf(d) > tol)) {
      for (int i = j; i < r; ++i) (*L)(i, j) = Scalar(0.0);
      continue;
    }
    const Scalar ljj = sqrt(d);
    (*L)(j, j) = ljj;
    for (int i = j + 1; i < r; ++i) {
      Scalar v = S(i, j);
      for (int k = 0; k < j; ++k) SubtractProduct((*L)(i, k), (*L)(j, k), &v);
      (*L)(i, j) = v / ljj;
    }
  }
}

namespace {

// CholeskySolveInPlace for SecondOrderAutoDiff, whose x / y is defined as x * (1 / y): the k
// reciprocals 1 / L(i, i) are made once instead of once per column and direction, and each entry
// is updated in place. The same operations in the same order: bit-identical to the generic loop.
bool CholeskySolveSecondOrder(const MatrixX<SecondOrderAutoDiff>& L, int k,
                              MatrixX<SecondOrderAutoDiff>* B) {
  constexpr int kMaxK = 8;
  if (k > kMaxK) return false;
  std::array<SecondOrderAutoDiff, kMaxK> inv;
  for (int i = 0; i < k; ++i) inv[i] = 1.0 / L(i, i);
  SecondOrderAutoDiff v;
  for (Eigen::Index c = 0; c < B->cols(); ++c) {
    for (int i = 0; i < k; ++i) {  // forward: L y = b
      v = (*B)(i, c);
      for (int j = 0; j < i; ++j) v.SubtractProduct(L(i, j), (*B)(j, c));
      (*B)(i, c).SetProduct(v, inv[i]);
    }
    for (int i = k - 1; i >= 0; --i) {  // backward: L' x = y
      v = (*B)(i, c);
      for (int j = i + 1; j < k; ++j) v.SubtractProduct(L(j, i), (*B)(j, c));
      (*B)(i, c).SetProduct(v, inv[i]);
    }
  }
  return true;
}

}  // namespace

template <class Scalar>
void CholeskySolveInPlace(const MatrixX<Scalar>& L, int k, MatrixX<Scalar>* B) {
  if constexpr (std::is_same_v<Scalar, SecondOrderAutoDiff>) {
    if (CholeskySolveSecondOrder(L, k, B)) return;
  }
  for (Eigen::Index c = 0; c < B->cols(); ++c) {
    for (int i = 0; i < k; ++i) {  // forward: L y = b
      Scalar v = (*B)(i, c);
      for (int j = 0; j < i; ++j) SubtractProduct(L(i, j), (*B)(j, c), &v);
      (*B)(i, c) = v / L(i, i);
    }
    for (int i = k - 1; i >= 0; --i) {  // backward: L' x = y
      Scalar v = (*B)(i, c);
      for (int j = i + 1; j < k; ++j) SubtractProduct(L(j, i), (*B)(j, c), &v);
      (*B)(i, c) = v / L(i, i);
    }
  }
}

template <class Scalar>
void SymmetrizeInPlace(MatrixX<Scalar>* P) {
  for (Eigen::Index i = 0; i < P->rows(); ++i) {
    for (Eigen::Index j = 0; j < i; ++j) {
      const Scalar v = 0.5 * ((*P)(i, j) + (*P)(j, i));
      (*P)(i, j) = v;
      (*P)(j, i) = v;
    }
  }
}

Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& S) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  const Eigen::VectorXd root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eig.eigenvectors() * root.asDiagonal();
}

#define HPOMDP_INSTANTIATE(S)                                                 \
  template void SemidefiniteCholesky<S>(const MatrixX<S>&, int, MatrixX<S>*); \
  template void CholeskySolveInPlace<S>(const MatrixX<S>&, int, MatrixX<S>*); \
  template void SymmetrizeInPlace<S>(MatrixX<S>*);

HPOMDP_INSTANTIATE(double)
HPOMDP_INSTANTIATE(AutoDiff)
HPOMDP_INSTANTIATE(SecondOrderAutoDiff)
#undef HPOMDP_INSTANTIATE

}  // namespace hpomdp
