#pragma once

/// @file
/// A forward-mode scalar carrying exact first and second derivatives (a second-order "jet"): the
/// value, the gradient and the symmetric Hessian with respect to up to 8 directions, all inline
/// (no heap allocation). One pass of code templated on the scalar gives the value, the Jacobian
/// and the Hessian of every output, exact to round-off (no differencing). Eigen's AutoDiff nests
/// to the same end, but its dynamic derivative vectors make a nested pass cost more than the
/// forward differences it would replace; this type keeps the packed Hessian of a small fixed
/// capacity, so a multiplication is about 4 n (n + 1) / 2 + 2 n flops.
///
/// Sizes: a constant has no directions (size 0) and combines with any size; two operands with
/// different non-zero sizes are an error (std::invalid_argument), as with AutoDiff.

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace hpomdp {

/// Maximum number of directions of SecondOrderAutoDiff.
inline constexpr int kMaxSecondOrderDirections = 8;

/// Scalar with value, gradient and Hessian (lower triangle packed row by row) in up to
/// kMaxSecondOrderDirections directions.
class SecondOrderAutoDiff {
 public:
  static constexpr int kMax = kMaxSecondOrderDirections;
  static constexpr int kMaxPacked = kMax * (kMax + 1) / 2;

  /// Zero, a constant.
  SecondOrderAutoDiff() = default;
  /// A constant (implicit, like double; no directions).
  SecondOrderAutoDiff(double value) : value_(value) {}  // NOLINT(runtime/explicit)
  SecondOrderAutoDiff(const SecondOrderAutoDiff& o) { CopyFrom(o); }
  SecondOrderAutoDiff& operator=(const SecondOrderAutoDiff& o) {
    CopyFrom(o);
    return *this;
  }

  /// Independent variable `index` of `size` directions with the given value: gradient e_index,
  /// zero Hessian. Throws std::invalid_argument for a size above kMax or an index outside it.
  static SecondOrderAutoDiff Variable(double value, int size, int index) {
    if (size < 0 || size > kMax || index < 0 || index >= size) {
      throw std::invalid_argument("SecondOrderAutoDiff::Variable: index " + std::to_string(index) +
                                  " of " + std::to_string(size) + " directions (at most " +
                                  std::to_string(kMax) + ")");
    }
    SecondOrderAutoDiff x(value);
    x.Resize(size);
    x.gradient_[index] = 1.0;
    return x;
  }

  double value() const { return value_; }
  double& value() { return value_; }
  /// Number of directions (0 for a constant).
  int size() const { return size_; }
  /// d x / d z_i (0 <= i < size()).
  double gradient(int i) const { return gradient_[i]; }
  /// d^2 x / d z_i d z_j (0 <= i, j < size()).
  double hessian(int i, int j) const {
    return i >= j ? hessian_[Packed(i, j)] : hessian_[Packed(j, i)];
  }
  /// True when the value, the gradient and the Hessian are all exactly zero.
  bool IsExactlyZero() const {
    if (value_ != 0.0) return false;
    for (int i = 0; i < size_; ++i)
      if (gradient_[i] != 0.0) return false;
    for (int k = 0; k < NumPacked(size_); ++k)
      if (hessian_[k] != 0.0) return false;
    return true;
  }

  /// Chain rule for a scalar function: value f, first derivative d1, second d2 at x.value().
  static SecondOrderAutoDiff Chain(double f, double d1, double d2, const SecondOrderAutoDiff& x) {
    SecondOrderAutoDiff r(f);
    r.size_ = x.size_;  // every entry is written below
    for (int i = 0; i < x.size_; ++i) r.gradient_[i] = d1 * x.gradient_[i];
    int k = 0;
    for (int i = 0; i < x.size_; ++i) {
      const double gi = d2 * x.gradient_[i];
      for (int j = 0; j <= i; ++j, ++k) r.hessian_[k] = d1 * x.hessian_[k] + gi * x.gradient_[j];
    }
    return r;
  }

  /// Chain rule for f(x, y, z): value f, gradient (fx, fy, fz), Hessian entries fxx ... fyz.
  static SecondOrderAutoDiff Chain3(double f, const double grad[3], const double hess[3][3],
                                    const SecondOrderAutoDiff& x, const SecondOrderAutoDiff& y,
                                    const SecondOrderAutoDiff& z) {
    const SecondOrderAutoDiff* in[3] = {&x, &y, &z};
    SecondOrderAutoDiff r(f);
    r.Resize(CommonSize(CommonSize(x.size_, y.size_), z.size_));
    for (int a = 0; a < 3; ++a) {
      if (in[a]->size_ == 0) continue;
      for (int i = 0; i < r.size_; ++i) r.gradient_[i] += grad[a] * in[a]->gradient_[i];
      for (int k = 0; k < NumPacked(r.size_); ++k) r.hessian_[k] += grad[a] * in[a]->hessian_[k];
      for (int b = 0; b < 3; ++b) {
        if (in[b]->size_ == 0 || hess[a][b] == 0.0) continue;
        int k = 0;
        for (int i = 0; i < r.size_; ++i) {
          const double gi = hess[a][b] * in[a]->gradient_[i];
          for (int j = 0; j <= i; ++j, ++k) r.hessian_[k] += gi * in[b]->gradient_[j];
        }
      }
    }
    return r;
  }

  friend SecondOrderAutoDiff operator-(const SecondOrderAutoDiff& x) {
    SecondOrderAutoDiff r;
    r.value_ = -x.value_;
    r.size_ = x.size_;
    for (int i = 0; i < r.size_; ++i) r.gradient_[i] = -x.gradient_[i];
    for (int k = 0; k < NumPacked(r.size_); ++k) r.hessian_[k] = -x.hessian_[k];
    return r;
  }

  SecondOrderAutoDiff& operator+=(const SecondOrderAutoDiff& o) { return Axpy(1.0, o); }
  SecondOrderAutoDiff& operator-=(const SecondOrderAutoDiff& o) { return Axpy(-1.0, o); }
  SecondOrderAutoDiff& operator+=(double c) {
    value_ += c;
    return *this;
  }
  SecondOrderAutoDiff& operator-=(double c) {
    value_ -= c;
    return *this;
  }
  SecondOrderAutoDiff& operator*=(double c) {
    value_ *= c;
    for (int i = 0; i < size_; ++i) gradient_[i] *= c;
    for (int k = 0; k < NumPacked(size_); ++k) hessian_[k] *= c;
    return *this;
  }
  SecondOrderAutoDiff& operator/=(double c) { return *this *= 1.0 / c; }
  SecondOrderAutoDiff& operator*=(const SecondOrderAutoDiff& o) { return *this = *this * o; }
  SecondOrderAutoDiff& operator/=(const SecondOrderAutoDiff& o) { return *this = *this / o; }

  /// *this += a * b without the temporary product: every entry is rounded exactly as in
  /// `*this += a * b` (the product's entry first, then the sum), so the result is bit-identical.
  SecondOrderAutoDiff& AddProduct(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b) {
    return AxpyProduct(1.0, a, b);
  }
  /// *this -= a * b, bit-identical to `*this -= a * b` (see AddProduct).
  SecondOrderAutoDiff& SubtractProduct(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b) {
    return AxpyProduct(-1.0, a, b);
  }
  /// *this = a * b written in place (no temporary), bit-identical to `*this = a * b`.
  SecondOrderAutoDiff& SetProduct(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b) {
    if (this == &a || this == &b) return *this = a * b;
    if (a.size_ == 0) return SetScaled(b, a.value_);
    if (b.size_ == 0) return SetScaled(a, b.value_);
    const int n = CommonSize(a.size_, b.size_);
    value_ = a.value_ * b.value_;
    size_ = n;
    // *this is neither a nor b (checked above): say so, so that the loops need no alias checks.
    const double av = a.value_, bv = b.value_;
    const double* __restrict ag = a.gradient_.data();
    const double* __restrict bg = b.gradient_.data();
    const double* __restrict ah = a.hessian_.data();
    const double* __restrict bh = b.hessian_.data();
    double* __restrict rg = gradient_.data();
    double* __restrict rh = hessian_.data();
    for (int i = 0; i < n; ++i) rg[i] = av * bg[i] + bv * ag[i];
    int k = 0;
    for (int i = 0; i < n; ++i) {
      const double ai = ag[i], bi = bg[i];
      for (int j = 0; j <= i; ++j, ++k) rh[k] = av * bh[k] + bv * ah[k] + ai * bg[j] + bi * ag[j];
    }
    return *this;
  }

  friend SecondOrderAutoDiff operator+(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b) {
    return Sum(a, 1.0, b);
  }
  friend SecondOrderAutoDiff operator-(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b) {
    return Sum(a, -1.0, b);
  }
  friend SecondOrderAutoDiff operator+(const SecondOrderAutoDiff& a, double c) {
    SecondOrderAutoDiff r(a);
    r.value_ += c;
    return r;
  }
  friend SecondOrderAutoDiff operator+(double c, const SecondOrderAutoDiff& a) { return a + c; }
  friend SecondOrderAutoDiff operator-(const SecondOrderAutoDiff& a, double c) {
    SecondOrderAutoDiff r(a);
    r.value_ -= c;
    return r;
  }
  friend SecondOrderAutoDiff operator-(double c, const SecondOrderAutoDiff& a) {
    SecondOrderAutoDiff r = -a;
    r.value_ += c;
    return r;
  }
  friend SecondOrderAutoDiff operator*(const SecondOrderAutoDiff& a, double c) {
    SecondOrderAutoDiff r;
    r.SetScaled(a, c);
    return r;
  }
  friend SecondOrderAutoDiff operator*(double c, const SecondOrderAutoDiff& a) { return a * c; }
  friend SecondOrderAutoDiff operator/(const SecondOrderAutoDiff& a, double c) {
    return a * (1.0 / c);
  }
  friend SecondOrderAutoDiff operator/(double c, const SecondOrderAutoDiff& a) {
    const double inv = 1.0 / a.value_;
    return Chain(c * inv, -c * inv * inv, 2.0 * c * inv * inv * inv, a);
  }

  friend SecondOrderAutoDiff operator*(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b) {
    SecondOrderAutoDiff r;
    r.SetProduct(a, b);
    return r;
  }
  friend SecondOrderAutoDiff operator/(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b) {
    if (b.size_ == 0) return a * (1.0 / b.value_);
    return a * (1.0 / b);
  }

 private:
  static int NumPacked(int n) { return n * (n + 1) / 2; }
  static int Packed(int i, int j) { return i * (i + 1) / 2 + j; }  // i >= j
  static int CommonSize(int a, int b) {
    if (a == b || b == 0) return a;
    if (a == 0) return b;
    ThrowMixedSizes(a, b);
  }
  [[noreturn, gnu::cold, gnu::noinline]] static void ThrowMixedSizes(int a, int b) {
    throw std::invalid_argument("SecondOrderAutoDiff: operands with " + std::to_string(a) +
                                " and " + std::to_string(b) + " directions are mixed");
  }
  // Sets the size and zeroes the gradient and the Hessian.
  void Resize(int n) {
    size_ = n;
    for (int i = 0; i < n; ++i) gradient_[i] = 0.0;
    for (int k = 0; k < NumPacked(n); ++k) hessian_[k] = 0.0;
  }
  void CopyFrom(const SecondOrderAutoDiff& o) {
    value_ = o.value_;
    size_ = o.size_;
    for (int i = 0; i < size_; ++i) gradient_[i] = o.gradient_[i];
    for (int k = 0; k < NumPacked(size_); ++k) hessian_[k] = o.hessian_[k];
  }
  // *this += c * o.
  SecondOrderAutoDiff& Axpy(double c, const SecondOrderAutoDiff& o) {
    value_ += c * o.value_;
    if (o.size_ == 0) return *this;
    if (size_ == 0) Resize(o.size_);
    CommonSize(size_, o.size_);
    for (int i = 0; i < size_; ++i) gradient_[i] += c * o.gradient_[i];
    for (int k = 0; k < NumPacked(size_); ++k) hessian_[k] += c * o.hessian_[k];
    return *this;
  }
  // *this = x * c (every entry of x times c), in place; *this may be x.
  SecondOrderAutoDiff& SetScaled(const SecondOrderAutoDiff& x, double c) {
    value_ = x.value_ * c;
    size_ = x.size_;
    for (int i = 0; i < size_; ++i) gradient_[i] = x.gradient_[i] * c;
    for (int k = 0; k < NumPacked(size_); ++k) hessian_[k] = x.hessian_[k] * c;
    return *this;
  }
  // a + c * b in one pass, rounded as a copy of a followed by Axpy(c, b) (a constant a gives
  // 0.0 + c * b in the derivatives, as Axpy's Resize does).
  static SecondOrderAutoDiff Sum(const SecondOrderAutoDiff& a, double c,
                                 const SecondOrderAutoDiff& b) {
    if (b.size_ == 0) {
      SecondOrderAutoDiff r(a);
      r.value_ += c * b.value_;
      return r;
    }
    SecondOrderAutoDiff r;
    r.value_ = a.value_ + c * b.value_;
    if (a.size_ == 0) {
      r.size_ = b.size_;
      for (int i = 0; i < r.size_; ++i) r.gradient_[i] = 0.0 + c * b.gradient_[i];
      for (int k = 0; k < NumPacked(r.size_); ++k) r.hessian_[k] = 0.0 + c * b.hessian_[k];
      return r;
    }
    r.size_ = CommonSize(a.size_, b.size_);
    for (int i = 0; i < r.size_; ++i) r.gradient_[i] = a.gradient_[i] + c * b.gradient_[i];
    for (int k = 0; k < NumPacked(r.size_); ++k) r.hessian_[k] = a.hessian_[k] + c * b.hessian_[k];
    return r;
  }
  // *this += c * (a * b) with each entry of the product rounded as operator* rounds it, then
  // added as Axpy adds it: bit-identical to Axpy(c, a * b) without the temporary.
  SecondOrderAutoDiff& AxpyProduct(double c, const SecondOrderAutoDiff& a,
                                   const SecondOrderAutoDiff& b) {
    if (this == &a || this == &b) return Axpy(c, a * b);
    if (a.size_ == 0 || b.size_ == 0) {  // a constant factor: the product is x * s
      const SecondOrderAutoDiff& x = a.size_ == 0 ? b : a;
      const double s = a.size_ == 0 ? a.value_ : b.value_;
      value_ += c * (x.value_ * s);
      if (x.size_ == 0) return *this;
      if (size_ == 0) Resize(x.size_);
      CommonSize(size_, x.size_);
      for (int i = 0; i < size_; ++i) gradient_[i] += c * (x.gradient_[i] * s);
      for (int k = 0; k < NumPacked(size_); ++k) hessian_[k] += c * (x.hessian_[k] * s);
      return *this;
    }
    const int n = CommonSize(a.size_, b.size_);
    value_ += c * (a.value_ * b.value_);
    if (size_ == 0) Resize(n);
    CommonSize(size_, n);
    // *this is neither a nor b (checked above): say so, so that the loops need no alias checks.
    const double av = a.value_, bv = b.value_;
    const double* __restrict ag = a.gradient_.data();
    const double* __restrict bg = b.gradient_.data();
    const double* __restrict ah = a.hessian_.data();
    const double* __restrict bh = b.hessian_.data();
    double* __restrict rg = gradient_.data();
    double* __restrict rh = hessian_.data();
    for (int i = 0; i < n; ++i) rg[i] += c * (av * bg[i] + bv * ag[i]);
    int k = 0;
    for (int i = 0; i < n; ++i) {
      const double ai = ag[i], bi = bg[i];
      for (int j = 0; j <= i; ++j, ++k) {
        rh[k] += c * (av * bh[k] + bv * ah[k] + ai * bg[j] + bi * ag[j]);
      }
    }
    return *this;
  }

  double value_ = 0.0;
  int size_ = 0;
  std::array<double, kMax> gradient_;       // entries [0, size_) valid
  std::array<double, kMaxPacked> hessian_;  // entries [0, size_ (size_ + 1) / 2) valid
};

inline SecondOrderAutoDiff sqrt(const SecondOrderAutoDiff& x) {
  const double s = std::sqrt(x.value());
  return SecondOrderAutoDiff::Chain(s, 0.5 / s, -0.25 / (s * x.value()), x);
}
inline SecondOrderAutoDiff exp(const SecondOrderAutoDiff& x) {
  const double e = std::exp(x.value());
  return SecondOrderAutoDiff::Chain(e, e, e, x);
}
inline SecondOrderAutoDiff log(const SecondOrderAutoDiff& x) {
  const double inv = 1.0 / x.value();
  return SecondOrderAutoDiff::Chain(std::log(x.value()), inv, -inv * inv, x);
}

/// The value part (drops the derivatives).
inline double ValueOf(const SecondOrderAutoDiff& x) { return x.value(); }
/// True when the value and every derivative are exactly zero.
inline bool IsExactlyZero(const SecondOrderAutoDiff& x) { return x.IsExactlyZero(); }
/// Number of directions.
inline int DerivativeSize(const SecondOrderAutoDiff& x) { return x.size(); }
/// No-op: SecondOrderAutoDiff combines a constant (size 0) with any size itself.
inline void MakeCoherent(SecondOrderAutoDiff*, int) {}
/// *r -= a * b (the generic form for double and AutoDiff is in autodiff.h); here without the
/// temporary product, bit-identical.
inline void SubtractProduct(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b,
                            SecondOrderAutoDiff* r) {
  r->SubtractProduct(a, b);
}
/// *r += a * b without the temporary product, bit-identical.
inline void AddProduct(const SecondOrderAutoDiff& a, const SecondOrderAutoDiff& b,
                       SecondOrderAutoDiff* r) {
  r->AddProduct(a, b);
}

}  // namespace hpomdp

namespace Eigen {
/// Lets Eigen matrices hold SecondOrderAutoDiff (a real, non-vectorized scalar).
template <>
struct NumTraits<hpomdp::SecondOrderAutoDiff> : NumTraits<double> {
  using Real = hpomdp::SecondOrderAutoDiff;
  using NonInteger = hpomdp::SecondOrderAutoDiff;
  using Nested = hpomdp::SecondOrderAutoDiff;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 20,
    MulCost = 80
  };
};
}  // namespace Eigen
