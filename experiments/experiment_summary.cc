#include "hpomdp/experiments/experiment_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <string>

#include "hpomdp/experiments/version.h"

namespace hpomdp {

namespace {

SummaryStats Summarize(std::vector<double> values) {
  SummaryStats s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(n);
  s.max = values.back();
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.stddev = n > 1 ? std::sqrt(squares / static_cast<double>(n - 1)) : 0.0;
  s.min = values.front();
  auto quantile = [&values, n](double q) {
    const double position = q * static_cast<double>(n - 1);
    const std::size_t below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, n - 1);
    return values[below] +
           (position - static_cast<double>(below)) * (values[above] - values[below]);
  };
  s.q10 = quantile(0.10);
  s.q25 = quantile(0.25);
  s.q75 = quantile(0.75);
  s.q90 = quantile(0.90);
  return s;
}

RunRecord Record(const EpisodeResult& r) {
  RunRecord record;
  record.run = r.run;
  record.seed = r.seed;
  record.outcome = !r.error.empty() ? "error"
                   : r.success      ? "success"
                   : r.terminated   ? "terminated_off_goal"
                                    : "step_limit";
  record.error = r.error;
  record.steps = r.steps;
  record.replans = r.replans;
  record.failed_replans = r.failed_replans;
  record.final_error = r.final_error;
  record.final_error_norm = r.final_error.norm();
  record.final_max_cov_eig = r.final_max_cov_eig;
  record.first_plan_time_s = r.first_plan_time_s;
  record.total_plan_time_s = r.total_plan_time_s;
  record.plan_times_s = r.plan_times_s;
  record.plan_cpu_times_s = r.plan_cpu_times_s;
  record.wall_time_s = r.wall_time_s;
  return record;
}

SummaryStats Summarize(const std::vector<EpisodeResult>& runs, double (*f)(const EpisodeResult&)) {
  std::vector<double> values;
  for (const auto& r : runs) values.push_back(f(r));
  return Summarize(std::move(values));
}

PlannerSummary SummarizePlanner(const Scenario& scenario, const PlannerRuns& p) {
  const auto& runs = p.runs;
  PlannerSummary s;
  s.planner = p.planner;
  s.runs = static_cast<int>(runs.size());
  Eigen::VectorXd error_sum = Eigen::VectorXd::Zero(scenario.goal.size());
  for (const auto& r : runs) {
    s.successes += r.success ? 1 : 0;
    s.terminated += r.terminated ? 1 : 0;
    s.errors += r.error.empty() ? 0 : 1;
    error_sum += r.final_error;
    if (!r.first_plan.hierarchical.mode_sequence.empty()) {
      s.chosen_sequences.push_back(r.first_plan.hierarchical.mode_sequence);
    }
  }
  // Divided by at least 1, so that no runs give zeros.
  const double count = std::max<double>(1.0, static_cast<double>(runs.size()));
  s.success_rate = runs.empty() ? 0.0 : s.successes / count;
  using R = EpisodeResult;
  s.plan_time_s = Summarize(runs, [](const R& r) { return r.first_plan_time_s; });
  s.total_time_s = Summarize(runs, [](const R& r) { return r.total_plan_time_s; });
  s.final_error_mean = error_sum / count;
  s.final_error_norm = Summarize(runs, [](const R& r) { return r.final_error.norm(); });
  s.final_max_cov_eig = Summarize(runs, [](const R& r) { return r.final_max_cov_eig; });
  s.replans = Summarize(runs, [](const R& r) { return static_cast<double>(r.replans); });
  s.failed_replans =
      Summarize(runs, [](const R& r) { return static_cast<double>(r.failed_replans); });
  s.steps = Summarize(runs, [](const R& r) { return static_cast<double>(r.steps); });
  if (!runs.empty()) s.mode_sequence = runs.front().mode_sequence;
  s.missing_runs = p.missing;
  for (const auto& r : runs) s.run_records.push_back(Record(r));
  return s;
}

nlohmann::json StatsJson(const SummaryStats& s) {
  return {{"median", s.median}, {"mean", s.mean}, {"max", s.max},
          {"stddev", s.stddev}, {"min", s.min},   {"q10", s.q10},
          {"q25", s.q25},       {"q75", s.q75},   {"q90", s.q90}};
}

std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json RecordJson(const RunRecord& r) {
  return {{"run", r.run},
          {"seed", r.seed},
          {"outcome", r.outcome},
          {"error", r.error},
          {"steps", r.steps},
          {"replans", r.replans},
          {"failed_replans", r.failed_replans},
          {"final_error", ToVector(r.final_error)},
          {"final_error_norm", r.final_error_norm},
          {"final_max_cov_eig", r.final_max_cov_eig},
          {"first_plan_time_s", r.first_plan_time_s},
          {"total_plan_time_s", r.total_plan_time_s},
          {"plan_times_s", r.plan_times_s},
          {"plan_cpu_times_s", r.plan_cpu_times_s},
          {"wall_time_s", r.wall_time_s}};
}

nlohmann::json PlannerJson(const PlannerSummary& s) {
  nlohmann::json pj;
  pj["runs"] = s.runs;
  pj["successes"] = s.successes;
  pj["success_rate"] = s.success_rate;
  pj["terminated"] = s.terminated;
  pj["errors"] = s.errors;
  // Without a finished run there is nothing to summarize: null, never a figure of 0.
  const bool data = s.runs > 0;
  const auto stats = [data](const SummaryStats& x) { return data ? StatsJson(x) : nullptr; };
  if (!data) pj["success_rate"] = nullptr;
  pj["plan_time_s"] = stats(s.plan_time_s);
  pj["total_time_s"] = stats(s.total_time_s);
  const Eigen::VectorXd& e = s.final_error_mean;
  pj["final_error"] = {{"mean", data ? nlohmann::json(ToVector(e)) : nullptr},
                       {"mean_norm", data ? nlohmann::json(s.final_error_norm.mean) : nullptr},
                       {"norm", stats(s.final_error_norm)}};
  pj["final_max_cov_eig"] = stats(s.final_max_cov_eig);
  pj["replans"] = stats(s.replans);
  pj["failed_replans"] = stats(s.failed_replans);
  pj["steps"] = stats(s.steps);
  pj["mode_sequence"] = s.mode_sequence;
  if (!s.chosen_sequences.empty()) pj["chosen_sequences"] = s.chosen_sequences;
  pj["missing_runs"] = s.missing_runs;
  pj["run_records"] = nlohmann::json::array();
  for (const RunRecord& r : s.run_records) pj["run_records"].push_back(RecordJson(r));
  return pj;
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string VectorText(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Format("%.3f", v(i));
  return s + "]";
}

}  // namespace

ExperimentSummary SummarizeExperiment(const Scenario& scenario, uint64_t seed,
                                      const std::vector<PlannerRuns>& results) {
  ExperimentSummary summary;
  summary.scenario = scenario.name;
  summary.seed = seed;
  summary.version = Version();
  summary.runs =
      results.empty()
          ? 0
          : static_cast<int>(results.front().runs.size() + results.front().missing.size());
  for (const PlannerRuns& p : results) summary.planners.push_back(SummarizePlanner(scenario, p));
  return summary;
}

std::string SummaryJson(const ExperimentSummary& summary) {
  nlohmann::json j;
  j["scenario"] = summary.scenario;
  j["seed"] = summary.seed;
  j["runs"] = summary.runs;
  j["interrupted"] = summary.interrupted;
  if (summary.interrupted) j["signal"] = summary.signal;
  j["threads"] = summary.threads;
  j["version"] = summary.version;
  j["command_line"] = summary.command_line;
  if (summary.ranks > 1) {
    j["ranks"] = summary.ranks;
    j["failed_ranks"] = nlohmann::json::array();
    for (const RankFailure& f : summary.failed_ranks) {
      j["failed_ranks"].push_back({{"rank", f.rank},
                                   {"planner", f.planner},
                                   {"error", f.error},
                                   {"missing_runs", f.missing_runs}});
    }
  }
  j["planners"] = nlohmann::json::object();
  for (const PlannerSummary& s : summary.planners) j["planners"][s.planner] = PlannerJson(s);
  return j.dump(2) + "\n";
}

namespace {

std::string MeanSd(const char* format, const SummaryStats& s) {
  return Format(format, s.mean) + " +- " + Format(format, s.stddev);
}

// When two planners ran, the ratio of a figure of the second to the first's (`--planner both`:
// direct/hierarchical, the paper's comparison), otherwise empty.
std::string Ratio(const ExperimentSummary& summary, double (*f)(const PlannerSummary&)) {
  if (summary.planners.size() != 2) return "";
  if (summary.planners[0].runs == 0 || summary.planners[1].runs == 0) return "no data";
  if (f(summary.planners[0]) == 0.0) return "";
  return Format("%.2f", f(summary.planners[1]) / f(summary.planners[0]));
}

// The ratio column's heading: "<second>/<first>".
std::string RatioHeading(const ExperimentSummary& summary) {
  return summary.planners[1].planner + "/" + summary.planners[0].planner;
}

}  // namespace

std::string ResultsTable(const ExperimentSummary& summary) {
  std::ostringstream out;
  char line[320];
  const bool ratios = !Ratio(summary, [](const PlannerSummary&) { return 1.0; }).empty();
  std::snprintf(line, sizeof line, "%-36s", ("scenario " + summary.scenario).c_str());
  out << line;
  for (const PlannerSummary& s : summary.planners) {
    std::snprintf(line, sizeof line, " %20s", s.planner.c_str());
    out << line;
  }
  out << (ratios ? "   " + RatioHeading(summary) + "\n" : "\n");
  using S = PlannerSummary;
  auto row = [&](const char* label, const std::function<std::string(const S&)>& cell,
                 double (*ratio)(const S&)) {
    std::snprintf(line, sizeof line, "%-36s", label);
    out << line;
    for (const S& s : summary.planners) {
      // A planner without a finished run has no figures: "no data", never 0.000 +- 0.000.
      const bool data = s.runs > 0 || std::string(label) == "runs";
      std::snprintf(line, sizeof line, " %20s", data ? cell(s).c_str() : "no data");
      out << line;
    }
    if (ratios && ratio != nullptr) out << "   " << Ratio(summary, ratio);
    out << "\n";
  };
  row(
      "runs", [](const S& s) { return std::to_string(s.runs); }, nullptr);
  row(
      "successes",
      [](const S& s) {
        return std::to_string(s.successes) + " (" + Format("%.0f", 100 * s.success_rate) + " %)";
      },
      nullptr);
  row(
      "total planning time per run (s)", [](const S& s) { return MeanSd("%.3f", s.total_time_s); },
      [](const S& s) { return s.total_time_s.mean; });
  row(
      "first plan time, median (s)",
      [](const S& s) { return Format("%.4f", s.plan_time_s.median); },
      [](const S& s) { return s.plan_time_s.median; });
  row(
      "final error, mean", [](const S& s) { return VectorText(s.final_error_mean); }, nullptr);
  row(
      "final error norm", [](const S& s) { return MeanSd("%.3f", s.final_error_norm); },
      [](const S& s) { return s.final_error_norm.mean; });
  row(
      "final max belief uncertainty",
      [](const S& s) { return MeanSd("%.4f", s.final_max_cov_eig); },
      [](const S& s) { return s.final_max_cov_eig.mean; });
  row(
      "steps", [](const S& s) { return MeanSd("%.1f", s.steps); }, nullptr);
  row(
      "replans", [](const S& s) { return MeanSd("%.1f", s.replans); }, nullptr);
  row(
      "failed replans", [](const S& s) { return MeanSd("%.1f", s.failed_replans); }, nullptr);
  out << "(mean +- standard deviation over the runs; final max belief uncertainty is the largest\n"
         " eigenvalue of the final belief covariance)\n";
  if (summary.interrupted) {
    out << "interrupted by " << summary.signal << ": figures of the finished runs only (";
    for (std::size_t i = 0; i < summary.planners.size(); ++i) {
      const PlannerSummary& s = summary.planners[i];
      out << (i ? ", " : "") << s.planner << " " << s.runs << " of " << summary.runs;
    }
    out << ")\n";
  }
  for (const RankFailure& f : summary.failed_ranks) {
    out << "rank " << f.rank << " failed (" << f.planner << ", " << f.missing_runs.size()
        << " runs missing): figures of the finished runs only\n";
  }
  return out.str();
}

}  // namespace hpomdp
