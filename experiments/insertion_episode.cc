#include "hpomdp/experiments/insertion_episode.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hpomdp/framework/simulator.h"
#include "hpomdp/framework/thread_cpu_time.h"
#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {

namespace {

int ContactMode(int code) {
  return code == static_cast<int>(InsertionContact::kSurface) ? 0 : code;
}

// The scene's part of a step's record, from its context.
void RecordScene(const InsertionScene& scene, const Context& context, int phase, EpisodeStep* s,
                 InsertionStepInfo* info) {
  const Eigen::VectorXd pose = scene.pose_output().Eval(context);
  const int contact = static_cast<int>(scene.contact_output().Eval(context)(0));
  s->true_state = pose.head<2>();
  s->true_mode = ContactMode(contact);
  info->z = pose(2);
  info->contact = contact;
  info->seated = scene.seated_output().Eval(context)(0) > 0.5;
  info->phase = phase;
}

void RecordLoop(const InsertionLoop& loop, const Context& root, int step, InsertionRun* run) {
  const Diagram& d = *loop.diagram;
  EpisodeStep s;
  InsertionStepInfo info;
  s.step = step;
  RecordScene(*loop.scene, d.GetSubsystemContext(*loop.scene, root), 1, &s, &info);
  const HybridBelief& belief =
      loop.estimator->GetBelief(d.GetSubsystemContext(*loop.estimator, root));
  s.belief_mean = belief.MixtureMean();
  s.belief_covariance = belief.MixtureCovariance();
  s.mode_probabilities = belief.mode_probabilities();
  s.control = loop.controller->control_output().Eval(d.GetSubsystemContext(*loop.controller, root));
  s.replans = loop.planner->GetStatus(d.GetSubsystemContext(*loop.planner, root)).replans;
  if (step > 0) info.motion << s.control, 0.0;
  run->result.trajectory.push_back(std::move(s));
  run->steps.push_back(info);
}

// Phase 2's hand motions from the estimated (x, y): lift, transit, descent (InsertionTask).
std::vector<Eigen::Vector3d> InsertionMotions(const InsertionTask& task,
                                              const Eigen::Vector2d& estimate) {
  std::vector<Eigen::Vector3d> motions;
  motions.emplace_back(0.0, 0.0, task.lift);
  const Eigen::Vector2d d = task.scene.hole_center - estimate;
  const int n =
      std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / task.max_transit_step)));
  for (int i = 0; i < n; ++i) motions.emplace_back(d.x() / n, d.y() / n, 0.0);
  const double drop = task.localization_z + task.lift + task.scene.wing_thickness + task.press;
  for (int i = 0; i < task.descent_steps; ++i) {
    motions.emplace_back(0.0, 0.0, -drop / task.descent_steps);
  }
  return motions;
}

// Phase 2 on the scene alone, from the diagram's scene state: the robot's estimate is the
// handoff belief moved by the commanded displacements (dead reckoning; nothing is observed).
void RunInsertionPhase(const InsertionTask& task, const InsertionLoop& loop,
                       const Context& scene_context, InsertionRun* run) {
  const InsertionScene& scene = *loop.scene;
  Simulator simulator(scene);
  Context& context = simulator.get_mutable_context();
  context.get_mutable_discrete_state(0) = scene_context.get_discrete_state(0);
  context.get_mutable_discrete_state(1) = scene_context.get_discrete_state(1);
  const EpisodeStep handoff = run->result.trajectory.back();
  EpisodeStep s = handoff;
  for (const Eigen::Vector3d& motion : InsertionMotions(task, handoff.belief_mean)) {
    scene.motion_input().FixValue(&context, Eigen::VectorXd(motion));
    simulator.AdvanceTo(context.get_time() + loop.period);
    InsertionStepInfo info;
    s.step += 1;
    s.control = motion.head<2>();
    s.belief_mean += motion.head<2>();
    RecordScene(scene, context, 2, &s, &info);
    info.motion = motion;
    run->result.trajectory.push_back(s);
    run->steps.push_back(info);
  }
}

}  // namespace

