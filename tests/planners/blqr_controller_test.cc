#include "hpomdp/planners/blqr_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/framework/simulator.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kHorizon = 4;

const Eigen::Matrix2d kASlow{{1.0, 0.2}, {0.0, 0.9}};
const Eigen::Matrix2d kBSlow{{0.1, 0.0}, {0.05, 0.2}};
const Eigen::Matrix2d kAFast{{1.0, 0.5}, {-0.1, 1.0}};
const Eigen::Matrix2d kBFast{{0.3, 0.1}, {0.0, 0.4}};

// "slow" (default) and "fast" (x0 >= 100); n = m = k = 2. The offsets c do not enter the
// tracking LQR.
HybridModel TwoModes() {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec::Affine("slow", kASlow, kBSlow, Eigen::Vector2d(0.3, -0.1), I,
                                   Eigen::Vector2d::Zero(), 0.01 * I, I, std::nullopt));
  modes.push_back(ModeSpec::Affine(
      "fast", kAFast, kBFast, Eigen::Vector2d(-1.0, 2.0), I, Eigen::Vector2d::Zero(), 0.01 * I, I,
      GuardSet::Box(Eigen::Vector2d(100.0, -kInf), Eigen::Vector2d(kInf, kInf))));
  return HybridModel(2, 2, 2, std::move(modes));
}

BlqrControllerOptions Options() {
  BlqrControllerOptions options;
  options.Q = Eigen::Vector2d(1.0, 0.5).asDiagonal();
  options.R = Eigen::Matrix2d{{0.3, 0.05}, {0.05, 0.2}};
  options.Q_final = Eigen::Vector2d(10.0, 5.0).asDiagonal();
  return options;
}

// What the controller reads on "plan" and "plan_step": a plan and the index of its step due now.
struct PlanAndStep {
  BeliefPlan plan;  // empty: no plan yet
  int step = 0;
};

// Fixes the controller's "plan" and "plan_step" inputs to `status`.
void FixPlan(const BlqrController& controller, const PlanAndStep& status, Context* context) {
  controller.plan_input().FixValue(context, status.plan);
  const Eigen::VectorXd step = Eigen::VectorXd::Constant(1, status.step);
  controller.plan_step_input().FixValue(context, step);
}

// A plan of horizon 4 whose most likely mode at step t is modes[t].
PlanAndStep MakeStatus(const std::vector<int>& modes, int step) {
  PlanAndStep status;
  BeliefPlan& plan = status.plan;
  for (int t = 0; t <= kHorizon; ++t) {
    plan.times.push_back(t);
    plan.means.push_back(Eigen::Vector2d(1.0 + 0.5 * t, -0.3 * t));
    plan.covariances.push_back(Eigen::Matrix2d::Identity());
    plan.mode_weights.push_back(modes[t] == 0 ? Eigen::Vector2d(0.8, 0.2)
                                              : Eigen::Vector2d(0.4, 0.6));
    if (t < kHorizon) plan.controls.push_back(Eigen::Vector2d(0.1 * t - 0.2, 0.05 * t));
  }
  plan.mode_names = {"slow", "fast"};
  status.step = step;
  return status;
}

// The first gain of the finite-horizon LQR over (A_i, B_i), i = 0..N-1, by the textbook recursion
// M = R + B'PB, K = M^-1 B'PA, P <- Q + A'PA - A'PB M^-1 B'PA, P_N = Q_final.
Eigen::Matrix2d FirstGain(const std::vector<Eigen::Matrix2d>& A,
                          const std::vector<Eigen::Matrix2d>& B, const BlqrControllerOptions& o) {
  Eigen::Matrix2d P = o.Q_final;
  Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
  for (int i = static_cast<int>(A.size()) - 1; i >= 0; --i) {
    const Eigen::Matrix2d M = o.R + B[i].transpose() * P * B[i];
    const Eigen::Matrix2d BtPA = B[i].transpose() * P * A[i];
    K = M.inverse() * BtPA;
    P = o.Q + A[i].transpose() * P * A[i] - BtPA.transpose() * M.inverse() * BtPA;
  }
  return K;
}

