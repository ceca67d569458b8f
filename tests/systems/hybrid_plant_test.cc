#include "hpomdp/systems/hybrid_plant.h"

#include <gtest/gtest.h>

#include <limits>

#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two 1-D modes: "slow" (default) x+ = 0.5 x + u + 1, "fast" (x >= 10) x+ = 2 x.
HybridModel TwoModeLine(double process_variance) {
  const Eigen::MatrixXd V = Eigen::MatrixXd::Constant(1, 1, process_variance);
  const Eigen::MatrixXd W = Eigen::MatrixXd::Identity(1, 1);
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("slow", Eigen::MatrixXd::Constant(1, 1, 0.5),
                                   Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Ones(1),
                                   Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Zero(1), V, W,
                                   std::nullopt));
  modes.push_back(ModeSpec::Affine(
      "fast", Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Zero(1, 1),
      Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Zero(1), V, W,
      GuardSet::Box(Eigen::VectorXd::Constant(1, 10.0), Eigen::VectorXd::Constant(1, kInf))));
  return HybridModel(1, 1, 1, std::move(modes));
}

TEST(HybridPlantTest, NoiseFreeStepsFollowTheActiveModeAndTheWalls) {
  HybridPlantOptions options;
  options.domain_lower = Eigen::VectorXd::Constant(1, -100.0);
  options.domain_upper = Eigen::VectorXd::Constant(1, 50.0);
  HybridPlant plant(TwoModeLine(0.0), Eigen::VectorXd::Constant(1, 4.0), options);
  Simulator simulator(plant);
  plant.control_input().FixValue(&simulator.get_mutable_context(),
                                 Eigen::VectorXd::Constant(1, 3.0));
  // By hand: 4 -> 0.5*4+3+1 = 6 -> 7 -> 7.5 -> 7.75 ... while below 10.
  double x = 4.0;
  for (int k = 0; k < 6; ++k) {
    simulator.AdvanceTo(k + 0.5);  // the step at t = k has happened
    x = (x >= 10.0) ? 2.0 * x : 0.5 * x + 4.0;
    EXPECT_DOUBLE_EQ(plant.state_output().Eval(simulator.get_context())(0), x);
  }
  // In the fast mode the state doubles until the wall at 50 stops it.
  plant.SetState(&simulator.get_mutable_context(), Eigen::VectorXd::Constant(1, 20.0));
  EXPECT_EQ(plant.mode_output().Eval(simulator.get_context())(0), 1.0);
  simulator.AdvanceTo(6.5);
  EXPECT_DOUBLE_EQ(plant.state_output().Eval(simulator.get_context())(0), 40.0);
  simulator.AdvanceTo(7.5);
  EXPECT_DOUBLE_EQ(plant.state_output().Eval(simulator.get_context())(0), 50.0);
}

TEST(HybridPlantTest, ProcessNoiseHasTheModelsCovarianceAndIsSeeded) {
  const double variance = 0.25;
  HybridPlant plant(TwoModeLine(variance), Eigen::VectorXd::Zero(1));
  auto sample = [&](uint64_t seed) {
    Simulator simulator(plant);
    plant.SetSeed(&simulator.get_mutable_context(), seed);
    plant.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Zero(1));
    std::vector<double> noise;
    double x = 0.0;
    for (int k = 0; k < 20000; ++k) {
      simulator.AdvanceTo(k + 0.5);
      const double next = plant.state_output().Eval(simulator.get_context())(0);
      noise.push_back(next - (0.5 * x + 1.0));  // x stays far below the fast mode
      x = next;
    }
    return noise;
  };
  const auto a = sample(3), b = sample(3), c = sample(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double mean = 0, sq = 0;
  for (double v : a) mean += v;
  mean /= a.size();
  for (double v : a) sq += (v - mean) * (v - mean);
  const double var = sq / (a.size() - 1);
  const double n = static_cast<double>(a.size());
  EXPECT_NEAR(mean, 0.0, 5 * std::sqrt(variance / n));
  EXPECT_NEAR(var, variance, 5 * variance * std::sqrt(2.0 / n));
}

TEST(HybridPlantTest, BadInputNamesTheField) {
  HybridPlantOptions options;
  options.domain_lower = Eigen::VectorXd::Constant(1, 0.0);
  options.domain_upper = Eigen::VectorXd::Constant(1, 1.0);
  try {
    HybridPlant plant(TwoModeLine(0.0), Eigen::VectorXd::Constant(1, 5.0), options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("initial_state"), std::string::npos) << e.what();
  }
  EXPECT_THROW(HybridPlant(TwoModeLine(0.0), Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
