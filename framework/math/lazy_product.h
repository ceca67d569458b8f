#pragma once

/// @file
/// Coefficient-based matrix products (Eigen's lazyProduct) into a preallocated destination, with
/// the assignment, the addition or the subtraction of the product. For double and AutoDiff they are
/// exactly Eigen's `dst.noalias() op lhs.lazyProduct(rhs)`. For SecondOrderAutoDiff each
/// coefficient is accumulated in place (SetProduct, AddProduct) instead of through Eigen's redux,
/// which builds a 360-byte temporary per product and per partial sum; the operations and their
/// order are Eigen's (the first product, then the others added one by one in order of the inner
/// index), so the result is bit-identical. The destination must not alias an operand.

#include <type_traits>

#include <Eigen/Core>

#include "hpomdp/framework/math/autodiff.h"

namespace hpomdp {

/// How LazyProductInto combines the product with the destination.
enum class ProductUpdate { kAssign, kAdd, kSubtract };

/// *dst = lhs * rhs, *dst += lhs * rhs or *dst -= lhs * rhs (update), coefficient by coefficient.
/// dst is resized to lhs.rows() x rhs.cols() for kAssign and must have that size otherwise.
template <ProductUpdate update, class Dst, class Lhs, class Rhs>
void LazyProductInto(const Eigen::MatrixBase<Lhs>& lhs, const Eigen::MatrixBase<Rhs>& rhs,
                     Dst* dst) {
  using Scalar = typename Dst::Scalar;
  if constexpr (std::is_same_v<Scalar, SecondOrderAutoDiff>) {
    if constexpr (update == ProductUpdate::kAssign) dst->resize(lhs.rows(), rhs.cols());
    const Eigen::Index inner = lhs.cols();
    SecondOrderAutoDiff sum;
    for (Eigen::Index j = 0; j < dst->cols(); ++j) {
      for (Eigen::Index i = 0; i < dst->rows(); ++i) {
        // Eigen's redux: res = p_0; res = res + p_k for k = 1, 2, ... (an empty sum is 0).
        SecondOrderAutoDiff& r = update == ProductUpdate::kAssign ? dst->coeffRef(i, j) : sum;
        if (inner == 0) {
          r = SecondOrderAutoDiff(0.0);
        } else {
          r.SetProduct(lhs.coeff(i, 0), rhs.coeff(0, j));
          for (Eigen::Index k = 1; k < inner; ++k) r.AddProduct(lhs.coeff(i, k), rhs.coeff(k, j));
        }
        if constexpr (update == ProductUpdate::kAdd) dst->coeffRef(i, j) += sum;
        if constexpr (update == ProductUpdate::kSubtract) dst->coeffRef(i, j) -= sum;
      }
    }
  } else if constexpr (update == ProductUpdate::kAssign) {
    dst->noalias() = lhs.lazyProduct(rhs);
  } else if constexpr (update == ProductUpdate::kAdd) {
    dst->noalias() += lhs.lazyProduct(rhs);
  } else {
    dst->noalias() -= lhs.lazyProduct(rhs);
  }
}

}  // namespace hpomdp
