// The scenario fields the closed loop uses beyond the model: a mixture start belief and its mode
// probabilities (checked against closed-form Gaussian masses), a true start drawn per run (its
// statistics, its determinism and its independence of the thread count), the region-mass
// estimators and the plant's walls apart from the estimator's limits (wired into the blocks, and
// the true state held by the walls).
#include "hpomdp/scenario/scenario_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/episode.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/planners/hybrid_belief_dynamics.h"
#include "hpomdp/scenario/scenario_file.h"
#include "hpomdp/systems/hybrid_plant.h"

namespace hpomdp {
namespace {

// Standard normal CDF, written out here (not the library's) as the independent reference.
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// A 2-D problem of walled's structure: `start`, the top-level `extra` fields (plant, estimator)
// and more `planner` fields given by the caller.
std::string Problem(const std::string& start, const std::string& extra = "",
                    const std::string& planner = "") {
  return R"(dimensions: {states: 2, inputs: 2, outputs: 2}
domain: {lower: [-2, -2], upper: [15, 15]}
modes:
  - name: free
    W: 15
  - name: wall_left
    W: [0.01, 15]
    region: {box: {lower: [-.inf, -.inf], upper: [-1.9, .inf]}}
  - name: goal
    W: 15
    region: {box: {lower: [-0.2, -0.2], upper: [0.2, 0.2]}}
)" + extra +
         "start:\n" + start + R"(
goal: {point: [0, 0], mode: goal, max_steps: 6}
planner: {Q: 0.5, R: 10, horizon: 10, segments: 5)" +
         planner + "}\n";
}

const char* kMixture = R"(  belief:
    components:
      - {weight: 0.25, mean: [5, 5], covariance: 11.5}
      - {weight: 0.75, mean: [-1.95, 3], covariance: [0.0001, 1]}
  true_state: drawn)";

TEST(ScenarioStartTest, MixtureBeliefAndDerivedModeProbabilities) {
  const Scenario s = ParseScenario(Problem(kMixture), "mixture.yaml");
  const HybridBelief b = StartBelief(s);
  ASSERT_EQ(b.num_components(), 2);
  EXPECT_EQ(b.weight(0), 0.25);
  EXPECT_EQ(b.weight(1), 0.75);
  EXPECT_EQ(b.mean(1), Eigen::Vector2d(-1.95, 3));
  // The mixture's moments are what needs one Gaussian reads.
  const Eigen::Vector2d mean = 0.25 * Eigen::Vector2d(5, 5) + 0.75 * Eigen::Vector2d(-1.95, 3);
  EXPECT_NEAR((s.belief_mean - mean).norm(), 0, 1e-14);
  const double d0 = 5 - mean(0), d1 = -1.95 - mean(0);
  EXPECT_NEAR(s.belief_covariance(0, 0), 0.25 * (11.5 + d0 * d0) + 0.75 * (0.0001 + d1 * d1),
              1e-12);
  // Mode probabilities: the weighted masses (diagonal covariances: products of Phi differences).
  const double left = 0.25 * Phi((-1.9 - 5) / std::sqrt(11.5)) + 0.75 * Phi(0.05 / 0.01);
  const double goal_0 = (Phi((0.2 - 5) / std::sqrt(11.5)) - Phi((-0.2 - 5) / std::sqrt(11.5)));
  const double goal = 0.25 * goal_0 * goal_0 +
                      0.75 * (Phi(2.15 / 0.01) - Phi(1.75 / 0.01)) * (Phi(-2.8) - Phi(-3.2));
  EXPECT_NEAR(b.mode_probabilities()(1), left, 1e-12);
  EXPECT_NEAR(b.mode_probabilities()(2), goal, 1e-12);
  EXPECT_NEAR(b.mode_probabilities()(0), 1 - left - goal, 1e-12);
  EXPECT_EQ(b.MostLikelyMode(), 1);
  // The estimator starts from it.
  EXPECT_EQ(StartBelief(s).mode_probabilities(), b.mode_probabilities());
}

