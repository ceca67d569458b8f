#include "hpomdp/planners/mode_goals.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "tests/planners/walled_model.h"

namespace hpomdp {
namespace {

class ModeGoalsTest : public ::testing::Test {
 protected:
  ModeGoalsTest() : model_(MakeWalledModel()), dynamics_(model_) {
    options_.lower = Eigen::Vector2d(-2, -2);
    options_.upper = Eigen::Vector2d(15, 15);
    options_.tie_break_point = Eigen::Vector2d(0, 0);
  }

  // The smallest exact cost on a grid of spacing 0.1 over the domain.
  double GridMinimum(int q) const {
    double best = 1.0;
    for (int i = 0; i <= 170; ++i) {
      for (int j = 0; j <= 170; ++j) {
        const Eigen::Vector2d x(-2 + 0.1 * i, -2 + 0.1 * j);
        best = std::min(best, ModeConfidenceCost(dynamics_, q, x, Eigen::Matrix2d::Identity()));
      }
    }
    return best;
  }

  HybridModel model_;
  HybridBeliefDynamics dynamics_;
  ModeGoalOptions options_;
};

TEST(HellingerTest, MatchesTheClosedFormAgainstAOneHotVector) {
  // H(p, e_q)^2 = 1 - sum_i sqrt(p_i e_i) = 1 - sqrt(p_q).
  EXPECT_NEAR(HellingerToOneHot(Eigen::Vector2d(0.25, 0.75), 1), std::sqrt(1 - std::sqrt(0.75)),
              1e-15);
  EXPECT_EQ(HellingerToOneHot(Eigen::Vector2d(0.0, 1.0), 1), 0.0);
  EXPECT_EQ(HellingerToOneHot(Eigen::Vector2d(0.0, 1.0), 0), 1.0);
}

TEST_F(ModeGoalsTest, EachWallGoalLiesInItsRegionAtTheGlobalMinimum) {
  for (const char* name : {"wall_left", "wall_bottom"}) {
    const int q = model_.FindMode(name);
    const ModeGoal goal = ComputeModeGoal(dynamics_, q, options_);
    EXPECT_TRUE(model_.mode(q).region->Contains(goal.point))
        << name << ": " << goal.point.transpose();
    // No grid point is better by more than the tie tolerance the goal was allowed to give up
    // (plus 1e-6 for differential evolution's own convergence).
    EXPECT_LE(goal.cost, GridMinimum(q) + options_.tie_tolerance + 1e-6) << name;
    EXPECT_NEAR(goal.cost, HellingerToOneHot(Eigen::Vector2d(goal.confidence, 0), 0), 1e-12);
  }
}

TEST_F(ModeGoalsTest, AFlatMinimumIsResolvedTowardTheTieBreakPoint) {
  // wall_left's confidence does not depend on y: the goal is at the wall, level with the point.
  const ModeGoal goal = ComputeModeGoal(dynamics_, model_.FindMode("wall_left"), options_);
  EXPECT_LE(goal.point(0), -1.99);
  EXPECT_NEAR(goal.point(1), 0.0, 1e-9);
  options_.tie_break_point = Eigen::Vector2d(0, 7);
  EXPECT_NEAR(ComputeModeGoal(dynamics_, model_.FindMode("wall_left"), options_).point(1), 7.0,
              1e-9);
}

// Across a wall (the coordinate in which the confidence changes) the two goals agree within 0.35
// (a third of the confidence's length scale, 1, which 1000 samples over the 17 x 17 domain
// resolve to about their spacing, 0.54), and the sampled goal's exact cost is within 0.1 of the
// optimum. Along the wall the exact map is flat and the interpolant only ripples: there the
// sampled goal is arbitrary, which is why the exact path is the default.
TEST_F(ModeGoalsTest, ThePapersSampledPathAgreesWithTheExactOneAcrossTheWall) {
  ModeGoalOptions sampled = options_;
  sampled.method = ModeGoalMethod::kSampledInterpolated;
  sampled.tie_tolerance = 0.05;
  const std::vector<std::pair<const char*, int>> walls = {{"wall_left", 0}, {"wall_bottom", 1}};
  for (const auto& [name, across] : walls) {
    const int q = model_.FindMode(name);
    const ModeGoal exact = ComputeModeGoal(dynamics_, q, options_);
    const ModeGoal paper = ComputeModeGoal(dynamics_, q, sampled);
    EXPECT_LT(std::abs(exact.point(across) - paper.point(across)), 0.35)
        << name << ": exact " << exact.point.transpose() << ", sampled " << paper.point.transpose();
    EXPECT_LT(paper.cost - exact.cost, 0.1) << name;
  }
}

TEST_F(ModeGoalsTest, TheSameSeedGivesTheSameGoal) {
  const int q = model_.FindMode("wall_bottom");
  EXPECT_EQ(ComputeModeGoal(dynamics_, q, options_).point,
            ComputeModeGoal(dynamics_, q, options_).point);
}

TEST_F(ModeGoalsTest, AMissingDomainIsRefused) {
  options_.lower.resize(0);
  EXPECT_THROW(ComputeModeGoal(dynamics_, 1, options_), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
