#include "hpomdp/systems/noisy_sensor.h"

#include <gtest/gtest.h>

#include <limits>

#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 2-D, z = x + w: mode "far" (default) W = diag(4, 1); mode "touch" (x0 <= 0)
// W = [[0.01, 0.005], [0.005, 2]].
HybridModel TwoModes() {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d W_touch;
  W_touch << 0.01, 0.005, 0.005, 2.0;
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("far", I, I, Eigen::Vector2d::Zero(), I,
                                   Eigen::Vector2d(1.0, -1.0), Eigen::Matrix2d::Zero(),
                                   Eigen::Vector2d(4.0, 1.0).asDiagonal(), std::nullopt));
  modes.push_back(ModeSpec::Affine(
      "touch", I, I, Eigen::Vector2d::Zero(), I, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Zero(),
      W_touch, GuardSet::Box(Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(0.0, kInf))));
  return HybridModel(2, 2, 2, std::move(modes));
}

// Sample mean and covariance of z over many periods with the given mode.
void Moments(const NoisySensor& sensor, int mode, const Eigen::Vector2d& x, Eigen::Vector2d* mean,
             Eigen::Matrix2d* cov) {
  Simulator simulator(sensor);
  sensor.SetSeed(&simulator.get_mutable_context(), 11);
  sensor.state_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd(x));
  sensor.mode_input().FixValue(&simulator.get_mutable_context(),
                               Eigen::VectorXd::Constant(1, mode));
  std::vector<Eigen::Vector2d> z;
  for (int k = 0; k < 40000; ++k) {
    simulator.AdvanceTo(k + 0.5);
    z.push_back(sensor.measurement_output().Eval(simulator.get_context()));
  }
  mean->setZero();
  for (const auto& v : z) *mean += v;
  *mean /= z.size();
  cov->setZero();
  for (const auto& v : z) *cov += (v - *mean) * (v - *mean).transpose();
  *cov /= (z.size() - 1.0);
}

TEST(NoisySensorTest, MeasurementNoiseFollowsTheTrueMode) {
  const HybridModel model = TwoModes();
  NoisySensor sensor(model);
  const Eigen::Vector2d x(2.0, 3.0);
  for (int mode : {0, 1}) {
    Eigen::Vector2d mean;
    Eigen::Matrix2d cov;
    Moments(sensor, mode, x, &mean, &cov);
    const Eigen::Vector2d expected = mode == 0 ? Eigen::Vector2d(3.0, 2.0) : x;
    const Eigen::Matrix2d& W = model.mode(mode).W;
    const double n = 40000;
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(mean(i), expected(i), 5 * std::sqrt(W(i, i) / n)) << "mode " << mode;
      for (int j = 0; j < 2; ++j) {
        // Standard error of a sample covariance entry: sqrt((W_ii W_jj + W_ij^2) / n).
        const double se = std::sqrt((W(i, i) * W(j, j) + W(i, j) * W(i, j)) / n);
        EXPECT_NEAR(cov(i, j), W(i, j), 5 * se) << "mode " << mode << " entry " << i << j;
      }
    }
  }
}

TEST(NoisySensorTest, ABadModeInputFailsTheSimulation) {
  NoisySensor sensor(TwoModes());
  Simulator simulator(sensor);
  sensor.state_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Zero(2));
  sensor.mode_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Constant(1, 7));
  EXPECT_THROW(simulator.AdvanceTo(1.0), std::runtime_error);
}

}  // namespace
}  // namespace hpomdp