// u = u_nom_s - K (mean - mean_nom_s) with K from the remaining steps s..T-1.
Eigen::Vector2d ExpectedControl(const PlanAndStep& status, const Eigen::Vector2d& mean,
                                const BlqrControllerOptions& o) {
  const int s = status.step;
  std::vector<Eigen::Matrix2d> A, B;
  for (int t = s; t < kHorizon; ++t) {
    const bool fast = status.plan.mode_weights[t](1) > status.plan.mode_weights[t](0);
    A.push_back(fast ? kAFast : kASlow);
    B.push_back(fast ? kBFast : kBSlow);
  }
  const Eigen::Matrix2d K = FirstGain(A, B, o);
  return status.plan.controls[s] - K * (mean - status.plan.means[s]);
}

HybridBelief Belief(const Eigen::Vector2d& mean) {
  return HybridBelief::Gaussian(mean, 0.5 * Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.9, 0.1));
}

// Runs the controller's first update (t = 0) with the given inputs; returns its output.
Eigen::Vector2d ControlAfterFirstUpdate(const BlqrController& controller, const PlanAndStep& status,
                                        const HybridBelief& belief) {
  Simulator simulator(controller);
  FixPlan(controller, status, &simulator.get_mutable_context());
  controller.belief_input().FixValue(&simulator.get_mutable_context(), belief);
  simulator.AdvanceTo(0.5);
  return controller.control_output().Eval(simulator.get_context());
}

TEST(BlqrControllerTest, OneModeControlIsNominalMinusRiccatiGainTimesDeviation) {
  const BlqrControllerOptions options = Options();
  BlqrController controller(TwoModes(), options);
  const std::vector<int> all_slow(kHorizon + 1, 0);
  const Eigen::Vector2d mean_offset(0.4, -0.7);
  for (int step = 0; step < kHorizon; ++step) {
    const PlanAndStep status = MakeStatus(all_slow, step);
    const Eigen::Vector2d mean = Eigen::Vector2d(status.plan.means[step]) + mean_offset;
    const Eigen::Vector2d u = ControlAfterFirstUpdate(controller, status, Belief(mean));
    const Eigen::Vector2d expected = ExpectedControl(status, mean, options);
    EXPECT_NEAR((u - expected).lpNorm<Eigen::Infinity>(), 0.0, 1e-12) << "step " << step;
    // On the nominal mean the control is the nominal one.
    const Eigen::Vector2d on_plan =
        ControlAfterFirstUpdate(controller, status, Belief(status.plan.means[step]));
    EXPECT_NEAR((on_plan - status.plan.controls[step]).lpNorm<Eigen::Infinity>(), 0.0, 1e-15);
  }
  // The gain really is state feedback: the deviation changed the control.
  const PlanAndStep status = MakeStatus(all_slow, 0);
  EXPECT_GT((ExpectedControl(status, Eigen::Vector2d(status.plan.means[0]) + mean_offset, options) -
             status.plan.controls[0])
                .norm(),
            0.1);
}

TEST(BlqrControllerTest, LinearizesWithTheMostLikelyModeAtEachStep) {
  const BlqrControllerOptions options = Options();
  BlqrController controller(TwoModes(), options);
  const std::vector<int> modes = {0, 1, 1, 0, 0};
  const PlanAndStep status = MakeStatus(modes, 0);
  const Eigen::Vector2d mean(1.8, 0.6);
  const Eigen::Vector2d u = ControlAfterFirstUpdate(controller, status, Belief(mean));
  EXPECT_NEAR((u - ExpectedControl(status, mean, options)).lpNorm<Eigen::Infinity>(), 0.0, 1e-12);
  // Using "slow" everywhere would give a different control.
  const PlanAndStep slow = MakeStatus(std::vector<int>(kHorizon + 1, 0), 0);
  EXPECT_GT((u - ExpectedControl(slow, mean, options)).norm(), 1e-3);
}

