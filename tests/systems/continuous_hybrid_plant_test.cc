#include "hpomdp/systems/continuous_hybrid_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

ModeSpec Mode(std::string name, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
              const Eigen::VectorXd& c, std::optional<GuardSet> region) {
  const int n = static_cast<int>(A.rows());
  return ModeSpec::Affine(std::move(name), A, B, c, Eigen::MatrixXd::Identity(n, n),
                          Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n),
                          Eigen::MatrixXd::Identity(n, n), std::move(region));
}

Eigen::MatrixXd Scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

// 1-D: "low" (default) x' = u; "high" on [1, 3]: x' = 2 u.
HybridModel Line() {
  std::vector<ModeSpec> modes;
  modes.push_back(Mode("low", Scalar(0.0), Scalar(1.0), Eigen::VectorXd::Zero(1), std::nullopt));
  modes.push_back(
      Mode("high", Scalar(0.0), Scalar(2.0), Eigen::VectorXd::Zero(1),
           GuardSet::Box(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 3.0))));
  return HybridModel(1, 1, 1, std::move(modes));
}

// Records (time, mode) after every step. A crossing ends a step at its root and its reset is
// applied at the start of the next step, so the crossing time is the end of the step before the
// first step that reports the new mode.
class ModeTrace {
 public:
  ModeTrace(Simulator* simulator, const ContinuousHybridPlant& plant) {
    simulator->set_monitor([this, &plant](const Context& context) {
      trace_.emplace_back(context.get_time(), plant.GetMode(context));
      return EventStatus::DidNothing();
    });
  }
  std::vector<std::pair<double, int>> Changes() const {
    std::vector<std::pair<double, int>> changes;
    for (size_t i = 1; i < trace_.size(); ++i) {
      if (trace_[i].second != trace_[i - 1].second) {
        changes.emplace_back(trace_[i - 1].first, trace_[i].second);
      }
    }
    return changes;
  }

 private:
  std::vector<std::pair<double, int>> trace_;
};

void ExpectChanges(const std::vector<std::pair<double, int>>& got,
                   const std::vector<std::pair<double, int>>& expected, double tolerance) {
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(got[i].first, expected[i].first, tolerance) << "switch " << i;
    EXPECT_EQ(got[i].second, expected[i].second) << "switch " << i;
  }
}

// x0 = 0, u = 1: x' = 1 until x = 1 (t = 1), x' = 2 in [1, 3] until t = 2, x' = 1 after: x(2.5) =
// 3.5. Then u = -1: x' = -1 back to x = 3 (t = 3), x' = -2 to x = 1 (t = 4), x' = -1: x(5) = 0.
TEST(ContinuousHybridPlantTest, OneDimensionalSwitchTimesAreAnalytic) {
  ContinuousHybridPlant plant(Line(), Eigen::VectorXd::Zero(1));
  Simulator simulator(plant);
  ModeTrace trace(&simulator, plant);
  plant.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Ones(1));
  simulator.AdvanceTo(1.5);
  EXPECT_NEAR(plant.state_output().Eval(simulator.get_context())(0), 2.0, 1e-8);
  EXPECT_EQ(plant.mode_output().Eval(simulator.get_context())(0), 1.0);
  simulator.AdvanceTo(2.5);
  EXPECT_NEAR(plant.state_output().Eval(simulator.get_context())(0), 3.5, 1e-8);
  EXPECT_EQ(plant.GetMode(simulator.get_context()), 0);
  plant.control_input().FixValue(&simulator.get_mutable_context(), -Eigen::VectorXd::Ones(1));
  simulator.AdvanceTo(5.0);
  EXPECT_NEAR(plant.state_output().Eval(simulator.get_context())(0), 0.0, 1e-8);
  EXPECT_EQ(plant.GetMode(simulator.get_context()), 0);
  ExpectChanges(trace.Changes(), {{1.0, 1}, {2.0, 0}, {3.0, 1}, {4.0, 0}}, 1e-8);
}

