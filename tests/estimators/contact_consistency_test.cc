// The estimator kind under test against the reference filters on every scripted contact sequence
// (tests/estimators/consistency_harness.h), 200 seeds each. Labelled long.
//
// First the reference itself: over the seeds its posterior must be calibrated, as a Bayes filter of
// the true model is by construction: at every step the mean squared error of each axis equals the
// mean posterior variance (within 5 standard errors), and the number of seeds in each mode is a
// likely draw of the posterior mode probabilities (Poisson-binomial tail above 1e-6). Then the kind
// under test, at every step: at most kMaxOutside of the seeds outside its 99 % ellipse (or the
// reference's own fraction at that step where it is higher: the exact posterior is not Gaussian and
// has up to 3.5 % of these seeds outside its own ellipse at a step, 7 of 200 on the strip
// crossing), the median per-axis sd ratio ours / reference within kSdRatio, and over all steps at
// most kMaxMissed of the seed-steps where the reference gives the true mode >= 0.99 with ours
// giving it < 0.9.
//
// Build/run: build/release/tests/estimators/contact_consistency_test (the reference's figures and
// ours are printed per step).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "hpomdp/estimators/estimator_kinds.h"
#include "tests/estimators/consistency_harness.h"
#include "tests/estimators/consistency_summary.h"
#include "tests/estimators/scripted_sequences.h"

