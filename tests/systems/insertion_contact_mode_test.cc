#include "hpomdp/systems/insertion/insertion_contact_mode.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {
namespace {

double ModeOf(const InsertionContactMode& block, double code) {
  auto context = block.CreateDefaultContext();
  block.contact_input().FixValue(context.get(), Eigen::VectorXd(Eigen::Vector4d(code, 1, 2, 3)));
  return block.mode_output().Eval(*context)(0);
}

TEST(InsertionContactModeTest, TheFourModesPassAndTheSurfaceReadsAsFree) {
  const InsertionContactMode block;
  EXPECT_EQ(ModeOf(block, static_cast<double>(InsertionContact::kFree)), 0.0);
  EXPECT_EQ(ModeOf(block, static_cast<double>(InsertionContact::kEdgeX)), 1.0);
  EXPECT_EQ(ModeOf(block, static_cast<double>(InsertionContact::kEdgeY)), 2.0);
  EXPECT_EQ(ModeOf(block, static_cast<double>(InsertionContact::kCorner)), 3.0);
  EXPECT_EQ(ModeOf(block, static_cast<double>(InsertionContact::kSurface)), 0.0);
}

TEST(InsertionContactModeTest, ACodeThatIsNoContactStateThrowsNamingThePort) {
  const InsertionContactMode block;
  for (double bad : {-1.0, 2.5, 5.0}) {
    try {
      ModeOf(block, bad);
      ADD_FAILURE() << "no error for code " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'contact'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hpomdp
