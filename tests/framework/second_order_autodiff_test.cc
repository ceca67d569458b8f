#include "hpomdp/framework/math/second_order_autodiff.h"

#include <bit>
#include <cstdint>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "hpomdp/framework/math/autodiff.h"
#include "hpomdp/framework/math/cholesky.h"
#include "hpomdp/framework/math/lazy_product.h"

namespace hpomdp {
namespace {

using Jet = SecondOrderAutoDiff;
constexpr int kDirs = 7;

// Empty when a and b are equal bit for bit (signed zeros distinguished), else the first difference.
std::string BitDifference(const Jet& a, const Jet& b) {
  auto same = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  if (!same(a.value(), b.value())) return "value";
  if (a.size() != b.size()) return "size";
  for (int i = 0; i < a.size(); ++i) {
    if (!same(a.gradient(i), b.gradient(i))) return "gradient " + std::to_string(i);
    for (int j = 0; j <= i; ++j) {
      if (!same(a.hessian(i, j), b.hessian(i, j))) return "hessian " + std::to_string(i);
    }
  }
  return "";
}

// A jet with kDirs directions (or a constant, with probability 1/4) and random entries, now and
// then +0 or -0, so that the signed-zero rules of the sums (0 + -0 = +0) are exercised.
Jet RandomJet(std::mt19937_64* rng) {
  std::normal_distribution<double> nd;
  std::uniform_int_distribution<int> pick(0, 15);
  auto entry = [&]() {
    const int p = pick(*rng);
    return p == 0 ? 0.0 : p == 1 ? -0.0 : nd(*rng);
  };
  const double v = entry();
  if (pick(*rng) < 4) return Jet(v);
  // x = v + g' z + z' H z / 2 built from the operators: v + sum_i g_i z_i + sum_ij h_ij z_i z_j.
  Jet x(v);
  for (int i = 0; i < kDirs; ++i) x += entry() * Jet::Variable(0.0, kDirs, i);
  for (int i = 0; i < kDirs; ++i) {
    for (int j = 0; j <= i; ++j) {
      x += entry() * (Jet::Variable(0.0, kDirs, i) * Jet::Variable(0.0, kDirs, j));
    }
  }
  // Now and then a jet of signed zeros (+0 or -0 by the sign of each entry) or a negated one.
  const int p = pick(*rng);
  return p == 0 ? x * 0.0 : p == 1 ? x * -0.0 : p == 2 ? -x : x;
}

MatrixX<Jet> RandomJetMatrix(int rows, int cols, std::mt19937_64* rng) {
  MatrixX<Jet> m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = RandomJet(rng);
  return m;
}

// The product rule, against closed forms: f = x y z at (2, 3, 5) in three directions.
TEST(SecondOrderAutoDiff, ProductHasTheClosedFormDerivatives) {
  const Jet x = Jet::Variable(2.0, 3, 0), y = Jet::Variable(3.0, 3, 1),
            z = Jet::Variable(5.0, 3, 2);
  Jet f;
  f.SetProduct(x, y);
  f *= z;
  EXPECT_EQ(f.value(), 30.0);
  EXPECT_EQ(f.gradient(0), 15.0);  // y z
  EXPECT_EQ(f.gradient(1), 10.0);  // x z
  EXPECT_EQ(f.gradient(2), 6.0);   // x y
  EXPECT_EQ(f.hessian(0, 0), 0.0);
  EXPECT_EQ(f.hessian(1, 0), 5.0);  // z
  EXPECT_EQ(f.hessian(2, 0), 3.0);  // y
  EXPECT_EQ(f.hessian(2, 1), 2.0);  // x
  Jet g(1.0);  // 1 - x y: a constant accumulator takes the product's directions
  g.SubtractProduct(x, y);
  EXPECT_EQ(g.value(), -5.0);
  EXPECT_EQ(g.size(), 3);
  EXPECT_EQ(g.gradient(0), -3.0);
  EXPECT_EQ(g.hessian(1, 0), -1.0);
}

// The in-place forms round every entry as the operators do (product first, then the sum).
TEST(SecondOrderAutoDiff, InPlaceProductsAreBitIdenticalToTheOperators) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const Jet a = RandomJet(&rng), b = RandomJet(&rng), r0 = RandomJet(&rng);
    Jet add = r0, add_ref = r0, sub = r0, sub_ref = r0, set;
    add.AddProduct(a, b);
    add_ref += a * b;
    sub.SubtractProduct(a, b);
    sub_ref -= a * b;
    set.SetProduct(a, b);
    ASSERT_EQ(BitDifference(add, add_ref), "") << trial;
    ASSERT_EQ(BitDifference(sub, sub_ref), "") << trial;
    ASSERT_EQ(BitDifference(set, a * b), "") << trial;
    Jet self = a;  // aliasing the accumulator with a factor
    self.AddProduct(self, b);
    ASSERT_EQ(BitDifference(self, a + a * b), "") << trial;
  }
}

