#include "hpomdp/systems/bouncing_ball.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

TEST(BouncingBallTest, ClosedFormImpactTimes) {
  // h0 = 2 m, g = 10: t1 = sqrt(0.4); flights of 2 e^k t1 after that.
  BouncingBall ball(2.0, 0.5, 10.0);
  const auto times = ball.AnalyticImpactTimes(3);
  const double t1 = std::sqrt(0.4);
  EXPECT_DOUBLE_EQ(times[0], t1);
  EXPECT_DOUBLE_EQ(times[1], t1 + t1);
  EXPECT_DOUBLE_EQ(times[2], t1 + t1 + 0.5 * t1);
}

TEST(BouncingBallTest, SimulatedImpactsAndApexHeights) {
  BouncingBall ball(2.0, 0.5, 10.0);
  Simulator simulator(ball);
  const auto expected = ball.AnalyticImpactTimes(5);
  // Apex between impacts 1 and 2: h = e^2 h0 = 0.5 m, reached halfway.
  simulator.AdvanceTo(0.5 * (expected[0] + expected[1]));
  EXPECT_NEAR(ball.state_output().Eval(simulator.get_context())(0), 0.5, 1e-8);
  simulator.AdvanceTo(expected[4] + 1e-6);
  const auto& got = ball.impact_times(simulator.get_context());
  ASSERT_EQ(got.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(got[k], expected[k], 1e-8);
}

TEST(BouncingBallTest, RejectsBadParameters) {
  EXPECT_THROW(BouncingBall(-1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(BouncingBall(1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