namespace hpomdp::testing {
namespace {

constexpr char kKindUnderTest[] = "imm";
constexpr int kSeeds = 200;
constexpr double kMaxOutside = 0.03;
constexpr double kSdRatio = 1.5;
constexpr double kMaxMissed = 0.02;

bool IsRegistered(const std::string& kind) {
  for (const EstimatorKind& k : EstimatorKinds()) {
    if (k.name == kind) return true;
  }
  return false;
}

// The smaller tail P(C <= count) or P(C >= count) of the number C of successes of independent
// Bernoulli(p_k).
double PoissonBinomialTail(const std::vector<double>& p, int count) {
  std::vector<double> distribution(p.size() + 1, 0.0);
  distribution[0] = 1.0;
  for (size_t k = 0; k < p.size(); ++k) {
    for (size_t j = k + 1; j > 0; --j) {
      distribution[j] = distribution[j] * (1.0 - p[k]) + distribution[j - 1] * p[k];
    }
    distribution[0] *= 1.0 - p[k];
  }
  double lower = 0.0, upper = 0.0;
  for (size_t j = 0; j < distribution.size(); ++j) {
    if (static_cast<int>(j) <= count) lower += distribution[j];
    if (static_cast<int>(j) >= count) upper += distribution[j];
  }
  return std::min(lower, upper);
}

// Checks the reference's calibration at every step; returns the worst squared-error z-score and
// the smallest mode-count tail probability.
std::pair<double, double> ExpectCalibratedReference(const SequenceRun& run) {
  double worst_z = 0.0, smallest_tail = 1.0;
  const int T = static_cast<int>(run.reference[0].size());
  for (int t = 0; t < T; ++t) {
    for (int i = 0; i < run.num_states; ++i) {
      std::vector<double> d;
      double mean = 0.0, spread = 0.0;
      for (const auto& seed : run.reference)
        d.push_back(std::pow(seed[t].error(i), 2) - std::pow(seed[t].sd(i), 2));
      for (double v : d) mean += v / d.size();
      for (double v : d) spread += (v - mean) * (v - mean) / (d.size() - 1);
      const double z = spread > 0 ? mean / std::sqrt(spread / d.size()) : 0.0;
      if (std::abs(z) > std::abs(worst_z)) worst_z = z;
      EXPECT_LT(std::abs(z), 5.0) << "step " << t + 1 << ", axis " << i;
    }
    for (int j = 0; j < run.reference[0][t].mode_probabilities.size(); ++j) {
      std::vector<double> p;
      int count = 0;
      for (const auto& seed : run.reference) {
        p.push_back(std::clamp(seed[t].mode_probabilities(j), 0.0, 1.0));
        count += seed[t].true_mode == j ? 1 : 0;
      }
      const double tail = PoissonBinomialTail(p, count);
      smallest_tail = std::min(smallest_tail, tail);
      EXPECT_GT(tail, 1e-6) << "step " << t + 1 << ", mode " << j << ": " << count << " seeds";
    }
  }
  return {worst_z, smallest_tail};
}

class ContactConsistencyTest : public ::testing::TestWithParam<int> {};

TEST_P(ContactConsistencyTest, TheKindUnderTestMatchesACalibratedReference) {
  const ScriptedSequence sequence = ScriptedSequences()[GetParam()];
  const bool registered = IsRegistered(kKindUnderTest);
  ConsistencyOptions options;
  options.num_seeds = kSeeds;
  const std::vector<std::string> kinds =
      registered ? std::vector<std::string>{kKindUnderTest} : std::vector<std::string>{};
  const SequenceRun run = RunSequence(sequence, kinds, options);
  const auto [worst_z, smallest_tail] = ExpectCalibratedReference(run);
  int outside = 0, worst_outside = 0;
  for (size_t t = 0; t < run.reference[0].size(); ++t) {
    int here = 0;
    for (const auto& seed : run.reference) here += seed[t].inside ? 0 : 1;
    outside += here;
    worst_outside = std::max(worst_outside, here);
  }
  std::cout << sequence.name << ", reference " << run.reference_name
            << ": squared error against variance, worst " << worst_z
            << " standard errors; seeds per mode, smallest tail probability " << smallest_tail
            << "; outside its own 99 % ellipse at most " << worst_outside << " of " << kSeeds
            << " seeds at a step, " << outside << " of " << kSeeds * run.reference[0].size()
            << " seed-steps\n";
  if (!registered) {
    GTEST_SKIP() << "the estimator kind '" << kKindUnderTest
                 << "' is not registered (estimators/estimator_kinds.cc); only the reference "
                    "was checked";
  }
  std::cout << MarkdownStepTable(run, kKindUnderTest);
  const std::vector<ConsistencySummary> steps = SummarizeSteps(run, 0);
  for (size_t t = 0; t < steps.size(); ++t) {
    const ConsistencySummary& s = steps[t];
    EXPECT_LE(s.outside_fraction(), std::max(kMaxOutside, s.reference_outside_fraction()))
        << "step " << t + 1 << ": outside the 99 % ellipse " << s.outside << " of " << s.seed_steps
        << " (reference " << s.reference_outside << ")";
    for (int i = 0; i < run.num_states; ++i) {
      EXPECT_LE(std::abs(std::log(s.median_sd_ratio(i))), std::log(kSdRatio))
          << "step " << t + 1 << ", axis " << i << ": median sd ratio " << s.median_sd_ratio(i);
    }
  }
  const ConsistencySummary all = Summarize(run, 0, 1, static_cast<int>(steps.size()));
  std::cout << "true mode missed (reference >= 0.99, " << kKindUnderTest
            << " < 0.9): " << all.misses << " of " << all.confident << " seed-steps ("
            << 100 * all.miss_fraction() << " %); failures " << all.failures << "\n";
  EXPECT_LE(all.miss_fraction(), kMaxMissed);
  EXPECT_EQ(all.failures, 0) << (run.failures[0].empty() ? "" : run.failures[0].front());
}

std::string SequenceName(const ::testing::TestParamInfo<int>& info) {
  const std::vector<ScriptedSequence> sequences = ScriptedSequences();
  std::string name;
  for (char c : sequences[info.param].name) {
    if (std::isalnum(static_cast<unsigned char>(c))) name += c;
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Sequences, ContactConsistencyTest,
                         ::testing::Range(0, static_cast<int>(ScriptedSequences().size())),
                         SequenceName);

}  // namespace
}  // namespace hpomdp::testing
