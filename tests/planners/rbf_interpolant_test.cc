#include "hpomdp/planners/rbf_interpolant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hpomdp {
namespace {

double Smooth(const Eigen::VectorXd& x) { return std::sin(x(0)) * std::cos(0.5 * x(1)); }

// A 15 x 15 grid on [0, 3]^2.
Eigen::MatrixXd Grid() {
  Eigen::MatrixXd points(2, 225);
  for (int i = 0; i < 15; ++i) {
    for (int j = 0; j < 15; ++j) points.col(15 * i + j) << 3.0 * i / 14, 3.0 * j / 14;
  }
  return points;
}

TEST(RbfInterpolantTest, ReproducesTheDataAtTheCenters) {
  const Eigen::MatrixXd points = Grid();
  Eigen::VectorXd values(points.cols());
  for (int s = 0; s < points.cols(); ++s) values(s) = Smooth(points.col(s));
  const RbfInterpolant rbf(points, values, 1.0 / (3.0 / 14));
  for (int s = 0; s < points.cols(); ++s) EXPECT_NEAR(rbf.Value(points.col(s)), values(s), 1e-8);
}

TEST(RbfInterpolantTest, InterpolatesASmoothFunctionBetweenTheCenters) {
  const Eigen::MatrixXd points = Grid();
  Eigen::VectorXd values(points.cols());
  for (int s = 0; s < points.cols(); ++s) values(s) = Smooth(points.col(s));
  const RbfInterpolant rbf(points, values, 0.5 / (3.0 / 14));  // half the inverse spacing
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.5, 2.5);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d x(u(rng), u(rng));
    // Measured worst error 1.4e-3 over these points (4e-3 at shape 1 / spacing, 1.4e-5 at 0.3 /
    // spacing): the bound leaves a factor 2 and catches a wrong kernel or a wrong solve.
    EXPECT_NEAR(rbf.Value(x), Smooth(x), 3e-3);
  }
}

TEST(RbfInterpolantTest, ReproducesConstantsExactly) {
  const Eigen::MatrixXd points = Grid();
  const RbfInterpolant rbf(points, Eigen::VectorXd::Constant(points.cols(), 0.7), 2.0, 1e-6);
  EXPECT_NEAR(rbf.Value(Eigen::Vector2d(1.234, 2.5)), 0.7, 1e-12);
  EXPECT_NEAR(rbf.Value(Eigen::Vector2d(10.0, -4.0)), 0.7, 1e-12);
}

TEST(RbfInterpolantTest, RefusesBadInput) {
  const Eigen::MatrixXd points = Grid();
  EXPECT_THROW(RbfInterpolant(points, Eigen::VectorXd::Zero(3), 1.0), std::invalid_argument);
  EXPECT_THROW(RbfInterpolant(points, Eigen::VectorXd::Zero(225), 0.0), std::invalid_argument);
  const RbfInterpolant rbf(points, Eigen::VectorXd::Zero(225), 1.0);
  EXPECT_THROW(rbf.Value(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
