#include "hpomdp/estimators/estimator_kinds.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "hpomdp/estimators/hybrid_belief_estimator.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

TEST(EstimatorKindsTest, EveryKindMakesABlockThatSaysItsKindAndStartsFromTheGivenBelief) {
  const HybridModel model = testing::MakeWalledModel();
  const HybridBelief start = HybridBelief::Gaussian(
      Eigen::Vector2d(5, 5), 11.5 * Eigen::Matrix2d::Identity(), Eigen::Vector4d(1, 0, 0, 0));
  std::set<std::string> names;
  for (const EstimatorKind& kind : EstimatorKinds()) {
    EXPECT_TRUE(names.insert(kind.name).second) << "kind '" << kind.name << "' registered twice";
    EXPECT_FALSE(kind.description.empty()) << kind.name;
    const auto block = kind.make(model, start, BeliefEstimatorOptions{});
    ASSERT_NE(block, nullptr) << kind.name;
    EXPECT_EQ(block->kind(), kind.name);
    const auto context = block->CreateDefaultContext();
    const HybridBelief& b = block->GetBelief(*context);
    EXPECT_TRUE(b.MixtureMean().isApprox(start.MixtureMean(), 1e-12)) << kind.name;
    EXPECT_TRUE(b.MixtureCovariance().isApprox(start.MixtureCovariance(), 1e-12)) << kind.name;
    EXPECT_TRUE(b.mode_probabilities().isApprox(start.mode_probabilities(), 1e-12)) << kind.name;
  }
  EXPECT_EQ(DefaultEstimatorKind(), EstimatorKinds().front().name);
  EXPECT_TRUE(names.count("gpb1"));
}

TEST(EstimatorKindsTest, AnUnknownKindIsRefusedWithTheKnownNames) {
  try {
    FindEstimatorKind("kalman");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown estimator kind 'kalman'"), std::string::npos) << what;
    for (const EstimatorKind& kind : EstimatorKinds()) {
      EXPECT_NE(what.find(kind.name), std::string::npos) << what;
    }
  }
  EXPECT_EQ(FindEstimatorKind("gpb1").name, "gpb1");
}

}  // namespace
}  // namespace hpomdp