TEST(ScenarioStartTest, GivenModeProbabilitiesAreUsedAsGiven) {
  const Scenario s = ParseScenario(Problem(R"(  belief:
    mean: [5, 5]
    covariance: 11.5
    mode_probabilities: {free: 0.25, wall_left: 0.75}
  true_state: [3.5, 2])"),
                                   "given.yaml");
  const HybridBelief b = StartBelief(s);
  EXPECT_EQ(b.num_components(), 1);
  EXPECT_EQ(b.mode_probabilities(), Eigen::Vector3d(0.25, 0.75, 0));
}

TEST(ScenarioStartTest, DrawnTrueStartFollowsTheMixtureWeights) {
  const Scenario s = ParseScenario(Problem(kMixture), "mixture.yaml");
  ASSERT_TRUE(s.draw_true_start);
  EXPECT_EQ(RunTrueStart(s, 7), RunTrueStart(s, 7));
  EXPECT_NE(RunTrueStart(s, 7), RunTrueStart(s, 8));
  // Component 1 sits 0.05 inside the wall band with sd 0.01 in x: its draws have x < -1.8;
  // component 0's do with probability below 0.003. The fraction of such draws is component 1's
  // weight (N = 4000: sd 0.0068).
  const int N = 4000;
  int from_second = 0;
  for (int i = 0; i < N; ++i) {
    const Eigen::VectorXd x = RunTrueStart(s, static_cast<uint64_t>(i));
    ASSERT_TRUE((x.array() >= -2.0).all() && (x.array() <= 15.0).all()) << x.transpose();
    from_second += x(0) < -1.8;
  }
  EXPECT_NEAR(from_second / double(N), 0.75, 4 * 0.0068);
}

// One Gaussian N([-1.5, 5], I) across the wall at x = -2: the draws are the Gaussian truncated
// there, whose mean in x is -1.5 + phi(a) / (1 - Phi(a)), a = -0.5 (the wall at 15 is 16 sd off).
TEST(ScenarioStartTest, DrawnTrueStartIsConditionedOnThePlantWalls) {
  const Scenario s = ParseScenario(Problem(R"(  belief: {mean: [-1.5, 5], covariance: 1}
  true_state: drawn)"),
                                   "straddle.yaml");
  const int N = 4000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < N; ++i) {
    const Eigen::VectorXd x = RunTrueStart(s, static_cast<uint64_t>(i));
    ASSERT_GE(x(0), -2.0);
    sum += x;
  }
  const double a = -0.5;
  const double expected = -1.5 + std::exp(-a * a / 2) / std::sqrt(2 * M_PI) / (1 - Phi(a));
  // The truncated variance is below 1: 4 sd of the mean of N draws is below 4 / sqrt(N) = 0.063,
  // the shift itself 0.51.
  EXPECT_NEAR(sum(0) / N, expected, 4 / std::sqrt(double(N)));
  EXPECT_NEAR(sum(1) / N, 5.0, 4 / std::sqrt(double(N)));
}

// A drawn start in the closed loop: run i starts at RunTrueStart(seed of run i), and the logs do
// not depend on the number of threads.
TEST(ScenarioStartTest, DrawnStartRunsAreTheSameOnAnyThreadCount) {
  const Scenario s = ParseScenario(Problem(kMixture), "mixture.yaml");
  ExperimentOptions options;
  options.runs = 3;
  options.seed = 5;
  options.threads = 1;
  const PlannerRuns one = RunPlanner(s, MakeDirectPlanner(s), options);
  options.threads = 2;
  const PlannerRuns two = RunPlanner(s, MakeDirectPlanner(s), options);
  ASSERT_EQ(one.runs.size(), 3u);
  ASSERT_EQ(two.runs.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(one.runs[i].trajectory.front().true_state, RunTrueStart(s, RunSeed(5, i)));
    EXPECT_EQ(TrajectoryCsv(s, one.runs[i]), TrajectoryCsv(s, two.runs[i])) << i;
  }
  EXPECT_NE(one.runs[0].trajectory.front().true_state, one.runs[1].trajectory.front().true_state);
}

