#include "hpomdp/diagrams/experiment.h"

#include <gtest/gtest.h>

namespace hpomdp {
namespace {

TEST(ExperimentTest, RunSeedsAreDistinct) {
  EXPECT_NE(RunSeed(1, 0), RunSeed(1, 1));
  EXPECT_NE(RunSeed(1, 0), RunSeed(2, 0));
  EXPECT_EQ(RunSeed(3, 4), RunSeed(3, 4));
}

}  // namespace
}  // namespace hpomdp
