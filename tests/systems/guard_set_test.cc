#include "hpomdp/systems/hybrid/guard_set.h"

#include <limits>

#include <gtest/gtest.h>

namespace hpomdp {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

TEST(GuardSet, BoxContainsIsClosed) {
  const GuardSet box = GuardSet::Box(Eigen::Vector2d(-kInf, -1), Eigen::Vector2d(-1.9, 1));
  EXPECT_EQ(box.kind(), GuardKind::kBox);
  EXPECT_EQ(box.dimension(), 2);
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(-1.9, 1.0)));
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(-1e300, 0.0)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(-1.8999, 0.0)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(-3, 1.0001)));
  EXPECT_EQ(box.Describe(), "box [-inf, -1.9] x [-1, 1]");
  EXPECT_THROW(box.Contains(Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(GuardSet, BadBoxesNameTheCoordinate) {
  try {
    GuardSet::Box(Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("coordinate 1 has lower 2 > upper 1"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(GuardSet::Box(Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1)),
               std::invalid_argument);
  EXPECT_THROW(GuardSet::Polytope(Eigen::Matrix2d::Zero(), Eigen::Vector2d(1, 1)),
               std::invalid_argument);
}

TEST(GuardSet, PolytopeAndPredicateContain) {
  // Triangle x >= 0, y >= 0, x + y <= 1.
  Eigen::Matrix<double, 3, 2> A;
  A << -1, 0, 0, -1, 1, 1;
  const GuardSet tri = GuardSet::Polytope(A, Eigen::Vector3d(0, 0, 1));
  EXPECT_TRUE(tri.Contains(Eigen::Vector2d(0.2, 0.3)));
  EXPECT_TRUE(tri.Contains(Eigen::Vector2d(0.5, 0.5)));
  EXPECT_FALSE(tri.Contains(Eigen::Vector2d(0.6, 0.5)));
  const GuardSet disk = GuardSet::Predicate(
      2, [](const Eigen::VectorXd& x) { return x.squaredNorm() <= 1.0; }, "unit disk");
  EXPECT_TRUE(disk.Contains(Eigen::Vector2d(0.6, 0.6)));
  EXPECT_FALSE(disk.Contains(Eigen::Vector2d(0.8, 0.8)));
  EXPECT_EQ(disk.Describe(), "predicate 'unit disk' in R^2");
  EXPECT_THROW(disk.lower(), std::logic_error);
}

TEST(GuardSet, BoxSeparationIsExact) {
  const GuardSet left = GuardSet::Box(Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(-1.9, kInf));
  const GuardSet bottom = GuardSet::Box(Eigen::Vector2d(-1.9, -kInf), Eigen::Vector2d(kInf, -1.9));
  const GuardSet goal = GuardSet::Box(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2));
  EXPECT_FALSE(left.IsPositivelySeparatedFrom(bottom));   // share the line x = -1.9
  EXPECT_TRUE(left.IsPositivelySeparatedFrom(goal));      // gap 1.7 in x
  EXPECT_TRUE(goal.IsPositivelySeparatedFrom(bottom));    // gap 1.7 in y
  EXPECT_FALSE(left.OverlapsWithPositiveVolume(bottom));  // touching is not overlapping
  const GuardSet big = GuardSet::Box(Eigen::Vector2d(-3, -3), Eigen::Vector2d(0, 0));
  EXPECT_TRUE(big.OverlapsWithPositiveVolume(goal));
  EXPECT_TRUE(big.OverlapsWithPositiveVolume(left));
}

TEST(GuardSet, PolytopeSeparationIsConservative) {
  const GuardSet goal = GuardSet::Box(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2));
  // x + y >= 1  <=>  -x - y <= -1: the box's max of x + y is 0.4 < 1: separated.
  const GuardSet far = GuardSet::HalfSpace(Eigen::Vector2d(-1, -1), -1.0);
  EXPECT_TRUE(far.IsPositivelySeparatedFrom(goal));
  EXPECT_TRUE(goal.IsPositivelySeparatedFrom(far));
  // x + y >= 0.4 touches the corner (0.2, 0.2): not separated.
  EXPECT_FALSE(GuardSet::HalfSpace(Eigen::Vector2d(-1, -1), -0.4).IsPositivelySeparatedFrom(goal));
  // Opposite half-spaces x <= 0 and x >= 1 (written -2x <= -2): separated; x >= 0: not.
  const GuardSet h1 = GuardSet::HalfSpace(Eigen::Vector2d(1, 0), 0.0);
  EXPECT_TRUE(h1.IsPositivelySeparatedFrom(GuardSet::HalfSpace(Eigen::Vector2d(-2, 0), -2.0)));
  EXPECT_FALSE(h1.IsPositivelySeparatedFrom(GuardSet::HalfSpace(Eigen::Vector2d(-1, 0), 0.0)));
  // Predicates are never proven separated.
  const GuardSet p = GuardSet::Predicate(
      2, [](const Eigen::VectorXd&) { return false; }, "empty");
  EXPECT_FALSE(p.IsPositivelySeparatedFrom(goal));
}

}  // namespace
}  // namespace hpomdp
