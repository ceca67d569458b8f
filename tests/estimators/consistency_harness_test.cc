#include "tests/estimators/consistency_harness.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/framework/math/cholesky.h"
#include "hpomdp/systems/random_source.h"
#include "tests/estimators/consistency_summary.h"

namespace hpomdp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The stated stream layout, followed by hand: the start by rejection from g, then g's next three
// outputs seed the plant, the sensor and the particle filter; the plant's and sensor's semantics.
TEST(ConsistencyHarnessTest, SimulateTruthFollowsTheStatedStreams) {
  const ScriptedSequence s =
      FindScriptedSequence("noisy walled: push into the bottom wall, then slide left");
  for (uint64_t seed : {3u, 4u}) {
    std::mt19937_64 g(seed);
    const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(s.start_covariance).matrixL();
    Eigen::VectorXd x(2), xi(2);
    do {
      DrawStandardNormals(&g, xi);
      x = s.start_mean + L * xi;
    } while ((x.array() < s.domain_lower.array()).any() ||
             (x.array() > s.domain_upper.array()).any());
    std::mt19937_64 plant(g()), sensor(g());
    const uint64_t reference_seed = g();
    const TruePath path = SimulateTruth(s, seed);
    EXPECT_EQ(path.reference_seed, reference_seed);
    ASSERT_EQ(path.states.size(), s.controls.size() + 1);
    EXPECT_EQ(path.states[0], x);
    Eigen::VectorXd next, v(2), w(2), h;
    for (size_t k = 0; k < s.controls.size(); ++k) {
      const int q = s.model.ActiveMode(x);
      s.model.CalcDynamics(q, x, s.controls[k], &next);
      DrawStandardNormals(&plant, v);
      next += CovarianceFactor(s.model.mode(q).V) * v;
      x = next.cwiseMax(s.domain_lower).cwiseMin(s.domain_upper);
      const int q_next = s.model.ActiveMode(x);
      s.model.CalcObservation(q_next, x, &h);
      DrawStandardNormals(&sensor, w);
      const Eigen::VectorXd z =
          h + Eigen::LLT<Eigen::MatrixXd>(s.model.mode(q_next).W).matrixL() * w;
      EXPECT_EQ(path.states[k + 1], x) << "seed " << seed << ", step " << k + 1;
      EXPECT_EQ(path.modes[k + 1], q_next) << "seed " << seed << ", step " << k + 1;
      EXPECT_EQ(path.measurements[k], z) << "seed " << seed << ", step " << k + 1;
    }
  }
}

TEST(ConsistencyHarnessTest, NeesOfKnownCases) {
  const auto nees = [](Eigen::Vector2d e, Eigen::Matrix2d P) { return Nees(e, P); };
  EXPECT_NEAR(nees({2, 1}, Eigen::Vector2d(4, 1).asDiagonal()), 2.0, 1e-15);
  EXPECT_NEAR(nees({1, 1}, Eigen::Matrix2d{{2, 1}, {1, 2}}), 2.0 / 3.0, 1e-15);
  // A pinned coordinate: no error along it adds nothing, any error is infinitely unlikely.
  EXPECT_NEAR(nees({0, 2}, Eigen::Vector2d(0, 1).asDiagonal()), 4.0, 1e-15);
  EXPECT_EQ(nees({1e-3, 2}, Eigen::Vector2d(0, 1).asDiagonal()), kInf);
  // A variance of 1e-30 beside one of 10 is inverted as it is.
  EXPECT_NEAR(nees({1e-15, 0}, Eigen::Vector2d(1e-30, 10).asDiagonal()), 1.0, 1e-12);
  // Perfectly correlated: the error along the line counts, across it is infinitely unlikely.
  EXPECT_NEAR(nees({1, 1}, Eigen::Matrix2d{{1, 1}, {1, 1}}), 1.0, 1e-12);
  EXPECT_EQ(nees({1, -1}, Eigen::Matrix2d{{1, 1}, {1, 1}}), kInf);
  EXPECT_EQ(Nees(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 1)), 0.0);
}

TEST(ConsistencyHarnessTest, ChiSquareQuantiles) {
  EXPECT_NEAR(ChiSquare99(1), 6.634896601021214, 1e-12);
  EXPECT_NEAR(ChiSquare99(2), 9.210340371976184, 1e-12);
  EXPECT_NEAR(ChiSquare99(3), 11.344866730144373, 1e-12);
  EXPECT_THROW(ChiSquare99(4), std::invalid_argument);
}

// An estimator whose third update (at t = 2.8) throws; before that it keeps its belief.
class ThrowsAtTheThirdUpdate final : public BeliefEstimator {
 public:
  ThrowsAtTheThirdUpdate(const HybridModel& model, const HybridBelief& belief,
                         const BeliefEstimatorOptions& options)
      : BeliefEstimator(model, belief, options) {}
  std::string kind() const override { return "throws"; }

