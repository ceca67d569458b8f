#include "tests/estimators/scripted_sequences.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/scenario/scenario_file.h"
#include "hpomdp/scenario/scenario_start.h"
#include "tests/estimators/consistency_harness.h"

namespace hpomdp::testing {
namespace {

void ExpectSameModel(const HybridModel& a, const HybridModel& b) {
  ASSERT_EQ(a.num_states(), b.num_states());
  ASSERT_EQ(a.num_inputs(), b.num_inputs());
  ASSERT_EQ(a.num_outputs(), b.num_outputs());
  ASSERT_EQ(a.num_modes(), b.num_modes());
  EXPECT_EQ(a.default_mode(), b.default_mode());
  for (int q = 0; q < a.num_modes(); ++q) {
    const ModeSpec& x = a.mode(q);
    const ModeSpec& y = b.mode(q);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(a.affine_dynamics(q).A, b.affine_dynamics(q).A) << x.name;
    EXPECT_EQ(a.affine_dynamics(q).B, b.affine_dynamics(q).B) << x.name;
    EXPECT_EQ(a.affine_dynamics(q).c, b.affine_dynamics(q).c) << x.name;
    EXPECT_EQ(a.affine_observation(q).C, b.affine_observation(q).C) << x.name;
    EXPECT_EQ(a.affine_observation(q).d, b.affine_observation(q).d) << x.name;
    EXPECT_EQ(x.V, y.V) << x.name;
    EXPECT_EQ(x.W, y.W) << x.name;
    ASSERT_EQ(x.region.has_value(), y.region.has_value()) << x.name;
    if (x.region) {
      EXPECT_EQ(x.region->lower(), y.region->lower()) << x.name;
      EXPECT_EQ(x.region->upper(), y.region->upper()) << x.name;
    }
    for (int r = 0; r < a.num_modes(); ++r) EXPECT_EQ(a.HasEdge(q, r), b.HasEdge(q, r));
  }
}

TEST(ScriptedSequencesTest, TheWalledModelIsTheShippedScenarioFile) {
  const Scenario scenario = LoadScenarioFile(HPOMDP_WALLED_SCENARIO);
  ExpectSameModel(MakeShippedWalledModel(), scenario.model);
  ExpectSameModel(MakeShippedWalledModel(), scenario.plant_model);
  const auto [lower, upper] = WalledDomain();
  const auto [walls_lower, walls_upper] = PlantWalls(scenario);
  EXPECT_EQ(walls_lower, lower);
  EXPECT_EQ(walls_upper, upper);
  const ScriptedSequence s = FindScriptedSequence("walled: free space out and back");
  EXPECT_EQ(s.start_mean, scenario.belief_mean);
  EXPECT_EQ(s.start_covariance, scenario.belief_covariance);
}

// The harness makes the estimator as the closed loop makes it for walled.yaml.
TEST(ScriptedSequencesTest, TheEstimatorStartsAsInTheClosedLoop) {
  const Scenario scenario = LoadScenarioFile(HPOMDP_WALLED_SCENARIO);
  const ScriptedSequence s = FindScriptedSequence("walled: free space out and back");
  const BeliefEstimatorOptions ours = SequenceEstimatorOptions(s);
  const BeliefEstimatorOptions loop = MakeEstimatorOptions(scenario, 1.0);
  EXPECT_EQ(ours.period, loop.period);
  EXPECT_EQ(ours.offset, loop.offset);
  EXPECT_EQ(ours.transition.epsilon, loop.transition.epsilon);
  EXPECT_EQ(ours.transition.mass.estimator, loop.transition.mass.estimator);
  EXPECT_EQ(ours.transition.mass.num_samples, loop.transition.mass.num_samples);
  EXPECT_EQ(ours.transition.mass.base_seed, loop.transition.mass.base_seed);
  EXPECT_EQ(ours.transition.mass.lattice_points, loop.transition.mass.lattice_points);
  EXPECT_EQ(ours.domain_lower, loop.domain_lower);
  EXPECT_EQ(ours.domain_upper, loop.domain_upper);
  EXPECT_EQ(ours.has_measurement_valid_input, loop.has_measurement_valid_input);
  const HybridBelief a = SequenceStartBelief(s);
  const HybridBelief b = StartBelief(scenario);
  ASSERT_EQ(a.num_components(), b.num_components());
  EXPECT_EQ(a.mean(0), b.mean(0));
  EXPECT_EQ(a.covariance(0), b.covariance(0));
  EXPECT_EQ(a.weights(), b.weights());
  EXPECT_LT((a.mode_probabilities() - b.mode_probabilities()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ScriptedSequencesTest, EverySequenceHasANameOf20To24StepsAndAStartInItsDomain) {
  std::set<std::string> names;
  for (const ScriptedSequence& s : ScriptedSequences()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_GE(s.controls.size(), 20u) << s.name;
    EXPECT_LE(s.controls.size(), 24u) << s.name;
    for (const Eigen::VectorXd& u : s.controls) EXPECT_EQ(u.size(), s.model.num_inputs());
    EXPECT_TRUE((s.start_mean.array() >= s.domain_lower.array()).all() &&
                (s.start_mean.array() <= s.domain_upper.array()).all())
        << s.name;
  }
  EXPECT_THROW(FindScriptedSequence("no such sequence"), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp::testing
