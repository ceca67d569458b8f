#include "hpomdp/estimators/normal_distribution.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace hpomdp {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

// Independent reference: Phi2(h, k; rho) = int_{-inf}^{h} phi(x) Phi((k - rho x)/sqrt(1 - rho^2))
// dx, composite Simpson on [-10, h] with 20000 intervals (Phi from std::erfc).
double ReferenceBvn(double h, double k, double rho) {
  auto phi = [](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi); };
  auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  const double s = std::sqrt(1.0 - rho * rho);
  auto f = [&](double x) { return phi(x) * Phi((k - rho * x) / s); };
  const double a = -10.0, b = std::min(h, 10.0);
  const int N = 20000;
  const double dx = (b - a) / N;
  double sum = f(a) + f(b);
  for (int i = 1; i < N; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * dx);
  return sum * dx / 3.0;
}

TEST(NormalDistribution, CdfKnownValues) {
  EXPECT_DOUBLE_EQ(NormalCdf(0.0), 0.5);
  EXPECT_NEAR(NormalCdf(1.0), 0.8413447460685429, 1e-15);
  EXPECT_NEAR(NormalCdf(-1.96), 0.024997895148220435, 1e-16);
  EXPECT_NEAR(NormalCdf(-8.0) / 6.22096057427178e-16, 1.0, 1e-12);
  EXPECT_EQ(NormalCdf(-kInf), 0.0);
  EXPECT_EQ(NormalCdf(kInf), 1.0);
}

TEST(NormalDistribution, QuantileInvertsCdf) {
  for (double p :
       {1e-300, 1e-12, 1e-5, 0.01, 0.02425, 0.1, 0.3, 0.5, 0.77, 0.97, 0.999, 1 - 1e-9}) {
    const double x = NormalQuantile(p);
    const double back = p < 0.5 ? NormalCdf(x) : 1.0 - NormalCdf(-x);
    EXPECT_NEAR(back / p, 1.0, p < 0.5 ? 1e-13 : 1e-9) << "p = " << p;
  }
  EXPECT_EQ(NormalQuantile(0.0), -kInf);
  EXPECT_EQ(NormalQuantile(1.0), kInf);
  EXPECT_THROW(NormalQuantile(1.5), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(std::nan("")), std::invalid_argument);
}

TEST(NormalDistribution, FastQuantileWithinAcklamBound) {
  for (double p : {1e-10, 1e-4, 0.02, 0.0243, 0.2, 0.5, 0.9, 0.975, 0.99999}) {
    const double exact = NormalQuantile(p);
    EXPECT_NEAR(NormalQuantileFast(p), exact, 1.2e-9 * std::max(1.0, std::abs(exact))) << p;
  }
}

TEST(NormalDistribution, LogCdfFarTail) {
  EXPECT_NEAR(LogNormalCdf(-1.0), std::log(NormalCdf(-1.0)), 1e-14);
  // Continuity across the switch to the asymptotic series and the known value at x = -40:
  // log Phi(-40) = -804.608442013754 (from the series / mpmath).
  EXPECT_NEAR(LogNormalCdf(-36.999), std::log(NormalCdf(-36.999)), 1e-9);
  EXPECT_NEAR(LogNormalCdf(-37.001), std::log(NormalCdf(-37.001)), 1e-9);
  EXPECT_NEAR(LogNormalCdf(-40.0), -804.6084420137538, 1e-9);
}