TEST(ContinuousHybridPlantTest, WitnessSetDependsOnTheRecordedMode) {
  ContinuousHybridPlant plant(Line(), Eigen::VectorXd::Zero(1));
  auto context = plant.CreateDefaultContext();
  auto names = [&] {
    std::vector<const WitnessFunction*> witnesses;
    plant.GetWitnessFunctions(*context, &witnesses);
    std::vector<std::string> out;
    for (const auto* w : witnesses) out.push_back(w->description());
    return out;
  };
  EXPECT_EQ(names(),
            (std::vector<std::string>{"enter high at x[0] = 1", "enter high at x[0] = 3"}));
  plant.SetState(context.get(), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(plant.GetMode(*context), 1);
  EXPECT_EQ(names(),
            (std::vector<std::string>{"leave high at x[0] = 1", "leave high at x[0] = 3"}));
  plant.SetState(context.get(), Eigen::VectorXd::Constant(1, 7.0));
  EXPECT_EQ(plant.GetMode(*context), 0);
}

// 2-D, x0 = (4, 3): "far" (default) x' = -x; "near" (x[0] <= 1) x' = -2 x. x[0] = 4 e^-t reaches 1
// at t = ln 4, where x = (1, 3/4); after that x(t) = (1, 3/4) e^(-2 (t - ln 4)).
TEST(ContinuousHybridPlantTest, ExponentialFlowCrossesAtLogFour) {
  std::vector<ModeSpec> modes;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  modes.push_back(Mode("far", -I, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), std::nullopt));
  modes.push_back(Mode("near", -2.0 * I, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                       GuardSet::Box(Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(1.0, kInf))));
  ContinuousHybridPlant plant(HybridModel(2, 1, 2, std::move(modes)), Eigen::Vector2d(4.0, 3.0));
  Simulator simulator(plant);
  ModeTrace trace(&simulator, plant);
  plant.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Zero(1));
  const double t_cross = std::log(4.0);
  simulator.AdvanceTo(t_cross + 1.0);
  ExpectChanges(trace.Changes(), {{t_cross, 1}}, 1e-8);
  const Eigen::VectorXd x = plant.state_output().Eval(simulator.get_context());
  const double decay = std::exp(-2.0);
  EXPECT_NEAR(x(0), decay, 1e-8);
  EXPECT_NEAR(x(1), 0.75 * decay, 1e-8);
  // Without the switch x would be (4, 3) e^-(ln 4 + 1) = (e^-1, 0.75 e^-1): far from the above.
  EXPECT_GT(std::exp(-1.0) - x(0), 0.2);
}

// 2-D rotation, a curved crossing: "ring" (default) x' = J x (angular speed 1), "top" (y >= 1)
// x' = 2 J x. From (2, 0), y = 2 sin(angle) = 1 at angle pi/6 and 5 pi/6: enter at t = pi/6,
// leave at pi/6 + (2 pi/3) / 2 = pi/2, enter again at pi/2 + 4 pi/3 = 11 pi/6, leave at 13 pi/6.
TEST(ContinuousHybridPlantTest, RotationEntersAndLeavesAtAnalyticTimes) {
  const Eigen::Matrix2d J{{0.0, -1.0}, {1.0, 0.0}};
  std::vector<ModeSpec> modes;
  modes.push_back(Mode("ring", J, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), std::nullopt));
  modes.push_back(Mode("top", 2.0 * J, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                       GuardSet::Box(Eigen::Vector2d(-kInf, 1.0), Eigen::Vector2d(kInf, kInf))));
  ContinuousHybridPlant plant(HybridModel(2, 1, 2, std::move(modes)), Eigen::Vector2d(2.0, 0.0));
  Simulator simulator(plant);
  ModeTrace trace(&simulator, plant);
  plant.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Zero(1));
  simulator.AdvanceTo(2.5 * kPi);
  ExpectChanges(trace.Changes(), {{kPi / 6, 1}, {kPi / 2, 0}, {11 * kPi / 6, 1}, {13 * kPi / 6, 0}},
                1e-8);
  // At 5 pi/2 the angle is 5 pi/6 + (5 pi/2 - 13 pi/6) = 7 pi/6; the radius stays 2. (The
  // state carries CVODE's global error over 8 s of rotation at rtol 1e-10, about 2e-8.)
  const Eigen::VectorXd x = plant.state_output().Eval(simulator.get_context());
  EXPECT_NEAR(x(0), 2.0 * std::cos(7 * kPi / 6), 1e-7);
  EXPECT_NEAR(x(1), 2.0 * std::sin(7 * kPi / 6), 1e-7);
}

