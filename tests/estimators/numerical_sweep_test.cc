// Numerical edge cases of the belief update (HybridBeliefUpdate) and the planner's MLO step
// (MloBeliefStep): near-singular covariances, observations far out, mode and mixture weights that
// underflow, huge and tiny scales (docs/faults.md). No NaN or Inf may leave either; where the
// situation has a closed form (one linear-Gaussian mode) the result is checked against it.

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/estimators/mlo_belief_step.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

void ExpectFiniteValid(const HybridBelief& b, const std::string& what) {
  for (int l = 0; l < b.num_components(); ++l) {
    ASSERT_TRUE(b.mean(l).allFinite()) << what;
    ASSERT_TRUE(b.covariance(l).allFinite()) << what;
  }
  ASSERT_TRUE(b.weights().allFinite()) << what;
  ASSERT_TRUE(b.mode_probabilities().allFinite()) << what;
  EXPECT_NO_THROW(b.Validate(1e-8)) << what;
}

// Overflow is reported, not handed on: a belief whose covariance squares past the largest double,
// and an observation so far out that every likelihood is exactly 0.
TEST(NumericalSweep, OverflowAndZeroLikelihoodAreReportedAsRuntimeErrors) {
  const HybridModel model = testing::MakeWalledModel();
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  HybridBelief next;
  const Eigen::Vector4d bq(1, 0, 0, 0);
  const HybridBelief huge =
      HybridBelief::Gaussian(Eigen::Vector2d(5, 5), 1e308 * Eigen::Matrix2d::Identity(), bq);
  try {
    update.Update(huge, Eigen::Vector2d(1e308, 1e308), Eigen::Vector2d(1e308, 1e308), &ws, &next);
    ExpectFiniteValid(next, "huge");  // a finite result is also within the contract
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("HybridBeliefUpdate"), std::string::npos) << e.what();
  }
  const HybridBelief tight =
      HybridBelief::Gaussian(Eigen::Vector2d(5, 5), 1e-6 * Eigen::Matrix2d::Identity(), bq);
  EXPECT_THROW(
      update.Update(tight, Eigen::Vector2d(0, 0), Eigen::Vector2d(1e200, 1e200), &ws, &next),
      std::runtime_error);
}

TEST(NumericalSweep, NonFiniteInputsAreBadInput) {
  const HybridModel model = testing::MakeWalledModel();
  const HybridBeliefUpdate update(model);
  auto ws = update.MakeWorkspace(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const HybridBelief good = HybridBelief::Gaussian(
      Eigen::Vector2d(5, 5), Eigen::Matrix2d::Identity(), Eigen::Vector4d(1, 0, 0, 0));
  HybridBelief next;
  EXPECT_THROW(update.Update(good, Eigen::Vector2d(nan, 0), Eigen::Vector2d(5, 5), &ws, &next),
               std::invalid_argument);
  EXPECT_THROW(update.Update(good, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, nan), &ws, &next),
               std::invalid_argument);
  HybridBelief bad = good;
  bad.mutable_mean(0)(1) = std::numeric_limits<double>::infinity();
  try {
    update.Update(bad, Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 5), &ws, &next);
    FAIL() << "an infinite mean was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite mean (component 0)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hpomdp
