#pragma once

#include <string>

#include "hpomdp/diagrams/episode.h"
#include "hpomdp/diagrams/scenario.h"

namespace hpomdp {

/// An SVG figure of one run of a 2-D scenario: the domain and the guard
/// regions, the first plan's nominal means with their 1-sigma covariance
/// ellipses, the true trajectory, and the belief means with their 1-sigma
/// ellipses. Throws std::invalid_argument for a scenario that is not 2-D.
std::string TrajectoryFigureSvg(const Scenario& scenario, const std::string& planner,
                                const EpisodeResult& run);

}  // namespace hpomdp
