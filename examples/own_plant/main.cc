// A user's own plant block run from a scenario file: registers the plant kind `rail`
// (rail_plant.h), loads rail.yaml (or the file given), runs a few closed-loop episodes of each
// planner and prints the results table, as `hpomdp run` would for a built-in plant. Exits 0 when
// every run finished without an error, 2 for a bad scenario file (its file:line:column: field).
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hpomdp/diagrams/planner_kinds.h"
#include "hpomdp/diagrams/plant_kinds.h"
#include "hpomdp/experiments/experiment.h"
#include "hpomdp/experiments/experiment_summary.h"
#include "hpomdp/scenario/scenario_file.h"
#include "rail_plant.h"

int main(int argc, char** argv) {
  hpomdp::RegisterPlantKind(std::make_shared<own_plant::RailPlantKind>());
  const std::string file = argc > 1 ? argv[1] : OWN_PLANT_SCENARIO;
  try {
    const hpomdp::Scenario scenario = hpomdp::LoadScenarioFile(file);
    hpomdp::ExperimentOptions options;
    options.runs = 4;
    options.seed = 1;
    std::vector<hpomdp::PlannerRuns> results;
    for (const hpomdp::PlannerKind& planner : hpomdp::PlannerKinds()) {
      results.push_back(hpomdp::RunPlanner(scenario, planner.make(scenario), options));
    }
    const hpomdp::ExperimentSummary summary =
        hpomdp::SummarizeExperiment(scenario, options.seed, results);
    std::cout << hpomdp::ResultsTable(summary);
    std::cout << "direct run 0, its first rows:\n"
              << hpomdp::TrajectoryCsv(scenario, results.back().runs.at(0)).substr(0, 400)
              << "...\n";
    for (const hpomdp::PlannerSummary& p : summary.planners) {
      if (p.errors > 0 || p.runs != options.runs) return 1;
    }
    return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "own_plant: %s\n", e.what());
    return 2;
  }
}