TEST(NormalDistribution, BivariateClosedForms) {
  // Independence, the orthant formula 1/4 + asin(rho)/(2 pi), and the |rho| = 1 limits.
  for (double h : {-2.0, -0.3, 0.0, 1.1}) {
    for (double k : {-1.5, 0.0, 0.7, 2.5}) {
      EXPECT_NEAR(BivariateNormalCdf(h, k, 0.0), NormalCdf(h) * NormalCdf(k), 1e-15);
      EXPECT_NEAR(BivariateNormalCdf(h, k, 1.0), NormalCdf(std::min(h, k)), 1e-15);
      EXPECT_NEAR(BivariateNormalCdf(h, k, -1.0), std::max(0.0, NormalCdf(h) + NormalCdf(k) - 1.0),
                  1e-15);
    }
  }
  for (double rho : {-0.99, -0.8, -0.5, -0.1, 0.2, 0.6, 0.9, 0.95, 0.999}) {
    EXPECT_NEAR(BivariateNormalCdf(0.0, 0.0, rho), 0.25 + std::asin(rho) / (2 * std::numbers::pi),
                1e-15)
        << rho;
  }
  EXPECT_EQ(BivariateNormalCdf(-kInf, 0.3, 0.5), 0.0);
  EXPECT_NEAR(BivariateNormalCdf(kInf, 0.3, 0.5), NormalCdf(0.3), 1e-16);
  EXPECT_NEAR(BivariateNormalCdf(0.3, kInf, 0.5), NormalCdf(0.3), 1e-16);
  EXPECT_THROW(BivariateNormalCdf(0.0, 0.0, 1.01), std::invalid_argument);
}

TEST(NormalDistribution, BivariateMatchesQuadrature) {
  // All three branches of Genz's algorithm (|rho| < 0.3, < 0.75, < 0.925, above).
  for (double rho : {-0.97, -0.93, -0.8, -0.4, -0.2, 0.1, 0.5, 0.74, 0.9, 0.94, 0.99}) {
    for (double h : {-2.5, -0.7, 0.4, 1.8}) {
      for (double k : {-1.2, 0.0, 0.9, 3.0}) {
        EXPECT_NEAR(BivariateNormalCdf(h, k, rho), ReferenceBvn(h, k, rho), 2e-13)
            << h << " " << k << " " << rho;
      }
    }
  }
}

TEST(NormalDistribution, AutoDiffDerivativesMatchCentralDifferences) {
  const double step = 1e-6;
  for (double x : {-3.0, -0.5, 0.0, 1.2}) {
    const AutoDiff ax(x, 1, 0);
    EXPECT_NEAR(NormalCdf(ax).derivatives()(0),
                (NormalCdf(x + step) - NormalCdf(x - step)) / (2 * step), 1e-9);
    EXPECT_NEAR(NormalPdf(ax).derivatives()(0),
                (NormalPdf(x + step) - NormalPdf(x - step)) / (2 * step), 1e-9);
  }
  for (double p : {0.01, 0.3, 0.5, 0.8}) {
    const AutoDiff ap(p, 1, 0);
    EXPECT_NEAR(NormalQuantile(ap).derivatives()(0),
                (NormalQuantile(p + step) - NormalQuantile(p - step)) / (2 * step), 1e-5);
  }
  for (double rho : {-0.6, 0.0, 0.3, 0.95}) {
    const double h = 0.4, k = -0.8;
    const AutoDiff r =
        BivariateNormalCdf(AutoDiff(h, 3, 0), AutoDiff(k, 3, 1), AutoDiff(rho, 3, 2));
    EXPECT_NEAR(r.value(), BivariateNormalCdf(h, k, rho), 0.0);
    EXPECT_NEAR(
        r.derivatives()(0),
        (BivariateNormalCdf(h + step, k, rho) - BivariateNormalCdf(h - step, k, rho)) / (2 * step),
        1e-8);
    EXPECT_NEAR(
        r.derivatives()(1),
        (BivariateNormalCdf(h, k + step, rho) - BivariateNormalCdf(h, k - step, rho)) / (2 * step),
        1e-8);
    EXPECT_NEAR(
        r.derivatives()(2),
        (BivariateNormalCdf(h, k, rho + step) - BivariateNormalCdf(h, k, rho - step)) / (2 * step),
        1e-8);
  }
}

}  // namespace
}  // namespace hpomdp
