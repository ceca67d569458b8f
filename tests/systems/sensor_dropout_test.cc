#include "hpomdp/systems/sensor_dropout.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace hpomdp {
namespace {

TEST(SensorDropoutTest, PassesTheMeasurementOutsideTheWindowsAndNaNInside) {
  const SensorDropout dropout(2, {{3.0, 5.0}, {10.0, 10.5}});
  auto context = dropout.CreateDefaultContext();
  dropout.measurement_input().FixValue(context.get(), Eigen::Vector2d(1.5, -2.0));
  // Inside means start <= t < end.
  for (double t : {0.0, 2.999, 5.0, 9.9, 10.5, 20.0}) {
    context->SetTime(t);
    EXPECT_EQ(dropout.measurement_output().Eval(*context), Eigen::Vector2d(1.5, -2.0)) << t;
    EXPECT_EQ(dropout.valid_output().Eval(*context)(0), 1.0) << t;
  }
  for (double t : {3.0, 4.8, 4.999, 10.0, 10.25}) {
    context->SetTime(t);
    EXPECT_TRUE(dropout.measurement_output().Eval(*context).array().isNaN().all()) << t;
    EXPECT_EQ(dropout.valid_output().Eval(*context)(0), 0.0) << t;
  }
  EXPECT_TRUE(dropout.HasDirectFeedthrough(0, 0));
}

TEST(SensorDropoutTest, RejectsBadWindowsNamingThem) {
  EXPECT_THROW(SensorDropout(0, {}), std::invalid_argument);
  try {
    SensorDropout(2, {{1.0, 2.0}, {5.0, 5.0}});
    FAIL() << "an empty window was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("window 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SensorDropout(1, {{0.0, INFINITY}}), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
