#include "hpomdp/diagrams/experiment.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "hpomdp/diagrams/closed_loop.h"

namespace hpomdp {

uint64_t RunSeed(uint64_t seed, int run) {
  return MixSeed(seed, 1000 + static_cast<uint64_t>(run));
}

PlannerRuns RunEpisodes(const std::string& planner,
                        const std::function<EpisodeResult(int, uint64_t)>& episode,
                        const ExperimentOptions& options) {
  PlannerRuns result;
  result.planner = planner;
  result.runs.resize(options.runs);
  std::atomic<int> next{0};
  std::mutex report;
  std::exception_ptr failure;
  auto worker = [&]() {
    for (int i = next++; i < options.runs; i = next++) {
      try {
        result.runs[i] = episode(i, RunSeed(options.seed, i));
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

PlannerRuns RunPlanner(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                       const ExperimentOptions& options) {
  // One diagram serves every run: all that changes lives in each run's context.
  const ClosedLoop loop = BuildClosedLoop(scenario, planner);
  return RunEpisodes(
      planner->name(), [&](int, uint64_t seed) { return RunEpisode(scenario, loop, seed); },
      options);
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

}  // namespace hpomdp
