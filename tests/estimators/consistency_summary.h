#pragma once

// Summaries of a SequenceRun (consistency_harness.h) per step and over all steps, and their
// Markdown tables.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tests/estimators/consistency_harness.h"

namespace hpomdp::testing {

/// How the summaries count.
struct SummaryOptions {
  /// Standard deviations below this are raised to it before the ratio ours / reference is taken
  /// (a coordinate pinned at a wall has sd 0 in the exact posterior).
  double sd_floor = 0.01;
  /// "The reference is sure of the true mode" and "ours misses it".
  double confident = 0.99;
  double missed = 0.9;
  /// Seed-steps where the particle filter's effective sample size is below this are left out of
  /// every figure (its covariance is then that of a handful of particles) and counted apart.
  double min_reference_ess = 100.0;
};

/// One estimator kind's figures over a set of seed-steps (one step's seeds, or every step's).
struct ConsistencySummary {
  /// Seed-steps counted, and those left out for a reference of too few effective particles.
  int seed_steps = 0;
  int unreliable = 0;
  /// Seed-steps whose estimator failed (counted outside the ellipse and missing the true mode).
  int failures = 0;
  /// Seed-steps with the truth outside the 99 % ellipse: ours, the reference's.
  int outside = 0;
  int reference_outside = 0;
  /// Median over the seed-steps of max(sd_ours, floor) / max(sd_reference, floor), per axis
  /// (failures left out).
  Eigen::VectorXd median_sd_ratio;
  /// Seed-steps where the reference gives the true mode >= confident, and of those the ones where
  /// ours gives it < missed.
  int confident = 0;
  int misses = 0;
  /// NEES, failures left out: ours, the reference's.
  double mean_nees = 0.0, median_nees = 0.0;
  double reference_mean_nees = 0.0, reference_median_nees = 0.0;

  double outside_fraction() const { return Fraction(outside, seed_steps); }
  double reference_outside_fraction() const { return Fraction(reference_outside, seed_steps); }
  double miss_fraction() const { return Fraction(misses, confident); }

 private:
  static double Fraction(int count, int of) {
    return of > 0 ? static_cast<double>(count) / of : 0.0;
  }
};

/// Kind `kind` (an index into run.kinds) over the steps first_step..last_step (1-based,
/// inclusive).
ConsistencySummary Summarize(const SequenceRun& run, int kind, int first_step, int last_step,
                             const SummaryOptions& options = {});

/// One summary per step 1..T.
std::vector<ConsistencySummary> SummarizeSteps(const SequenceRun& run, int kind,
                                               const SummaryOptions& options = {});

/// The Markdown table of kind `kind` (by name) over the runs: one row per sequence, each figure
/// as its worst step (with the step) and over all steps.
std::string MarkdownTable(const std::vector<SequenceRun>& runs, const std::string& kind,
                          const SummaryOptions& options = {});

/// The Markdown table of one run and kind, one row per step.
std::string MarkdownStepTable(const SequenceRun& run, const std::string& kind,
                              const SummaryOptions& options = {});

}  // namespace hpomdp::testing