const char* kFixed = R"(  belief: {mean: [5, 5], covariance: 11.5}
  true_state: [3.5, 2])";

TEST(ScenarioStartTest, RegionMassEstimatorsReachThePlannerAndTheEstimator) {
  const Scenario s = ParseScenario(
      Problem(kFixed, "estimator: {kind: gpb1, region_mass: {method: monte_carlo, samples: 300}}\n",
              ", region_mass: {method: fixed_samples, samples: 64, seed: 3}"),
      "masses.yaml");
  EXPECT_EQ(s.planner_region_mass.estimator, MassEstimator::kFixedSamples);
  EXPECT_EQ(s.planner_region_mass.num_samples, 64);
  EXPECT_EQ(s.planner_region_mass.base_seed, 3u);
  const ClosedLoop loop = BuildClosedLoop(s, MakeDirectPlanner(s));
  const RegionMassOptions& e = loop.estimator->options().transition.mass;
  EXPECT_EQ(e.estimator, MassEstimator::kMonteCarlo);
  EXPECT_EQ(e.num_samples, 300);
  const auto dynamics = MakePlanningDynamics(s);
  const auto* hybrid = dynamic_cast<const HybridBeliefDynamics*>(dynamics.get());
  ASSERT_NE(hybrid, nullptr);
  EXPECT_EQ(hybrid->step().options().transition.mass.estimator, MassEstimator::kFixedSamples);
  EXPECT_EQ(hybrid->step().options().transition.mass.num_samples, 64);
  // Monte-Carlo masses in the estimator: runs are reproducible and the same on any thread count.
  ExperimentOptions options;
  options.runs = 2;
  options.threads = 1;
  const PlannerRuns one = RunPlanner(s, MakeDirectPlanner(s), options);
  options.threads = 2;
  const PlannerRuns two = RunPlanner(s, MakeDirectPlanner(s), options);
  ASSERT_EQ(one.runs.size(), 2u);
  ASSERT_EQ(two.runs.size(), 2u);
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(TrajectoryCsv(s, one.runs[i]), TrajectoryCsv(s, two.runs[i]));
}

TEST(ScenarioStartTest, PlantWallsApartFromTheEstimatorLimits) {
  const Scenario s =
      ParseScenario(Problem(kFixed,
                            "plant: {kind: hybrid, walls: {lower: [-1, -1], upper: [14, 14]}}\n"
                            "estimator: {limits: {lower: [-3, -3]}}\n"),
                    "walls.yaml");
  const ClosedLoop loop = BuildClosedLoop(s, MakeDirectPlanner(s));
  const auto& plant = dynamic_cast<const HybridPlant&>(*loop.plant.block);
  EXPECT_EQ(plant.options().domain_lower, Eigen::Vector2d(-1, -1));
  EXPECT_EQ(plant.options().domain_upper, Eigen::Vector2d(14, 14));
  const BeliefEstimatorOptions& u = loop.estimator->options();
  EXPECT_EQ(u.domain_lower, Eigen::Vector2d(-3, -3));
  EXPECT_TRUE(std::isinf(u.domain_upper(0)) && u.domain_upper(0) > 0);
  // The planners keep the domain.
  EXPECT_EQ(MakeDirectPlannerOptions(s).problem.x_lower, Eigen::Vector2d(-2, -2));
  // Without the fields: the domain for both (today's closed loop).
  const Scenario d = ParseScenario(Problem(kFixed), "default.yaml");
  const ClosedLoop dl = BuildClosedLoop(d, MakeDirectPlanner(d));
  EXPECT_EQ(dynamic_cast<const HybridPlant&>(*dl.plant.block).options().domain_lower,
            d.domain_lower);
  EXPECT_EQ(dl.estimator->options().domain_upper, d.domain_upper);
}

}  // namespace
}  // namespace hpomdp
