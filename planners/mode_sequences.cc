#include "hpomdp/planners/mode_sequences.h"

#include <stdexcept>

namespace hpomdp {

ModeGraph ModeGraph::Of(const HybridModel& model) {
  ModeGraph graph;
  const int Q = model.num_modes();
  graph.adjacency.resize(Q, Q);
  for (int i = 0; i < Q; ++i) {
    for (int j = 0; j < Q; ++j) graph.adjacency(i, j) = model.HasEdge(i, j);
  }
  graph.default_mode = model.default_mode();
  return graph;
}

bool ModeGraph::Reachable(int from, int to) const {
  if (adjacency(from, to)) return true;
  const int d = default_mode;
  return d >= 0 && adjacency(from, d) && adjacency(d, to);
}

namespace {

void CheckMode(const ModeGraph& graph, int q, const char* what) {
  if (q < 0 || q >= graph.num_modes()) {
    throw std::invalid_argument("EnumerateModeSequences: " + std::string(what) + " mode " +
                                std::to_string(q) + " is not a mode of the graph (0.." +
                                std::to_string(graph.num_modes() - 1) + ")");
  }
}

}  // namespace

ModeSequenceSet EnumerateModeSequences(const ModeGraph& graph, int start, int goal,
                                       const ModeSequenceOptions& options) {
  if (graph.adjacency.rows() != graph.adjacency.cols()) {
    throw std::invalid_argument("EnumerateModeSequences: the adjacency matrix is not square");
  }
  CheckMode(graph, start, "start");
  CheckMode(graph, goal, "goal");
  if (options.max_candidates < 1) {
    throw std::invalid_argument("ModeSequenceOptions: max_candidates must be >= 1");
  }
  std::vector<int> intermediates;
  for (int q = 0; q < graph.num_modes(); ++q) {
    if (q != start && q != goal && q != graph.default_mode) intermediates.push_back(q);
  }
  const int max_length = options.max_intermediate_modes < 0 ? static_cast<int>(intermediates.size())
                                                            : options.max_intermediate_modes;

  // Breadth first over the length: `frontier` holds the reachable prefixes of the current length
  // (in mode-index order), each extended by one unused intermediate mode.
  ModeSequenceSet set;
  std::vector<std::vector<int>> frontier{{}};
  for (int length = 0; length <= max_length && !frontier.empty(); ++length) {
    std::vector<std::vector<int>> next;
    for (const std::vector<int>& prefix : frontier) {
      const int last = prefix.empty() ? start : prefix.back();
      // The direct candidate is always there (so the hierarchical planner is never worse than
      // the direct one), whatever the graph says.
      if (prefix.empty() || graph.Reachable(last, goal)) {
        if (static_cast<int>(set.sequences.size()) == options.max_candidates) {
          set.capped = true;
          return set;
        }
        set.sequences.push_back(prefix);
      }
      if (length == max_length) continue;
      for (int q : intermediates) {
        bool used = false;
        for (int p : prefix) used = used || p == q;
        if (used || !graph.Reachable(last, q)) continue;
        next.push_back(prefix);
        next.back().push_back(q);
      }
    }
    // Prefixes that cannot reach the goal yet still grow: bound the work as well.
    const std::size_t frontier_limit = 64 * static_cast<std::size_t>(options.max_candidates);
    if (next.size() > frontier_limit) {
      next.resize(frontier_limit);
      set.capped = true;
    }
    frontier = std::move(next);
  }
  return set;
}

}  // namespace hpomdp
