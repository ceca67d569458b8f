// The hpomdp command-line tool; see `hpomdp --help` and the README.
// Exit status: 0 success, 2 bad input (one line on stderr), 1 internal failure.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/planner_kinds.h"
#include "hpomdp/diagrams/scenario_planners.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/experiments/experiment_summary.h"
#include "hpomdp/experiments/version.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/scenario/scenario_file.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/scenario/scenario_summary.h"
#include "hpomdp/systems/bouncing_ball.h"
#include "tools/hpomdp/distributed_runs.h"
#include "tools/hpomdp/interrupt.h"
#include "tools/hpomdp/output_folder.h"
#include "tools/hpomdp/run_distribution.h"
#include "tools/hpomdp/run_figure.h"
#include "tools/hpomdp/run_message.h"
#include "tools/hpomdp/run_progress.h"

namespace hpomdp {
namespace {

// Bad input from the user: exit status 2.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

std::shared_ptr<const BeliefPlanner> MakePlanner(const Scenario& scenario,
                                                 const std::string& kind) {
  try {
    return FindPlannerKind(kind).make(scenario);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--planner: ") + e.what());
  }
}

// The planners `--planner` names: one, or `both`, every registered one in order.
std::vector<std::string> PlannersOf(const std::string& choice) {
  if (choice == "both") return PlannerKindNames();
  return {choice};
}

// A seed given on the command line: a decimal integer from 0 to 2^64 - 1 (no sign, no wrap).
uint64_t ParseSeed(const std::string& text) {
  uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [last, error] = std::from_chars(text.data(), end, seed);
  if (text.empty() || error != std::errc() || last != end) {
    throw UsageError("--seed: '" + text + "' is not an integer from 0 to " +
                     std::to_string(std::numeric_limits<uint64_t>::max()));
  }
  return seed;
}

// Writes each run's CSV log as the run finishes, and <planner>.svg when run `figure_run` of a 2-D
// scenario does, atomically (output_folder.h), and reports it. The runs are kept as records only
// (ExperimentOptions::keep_records_only), so this is where each run is seen whole.
std::function<void(const std::string&, int, const EpisodeResult&)> RunWriter(
    const Scenario& scenario, OutputFolder* folder, int figure_run, RunProgress* progress) {
  return [&scenario, folder, figure_run, progress](const std::string& planner, int i,
                                                   const EpisodeResult& r) {
    folder->Write(planner + "_run" + std::to_string(i) + ".csv", TrajectoryCsv(scenario, r));
    if (i == figure_run) {
      const std::string figure = RunFigureSvg(scenario, planner, r);
      if (!figure.empty()) folder->Write(planner + ".svg", figure);
    }
    progress->Finished(i, r);
  };
}

// The line naming what `hpomdp run` wrote, from the files it did write: per planner its CSV logs
// and figure, or why there is no figure (its run did not finish; a scenario without one).
std::string WroteLine(const OutputFolder& folder, const ExperimentSummary& summary,
                      int figure_run) {
  const std::vector<std::string> written = folder.written();
  std::string line = "wrote " + folder.path().string() + "/summary.json";
  for (const PlannerSummary& p : summary.planners) {
    const std::string prefix = p.planner + "_run";
    const auto logs = std::count_if(written.begin(), written.end(), [&](const std::string& n) {
      return n.rfind(prefix, 0) == 0 && n.size() > 4 && n.compare(n.size() - 4, 4, ".csv") == 0;
    });
    line += "; " + p.planner + ": " + std::to_string(logs) + " CSV log" + (logs == 1 ? "" : "s");
    const std::string svg = p.planner + ".svg";
    const auto& missing = p.missing_runs;
    if (std::find(written.begin(), written.end(), svg) != written.end()) {
      line += " and " + svg;
    } else if (std::find(missing.begin(), missing.end(), figure_run) != missing.end()) {
      line += ", no figure (run " + std::to_string(figure_run) + " did not finish)";
    } else {
      line += ", no figure (figures are drawn for 2-D scenarios and the insertion)";
    }
  }
  return line + "\n";
}

// The command line as a shell would take it back: arguments with spaces or quotes single-quoted.
std::string CommandLine(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.empty() || arg.find_first_of(" \t\n'\"\\$`*?") != std::string::npos) {
      std::string quoted = "'";
      for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      arg = quoted + "'";
    }
    line += (i ? " " : "") + arg;
  }
  return line;
}