TEST(ContinuousHybridPlantTest, PolytopeRegionsAreLocatedToo) {
  // 2-D, x' = (1, 1) everywhere except in the half-plane x + y >= 4 ("past"), where x' = (0, 0).
  // From the origin, x + y = 2 t reaches 4 at t = 2 and the state stops at (2, 2).
  std::vector<ModeSpec> modes;
  const Eigen::Matrix2d Z = Eigen::Matrix2d::Zero();
  modes.push_back(
      Mode("before", Z, Eigen::Vector2d::Zero(), Eigen::Vector2d(1.0, 1.0), std::nullopt));
  modes.push_back(Mode("past", Z, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                       GuardSet::HalfSpace(Eigen::Vector2d(-1.0, -1.0), -4.0)));
  ContinuousHybridPlant plant(HybridModel(2, 1, 2, std::move(modes)), Eigen::Vector2d::Zero());
  Simulator simulator(plant);
  ModeTrace trace(&simulator, plant);
  plant.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Zero(1));
  simulator.AdvanceTo(5.0);
  ExpectChanges(trace.Changes(), {{2.0, 1}}, 1e-8);
  const Eigen::VectorXd x = plant.state_output().Eval(simulator.get_context());
  EXPECT_NEAR(x(0), 2.0, 1e-8);
  EXPECT_NEAR(x(1), 2.0, 1e-8);
}

TEST(ContinuousHybridPlantTest, RejectsBadModelsAndStates) {
  EXPECT_THROW(ContinuousHybridPlant(Line(), Eigen::VectorXd::Zero(2)), std::invalid_argument);
  // No default mode and a start outside every region.
  std::vector<ModeSpec> boxed;
  boxed.push_back(Mode("only", Scalar(0.0), Scalar(1.0), Eigen::VectorXd::Zero(1),
                       GuardSet::Box(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1))));
  const HybridModel only_box(1, 1, 1, std::move(boxed));
  try {
    ContinuousHybridPlant plant(only_box, Eigen::VectorXd::Constant(1, 5.0));
    FAIL() << "a start in no mode was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("initial_state"), std::string::npos) << e.what();
  }
  // Leaving the only region with no default mode fails the simulation.
  ContinuousHybridPlant plant(only_box, Eigen::VectorXd::Constant(1, 0.5));
  Simulator simulator(plant);
  plant.control_input().FixValue(&simulator.get_mutable_context(), Eigen::VectorXd::Ones(1));
  EXPECT_THROW(simulator.AdvanceTo(1.0), std::runtime_error);
  // A predicate region cannot be located.
  std::vector<ModeSpec> predicate;
  predicate.push_back(
      Mode("free", Scalar(0.0), Scalar(1.0), Eigen::VectorXd::Zero(1), std::nullopt));
  predicate.push_back(Mode("odd", Scalar(0.0), Scalar(1.0), Eigen::VectorXd::Zero(1),
                           GuardSet::Predicate(
                               1, [](const Eigen::VectorXd& x) { return x(0) > 2; }, "x > 2")));
  try {
    ContinuousHybridPlant p(HybridModel(1, 1, 1, std::move(predicate)), Eigen::VectorXd::Zero(1));
    FAIL() << "a predicate region was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'odd'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hpomdp
