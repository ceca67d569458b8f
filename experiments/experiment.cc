#include "hpomdp/experiments/experiment.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/plant_kinds.h"

namespace hpomdp {

uint64_t RunSeed(uint64_t seed, int run) {
  return MixSeed(seed, 1000 + static_cast<uint64_t>(run));
}

int RankOfRun(int run, int ranks) { return run % ranks; }

std::vector<int> RunsOfRank(int runs, int rank, int ranks) {
  std::vector<int> held;
  for (int i = 0; i < runs; ++i) {
    if (RankOfRun(i, ranks) == rank) held.push_back(i);
  }
  return held;
}

PlannerRuns RunEpisodes(
    const std::string& planner,
    const std::function<EpisodeResult(int, uint64_t, const std::atomic<bool>*)>& episode,
    const ExperimentOptions& options) {
  PlannerRuns result;
  result.planner = planner;
  std::vector<EpisodeResult> runs(options.runs);
  std::vector<char> finished(options.runs, 0);
  const std::vector<int> held = RunsOfRank(options.runs, options.rank, std::max(1, options.ranks));
  const int count = static_cast<int>(held.size());
  std::atomic<int> next{0};
  std::mutex report;
  std::exception_ptr failure;
  auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  auto worker = [&]() {
    for (int k = next++; k < count && !stopped(); k = next++) {
      const int i = held[k];
      try {
        EpisodeResult r = episode(i, RunSeed(options.seed, i), options.stop);
        if (r.stopped) break;
        r.run = i;
        std::lock_guard<std::mutex> lock(report);
        runs[i] = std::move(r);
        finished[i] = 1;
        if (options.on_run) options.on_run(result.planner, i, runs[i]);
        if (options.keep_records_only) runs[i] = RecordFields(runs[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  const int threads = std::max(1, std::min(options.threads, count));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  for (int i : held) {
    if (finished[i]) {
      result.runs.push_back(std::move(runs[i]));
    } else {
      result.missing.push_back(i);
    }
  }
  return result;
}

PlannerRuns RunPlanner(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                       const ExperimentOptions& options) {
  // One diagram serves every run: all that changes lives in each run's context.
  const ClosedLoop loop = BuildClosedLoop(scenario, planner);
  return RunEpisodes(
      planner->name(),
      [&](int, uint64_t seed, const std::atomic<bool>* stop) {
        return RunEpisode(scenario, loop, seed, stop);
      },
      options);
}

namespace {

// `count` empty cells where a step has no value (step 0: no plan and no observation yet).
void Cells(std::ostream& out, const Eigen::VectorXd& v, int count) {
  for (int i = 0; i < count; ++i) {
    out << ",";
    if (v.size() == count) out << v(i);
  }
}

void LowerTriangle(std::ostream& out, const Eigen::MatrixXd& m, int n) {
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      out << ",";
      if (m.rows() == n) out << m(i, j);
    }
  }
}

void LowerTriangleHeader(std::ostream& out, const char* prefix, int n) {
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) out << "," << prefix << i << j;
  }
}

// The plant kind's own columns of a step (PlantRecorder::columns).
void PlantCells(std::ostream& out, const std::vector<PlantColumn>& columns, const EpisodeStep& s) {
  if (s.plant_values.size() != static_cast<Eigen::Index>(columns.size())) {
    throw std::logic_error("TrajectoryCsv: step " + std::to_string(s.step) + " has " +
                           std::to_string(s.plant_values.size()) + " plant values for " +
                           std::to_string(columns.size()) + " plant columns");
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const double v = s.plant_values(static_cast<Eigen::Index>(c));
    out << ",";
    if (columns[c].format != nullptr) {
      out << columns[c].format(v);
    } else {
      out << v;
    }
  }
}

}  // namespace

std::string TrajectoryCsv(const Scenario& scenario, const EpisodeResult& run) {
  const int n = scenario.model.num_states();
  const int m = scenario.model.num_inputs();
  const int p = scenario.model.num_outputs();
  const int Q = scenario.model.num_modes();
  std::ostringstream out;
  out.precision(10);
  out << "step";
  for (int i = 0; i < n; ++i) out << ",true_x" << i;
  out << ",true_mode";
  for (int i = 0; i < n; ++i) out << ",mean_x" << i;
  LowerTriangleHeader(out, "cov_", n);
  for (int q = 0; q < Q; ++q) out << ",p_" << scenario.model.mode_name(q);
  for (int i = 0; i < m; ++i) out << ",u" << i;
  out << ",replans,plan_index";
  for (int i = 0; i < n; ++i) out << ",planned_mean_x" << i;
  LowerTriangleHeader(out, "planned_cov_", n);
  for (int i = 0; i < p; ++i) out << ",z" << i;
  const std::vector<PlantColumn> columns = FindPlantKind(scenario.plant.kind).recorder().columns();
  for (const PlantColumn& c : columns) out << "," << c.name;
  out << "\n";
  for (const EpisodeStep& s : run.trajectory) {
    out << s.step;
    for (int i = 0; i < n; ++i) out << "," << s.true_state(i);
    out << "," << scenario.model.mode_name(s.true_mode);
    for (int i = 0; i < n; ++i) out << "," << s.belief_mean(i);
    LowerTriangle(out, s.belief_covariance, n);
    for (int q = 0; q < Q; ++q) out << "," << s.mode_probabilities(q);
    for (int i = 0; i < m; ++i) out << "," << s.control(i);
    out << "," << s.replans << ",";
    if (s.plan_index >= 0) out << s.plan_index;
    Cells(out, s.planned_mean, n);
    LowerTriangle(out, s.planned_covariance, n);
    Cells(out, s.observation, p);
    PlantCells(out, columns, s);
    out << "\n";
  }
  return out.str();
}

}  // namespace hpomdp