// Runs that a failing block ended are results too (summary.json has them), but not a clean
// experiment: says how many and the first, and gives exit status 1.
int ReportErrors(const ExperimentSummary& summary) {
  int errors = 0;
  const RunRecord* first = nullptr;
  const PlannerSummary* first_planner = nullptr;
  for (const PlannerSummary& p : summary.planners) {
    errors += p.errors;
    for (const RunRecord& r : p.run_records) {
      if (first == nullptr && !r.error.empty()) {
        first = &r;
        first_planner = &p;
      }
    }
  }
  if (first == nullptr) return 0;
  std::fprintf(stderr,
               "hpomdp: %d run(s) ended with an error (summary.json, outcome \"error\"); the "
               "first, %s run %d: %s\n",
               errors, first_planner->planner.c_str(), first->run, first->error.c_str());
  return 1;
}

// A rank's share of one planner's runs (docs/scaling.md): each finished run's record, CSV log
// and, for run `figure_run` of a 2-D scenario, figure, rendered where the run ran.
RankRuns MakeRankRuns(const Scenario& scenario, std::shared_ptr<const BeliefPlanner> planner,
                      int figure_run) {
  return [&scenario, planner, figure_run](ExperimentOptions options, const EmitRun& emit) {
    options.keep_records_only = true;  // each run is seen whole in on_run, then sent
    options.on_run = [&](const std::string& name, int i, const EpisodeResult& r) {
      emit({0, RecordFields(r), TrajectoryCsv(scenario, r),
            i == figure_run ? RunFigureSvg(scenario, name, r) : ""});
    };
    return RunPlanner(scenario, planner, options);
  };
}

