#include "hpomdp/diagrams/experiment_summary.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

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
  return s;
}

double Mean(const std::vector<EpisodeResult>& runs, double (*f)(const EpisodeResult&)) {
  double sum = 0;
  for (const auto& r : runs) sum += f(r);
  return runs.empty() ? 0.0 : sum / static_cast<double>(runs.size());
}

PlannerSummary SummarizePlanner(const Scenario& scenario, const PlannerRuns& p) {
  const auto& runs = p.runs;
  PlannerSummary s;
  s.planner = p.planner;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> plan_times, total_times;
  Eigen::VectorXd error_sum = Eigen::VectorXd::Zero(scenario.goal.size());
  double error_norm = 0;
  for (const auto& r : runs) {
    plan_times.push_back(r.first_plan_time_s);
    total_times.push_back(r.total_plan_time_s);
    s.successes += r.success ? 1 : 0;
    s.terminated += r.terminated ? 1 : 0;
    error_sum += r.final_error;
    error_norm += r.final_error.norm();
  }
  // Divided by at least 1, so that no runs give zeros.
  const double count = std::max<double>(1.0, static_cast<double>(runs.size()));
  s.success_rate = runs.empty() ? 0.0 : s.successes / count;
  s.plan_time_s = Summarize(plan_times);
  s.total_time_s = Summarize(total_times);
  s.final_error_mean = error_sum / count;
  s.final_error_mean_norm = error_norm / count;
  s.final_max_cov_eig_mean = Mean(runs, [](const EpisodeResult& r) { return r.final_max_cov_eig; });
  s.replans_mean =
      Mean(runs, [](const EpisodeResult& r) { return static_cast<double>(r.replans); });
  s.failed_replans_mean =
      Mean(runs, [](const EpisodeResult& r) { return static_cast<double>(r.failed_replans); });
  s.steps_mean = Mean(runs, [](const EpisodeResult& r) { return static_cast<double>(r.steps); });
  if (!runs.empty()) s.mode_sequence = runs.front().mode_sequence;
  return s;
}

nlohmann::json StatsJson(const SummaryStats& s) {
  return {{"median", s.median}, {"mean", s.mean}, {"max", s.max}};
}

nlohmann::json PlannerJson(const PlannerSummary& s) {
  nlohmann::json pj;
  pj["runs"] = s.runs;
  pj["successes"] = s.successes;
  pj["success_rate"] = s.success_rate;
  pj["terminated"] = s.terminated;
  pj["plan_time_s"] = StatsJson(s.plan_time_s);
  pj["total_time_s"] = StatsJson(s.total_time_s);
  const Eigen::VectorXd& e = s.final_error_mean;
  pj["final_error"] = {{"mean", std::vector<double>(e.data(), e.data() + e.size())},
                       {"mean_norm", s.final_error_mean_norm}};
  pj["final_max_cov_eig"] = {{"mean", s.final_max_cov_eig_mean}};
  pj["replans"] = {{"mean", s.replans_mean}};
  pj["failed_replans"] = {{"mean", s.failed_replans_mean}};
  pj["steps"] = {{"mean", s.steps_mean}};
  pj["mode_sequence"] = s.mode_sequence;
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
  summary.runs = results.empty() ? 0 : static_cast<int>(results.front().runs.size());
  for (const PlannerRuns& p : results) summary.planners.push_back(SummarizePlanner(scenario, p));
  return summary;
}

std::string SummaryJson(const ExperimentSummary& summary) {
  nlohmann::json j;
  j["scenario"] = summary.scenario;
  j["seed"] = summary.seed;
  j["runs"] = summary.runs;
  j["planners"] = nlohmann::json::object();
  for (const PlannerSummary& s : summary.planners) j["planners"][s.planner] = PlannerJson(s);
  return j.dump(2) + "\n";
}

std::string ResultsTable(const ExperimentSummary& summary) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-34s", ("scenario " + summary.scenario).c_str());
  out << line;
  for (const PlannerSummary& s : summary.planners) {
    std::snprintf(line, sizeof line, " %16s", s.planner.c_str());
    out << line;
  }
  out << "\n";
  auto row = [&](const char* label, const std::function<std::string(const PlannerSummary&)>& cell) {
    std::snprintf(line, sizeof line, "%-34s", label);
    out << line;
    for (const PlannerSummary& s : summary.planners) {
      std::snprintf(line, sizeof line, " %16s", cell(s).c_str());
      out << line;
    }
    out << "\n";
  };
  using S = PlannerSummary;
  row("runs", [](const S& s) { return std::to_string(s.runs); });
  row("successes", [](const S& s) { return std::to_string(s.successes); });
  row("first plan time, median (s)",
      [](const S& s) { return Format("%.4f", s.plan_time_s.median); });
  row("total planning time, mean (s)",
      [](const S& s) { return Format("%.4f", s.total_time_s.mean); });
  row("final error, mean", [](const S& s) { return VectorText(s.final_error_mean); });
  row("final error norm, mean", [](const S& s) { return Format("%.3f", s.final_error_mean_norm); });
  row("final max covariance, mean",
      [](const S& s) { return Format("%.4f", s.final_max_cov_eig_mean); });
  row("steps, mean", [](const S& s) { return Format("%.1f", s.steps_mean); });
  row("replans, mean", [](const S& s) { return Format("%.1f", s.replans_mean); });
  row("failed replans, mean", [](const S& s) { return Format("%.1f", s.failed_replans_mean); });
  return out.str();
}

}  // namespace hpomdp
