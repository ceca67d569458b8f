#include "hpomdp/planners/mode_sequences.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/planners/walled_model.h"

namespace hpomdp {
namespace {

// A graph of `q` modes without a default mode: self-loops only.
ModeGraph EmptyGraph(int q) {
  ModeGraph graph;
  graph.adjacency.setConstant(q, q, false);
  for (int i = 0; i < q; ++i) graph.adjacency(i, i) = true;
  return graph;
}

void Connect(ModeGraph* graph, int a, int b, bool present = true) {
  graph->adjacency(a, b) = present;
  graph->adjacency(b, a) = present;
}

// Start 0, intermediates 1..4, goal 5; every pair connected.
ModeGraph CompleteGraph() {
  ModeGraph graph = EmptyGraph(6);
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) graph.adjacency(a, b) = true;
  }
  return graph;
}

TEST(ModeSequencesTest, ChainHasOnlyTheFullPathAndTheDirectCandidate) {
  ModeGraph graph = EmptyGraph(6);
  for (int i = 0; i < 5; ++i) Connect(&graph, i, i + 1);
  const ModeSequenceSet set = EnumerateModeSequences(graph, 0, 5);
  ASSERT_EQ(set.sequences.size(), 2u);  // by hand: [] (always) and 1 2 3 4
  EXPECT_TRUE(set.sequences[0].empty());
  EXPECT_EQ(set.sequences[1], (std::vector<int>{1, 2, 3, 4}));
  EXPECT_FALSE(set.capped);
}

TEST(ModeSequencesTest, CompleteGraphOfFourIntermediatesHasSixtyFiveCandidates) {
  const ModeSequenceSet set = EnumerateModeSequences(CompleteGraph(), 0, 5);
  EXPECT_FALSE(set.capped);
  // sum over k of 4! / (4 - k)!: 1 + 4 + 12 + 24 + 24.
  EXPECT_EQ(set.sequences.size(), 65u);
  std::set<std::vector<int>> distinct(set.sequences.begin(), set.sequences.end());
  EXPECT_EQ(distinct.size(), 65u);
  for (std::size_t i = 1; i < set.sequences.size(); ++i) {
    EXPECT_LE(set.sequences[i - 1].size(), set.sequences[i].size()) << "shortest first";
  }
}

TEST(ModeSequencesTest, AnInfeasibleEdgeRemovesTheSequencesThatUseIt) {
  ModeGraph graph = CompleteGraph();
  Connect(&graph, 1, 2, false);
  // By hand, 1 and 2 never consecutive: k = 0: 1, k = 1: 4, k = 2: 12 - 2, k = 3: 24 - 8,
  // k = 4: 24 - 12; 43 in all.
  const ModeSequenceSet set = EnumerateModeSequences(graph, 0, 5);
  EXPECT_EQ(set.sequences.size(), 43u);
  for (const auto& s : set.sequences) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      EXPECT_FALSE((s[i - 1] == 1 && s[i] == 2) || (s[i - 1] == 2 && s[i] == 1));
    }
  }
}

TEST(ModeSequencesTest, TheDefaultModeConnectsRegionsThatDoNotTouch) {
  // 0 default, 1 and 2 separated from each other and from the goal 3, all touching 0.
  ModeGraph graph = EmptyGraph(4);
  graph.default_mode = 0;
  for (int q = 1; q < 4; ++q) Connect(&graph, 0, q);
  EXPECT_TRUE(graph.Reachable(1, 2));
  const ModeSequenceSet set = EnumerateModeSequences(graph, 0, 3);
  EXPECT_EQ(set.sequences.size(), 5u);  // [], [1], [2], [1 2], [2 1]
  graph.default_mode = -1;              // without it, no region reaches another
  EXPECT_EQ(EnumerateModeSequences(graph, 0, 3).sequences.size(), 1u);
}

TEST(ModeSequencesTest, WalledModelHasFiveCandidatesFromFreeSpace) {
  const HybridModel model = MakeWalledModel();
  const ModeGraph graph = ModeGraph::Of(model);
  const ModeSequenceSet set =
      EnumerateModeSequences(graph, model.FindMode("free"), model.FindMode("goal"));
  // [], [left], [bottom], [left bottom], [bottom left].
  EXPECT_EQ(set.sequences.size(), 5u);
}

TEST(ModeSequencesTest, TheCapKeepsTheShortestAndSaysSo) {
  ModeSequenceOptions options;
  options.max_candidates = 10;
  const ModeSequenceSet set = EnumerateModeSequences(CompleteGraph(), 0, 5, options);
  ASSERT_EQ(set.sequences.size(), 10u);
  EXPECT_TRUE(set.capped);
  EXPECT_TRUE(set.sequences[0].empty());
  for (std::size_t i = 1; i < 5; ++i) EXPECT_EQ(set.sequences[i].size(), 1u);
  for (std::size_t i = 5; i < 10; ++i) EXPECT_EQ(set.sequences[i].size(), 2u);
  options.max_candidates = 65;
  EXPECT_FALSE(EnumerateModeSequences(CompleteGraph(), 0, 5, options).capped);
}

TEST(ModeSequencesTest, MaxIntermediateModesBoundsTheLength) {
  ModeSequenceOptions options;
  options.max_intermediate_modes = 1;
  EXPECT_EQ(EnumerateModeSequences(CompleteGraph(), 0, 5, options).sequences.size(), 5u);
}

TEST(ModeSequencesTest, BadInputIsRefusedWithTheReason) {
  EXPECT_THROW(EnumerateModeSequences(CompleteGraph(), 0, 6), std::invalid_argument);
  ModeSequenceOptions options;
  options.max_candidates = 0;
  EXPECT_THROW(EnumerateModeSequences(CompleteGraph(), 0, 5, options), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