// `hpomdp run` over the K > 1 ranks of an MPI job (docs/scaling.md): every rank runs its share,
// rank 0 writes every output and the summary. The same outputs as one process, timings aside,
// and summary.json's `ranks` and `failed_ranks`.
int RunDistributed(RunDistribution& distribution, const Scenario& scenario,
                   const std::vector<std::shared_ptr<const BeliefPlanner>>& planners,
                   ExperimentOptions options, int figure_run, OutputFolder* folder,
                   ProgressStyle progress_style, const std::string& command_line) {
  const bool writer = distribution.rank() == 0;
  const InterruptCatcher interrupt;
  options.stop = &interrupt.requested();
  RunProgress progress(stderr, writer ? progress_style : ProgressStyle::kNone);
  DistributedRuns runs(&distribution, options.stop);
  std::vector<RankRuns> rank_runs;
  std::vector<WriteRun> writers;
  std::vector<PlannerRuns> results;
  for (std::size_t k = 0; k < planners.size(); ++k) {
    const std::string name = planners[k]->name();
    if (interrupt.requested()) {
      PlannerRuns none{name, {}, RunsOfRank(options.runs, 0, 1)};
      results.push_back(std::move(none));
      continue;
    }
    rank_runs.push_back(MakeRankRuns(scenario, planners[k], figure_run));
    writers.push_back([name, folder, &progress](const RunMessage& m) {
      const int i = m.record.run;
      folder->Write(name + "_run" + std::to_string(i) + ".csv", m.csv);
      if (!m.figure_svg.empty()) folder->Write(name + ".svg", m.figure_svg);
      progress.Finished(i, m.record);
    });
    progress.Start(name, options.runs);
    results.push_back(
        runs.Run(static_cast<int>(k), name, options, rank_runs.back(), writers.back()));
    progress.Finish();
  }
  if (!writer) return 0;
  ExperimentSummary summary = SummarizeExperiment(scenario, options.seed, results);
  summary.interrupted = interrupt.requested();
  summary.signal = interrupt.signal_name();
  summary.threads = options.threads;
  summary.command_line = command_line;
  summary.ranks = distribution.size();
  summary.failed_ranks = runs.failures();
  folder->Write("summary.json", SummaryJson(summary));
  std::cout << ResultsTable(summary);
  std::cout << WroteLine(*folder, summary, figure_run);
  const GatherStats& g = runs.gather();
  std::fprintf(stderr, "hpomdp: %d ranks; rank 0 gathered %d runs (%.3f MB) in %.4f s\n",
               summary.ranks, g.messages, g.bytes / 1e6, g.seconds);
  for (const RankFailure& f : summary.failed_ranks) {
    std::string held;
    for (int i : f.missing_runs) held += (held.empty() ? "" : ", ") + std::to_string(i);
    std::fprintf(stderr, "hpomdp: rank %d failed in the %s runs: %s; its runs %s are missing\n",
                 f.rank, f.planner.c_str(), f.error.c_str(), held.c_str());
  }
  if (summary.interrupted) {
    std::string ranks;
    for (int r : runs.unfinished_ranks()) ranks += (ranks.empty() ? "" : ", ") + std::to_string(r);
    std::fprintf(stderr,
                 "hpomdp: interrupted by %s: the finished runs are written, summary.json lists "
                 "the missing ones; ranks not finished: %s; ending the MPI job\n",
                 summary.signal.c_str(), ranks.c_str());
    std::fflush(nullptr);
    distribution.Abort(interrupt.exit_status());
  }
  if (!summary.failed_ranks.empty()) return 1;
  return ReportErrors(summary);
}

int Run(const std::string& name, const std::string& planner_kind, int runs, uint64_t seed,
        int threads, std::string out_dir, ProgressStyle progress_style, bool overwrite,
        int figure_run, const std::string& command_line) {
  RunDistribution distribution;
  const Scenario scenario = ResolveScenario(name);
  if (runs < 1) throw UsageError("--runs must be at least 1");
  if (threads < 1) throw UsageError("--threads must be at least 1");
  if (figure_run < 0 || figure_run >= runs) {
    throw UsageError("--figure-run " + std::to_string(figure_run) + ": runs are numbered 0 to " +
                     std::to_string(runs - 1));
  }
  const std::vector<std::string> kinds = PlannersOf(planner_kind);
  if (out_dir.empty()) out_dir = "hpomdp-out/" + scenario.name;
  std::optional<OutputFolder> folder;
  if (distribution.rank() == 0) {
    try {
      folder.emplace(OutputFolder::Prepare(out_dir, overwrite));
    } catch (...) {
      distribution.Agree(false);
      throw;
    }
  }
  // Rank 0 alone writes: the others wait for its folder (and end, status 2, if it is refused).
  if (!distribution.Agree(true)) throw UsageError("rank 0 refused the output folder");
  std::vector<std::shared_ptr<const BeliefPlanner>> planners;
  for (const auto& kind : kinds) planners.push_back(MakePlanner(scenario, kind));
  if (distribution.size() > 1) {
    ExperimentOptions options;
    options.runs = runs;
    options.seed = seed;
    options.threads = threads;
    return RunDistributed(distribution, scenario, planners, options, figure_run,
                          folder ? &*folder : nullptr, progress_style, command_line);
  }

  const InterruptCatcher interrupt;
  ExperimentOptions options;
  options.runs = runs;
  options.seed = seed;
  options.threads = threads;
  options.stop = &interrupt.requested();
  RunProgress progress(stderr, progress_style);
  options.on_run = RunWriter(scenario, &*folder, figure_run, &progress);
  options.keep_records_only = true;
  std::vector<PlannerRuns> results;
  for (const auto& planner : planners) {
    if (interrupt.requested()) {
      // Not started: every run is missing.
      PlannerRuns none{planner->name(), {}, {}};
      for (int i = 0; i < runs; ++i) none.missing.push_back(i);
      results.push_back(std::move(none));
      continue;
    }
    progress.Start(planner->name(), runs);
    results.push_back(RunPlanner(scenario, planner, options));
    progress.Finish();
  }
  ExperimentSummary summary = SummarizeExperiment(scenario, seed, results);
  summary.interrupted = interrupt.requested();
  summary.signal = interrupt.signal_name();
  summary.threads = threads;
  summary.command_line = command_line;
  folder->Write("summary.json", SummaryJson(summary));
  std::cout << ResultsTable(summary);
  std::cout << WroteLine(*folder, summary, figure_run);
  if (summary.interrupted) {
    std::fprintf(stderr,
                 "hpomdp: interrupted by %s: the finished runs are written, "
                 "summary.json lists the missing ones\n",
                 summary.signal.c_str());
    return interrupt.exit_status();
  }
  return ReportErrors(summary);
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
  Scenario scenario = ResolveScenario(name);
  scenario.hierarchical.threads = threads;
  auto planner = MakePlanner(scenario, planner_kind);
  const BeliefPlan plan = planner->Plan(FirstPlanBelief(scenario), scenario.goal, nullptr, 0);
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

// The error for a first argument that names no subcommand ("" when it does, or is an option).
std::string UnknownSubcommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::string known;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == argv[1]) return "";
    known += (known.empty() ? "" : ", ") + sub->get_name();
  }
  return std::string("unknown subcommand '") + argv[1] + "' (" + known + "; see hpomdp --help)";
}

