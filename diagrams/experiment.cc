#include "hpomdp/diagrams/experiment.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <thread>

#include "hpomdp/diagrams/closed_loop.h"

namespace hpomdp {

uint64_t RunSeed(uint64_t seed, int run) { return MixSeed(seed, 1000 + static_cast<uint64_t>(run)); }

PlannerRuns RunPlanner(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                       const ExperimentOptions& options) {
  PlannerRuns result;
  result.planner = planner->name();
  result.runs.resize(options.runs);
  // One diagram serves every run: all that changes lives in each run's context.
  const ClosedLoop loop = BuildClosedLoop(scenario, planner);
  std::atomic<int> next{0};
  std::mutex report;
  std::exception_ptr failure;
  auto worker = [&]() {
    for (int i = next++; i < options.runs; i = next++) {
      try {
        result.runs[i] = RunEpisode(scenario, loop, RunSeed(options.seed, i));
        if (options.on_run) {
          std::lock_guard<std::mutex> lock(report);
          options.on_run(result.planner, i, result.runs[i]);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = options.runs;
      }
    }
  };
  const int threads = std::max(1, std::min(options.threads, options.runs));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return result;
}

namespace {

struct Stats {
  double median = 0, mean = 0, max = 0;
};

Stats Summarize(std::vector<double> values) {
  Stats s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(n);
  s.max = values.back();
  return s;
}

nlohmann::json StatsJson(const Stats& s) {
  return {{"median", s.median}, {"mean", s.mean}, {"max", s.max}};
}

double Mean(const std::vector<EpisodeResult>& runs, double (*f)(const EpisodeResult&)) {
  double sum = 0;
  for (const auto& r : runs) sum += f(r);
  return runs.empty() ? 0.0 : sum / static_cast<double>(runs.size());
}

}  // namespace

std::string SummaryJson(const Scenario& scenario, uint64_t seed,
                        const std::vector<PlannerRuns>& results) {
  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["seed"] = seed;
  j["runs"] = results.empty() ? 0 : results.front().runs.size();
  j["planners"] = nlohmann::json::object();
  for (const PlannerRuns& p : results) {
    const auto& runs = p.runs;
    std::vector<double> plan_times, total_times;
    int successes = 0;
    Eigen::VectorXd error_sum = Eigen::VectorXd::Zero(scenario.goal.size());
    double error_norm = 0;
    for (const auto& r : runs) {
      plan_times.push_back(r.first_plan_time_s);
      total_times.push_back(r.total_plan_time_s);
      successes += r.success ? 1 : 0;
      error_sum += r.final_error;
      error_norm += r.final_error.norm();
    }
    const double count = std::max<double>(1.0, static_cast<double>(runs.size()));
    nlohmann::json pj;
    pj["runs"] = runs.size();
    pj["successes"] = successes;
    pj["success_rate"] = runs.empty() ? 0.0 : successes / count;
    pj["terminated"] = std::count_if(runs.begin(), runs.end(),
                                     [](const EpisodeResult& r) { return r.terminated; });
    pj["plan_time_s"] = StatsJson(Summarize(plan_times));
    pj["total_time_s"] = StatsJson(Summarize(total_times));
    const Eigen::VectorXd mean_error = error_sum / count;
    pj["final_error"] = {{"mean", std::vector<double>(mean_error.data(),
                                                      mean_error.data() + mean_error.size())},
                         {"mean_norm", error_norm / count}};
    pj["final_max_cov_eig"] = {
        {"mean", Mean(runs, [](const EpisodeResult& r) { return r.final_max_cov_eig; })}};
    pj["replans"] = {
        {"mean", Mean(runs, [](const EpisodeResult& r) { return static_cast<double>(r.replans); })}};
    pj["failed_replans"] = {{"mean", Mean(runs, [](const EpisodeResult& r) {
                               return static_cast<double>(r.failed_replans);
                             })}};
    pj["steps"] = {
        {"mean", Mean(runs, [](const EpisodeResult& r) { return static_cast<double>(r.steps); })}};
    pj["mode_sequence"] = runs.empty() ? std::vector<std::string>{} : runs.front().mode_sequence;
    j["planners"][p.planner] = pj;
  }
  return j.dump(2) + "\n";
}

std::string TrajectoryCsv(const Scenario& scenario, const EpisodeResult& run) {
  const int n = scenario.model.num_states();
  const int m = scenario.model.num_inputs();
  const int Q = scenario.model.num_modes();
  std::ostringstream out;
  out.precision(10);
  out << "step";
  for (int i = 0; i < n; ++i) out << ",true_x" << i;
  out << ",true_mode";
  for (int i = 0; i < n; ++i) out << ",mean_x" << i;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) out << ",cov_" << i << j;
  }
  for (int q = 0; q < Q; ++q) out << ",p_" << scenario.model.mode_name(q);
  for (int i = 0; i < m; ++i) out << ",u" << i;
  out << ",replans\n";
  for (const EpisodeStep& s : run.trajectory) {
    out << s.step;
    for (int i = 0; i < n; ++i) out << "," << s.true_state(i);
    out << "," << scenario.model.mode_name(s.true_mode);
    for (int i = 0; i < n; ++i) out << "," << s.belief_mean(i);
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) out << "," << s.belief_covariance(i, j);
    }
    for (int q = 0; q < Q; ++q) out << "," << s.mode_probabilities(q);
    for (int i = 0; i < m; ++i) out << "," << s.control(i);
    out << "," << s.replans << "\n";
  }
  return out.str();
}

