#pragma once

#include <string>

#include "hpomdp/experiments/episode.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// An SVG figure of one run of a 2-D scenario: the view fitted to the run's trajectories (the
/// domain's walls and guard regions drawn where they fall in it), axes with ticks in state
/// units, the first plan's nominal means with their 1-sigma covariance ellipses, every replan's
/// plan (lighter), the true trajectory, the belief means with their 1-sigma ellipses, the goal;
/// a legend right of the plot; width, height and a viewBox, so that it scales. Throws
/// std::invalid_argument for a scenario that is not 2-D.
std::string TrajectoryFigureSvg(const Scenario& scenario, const std::string& planner,
                                const EpisodeResult& run);

}  // namespace hpomdp