// CLI11's message for a bad command line, in the tool's words: the option first, then what is
// wrong with it (CLI11 says "--seed: At Most 1 required but received 2", "Could not convert:
// --runs = 99999999999"). A message of another form is passed on as it is.
std::string CommandLineError(const std::string& cli11) {
  static const std::vector<std::pair<std::regex, std::string>> rewrites = {
      {std::regex(R"((\S+): At Most 1 required but received (\d+))"),
       "$1 given $2 times; give it once"},
      {std::regex(R"(Could not convert: (\S+) = (.*))"),
       "$1: '$2' is not an integer from -2147483648 to 2147483647"},
      {std::regex(R"((\S+): (.*) not in \{(.*)\})"), "$1: '$2' is not one of {$3}"},
      {std::regex(R"((\S+): 1 required \S+ missing)"), "$1 needs a value"},
      {std::regex(R"((\S+) is required)"), "the $1 argument is missing (see --help)"},
      {std::regex(R"(The following arguments? (?:was|were) not expected: (.*))"),
       "unexpected argument(s) $1 (see --help)"}};
  for (const auto& [pattern, format] : rewrites) {
    if (std::regex_match(cli11, pattern)) return std::regex_replace(cli11, pattern, format);
  }
  return cli11;
}

int Main(int argc, char** argv) {
  CLI::App app{"hpomdp: hierarchical POMDP planning under uncertainty with hybrid dynamics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hpomdp ") + Version());
  // --help shows every option's default (subcommands inherit this).
  app.option_defaults()->always_capture_default();

  std::string scenario, run_planner = "both", plan_planner = "direct", out, seed_text = "1";
  int runs = 20, threads = 1, figure_run = 0;
  bool no_progress = false, json = false, overwrite = false;

  auto* run = app.add_subcommand("run", "run closed-loop experiments and write results");
  run->add_option("scenario", scenario, "built-in scenario name or scenario file")->required();
  std::vector<std::string> planners = PlannerKindNames();
  run->add_option("--planner", run_planner, Join(planners, ", ") + " or both")
      ->check(CLI::IsMember([&] {
        std::vector<std::string> choices = planners;
        choices.push_back("both");
        return choices;
      }()));
  run->add_option("--runs", runs, "number of runs per planner");
  run->add_option("--seed", seed_text, "seed of all randomness, 0 to 2^64 - 1")
      ->type_name("UINT64");
  run->add_option("--threads", threads,
                  "runs in parallel (results do not depend on it); per rank under mpirun, "
                  "which shares the runs over its ranks (docs/scaling.md)");
  run->add_option("--out", out, "output directory; empty: hpomdp-out/<scenario>");
  run->add_option("--figure-run", figure_run,
                  "the run drawn in <planner>.svg (2-D scenarios), 0 to runs - 1");
  run->add_flag("--no-progress", no_progress,
                "no progress report (otherwise a bar on a terminal, a line per run elsewhere)");
  run->add_flag("--overwrite", overwrite,
                "replace the files of an earlier run in the output directory (removed first)");

  auto* plan = app.add_subcommand("plan", "make the first plan from the initial belief");
  plan->add_option("scenario", scenario, "built-in scenario name or scenario file")->required();
  plan->add_option("--planner", plan_planner, Join(planners, " or "))
      ->check(CLI::IsMember(planners));
  plan->add_option("--threads", threads,
                   "hierarchical: legs of one depth in parallel (the plan does not depend on it)");
  plan->add_flag("--json", json, "print the plan as JSON");

  auto* diagram = app.add_subcommand("diagram", "print the closed-loop diagram as Graphviz DOT");
  diagram->add_option("scenario", scenario, "built-in scenario name or scenario file")->required();

  auto* scenarios = app.add_subcommand("scenarios", "list the built-in scenarios");

  std::string check_file;
  auto* check = app.add_subcommand("check", "validate a scenario file and print its summary");
  check->add_option("file", check_file, "scenario file (or built-in name)")->required();

  std::string demo_name;
  auto* demo = app.add_subcommand("demo", "run a built-in demo diagram");
  demo->add_option("name", demo_name, "bouncing-ball")
      ->required()
      ->check(CLI::IsMember({"bouncing-ball"}));

  if (const std::string unknown = UnknownSubcommand(app, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "hpomdp: %s\n", unknown.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hpomdp: %s\n", CommandLineError(e.what()).c_str());
    return 2;
  }

  try {
    if (*run) {
      return Run(scenario, run_planner, runs, ParseSeed(seed_text), threads, out,
                 ProgressStyleFor(stderr, !no_progress), overwrite, figure_run,
                 CommandLine(argc, argv));
    }
    if (*plan) return Plan(scenario, plan_planner, threads, json);
    if (*diagram) {
      const Scenario s = ResolveScenario(scenario);
      std::cout << BuildClosedLoop(s, MakeDirectPlanner(s)).diagram->GetGraphvizString();
      return 0;
    }
    if (*demo) return DemoBouncingBall();
    if (*check) {
      const Scenario s = ResolveScenario(check_file);
      std::cout << check_file << ": valid\n" << ScenarioSummary(s);
      return 0;
    }
    if (*scenarios) {
      for (const auto& name : BuiltInScenarioNames()) {
        std::cout << name << "\t" << MakeScenario(name).description << "\n";
      }
      return 0;
    }
  } catch (const std::invalid_argument& e) {
    // Under mpirun every rank finds the same bad input: rank 0 says it.
    if (LaunchRank() == 0) std::fprintf(stderr, "hpomdp: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    if (LaunchSize() > 1) {
      std::fprintf(stderr, "hpomdp (rank %d): internal error: %s\n", LaunchRank(), e.what());
    } else {
      std::fprintf(stderr, "hpomdp: internal error: %s\n", e.what());
    }
    return 1;
  }
  return 1;
}

}  // namespace
}  // namespace hpomdp

int main(int argc, char** argv) { return hpomdp::Main(argc, argv); }
