#include "tools/hpomdp/run_figure.h"

#include <map>

#include "tools/hpomdp/insertion_figure.h"
#include "tools/hpomdp/svg_figure.h"

namespace hpomdp {

namespace {

using Figure = std::string (*)(const Scenario&, const std::string&, const EpisodeResult&);

// The plant kinds with a figure of their own.
const std::map<std::string, Figure>& KindFigures() {
  static const std::map<std::string, Figure> figures = {{"insertion", InsertionFigureSvg}};
  return figures;
}

}  // namespace

std::string RunFigureSvg(const Scenario& scenario, const std::string& planner,
                         const EpisodeResult& run) {
  const auto kind = KindFigures().find(scenario.plant.kind);
  if (kind != KindFigures().end()) return kind->second(scenario, planner, run);
  if (scenario.model.num_states() != 2) return "";
  return TrajectoryFigureSvg(scenario, planner, run);
}

}  // namespace hpomdp
