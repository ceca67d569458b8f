#pragma once

/// @file
/// The hierarchical planner's high level (paper section 4.3): candidate sequences of modes to
/// visit between the belief's most likely mode and the goal mode.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// The mode graph the candidates follow: adjacency(q, q') is true when a transition from mode q to
/// mode q' is possible (regions not positively separated, or an explicit edge), and the default
/// mode (the complement of every region, -1 if none).
struct ModeGraph {
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> adjacency;
  int default_mode = -1;

  /// The graph of a hybrid model (HybridModel::HasEdge, HybridModel::default_mode).
  static ModeGraph Of(const HybridModel& model);

  int num_modes() const { return static_cast<int>(adjacency.rows()); }
  /// True when a leg may go from mode `from` to mode `to`: a direct edge, or an edge into the
  /// default mode and one out of it (the default mode lies between any two regions, so reaching
  /// one region from another may cross it).
  bool Reachable(int from, int to) const;
};

/// Options of the candidate enumeration.
struct ModeSequenceOptions {
  /// At most this many candidates (the direct one included); must be >= 1. Candidates are
  /// enumerated shortest first (then in mode-index order), so the cap cuts the longest.
  int max_candidates = 128;
  /// At most this many intermediate modes per candidate (-1: no limit besides the modes).
  int max_intermediate_modes = -1;
};

/// The candidates of one planning call.
struct ModeSequenceSet {
  /// Intermediate modes of each candidate, in visiting order; candidate 0 is empty (the direct
  /// start-to-goal plan). Shortest first.
  std::vector<std::vector<int>> sequences;
  /// True when max_candidates stopped the enumeration before every feasible sequence was listed
  /// (or the prefixes still growing exceeded 64 x max_candidates).
  bool capped = false;
};

/// The empty sequence (the direct candidate, always), then every sequence of distinct
/// intermediate modes i_1..i_k (k >= 0) with start -> i_1 -> ... ->
/// i_k -> goal reachable step by step (ModeGraph::Reachable), shortest first. Intermediate modes
/// are all modes but the start, the goal and the default mode (the default mode is never a leg's
/// goal: it is where the robot is when it is in no region). Throws std::invalid_argument for a mode
/// index outside the graph or a bad option.
ModeSequenceSet EnumerateModeSequences(const ModeGraph& graph, int start, int goal,
                                       const ModeSequenceOptions& options = {});

}  // namespace hpomdp