InsertionRun RunInsertionEpisode(const Scenario& scenario, const InsertionTask& task,
                                 const InsertionLoop& loop, uint64_t seed,
                                 const std::atomic<bool>* stop) {
  const Diagram& d = *loop.diagram;
  Simulator simulator(d);
  Context& root = simulator.get_mutable_context();
  loop.sensor->SetSeed(&d.GetMutableSubsystemContext(*loop.sensor, &root), MixSeed(seed, 2));
  InsertionRun run;
  EpisodeResult& result = run.result;
  result.seed = seed;
  const auto start = std::chrono::steady_clock::now();
  const Context& planner_context = d.GetSubsystemContext(*loop.planner, root);
  simulator.Initialize();
  RecordLoop(loop, root, 0, &run);
  for (int k = 0; k < scenario.max_steps; ++k) {
    if (stop != nullptr && stop->load()) {
      result.stopped = true;
      return run;
    }
    const PlannerStatus before = loop.planner->GetStatus(planner_context);
    const double cpu_start = ThreadCpuSeconds();
    SimulatorStatus status;
    try {
      status = simulator.AdvanceTo((k + 1) * loop.period);
    } catch (const std::exception& e) {
      result.error = e.what();  // as RunEpisode: the run ends here, the experiment goes on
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
    run.localization_steps = k + 1;
    RecordLoop(loop, root, k + 1, &run);
  }
  const PlannerStatus& planner = loop.planner->GetStatus(planner_context);
  result.replans = planner.replans;
  result.failed_replans = planner.failed_replans;
  result.total_plan_time_s = planner.total_plan_time_s;
  const EpisodeStep handoff = result.trajectory.back();
  result.final_max_cov_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(
                                 handoff.belief_covariance, Eigen::EigenvaluesOnly)
                                 .eigenvalues()
                                 .maxCoeff();
  if (result.terminated) {
    RunInsertionPhase(task, loop, d.GetSubsystemContext(*loop.scene, root), &run);
  }
  result.steps = static_cast<int>(result.trajectory.size()) - 1;
  result.final_error = result.trajectory.back().true_state - task.scene.hole_center;
  result.success = result.terminated && run.steps.back().seated;
  result.mode_sequence = PlanModeSequence(result.first_plan);
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

InsertionPlannerRuns RunInsertionPlanner(const Scenario& scenario, const InsertionTask& task,
                                         std::shared_ptr<const BeliefPlanner> planner,
                                         const ExperimentOptions& options,
                                         const InsertionRunCallback& on_run) {
  const std::string name = planner->name();
  // One diagram serves every run: all that changes lives in each run's context.
  const InsertionLoop loop = BuildInsertionLoop(scenario, task, std::move(planner));
  InsertionPlannerRuns out;
  out.steps.resize(options.runs);
  ExperimentOptions inner = options;
  inner.on_run = [&](const std::string& p, int i, const EpisodeResult& r) {
    if (on_run) on_run(p, i, r, out.steps[i]);
    if (options.on_run) options.on_run(p, i, r);
    if (options.keep_records_only) std::vector<InsertionStepInfo>().swap(out.steps[i]);
  };
  out.runs = RunEpisodes(
      name,
      [&](int i, uint64_t seed, const std::atomic<bool>* stop) {
        InsertionRun run = RunInsertionEpisode(scenario, task, loop, seed, stop);
        out.steps[i] = std::move(run.steps);
        return std::move(run.result);
      },
      inner);
  return out;
}

std::string InsertionTrajectoryCsv(const Scenario& scenario, const EpisodeResult& run,
                                   const std::vector<InsertionStepInfo>& steps) {
  if (steps.size() != run.trajectory.size()) {
    throw std::logic_error("InsertionTrajectoryCsv: " + std::to_string(steps.size()) +
                           " step extras for " + std::to_string(run.trajectory.size()) +
                           " trajectory entries");
  }
  std::istringstream base(TrajectoryCsv(scenario, run));
  std::ostringstream out;
  out.precision(10);
  std::string line;
  std::getline(base, line);
  out << line << ",true_z,contact,seated,phase,motion_x,motion_y,motion_z\n";
  for (const InsertionStepInfo& info : steps) {
    std::getline(base, line);
    out << line << "," << info.z << ","
        << InsertionContactName(static_cast<InsertionContact>(info.contact)) << ","
        << (info.seated ? 1 : 0) << "," << info.phase << "," << info.motion.x() << ","
        << info.motion.y() << "," << info.motion.z() << "\n";
  }
  return out.str();
}

}  // namespace hpomdp