TEST(SecondOrderAutoDiff, MixedDirectionCountsAreAnError) {
  const Jet x = Jet::Variable(1.0, 2, 0), y = Jet::Variable(1.0, 3, 0);
  Jet r(0.0);
  EXPECT_THROW(r.AddProduct(x, y), std::invalid_argument);
  EXPECT_THROW(x * y, std::invalid_argument);
  EXPECT_THROW(x + y, std::invalid_argument);
}

// LazyProductInto against Eigen's own coefficient-based product of the same matrices.
TEST(SecondOrderAutoDiff, LazyProductIntoIsBitIdenticalToEigensLazyProduct) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 30; ++trial) {
    const MatrixX<Jet> A = RandomJetMatrix(3, 4, &rng), B = RandomJetMatrix(4, 2, &rng);
    const MatrixX<Jet> Bt = B.transpose(), D0 = RandomJetMatrix(3, 2, &rng);
    MatrixX<Jet> set, set_ref, add = D0, add_ref = D0, sub = D0, sub_ref = D0;
    LazyProductInto<ProductUpdate::kAssign>(A, B, &set);
    set_ref.noalias() = A.lazyProduct(B);
    LazyProductInto<ProductUpdate::kAdd>(A, Bt.transpose(), &add);
    add_ref.noalias() += A.lazyProduct(Bt.transpose());
    LazyProductInto<ProductUpdate::kSubtract>(A, B, &sub);
    sub_ref.noalias() -= A.lazyProduct(B);
    for (Eigen::Index i = 0; i < set.size(); ++i) {
      ASSERT_EQ(BitDifference(set.data()[i], set_ref.data()[i]), "") << trial << " " << i;
      ASSERT_EQ(BitDifference(add.data()[i], add_ref.data()[i]), "") << trial << " " << i;
      ASSERT_EQ(BitDifference(sub.data()[i], sub_ref.data()[i]), "") << trial << " " << i;
    }
  }
}

// CholeskySolveInPlace's second-order path against the generic loop written with the operators,
// and against the definition: L L' X = B.
TEST(SecondOrderAutoDiff, CholeskySolveIsBitIdenticalToTheGenericLoop) {
  std::mt19937_64 rng(5);
  const int k = 3;
  for (int trial = 0; trial < 30; ++trial) {
    MatrixX<Jet> L = RandomJetMatrix(k, k, &rng);
    for (int i = 0; i < k; ++i) {
      L(i, i) = L(i, i) * L(i, i) + 1.0;  // positive pivots
      for (int j = i + 1; j < k; ++j) L(i, j) = Jet(0.0);
    }
    const MatrixX<Jet> B = RandomJetMatrix(k, 2, &rng);
    MatrixX<Jet> X = B, ref = B;
    CholeskySolveInPlace(L, k, &X);
    for (Eigen::Index c = 0; c < ref.cols(); ++c) {
      for (int i = 0; i < k; ++i) {
        Jet v = ref(i, c);
        for (int j = 0; j < i; ++j) v -= L(i, j) * ref(j, c);
        ref(i, c) = v / L(i, i);
      }
      for (int i = k - 1; i >= 0; --i) {
        Jet v = ref(i, c);
        for (int j = i + 1; j < k; ++j) v -= L(j, i) * ref(j, c);
        ref(i, c) = v / L(i, i);
      }
    }
    for (Eigen::Index i = 0; i < X.size(); ++i) {
      ASSERT_EQ(BitDifference(X.data()[i], ref.data()[i]), "") << trial << " " << i;
    }
    const MatrixX<Jet> LtX = L.transpose().lazyProduct(X);
    const MatrixX<Jet> residual = L.lazyProduct(LtX) - B;
    for (Eigen::Index i = 0; i < residual.size(); ++i) {
      EXPECT_NEAR(residual.data()[i].value(), 0.0, 1e-9 * (1.0 + std::abs(B.data()[i].value())));
    }
  }
}

}  // namespace
}  // namespace hpomdp
