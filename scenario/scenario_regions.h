#pragma once

/// @file
/// The scenario file's checks of the mode regions against each other (docs/scenario-format.md).

#include <vector>

#include <Eigen/Core>

#include "hpomdp/scenario/yaml_field.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Points per axis of the grid on which CheckRegions looks for overlaps and gaps: about 20000
/// points in all, at least 2 per axis.
int RegionGridPointsPerAxis(int dimension);

/// Checks the regions of `modes` inside the domain [lower, upper] (finite): no two overlap with
/// positive volume, and, when no mode is the default one, every point of the domain lies in some
/// region (a gap is an error: the true plant has no mode there). Box pairs are checked exactly
/// (GuardSet::OverlapsWithPositiveVolume); other pairs, and the gaps, at the centres of a grid of
/// RegionGridPointsPerAxis cells per axis over the domain, so a sliver thinner than a cell can
/// pass. Errors are thrown at fields[q], the field of mode q's region (its mode for the default
/// mode), a gap at `list` (the modes).
void CheckRegions(const YamlField& list, const std::vector<ModeSpec>& modes,
                  const std::vector<YamlField>& fields, const Eigen::VectorXd& lower,
                  const Eigen::VectorXd& upper);

}  // namespace hpomdp
