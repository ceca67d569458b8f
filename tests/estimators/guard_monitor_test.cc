#include "hpomdp/estimators/guard_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/framework/diagram.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// x' = v (constant), output "x" = x.
class ConstantVelocity final : public LeafSystem {
 public:
  ConstantVelocity(const Eigen::VectorXd& x0, Eigen::VectorXd v) : v_(std::move(v)) {
    DeclareContinuousState(x0);
    DeclareVectorOutputPort("x", static_cast<int>(x0.size()), &ConstantVelocity::CalcX,
                            kContinuousStateTicket);
  }

 private:
  void DoCalcTimeDerivatives(const Context&, Eigen::VectorXd* xdot) const override { *xdot = v_; }
  void CalcX(const Context& context, Eigen::VectorXd* x) const {
    *x = context.get_continuous_state_vector();
  }
  Eigen::VectorXd v_;
};

// 2-D: "free" (default), "box" = [1, 2] x [-1, 1], "box2" = [3, 4] x [-1, inf). The boxes are
// positively separated (no edge between them); free is adjacent to both.
HybridModel TwoBoxes() {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("free", I, I, zero, I, zero, 0.1 * I, I, std::nullopt));
  modes.push_back(ModeSpec::Affine("box", I, I, zero, I, zero, 0.1 * I, I,
                                   GuardSet::Box(Eigen::Vector2d(1, -1), Eigen::Vector2d(2, 1))));
  modes.push_back(
      ModeSpec::Affine("box2", I, I, zero, I, zero, 0.1 * I, I,
                       GuardSet::Box(Eigen::Vector2d(3, -1), Eigen::Vector2d(4, kInf))));
  return HybridModel(2, 2, 2, std::move(modes));
}

std::vector<std::string> WitnessNames(const GuardMonitor& monitor, const Context& context) {
  std::vector<const WitnessFunction*> witnesses;
  monitor.GetWitnessFunctions(context, &witnesses);
  std::vector<std::string> names;
  for (const WitnessFunction* w : witnesses) names.push_back(w->description());
  return names;
}

TEST(GuardMonitorTest, WitnessSetDependsOnTheRecordedMode) {
  const HybridModel model = TwoBoxes();
  ASSERT_FALSE(model.HasEdge(1, 2));
  GuardMonitor monitor(model, GuardMonitor::Input::kState);
  auto context = monitor.CreateDefaultContext();
  EXPECT_TRUE(WitnessNames(monitor, *context).empty());  // -1: not initialized yet
  context->get_mutable_discrete_state(0)(0) = 0;
  // One witness per finite face: entering either box from free (box2 has no upper y face) ...
  EXPECT_EQ(WitnessNames(monitor, *context),
            (std::vector<std::string>{"enter box at x[0] = 1", "enter box at x[0] = 2",
                                      "enter box at x[1] = -1", "enter box at x[1] = 1",
                                      "enter box2 at x[0] = 3", "enter box2 at x[0] = 4",
                                      "enter box2 at x[1] = -1"}));
  // ... and only leaving its own box from a box (the boxes have no edge between them).
  context->get_mutable_discrete_state(0)(0) = 1;
  EXPECT_EQ(WitnessNames(monitor, *context),
            (std::vector<std::string>{"leave box at x[0] = 1", "leave box at x[0] = 2",
                                      "leave box at x[1] = -1", "leave box at x[1] = 1"}));
  context->get_mutable_discrete_state(0)(0) = 2;
  EXPECT_EQ(WitnessNames(monitor, *context),
            (std::vector<std::string>{"leave box2 at x[0] = 3", "leave box2 at x[0] = 4",
                                      "leave box2 at x[1] = -1"}));
}

