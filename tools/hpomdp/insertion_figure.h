#pragma once

#include <string>
#include <vector>

#include "hpomdp/experiments/episode.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// An SVG figure of one insertion run in the wing's plane (the paper's Figure 3, right panel):
/// the wing as Bullet has it (its boxes seen from above, the two edges bold, the hole), the
/// paper's mode regions, the first plan's means, the belief means, and the tip's true path
/// (localization in the plane, then the move above the hole, drawn dashed). The scenario's plant is
/// of kind `insertion` (its task: InsertionTaskOf) and the run's steps have its values
/// (InsertionStepValues).
std::string InsertionFigureSvg(const Scenario& scenario, const std::string& planner,
                               const EpisodeResult& run);

}  // namespace hpomdp