std::string ResultsTable(const Scenario& scenario, const std::vector<PlannerRuns>& results) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-34s", ("scenario " + scenario.name).c_str());
  out << line;
  for (const auto& p : results) {
    std::snprintf(line, sizeof line, " %16s", p.planner.c_str());
    out << line;
  }
  out << "\n";
  auto row = [&](const char* label, auto value) {
    std::snprintf(line, sizeof line, "%-34s", label);
    out << line;
    for (const auto& p : results) {
      std::snprintf(line, sizeof line, " %16s", value(p).c_str());
      out << line;
    }
    out << "\n";
  };
  auto fmt = [](const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  row("runs", [&](const PlannerRuns& p) { return std::to_string(p.runs.size()); });
  row("successes", [&](const PlannerRuns& p) {
    int s = 0;
    for (const auto& r : p.runs) s += r.success;
    return std::to_string(s);
  });
  row("first plan time, median (s)", [&](const PlannerRuns& p) {
    std::vector<double> v;
    for (const auto& r : p.runs) v.push_back(r.first_plan_time_s);
    return fmt("%.4f", Summarize(v).median);
  });
  row("total planning time, mean (s)", [&](const PlannerRuns& p) {
    std::vector<double> v;
    for (const auto& r : p.runs) v.push_back(r.total_plan_time_s);
    return fmt("%.4f", Summarize(v).mean);
  });
  row("final error, mean", [&](const PlannerRuns& p) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(scenario.goal.size());
    for (const auto& r : p.runs) e += r.final_error;
    e /= std::max<double>(1.0, static_cast<double>(p.runs.size()));
    std::string s = "[";
    for (int i = 0; i < e.size(); ++i) s += (i ? ", " : "") + fmt("%.3f", e(i));
    return s + "]";
  });
  row("final error norm, mean", [&](const PlannerRuns& p) {
    double sum = 0;
    for (const auto& r : p.runs) sum += r.final_error.norm();
    return fmt("%.3f", sum / std::max<double>(1.0, static_cast<double>(p.runs.size())));
  });
  row("final max covariance, mean", [&](const PlannerRuns& p) {
    return fmt("%.4f", Mean(p.runs, [](const EpisodeResult& r) { return r.final_max_cov_eig; }));
  });
  row("steps, mean", [&](const PlannerRuns& p) {
    return fmt("%.1f",
               Mean(p.runs, [](const EpisodeResult& r) { return static_cast<double>(r.steps); }));
  });
  row("replans, mean", [&](const PlannerRuns& p) {
    return fmt("%.1f", Mean(p.runs, [](const EpisodeResult& r) {
                 return static_cast<double>(r.replans);
               }));
  });
  row("failed replans, mean", [&](const PlannerRuns& p) {
    return fmt("%.1f", Mean(p.runs, [](const EpisodeResult& r) {
                 return static_cast<double>(r.failed_replans);
               }));
  });
  return out.str();
}

}  // namespace hpomdp
