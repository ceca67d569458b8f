#include "tests/estimators/consistency_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

namespace hpomdp::testing {
namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  if (values.size() % 2 == 1) return values[middle];
  const double upper = values[middle];
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + middle));
}

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / values.size();
}

int KindIndex(const SequenceRun& run, const std::string& kind) {
  for (size_t k = 0; k < run.kinds.size(); ++k) {
    if (run.kinds[k] == kind) return static_cast<int>(k);
  }
  throw std::invalid_argument("sequence '" + run.sequence + "' was not run with kind '" + kind +
                              "'");
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string Percent(double fraction) { return Format("%.1f %%", 100.0 * fraction); }

// The worst step by `badness` of the per-step summaries, written "value (t k)", then " / " and the
// figure over all steps.
std::string WorstAndAll(const std::vector<ConsistencySummary>& steps, const ConsistencySummary& all,
                        const std::function<double(const ConsistencySummary&)>& figure,
                        const std::function<double(double)>& badness,
                        const std::function<std::string(double)>& write) {
  size_t worst = 0;
  for (size_t t = 1; t < steps.size(); ++t) {
    if (badness(figure(steps[t])) > badness(figure(steps[worst]))) worst = t;
  }
  return write(figure(steps[worst])) + " (t " + std::to_string(worst + 1) + ") / " +
         write(figure(all));
}

}  // namespace

ConsistencySummary Summarize(const SequenceRun& run, int kind, int first_step, int last_step,
                             const SummaryOptions& options) {
  ConsistencySummary summary;
  const int n = run.num_states;
  std::vector<std::vector<double>> ratios(n);
  std::vector<double> nees, reference_nees;
  for (size_t seed = 0; seed < run.reference.size(); ++seed) {
    for (int t = first_step; t <= last_step; ++t) {
      const BeliefRecord& ref = run.reference[seed][t - 1];
      const BeliefRecord& ours = run.estimates[kind][seed][t - 1];
      if (run.reference_ess[seed][t - 1] < options.min_reference_ess) {
        ++summary.unreliable;
        continue;
      }
      ++summary.seed_steps;
      summary.reference_outside += ref.inside ? 0 : 1;
      reference_nees.push_back(ref.nees);
      const bool confident = ref.true_mode_probability >= options.confident;
      summary.confident += confident ? 1 : 0;
      if (ours.failed) {
        ++summary.failures;
        ++summary.outside;
        summary.misses += confident ? 1 : 0;
        continue;
      }
      summary.outside += ours.inside ? 0 : 1;
      summary.misses += confident && ours.true_mode_probability < options.missed ? 1 : 0;
      nees.push_back(ours.nees);
      for (int i = 0; i < n; ++i) {
        ratios[i].push_back(std::max(ours.sd(i), options.sd_floor) /
                            std::max(ref.sd(i), options.sd_floor));
      }
    }
  }
  summary.median_sd_ratio.resize(n);
  for (int i = 0; i < n; ++i) summary.median_sd_ratio(i) = Median(ratios[i]);
  summary.mean_nees = Mean(nees);
  summary.median_nees = Median(nees);
  summary.reference_mean_nees = Mean(reference_nees);
  summary.reference_median_nees = Median(reference_nees);
  return summary;
}

std::vector<ConsistencySummary> SummarizeSteps(const SequenceRun& run, int kind,
                                               const SummaryOptions& options) {
  std::vector<ConsistencySummary> steps;
  const int T = run.reference.empty() ? 0 : static_cast<int>(run.reference[0].size());
  for (int t = 1; t <= T; ++t) steps.push_back(Summarize(run, kind, t, t, options));
  return steps;
}

std::string MarkdownTable(const std::vector<SequenceRun>& runs, const std::string& kind,
                          const SummaryOptions& options) {
  std::string table =
      "| sequence | reference | outside 99 %, " + kind +
      " | outside 99 %, reference | median sd ratio x | median sd ratio y | true mode missed | "
      "mean NEES, " +
      kind + " | mean NEES, reference | median NEES, " + kind +
      " / reference | failures | reference unreliable |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto percent = [](double v) { return Percent(v); };
  const auto ratio = [](double v) { return Format("%.2f", v); };
  const auto nees = [](double v) { return Format("%.3g", v); };
  const auto itself = [](double v) { return v; };
  const auto off_one = [](double v) { return std::abs(std::log(v)); };
  for (const SequenceRun& run : runs) {
    const int k = KindIndex(run, kind);
    const std::vector<ConsistencySummary> steps = SummarizeSteps(run, k, options);
    const ConsistencySummary all = Summarize(run, k, 1, static_cast<int>(steps.size()), options);
    std::string row = "| " + run.sequence + " | " + run.reference_name + " | ";
    row += WorstAndAll(
               steps, all, [](const auto& s) { return s.outside_fraction(); }, itself, percent) +
           " | ";
    row += WorstAndAll(
               steps, all, [](const auto& s) { return s.reference_outside_fraction(); }, itself,
               percent) +
           " | ";
    for (int i = 0; i < 2; ++i) {
      row +=
          i < run.num_states
              ? WorstAndAll(
                    steps, all, [i](const auto& s) { return s.median_sd_ratio(i); }, off_one, ratio)
              : std::string("-");
      row += " | ";
    }
    row += WorstAndAll(
               steps, all, [](const auto& s) { return s.miss_fraction(); }, itself, percent) +
           " of " + std::to_string(all.confident) + " | ";
    row += WorstAndAll(
               steps, all, [](const auto& s) { return s.mean_nees; }, itself, nees) +
           " | ";
    row += WorstAndAll(
               steps, all, [](const auto& s) { return s.reference_mean_nees; }, itself, nees) +
           " | ";
    row += nees(all.median_nees) + " / " + nees(all.reference_median_nees) + " | ";
    row += std::to_string(all.failures) + " | " + std::to_string(all.unreliable) + " |\n";
    table += row;
  }
  return table;
}

std::string MarkdownStepTable(const SequenceRun& run, const std::string& kind,
                              const SummaryOptions& options) {
  const int k = KindIndex(run, kind);
  std::string table = "| t | outside 99 %, " + kind +
                      " / reference | median sd ratio | true mode missed | mean NEES, " + kind +
                      " / reference | median NEES, " + kind +
                      " / reference | failures |\n"
                      "|---|---|---|---|---|---|---|\n";
  const std::vector<ConsistencySummary> steps = SummarizeSteps(run, k, options);
  for (size_t t = 0; t < steps.size(); ++t) {
    const ConsistencySummary& s = steps[t];
    std::string ratios;
    for (int i = 0; i < run.num_states; ++i) {
      ratios += (i ? ", " : "") + Format("%.2f", s.median_sd_ratio(i));
    }
    table += "| " + std::to_string(t + 1) + " | " + Percent(s.outside_fraction()) + " / " +
             Percent(s.reference_outside_fraction()) + " | " + ratios + " | " +
             std::to_string(s.misses) + " of " + std::to_string(s.confident) + " | " +
             Format("%.3g", s.mean_nees) + " / " + Format("%.3g", s.reference_mean_nees) + " | " +
             Format("%.3g", s.median_nees) + " / " + Format("%.3g", s.reference_median_nees) +
             " | " + std::to_string(s.failures) + " |\n";
  }
  return table;
}

}  // namespace hpomdp::testing
