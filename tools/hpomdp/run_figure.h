#pragma once

#include <string>

#include "hpomdp/experiments/episode.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The SVG figure of one run (docs/outputs.md, "The figure"): the figure of the scenario's plant
/// kind when it has one of its own (`insertion`: InsertionFigureSvg), else the trajectory figure
/// of a 2-D scenario (TrajectoryFigureSvg); "" when there is none (a scenario of another
/// dimension).
std::string RunFigureSvg(const Scenario& scenario, const std::string& planner,
                         const EpisodeResult& run);

}  // namespace hpomdp