TEST(GuardMonitorTest, BoxWitnessIsTheLargestBoundViolation) {
  const GuardSet box = GuardSet::Box(Eigen::Vector2d(1, -1), Eigen::Vector2d(2, 1));
  EXPECT_DOUBLE_EQ(GuardMonitor::BoxWitness(box, Eigen::Vector2d(1.5, 0.0)), -0.5);
  EXPECT_DOUBLE_EQ(GuardMonitor::BoxWitness(box, Eigen::Vector2d(1.25, 0.9)), -0.1);
  EXPECT_DOUBLE_EQ(GuardMonitor::BoxWitness(box, Eigen::Vector2d(0.0, 0.5)), 1.0);
  EXPECT_DOUBLE_EQ(GuardMonitor::BoxWitness(box, Eigen::Vector2d(2.5, 4.0)), 3.0);
  EXPECT_DOUBLE_EQ(GuardMonitor::BoxWitness(box, Eigen::Vector2d(2.0, 0.0)), 0.0);
}

// A continuous-time run: x(t) = (0, -1.25) + t (0.5, 0.25). Enters box when x0 reaches 1 (t = 2; y
// is inside from t = 1 on), leaves it at x0 = 2 (t = 4), enters box2 at x0 = 3 (t = 6), leaves it
// at x0 = 4 (t = 8). The motion is straight, so CVODE takes steps far longer than a passage through
// a box: the crossings are found only because each face has its own (monotone) witness.
TEST(GuardMonitorTest, WitnessesStopTheSimulationAtTheAnalyticCrossings) {
  DiagramBuilder builder;
  auto* source = builder.AddSystem(
      std::make_unique<ConstantVelocity>(Eigen::Vector2d(0.0, -1.25), Eigen::Vector2d(0.5, 0.25)));
  source->set_name("source");
  auto* monitor =
      builder.AddSystem(std::make_unique<GuardMonitor>(TwoBoxes(), GuardMonitor::Input::kState));
  monitor->set_name("monitor");
  builder.Connect(source->get_output_port(0), monitor->state_input());
  auto diagram = builder.Build();
  Simulator simulator(*diagram);

  // After every step: (time, recorded mode). A crossing ends a step at its root; its reset is
  // applied at the start of the next step, so the crossing time is the end of the step before the
  // first one that reports the new mode.
  std::vector<std::pair<double, int>> trace;
  simulator.set_monitor([&](const Context& root) {
    const Context& mc = diagram->GetSubsystemContext(*monitor, root);
    trace.emplace_back(root.get_time(), monitor->GetRecordedMode(mc));
    return EventStatus::DidNothing();
  });
  simulator.Initialize();
  EXPECT_EQ(
      monitor->GetRecordedMode(diagram->GetSubsystemContext(*monitor, simulator.get_context())), 0);
  simulator.AdvanceTo(10.0);

  std::vector<std::pair<double, int>> changes;  // (crossing time, new mode)
  for (size_t i = 1; i < trace.size(); ++i) {
    if (trace[i].second != trace[i - 1].second)
      changes.emplace_back(trace[i - 1].first, trace[i].second);
  }
  const std::vector<std::pair<double, int>> expected = {{2.0, 1}, {4.0, 0}, {6.0, 2}, {8.0, 0}};
  ASSERT_EQ(changes.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(changes[i].first, expected[i].first, 1e-8) << "crossing " << i;
    EXPECT_EQ(changes[i].second, expected[i].second) << "crossing " << i;
  }
  // Six face crossings: at t = 1 the y = -1 faces of both boxes are crossed outside the boxes
  // (x0 = 0.5), which records nothing; then the four crossings above.
  EXPECT_EQ(simulator.num_witness_triggers(), 6);
  const Context& mc = diagram->GetSubsystemContext(*monitor, simulator.get_context());
  EXPECT_EQ(monitor->GetRecordedMode(mc), 0);
  // The "mode" output is the active mode of the current state, x = (5, 1.25): free.
  EXPECT_EQ(monitor->output().Eval(mc)(0), 0.0);
}