 private:
  void DoUpdate(const Context& context, const Eigen::VectorXd&, const Eigen::VectorXd*,
                State*) const override {
    if (context.get_time() > 2.5) throw std::runtime_error("no third update");
  }
};

TEST(ConsistencyHarnessTest, AnUpdateThatThrowsIsARecordedFailure) {
  const EstimatorKind throws{
      "throws", "throws at its third update",
      [](HybridModel model, HybridBelief belief, const BeliefEstimatorOptions& options) {
        return std::make_unique<ThrowsAtTheThirdUpdate>(model, belief, options);
      }};
  ConsistencyOptions options;
  options.num_seeds = 3;
  const ScriptedSequence s = FindScriptedSequence("1-D: push into the wall hard");
  const SequenceRun run = RunSequence(s, std::vector<EstimatorKind>{throws}, options);
  ASSERT_EQ(run.kinds, std::vector<std::string>{"throws"});
  ASSERT_EQ(run.failures[0].size(), 3u);
  EXPECT_EQ(run.failures[0][0], "seed 1, step 3: no third update");
  for (const std::vector<BeliefRecord>& seed : run.estimates[0]) {
    ASSERT_EQ(seed.size(), s.controls.size());
    for (size_t t = 0; t < seed.size(); ++t) EXPECT_EQ(seed[t].failed, t >= 2) << "step " << t + 1;
  }
  const ConsistencySummary all = Summarize(run, 0, 1, static_cast<int>(s.controls.size()));
  EXPECT_EQ(all.failures, 3 * static_cast<int>(s.controls.size() - 2));
  EXPECT_GE(all.outside, all.failures);
}

BeliefRecord Record(double error, double sd, double true_mode_probability, bool failed = false) {
  BeliefRecord r;
  r.failed = failed;
  r.error = Eigen::VectorXd::Constant(1, error);
  r.sd = Eigen::VectorXd::Constant(1, sd);
  r.nees = sd > 0 ? error * error / (sd * sd) : 0.0;
  r.inside = r.nees <= ChiSquare99(1);
  r.true_mode_probability = true_mode_probability;
  r.mode_probabilities = Eigen::Vector2d(true_mode_probability, 1 - true_mode_probability);
  return r;
}

// Three seeds, two steps, counted by hand.
TEST(ConsistencyHarnessTest, SummariesCountTheRecords) {
  SequenceRun run;
  run.num_states = 1;
  run.kinds = {"ours"};
  run.reference = {{Record(0.1, 0.0, 1.0), Record(0.1, 1.0, 0.5)},
                   {Record(1.0, 0.5, 0.995), Record(2.0, 1.0, 0.999)},
                   {Record(0.5, 1.0, 1.0), Record(0.0, 1.0, 1.0)}};
  run.reference_ess = {{kInf, kInf}, {kInf, kInf}, {kInf, 50.0}};
  run.estimates = {{{Record(0.1, 0.05, 0.95), Record(0.1, 2.0, 0.5)},
                    {Record(1.0, 0.1, 0.5), Record(0, 0, 0, true)},
                    {Record(0.5, 2.0, 0.2), Record(0.0, 1.0, 1.0)}}};
  run.failures = {{"seed 2, step 2: failed"}};
  const ConsistencySummary first = Summarize(run, 0, 1, 1, {});
  EXPECT_EQ(first.seed_steps, 3);
  EXPECT_EQ(first.outside, 1);  // seed 2: 1.0 / 0.1 = 10 sds
  EXPECT_EQ(first.reference_outside, 0);
  EXPECT_EQ(first.confident, 3);
  EXPECT_EQ(first.misses, 2);  // seeds 2 and 3
  // Ratios max(sd, 0.01) / max(sd_ref, 0.01): 0.05 / 0.01 = 5, 0.1 / 0.5 = 0.2, 2 / 1 = 2.
  EXPECT_NEAR(first.median_sd_ratio(0), 2.0, 1e-15);
  const ConsistencySummary second = Summarize(run, 0, 2, 2, {});
  EXPECT_EQ(second.unreliable, 1);  // seed 3's reference had 50 effective particles
  EXPECT_EQ(second.seed_steps, 2);
  EXPECT_EQ(second.failures, 1);
  EXPECT_EQ(second.outside, 1);                        // the failure
  EXPECT_EQ(second.reference_outside, 0);              // 2 sds, inside
  EXPECT_EQ(second.confident, 1);                      // seed 2's reference
  EXPECT_EQ(second.misses, 1);                         // ... whose estimator failed
  EXPECT_NEAR(second.median_sd_ratio(0), 2.0, 1e-15);  // the failure is left out
  EXPECT_NEAR(second.mean_nees, 0.0025, 1e-15);
  EXPECT_NEAR(Summarize(run, 0, 1, 2, {}).miss_fraction(), 3.0 / 4.0, 1e-15);
}

}  // namespace
}  // namespace hpomdp::testing
