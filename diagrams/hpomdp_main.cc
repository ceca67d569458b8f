// The hpomdp command-line tool; see `hpomdp --help` and the README.
// Exit status: 0 success, 2 bad input (one line on stderr), 1 internal failure.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/experiment.h"
#include "hpomdp/diagrams/experiment_summary.h"
#include "hpomdp/diagrams/insertion_episode.h"
#include "hpomdp/diagrams/insertion_figure.h"
#include "hpomdp/diagrams/insertion_loop.h"
#include "hpomdp/diagrams/scenario.h"
#include "hpomdp/diagrams/svg_figure.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/systems/bouncing_ball.h"

namespace hpomdp {
namespace {

// Bad input from the user: exit status 2.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

std::shared_ptr<const BeliefPlanner> MakePlanner(const Scenario& scenario,
                                                 const std::string& kind) {
  if (kind == "direct") return MakeDirectPlanner(scenario);
  if (kind == "hierarchical") return MakeHierarchicalPlanner(scenario);
  throw UsageError("--planner: unknown planner '" + kind + "' (direct, hierarchical, both)");
}

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("could not write " + path.string());
}

// The runs of a scenario whose plant is the Bullet insertion scene: CSV logs with the scene's
// columns, the figure in the wing's plane.
PlannerRuns RunInsertion(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                         const ExperimentOptions& options, const std::filesystem::path& out_dir) {
  const InsertionTask task = MakeInsertionTask();
  InsertionPlannerRuns r = RunInsertionPlanner(scenario, task, std::move(planner), options);
  const std::string& name = r.runs.planner;
  for (std::size_t i = 0; i < r.runs.runs.size(); ++i) {
    WriteFile(out_dir / (name + "_run" + std::to_string(i) + ".csv"),
              InsertionTrajectoryCsv(scenario, r.runs.runs[i], r.steps[i]));
  }
  WriteFile(out_dir / (name + ".svg"),
            InsertionFigureSvg(scenario, task, name, r.runs.runs.front(), r.steps.front()));
  return std::move(r.runs);
}

int Run(const std::string& name, const std::string& planner_kind, int runs, uint64_t seed,
        int threads, std::string out_dir, bool progress) {
  const Scenario scenario = MakeScenario(name);
  if (runs < 1) throw UsageError("--runs must be at least 1");
  if (threads < 1) throw UsageError("--threads must be at least 1");
  std::vector<std::string> kinds;
  if (planner_kind == "both") {
    kinds = {"hierarchical", "direct"};
  } else {
    kinds = {planner_kind};
  }
  std::vector<std::shared_ptr<const BeliefPlanner>> planners;
  for (const auto& kind : kinds) planners.push_back(MakePlanner(scenario, kind));
  if (out_dir.empty()) out_dir = "hpomdp-out/" + scenario.name;
  std::filesystem::create_directories(out_dir);

  ExperimentOptions options;
  options.runs = runs;
  options.seed = seed;
  options.threads = threads;
  if (progress) {
    options.on_run = [runs](const std::string& planner, int i, const EpisodeResult& r) {
      std::fprintf(stderr, "%s run %d/%d: %s after %d steps, final error %.3f, %d replans\n",
                   planner.c_str(), i + 1, runs,
                   r.success ? "success" : (r.terminated ? "terminated off goal" : "step limit"),
                   r.steps, r.final_error.norm(), r.replans);
    };
  }
  std::vector<PlannerRuns> results;
  for (const auto& planner : planners) {
    if (scenario.plant_kind == PlantKind::kInsertion) {
      results.push_back(RunInsertion(scenario, planner, options, out_dir));
      continue;
    }
    results.push_back(RunPlanner(scenario, planner, options));
    const PlannerRuns& p = results.back();
    for (size_t i = 0; i < p.runs.size(); ++i) {
      WriteFile(std::filesystem::path(out_dir) / (p.planner + "_run" + std::to_string(i) + ".csv"),
                TrajectoryCsv(scenario, p.runs[i]));
    }
    if (scenario.model.num_states() == 2 && !p.runs.empty()) {
      WriteFile(std::filesystem::path(out_dir) / (p.planner + ".svg"),
                TrajectoryFigureSvg(scenario, p.planner, p.runs.front()));
    }
  }
  const ExperimentSummary summary = SummarizeExperiment(scenario, seed, results);
  WriteFile(std::filesystem::path(out_dir) / "summary.json", SummaryJson(summary));
  std::cout << ResultsTable(summary);
  std::cout << "wrote " << out_dir << "/summary.json, per-run CSV logs and figures\n";
  return 0;
}

std::string Join(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The hierarchical planner's part of `hpomdp plan --json`.
nlohmann::json HierarchicalJson(const HierarchicalPlanner& planner, const BeliefPlan& plan) {
  const HierarchicalPlanInfo& h = plan.hierarchical;
  nlohmann::json j;
  j["chosen_sequence"] = h.mode_sequence;
  j["leg_starts"] = h.leg_starts;
  for (const auto& g : h.leg_goals) j["leg_goals"].push_back(ToVector(g));
  j["mode_goals_time_s"] = planner.mode_goals_time_s();
  j["legs_solved"] = h.legs_solved;
  j["legs_time_s"] = h.legs_time_s;
  j["ranking_time_s"] = h.ranking_time_s;
  if (!h.note.empty()) j["note"] = h.note;
  for (const ModeGoal& g : planner.mode_goals()) {
    if (g.mode < 0) continue;
    j["mode_goals"].push_back({{"mode", plan.mode_names[g.mode]},
                               {"point", ToVector(g.point)},
                               {"confidence", g.confidence},
                               {"hellinger", g.cost}});
  }
  for (const PlanCandidate& c : h.candidates) {
    nlohmann::json cj{
        {"sequence", c.sequence},   {"legs", c.legs},   {"feasible", c.feasible}, {"cost", c.cost},
        {"hellinger", c.hellinger}, {"score", c.score}, {"time_s", c.time_s}};
    if (!c.error.empty()) cj["error"] = c.error;
    j["candidates"].push_back(cj);
  }
  return j;
}

// The hierarchical planner's part of `hpomdp plan`: mode goals, candidates, the choice.
void PrintHierarchical(const HierarchicalPlanner& planner, const BeliefPlan& plan) {
  const HierarchicalPlanInfo& h = plan.hierarchical;
  std::printf("mode goals (Algorithm 1, once per model, %.4f s):\n", planner.mode_goals_time_s());
  for (const ModeGoal& g : planner.mode_goals()) {
    if (g.mode < 0) continue;
    std::printf("  %-14s (%8.4f, %8.4f)  confidence %.4f  hellinger %.4f\n",
                plan.mode_names[g.mode].c_str(), g.point(0), g.point.size() > 1 ? g.point(1) : 0.0,
                g.confidence, g.cost);
  }
  std::printf("candidates (%d distinct legs, %.4f s; ranking %.6f s):\n", h.legs_solved,
              h.legs_time_s, h.ranking_time_s);
  std::printf("  %-3s %-44s %4s %12s %10s %10s %9s\n", "", "sequence", "legs", "cost", "hellinger",
              "score", "time (s)");
  for (std::size_t i = 0; i < h.candidates.size(); ++i) {
    const PlanCandidate& c = h.candidates[i];
    std::printf("  %-3s %-44s %4d", static_cast<int>(i) == h.chosen ? "->" : "",
                Join(c.sequence, " > ").c_str(), c.legs);
    if (c.feasible) {
      std::printf(" %12.6g %10.4f %10.4f %9.4f\n", c.cost, c.hellinger, c.score, c.time_s);
    } else {
      std::printf("  failed: %s\n", c.error.c_str());
    }
  }
  if (!h.note.empty()) std::printf("note: %s\n", h.note.c_str());
  std::printf("chosen: %s (legs start at steps", Join(h.mode_sequence, " > ").c_str());
  for (int t : h.leg_starts) std::printf(" %d", t);
  std::printf(")\n");
}

int Plan(const std::string& name, const std::string& planner_kind, int threads, bool json) {
  if (threads < 1) throw UsageError("--threads must be at least 1");
  Scenario scenario = MakeScenario(name);
  scenario.hierarchical.threads = threads;
  auto planner = MakePlanner(scenario, planner_kind);
  const BeliefPlan plan = planner->Plan(InitialBelief(scenario), scenario.goal, nullptr, 0);
  const auto modes = PlanModeSequence(plan);
  const auto* hierarchical = dynamic_cast<const HierarchicalPlanner*>(planner.get());
  if (json) {
    nlohmann::json j;
    j["scenario"] = scenario.name;
    j["planner"] = planner->name();
    j["cost"] = plan.cost;
    j["status"] = plan.stats.status;
    j["iterations"] = plan.stats.iterations;
    j["wall_time_s"] = plan.stats.wall_time_s;
    j["mode_sequence"] = modes;
    for (size_t t = 0; t < plan.means.size(); ++t) {
      const auto& mu = plan.means[t];
      j["means"].push_back(ToVector(mu));
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(plan.covariances[t],
                                                         Eigen::EigenvaluesOnly);
      j["max_cov_eig"].push_back(eig.eigenvalues().maxCoeff());
    }
    for (const auto& u : plan.controls) {
      j["controls"].push_back(ToVector(u));
    }
    if (hierarchical) j["hierarchical"] = HierarchicalJson(*hierarchical, plan);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s plan for %s: cost %.6g, %s after %d iterations, %.4f s\n",
              planner->name().c_str(), scenario.name.c_str(), plan.cost, plan.stats.status.c_str(),
              plan.stats.iterations, plan.stats.wall_time_s);
  if (hierarchical) PrintHierarchical(*hierarchical, plan);
  std::printf("most likely modes along the plan:");
  for (const auto& m : modes) std::printf(" %s", m.c_str());
  std::printf("\n%4s %24s %12s %24s\n", "t", "mean", "max cov", "control");
  for (size_t t = 0; t < plan.means.size(); ++t) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(plan.covariances[t], Eigen::EigenvaluesOnly);
    std::printf("%4zu %11.4f %11.4f  %12.5f", t, plan.means[t](0),
                plan.means[t].size() > 1 ? plan.means[t](1) : 0.0, eig.eigenvalues().maxCoeff());
    if (t < plan.controls.size()) {
      std::printf(" %11.4f %11.4f", plan.controls[t](0),
                  plan.controls[t].size() > 1 ? plan.controls[t](1) : 0.0);
    }
    std::printf("\n");
  }
  return 0;
}

// A ball dropped from 1 m with restitution 0.8, simulated with CVODE; its
// impacts are located by a witness function and printed beside the closed form.
int DemoBouncingBall() {
  BouncingBall ball(1.0, 0.8);
  Simulator simulator(ball);
  const std::vector<double> expected = ball.AnalyticImpactTimes(10);
  simulator.AdvanceTo(expected.back() + 1e-3);
  const auto& got = ball.impact_times(simulator.get_context());
  std::printf("bouncing ball, h0 = 1 m, e = 0.8, CVODE (BDF) with witness-function root finding\n");
  std::printf("%7s %20s %20s %12s\n", "impact", "simulated (s)", "closed form (s)", "error (s)");
  double worst = 0;
  for (size_t k = 0; k < expected.size() && k < got.size(); ++k) {
    const double error = got[k] - expected[k];
    worst = std::max(worst, std::abs(error));
    std::printf("%7zu %20.12f %20.12f %12.3e\n", k + 1, got[k], expected[k], error);
  }
  std::printf("largest error %.3e s over %zu impacts\n", worst, got.size());
  return got.size() >= expected.size() ? 0 : 1;
}

int Main(int argc, char** argv) {
  CLI::App app{"hpomdp: hierarchical POMDP planning under uncertainty with hybrid dynamics"};
  app.require_subcommand(1);

  std::string scenario, run_planner = "both", plan_planner = "direct", out;
  int runs = 20, threads = 1;
  uint64_t seed = 1;
  bool no_progress = false, json = false;

  auto* run = app.add_subcommand("run", "run closed-loop experiments and write results");
  run->add_option("scenario", scenario, "built-in scenario name")->required();
  run->add_option("--planner", run_planner, "hierarchical, direct or both (default both)")
      ->check(CLI::IsMember({"hierarchical", "direct", "both"}));
  run->add_option("--runs", runs, "number of runs per planner");
  run->add_option("--seed", seed, "seed of all randomness");
  run->add_option("--threads", threads, "runs in parallel (results do not depend on it)");
  run->add_option("--out", out, "output directory (default hpomdp-out/<scenario>)");
  run->add_flag("--no-progress", no_progress, "do not print a line per run");

  auto* plan = app.add_subcommand("plan", "make the first plan from the initial belief");
  plan->add_option("scenario", scenario, "built-in scenario name")->required();
  plan->add_option("--planner", plan_planner, "hierarchical or direct (default direct)")
      ->check(CLI::IsMember({"hierarchical", "direct"}));
  plan->add_option("--seed", seed, "seed (planning is deterministic)");
  plan->add_option("--threads", threads,
                   "hierarchical: legs of one depth in parallel (the plan does not depend on it)");
  plan->add_flag("--json", json, "print the plan as JSON");

  auto* diagram = app.add_subcommand("diagram", "print the closed-loop diagram as Graphviz DOT");
  diagram->add_option("scenario", scenario, "built-in scenario name")->required();

  auto* scenarios = app.add_subcommand("scenarios", "list the built-in scenarios");

  std::string demo_name;
  auto* demo = app.add_subcommand("demo", "run a built-in demo diagram");
  demo->add_option("name", demo_name, "bouncing-ball")
      ->required()
      ->check(CLI::IsMember({"bouncing-ball"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hpomdp: %s\n", e.what());
    return 2;
  }

  try {
    if (*run) return Run(scenario, run_planner, runs, seed, threads, out, !no_progress);
    if (*plan) return Plan(scenario, plan_planner, threads, json);
    if (*diagram) {
      const Scenario s = MakeScenario(scenario);
      if (s.plant_kind == PlantKind::kInsertion) {
        std::cout << BuildInsertionLoop(s, MakeInsertionTask(), MakeDirectPlanner(s))
                         .diagram->GetGraphvizString();
        return 0;
      }
      std::cout << BuildClosedLoop(s, MakeDirectPlanner(s)).diagram->GetGraphvizString();
      return 0;
    }
    if (*demo) return DemoBouncingBall();
    if (*scenarios) {
      for (const auto& name : BuiltInScenarioNames()) {
        std::cout << name << "\t" << MakeScenario(name).description << "\n";
      }
      return 0;
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "hpomdp: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hpomdp: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}

}  // namespace
}  // namespace hpomdp

int main(int argc, char** argv) { return hpomdp::Main(argc, argv); }
