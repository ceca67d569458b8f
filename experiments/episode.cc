#include "hpomdp/experiments/episode.h"

#include <chrono>
#include <exception>
#include <random>
#include <stdexcept>
#include <vector>

#include "hpomdp/framework/simulator.h"
#include "hpomdp/framework/thread_cpu_time.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/systems/random_source.h"

namespace hpomdp {

uint64_t MixSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::vector<std::string> PlanModeSequence(const BeliefPlan& plan) {
  std::vector<std::string> sequence;
  for (size_t t = 0; t < plan.mode_weights.size(); ++t) {
    const std::string& name = plan.mode_names.at(plan.MostLikelyMode(static_cast<int>(t)));
    if (sequence.empty() || sequence.back() != name) sequence.push_back(name);
  }
  return sequence;
}

namespace {

// Step `step` of the loop from its context `root`: the belief, the control and the planner's
// counts, the plan being followed and the observation (when the recorder logs them), and the
// plant's part (the recorder's).
EpisodeStep Record(const ClosedLoop& loop, const PlantRecorder& recorder, const Context& root,
                   int step) {
  const Diagram& d = *loop.diagram;
  EpisodeStep s;
  s.step = step;
  const HybridBelief& belief =
      loop.estimator->GetBelief(d.GetSubsystemContext(*loop.estimator, root));
  s.belief_mean = belief.MixtureMean();
  s.belief_covariance = belief.MixtureCovariance();
  s.mode_probabilities = belief.mode_probabilities();
  s.control = loop.controller->control_output().Eval(d.GetSubsystemContext(*loop.controller, root));
  const Context& planner = d.GetSubsystemContext(*loop.planner, root);
  const PlannerStatus& status = loop.planner->GetStatus(planner);
  s.replans = status.replans;
  if (recorder.logs_plan() && step > 0 && status.has_plan) {
    // The planner's update at t = step - 1 is the last one run (the one at t = step runs in the
    // next AdvanceTo): its plan step `status.step` was due then, so step + 1 is due now.
    s.plan_index = status.replans;
    const BeliefPlan& plan = loop.planner->GetPlan(planner);
    const std::size_t due = static_cast<std::size_t>(status.step) + 1;
    if (due < plan.means.size()) {
      s.planned_mean = plan.means[due];
      s.planned_covariance = plan.covariances[due];
    }
    s.observation =
        loop.sensor->measurement_output().Eval(d.GetSubsystemContext(*loop.sensor, root));
  }
  recorder.Record(loop, root, step, &s);
  return s;
}

// Appends the plan made in the step just run, if one was: its time (the growth of the planner's
// total) and its CPU time (the thread's over the step, and the solver workers' for the plan).
void RecordPlan(const PlannerStatus& before, const PlannerStatus& after, const BeliefPlan& plan,
                int step, double cpu_s, EpisodeResult* result) {
  const bool planned = after.has_plan && (!before.has_plan || after.replans > before.replans);
  if (!planned) return;
  result->plan_times_s.push_back(after.total_plan_time_s - before.total_plan_time_s);
  result->plan_cpu_times_s.push_back(cpu_s + plan.stats.child_cpu_time_s);
  result->plans.push_back(plan);
  result->plan_steps.push_back(step);
}

// Seeds the run's plant, sensor and estimator from `seed`, and starts the plant at its drawn
// true start when the scenario draws one.
void StartRun(const Scenario& scenario, const ClosedLoop& loop, uint64_t seed, Context* root) {
  const Diagram& d = *loop.diagram;
  if (scenario.draw_true_start) {
    const Eigen::VectorXd start = RunTrueStart(scenario, seed);
    loop.plant_kind->StartRun(loop.plant, d, root, MixSeed(seed, 1), &start);
  } else {
    loop.plant_kind->StartRun(loop.plant, d, root, MixSeed(seed, 1), nullptr);
  }
  loop.sensor->SetSeed(&d.GetMutableSubsystemContext(*loop.sensor, root), MixSeed(seed, 2));
  // The estimator's generator (used by the Monte-Carlo region masses only) from the run's own
  // stream, so that runs draw independently of each other and of the threads.
  loop.estimator->SetSeed(&d.GetMutableSubsystemContext(*loop.estimator, root), MixSeed(seed, 4));
}

// The run's counts, final values and outcome once its steps are made.
void EndRun(const Scenario& scenario, const ClosedLoop& loop, const PlantRecorder& recorder,
            const Context& root, EpisodeResult* result) {
  const auto& planner =
      loop.planner->GetStatus(loop.diagram->GetSubsystemContext(*loop.planner, root));
  result->replans = planner.replans;
  result->failed_replans = planner.failed_replans;
  result->total_plan_time_s = planner.total_plan_time_s;
  const PlantRunEnd end =
      recorder.Finish(scenario, loop, root, result->terminated, &result->trajectory);
  const EpisodeStep& last = result->trajectory.back();
  result->steps = static_cast<int>(result->trajectory.size()) - 1;
  result->final_error = end.final_error;
  result->final_max_cov_eig =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(last.belief_covariance, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .maxCoeff();
  result->success = end.success;
  result->mode_sequence = PlanModeSequence(result->first_plan);
}

}  // namespace

Eigen::VectorXd RunTrueStart(const Scenario& scenario, uint64_t seed) {
  if (!scenario.draw_true_start) return scenario.true_start;
  const HybridBelief belief = StartComponents(scenario);
  const auto [lower, upper] = PlantWalls(scenario);
  std::vector<Eigen::MatrixXd> factors;  // each component's Cholesky factor, once for all draws
  for (int l = 0; l < belief.num_components(); ++l) {
    factors.push_back(Eigen::LLT<Eigen::MatrixXd>(belief.covariance(l)).matrixL());
  }
  std::mt19937_64 generator(MixSeed(seed, 3));
  Eigen::VectorXd z(belief.num_states());
  for (int draw = 0; draw < 10000; ++draw) {
    // The component: the first whose cumulative weight exceeds a uniform on [0, 1).
    const double u = DrawUniform53(&generator);
    int l = 0;
    for (double cumulative = belief.weight(0);
         l + 1 < belief.num_components() && u >= cumulative;) {
      cumulative += belief.weight(++l);
    }
    DrawStandardNormals(&generator, z);
    const Eigen::VectorXd x = belief.mean(l) + factors[l] * z;
    if ((x.array() >= lower.array()).all() && (x.array() <= upper.array()).all()) return x;
  }
  throw std::runtime_error("scenario '" + scenario.name +
                           "': 10000 draws of the true start all fell outside the plant's walls");
}

EpisodeResult RecordFields(const EpisodeResult& run) {
  EpisodeResult r;
  r.run = run.run;
  r.seed = run.seed;
  r.error = run.error;
  r.terminated = run.terminated;
  r.success = run.success;
  r.steps = run.steps;
  r.replans = run.replans;
  r.failed_replans = run.failed_replans;
  r.first_plan_time_s = run.first_plan_time_s;
  r.total_plan_time_s = run.total_plan_time_s;
  r.plan_times_s = run.plan_times_s;
  r.plan_cpu_times_s = run.plan_cpu_times_s;
  r.wall_time_s = run.wall_time_s;
  r.final_error = run.final_error;
  r.final_max_cov_eig = run.final_max_cov_eig;
  r.mode_sequence = run.mode_sequence;
  r.first_plan.hierarchical.mode_sequence = run.first_plan.hierarchical.mode_sequence;
  return r;
}

EpisodeResult RunEpisode(const Scenario& scenario, const ClosedLoop& loop, uint64_t seed,
                         const std::atomic<bool>* stop) {
  return RunEpisode(scenario, loop, loop.plant_kind->recorder(), seed, stop);
}

EpisodeResult RunEpisode(const Scenario& scenario, const ClosedLoop& loop,
                         const PlantRecorder& recorder, uint64_t seed,
                         const std::atomic<bool>* stop) {
  Simulator simulator(*loop.diagram);
  Context& root = simulator.get_mutable_context();
  StartRun(scenario, loop, seed, &root);
  EpisodeResult result;
  result.seed = seed;
  const auto start = std::chrono::steady_clock::now();
  const Context& planner_context = loop.diagram->GetSubsystemContext(*loop.planner, root);
  simulator.Initialize();
  result.trajectory.push_back(Record(loop, recorder, root, 0));
  for (int k = 0; k < scenario.max_steps; ++k) {
    if (stop != nullptr && stop->load()) {
      result.stopped = true;
      return result;
    }
    const PlannerStatus before = loop.planner->GetStatus(planner_context);
    const double cpu_start = ThreadCpuSeconds();
    SimulatorStatus status;
    try {
      status = simulator.AdvanceTo((k + 1) * loop.period);
    } catch (const std::exception& e) {
      result.error = e.what();
      break;
    }
    RecordPlan(before, loop.planner->GetStatus(planner_context),
               loop.planner->GetPlan(planner_context), k, ThreadCpuSeconds() - cpu_start, &result);
    if (k == 0) {
      result.first_plan = loop.planner->GetPlan(planner_context);
      result.first_plan_time_s = loop.planner->GetStatus(planner_context).first_plan_time_s;
    }
    if (status.reached_termination()) {
      result.terminated = true;
      break;
    }
    result.trajectory.push_back(Record(loop, recorder, root, k + 1));
  }
  EndRun(scenario, loop, recorder, root, &result);
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hpomdp
