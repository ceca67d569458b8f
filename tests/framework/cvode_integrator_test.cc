#include "hpomdp/framework/cvode_integrator.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr double kPi = std::numbers::pi;

// x'' = -x from x = 0, x' = 1, so x(t) = sin t; a witness on x - 0.5 with the given direction
// records the times it fires. sin t = 0.5 rising at pi/6 + 2 pi k, falling at 5 pi/6 + 2 pi k.
class SineCrossing final : public LeafSystem {
 public:
  explicit SineCrossing(WitnessDirection direction) {
    DeclareContinuousState(Eigen::Vector2d(0.0, 1.0));
    witness_ = MakeWitnessFunction("sin t = 0.5", direction, &SineCrossing::Witness,
                                   &SineCrossing::Record);
    log_ = DeclareCacheEntry(std::vector<double>{});
  }
  const std::vector<double>& fired(const Context& context) const {
    return get_mutable_cache_value<std::vector<double>>(context, log_);
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    const Eigen::VectorXd& x = context.get_continuous_state_vector();
    (*xdot)(0) = x(1);
    (*xdot)(1) = -x(0);
  }
  void DoGetWitnessFunctions(const Context&,
                             std::vector<const WitnessFunction*>* w) const override {
    w->push_back(witness_.get());
  }
  double Witness(const Context& context) const {
    return context.get_continuous_state_vector()(0) - 0.5;
  }
  EventStatus Record(const Context& context) const {
    get_mutable_cache_value<std::vector<double>>(context, log_).push_back(context.get_time());
    return EventStatus::Succeeded();
  }
  std::unique_ptr<WitnessFunction> witness_;
  int log_ = 0;
};

// The crossing times CVODE's root finding reports for a direction, over t in [0, 4 pi].
std::vector<double> Crossings(WitnessDirection direction, IntegratorType integrator) {
  SineCrossing system(direction);
  SimulatorConfig config;
  config.integrator = integrator;
  Simulator simulator(system, nullptr, config);
  simulator.AdvanceTo(4 * kPi);
  return system.fired(simulator.get_context());
}

void ExpectTimes(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-7) << "crossing " << i;
}

class CvodeWitnessDirectionTest : public ::testing::TestWithParam<IntegratorType> {};

TEST_P(CvodeWitnessDirectionTest, PositiveThenNonPositiveFiresOnlyFalling) {
  ExpectTimes(Crossings(WitnessDirection::kPositiveThenNonPositive, GetParam()),
              {5 * kPi / 6, 5 * kPi / 6 + 2 * kPi});
}

TEST_P(CvodeWitnessDirectionTest, NegativeThenNonNegativeFiresOnlyRising) {
  ExpectTimes(Crossings(WitnessDirection::kNegativeThenNonNegative, GetParam()),
              {kPi / 6, kPi / 6 + 2 * kPi});
}

TEST_P(CvodeWitnessDirectionTest, CrossesZeroFiresBothWaysInOrder) {
  ExpectTimes(Crossings(WitnessDirection::kCrossesZero, GetParam()),
              {kPi / 6, 5 * kPi / 6, kPi / 6 + 2 * kPi, 5 * kPi / 6 + 2 * kPi});
}

INSTANTIATE_TEST_SUITE_P(BdfAndAdams, CvodeWitnessDirectionTest,
                         ::testing::Values(IntegratorType::kCvodeBdf, IntegratorType::kCvodeAdams));

}  // namespace
}  // namespace hpomdp