TEST(GuardMonitorTest, ModeOutputIsTheActiveModeOfTheInput) {
  GuardMonitor monitor(TwoBoxes(), GuardMonitor::Input::kState);
  auto context = monitor.CreateDefaultContext();
  monitor.state_input().FixValue(context.get(), Eigen::Vector2d(1.5, 0.0));
  EXPECT_EQ(monitor.output().Eval(*context)(0), 1.0);
  monitor.state_input().FixValue(context.get(), Eigen::Vector2d(3.5, 100.0));
  EXPECT_EQ(monitor.output().Eval(*context)(0), 2.0);
  monitor.state_input().FixValue(context.get(), Eigen::Vector2d(2.5, 0.0));
  EXPECT_EQ(monitor.output().Eval(*context)(0), 0.0);
  EXPECT_THROW(monitor.belief_input(), std::logic_error);
}

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Mass of N(m, diag(s^2)) in the box [lo, hi] (a product of 1-D masses).
double BoxMass(const Eigen::Vector2d& m, const Eigen::Vector2d& s, const Eigen::Vector2d& lo,
               const Eigen::Vector2d& hi) {
  double mass = 1.0;
  for (int i = 0; i < 2; ++i) mass *= Phi((hi(i) - m(i)) / s(i)) - Phi((lo(i) - m(i)) / s(i));
  return mass;
}

TEST(GuardMonitorTest, ConfidenceIsTheExactGaussianMassOfEachRegion) {
  GuardMonitor monitor(TwoBoxes(), GuardMonitor::Input::kBelief);
  EXPECT_THROW(monitor.state_input(), std::logic_error);
  auto context = monitor.CreateDefaultContext();
  const std::vector<Eigen::Vector2d> means = {Eigen::Vector2d(1.8, 0.2),
                                              Eigen::Vector2d(3.1, -0.4)};
  const std::vector<Eigen::Vector2d> sigmas = {Eigen::Vector2d(0.7, 0.5),
                                               Eigen::Vector2d(0.4, 1.3)};
  const Eigen::Vector2d alpha(0.3, 0.7);
  const HybridBelief belief(alpha, {means[0], means[1]},
                            {Eigen::MatrixXd(sigmas[0].cwiseAbs2().asDiagonal()),
                             Eigen::MatrixXd(sigmas[1].cwiseAbs2().asDiagonal())},
                            Eigen::Vector3d(0.2, 0.5, 0.3));
  monitor.belief_input().FixValue(context.get(), belief);
  const Eigen::VectorXd& confidence = monitor.output().Eval(*context);
  ASSERT_EQ(confidence.size(), 3);
  Eigen::Vector3d expected = Eigen::Vector3d::Zero();
  for (int l = 0; l < 2; ++l) {
    const double box = BoxMass(means[l], sigmas[l], Eigen::Vector2d(1, -1), Eigen::Vector2d(2, 1));
    const double box2 =
        BoxMass(means[l], sigmas[l], Eigen::Vector2d(3, -1), Eigen::Vector2d(4, kInf));
    expected += alpha(l) * Eigen::Vector3d(1.0 - box - box2, box, box2);
  }
  for (int q = 0; q < 3; ++q) EXPECT_NEAR(confidence(q), expected(q), 1e-12) << "mode " << q;
  EXPECT_NEAR(confidence.sum(), 1.0, 1e-12);
  // The masses are of the continuous belief only: the mode probabilities do not enter.
  EXPECT_GT(std::abs(confidence(1) - 0.5), 0.05);

  // A single Gaussian centred in box with a tiny spread: confidence ~ (0, 1, 0).
  monitor.belief_input().FixValue(
      context.get(),
      HybridBelief::Gaussian(Eigen::Vector2d(1.5, 0.0), 1e-4 * Eigen::Matrix2d::Identity(),
                             Eigen::Vector3d(1.0, 0.0, 0.0)));
  const Eigen::VectorXd& sharp = monitor.output().Eval(*context);
  EXPECT_NEAR(sharp(1), 1.0, 1e-12);
  EXPECT_NEAR(sharp(0), 0.0, 1e-12);
  EXPECT_NEAR(sharp(2), 0.0, 1e-12);
}

}  // namespace
}  // namespace hpomdp