TEST(BlqrControllerTest, ControlLimitsAreRespected) {
  BlqrControllerOptions options = Options();
  options.u_lower = Eigen::Vector2d(-0.5, -0.2);
  options.u_upper = Eigen::Vector2d(0.5, 0.2);
  BlqrController controller(TwoModes(), options);
  const PlanAndStep status = MakeStatus(std::vector<int>(kHorizon + 1, 0), 1);
  for (const Eigen::Vector2d& offset :
       {Eigen::Vector2d(3.0, -4.0), Eigen::Vector2d(-3.0, 4.0), Eigen::Vector2d(0.05, 0.02)}) {
    const Eigen::Vector2d mean = Eigen::Vector2d(status.plan.means[1]) + offset;
    const Eigen::Vector2d free = ExpectedControl(status, mean, Options());
    const Eigen::Vector2d u = ControlAfterFirstUpdate(controller, status, Belief(mean));
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(u(j), std::clamp(free(j), options.u_lower(j), options.u_upper(j)), 1e-12);
      EXPECT_GE(u(j), options.u_lower(j));
      EXPECT_LE(u(j), options.u_upper(j));
    }
  }
  // The large offsets do saturate (otherwise the test above checks nothing).
  const Eigen::Vector2d big = ExpectedControl(
      status, Eigen::Vector2d(status.plan.means[1]) + Eigen::Vector2d(3.0, -4.0), Options());
  EXPECT_GT(big.cwiseAbs().maxCoeff(), 0.5);
}

TEST(BlqrControllerTest, ZeroControlWithoutAPlanOrPastItsEnd) {
  BlqrController controller(TwoModes(), Options());
  PlanAndStep none;  // an empty plan: none yet
  EXPECT_EQ(ControlAfterFirstUpdate(controller, none, Belief(Eigen::Vector2d(5.0, 5.0))),
            Eigen::Vector2d::Zero());
  PlanAndStep used_up = MakeStatus(std::vector<int>(kHorizon + 1, 0), kHorizon);
  EXPECT_EQ(ControlAfterFirstUpdate(controller, used_up, Belief(Eigen::Vector2d(5.0, 5.0))),
            Eigen::Vector2d::Zero());
  // Before the first update the output is zero too.
  auto context = controller.CreateDefaultContext();
  EXPECT_EQ(controller.control_output().Eval(*context), Eigen::Vector2d::Zero());
}

TEST(BlqrControllerTest, HoldsTheControlBetweenUpdates) {
  const BlqrControllerOptions options = Options();
  BlqrController controller(TwoModes(), options);  // period 1, offset 0
  Simulator simulator(controller);
  const PlanAndStep status = MakeStatus(std::vector<int>(kHorizon + 1, 0), 0);
  const Eigen::Vector2d mean1(1.5, 0.5), mean2(0.0, -1.0);
  FixPlan(controller, status, &simulator.get_mutable_context());
  controller.belief_input().FixValue(&simulator.get_mutable_context(), Belief(mean1));
  simulator.AdvanceTo(0.5);
  const Eigen::Vector2d u1 = controller.control_output().Eval(simulator.get_context());
  EXPECT_NEAR((u1 - ExpectedControl(status, mean1, options)).norm(), 0.0, 1e-12);
  controller.belief_input().FixValue(&simulator.get_mutable_context(), Belief(mean2));
  simulator.AdvanceTo(0.9);  // no update since t = 0: the control is held
  EXPECT_EQ(controller.control_output().Eval(simulator.get_context()), u1);
  simulator.AdvanceTo(1.5);  // the update at t = 1 read the new belief
  EXPECT_NEAR((controller.control_output().Eval(simulator.get_context()) -
               ExpectedControl(status, mean2, options))
                  .norm(),
              0.0, 1e-12);
}

TEST(BlqrControllerTest, RejectsNonAffineModelsAndBadPeriods) {
  std::vector<ModeSpec> modes;
  modes.push_back(ModeSpec{
      "nonlinear", NonlinearDynamics([](const auto& x, const auto& u) { return (x + u).eval(); }),
      AffineObservation{Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero()},
      Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Identity(), std::nullopt});
  EXPECT_THROW(BlqrController(HybridModel(2, 2, 2, std::move(modes)), Options()),
               std::invalid_argument);
  BlqrControllerOptions bad = Options();
  bad.period = 0.0;
  EXPECT_THROW(BlqrController(TwoModes(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
