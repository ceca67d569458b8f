// The static assignment of runs to ranks (docs/scaling.md): rank r of K holds the runs
// i % K == r, RunEpisodes runs exactly those, and the K shares together are the one-process
// experiment, run for run. No MPI launch: the ranks are simulated by ExperimentOptions.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "hpomdp/experiments/experiment.h"

namespace hpomdp {
namespace {

TEST(MpiRankShareTest, RankRHoldsTheRunsCongruentToR) {
  EXPECT_EQ(RunsOfRank(10, 1, 3), (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(RunsOfRank(10, 0, 3), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(RunsOfRank(2, 2, 3), std::vector<int>{});  // more ranks than runs: nothing
  EXPECT_EQ(RunsOfRank(4, 0, 1), (std::vector<int>{0, 1, 2, 3}));
}

// An episode whose result is a function of (i, seed) alone, as a closed-loop run's is.
EpisodeResult FakeEpisode(int i, uint64_t seed, const std::atomic<bool>*) {
  EpisodeResult r;
  r.seed = seed;
  r.steps = 3 * i + 1;
  return r;
}

TEST(MpiRankShareTest, TheSharesOfAllRanksAreTheOneProcessRuns) {
  ExperimentOptions one;
  one.runs = 11;
  one.seed = 42;
  const PlannerRuns all = RunEpisodes("direct", FakeEpisode, one);
  ASSERT_EQ(all.runs.size(), 11u);
  for (int ranks : {2, 3, 5, 12}) {
    std::map<int, EpisodeResult> gathered;
    for (int rank = 0; rank < ranks; ++rank) {
      ExperimentOptions options = one;
      options.rank = rank;
      options.ranks = ranks;
      options.threads = 2;
      std::vector<int> called;
      options.on_run = [&](const std::string&, int i, const EpisodeResult&) {
        called.push_back(i);
      };
      const PlannerRuns share = RunEpisodes("direct", FakeEpisode, options);
      EXPECT_TRUE(share.missing.empty());
      EXPECT_EQ(called.size(), RunsOfRank(11, rank, ranks).size());
      std::vector<int> indices;
      for (const EpisodeResult& r : share.runs) {
        indices.push_back(r.run);
        gathered[r.run] = r;
      }
      EXPECT_EQ(indices, RunsOfRank(11, rank, ranks)) << rank << " of " << ranks;
    }
    ASSERT_EQ(gathered.size(), 11u) << ranks;
    for (const EpisodeResult& r : all.runs) {
      EXPECT_EQ(gathered[r.run].seed, r.seed);
      EXPECT_EQ(gathered[r.run].seed, RunSeed(42, r.run));
      EXPECT_EQ(gathered[r.run].steps, r.steps);
    }
  }
}

// A stopped share lists as missing only its own runs.
TEST(MpiRankShareTest, AStoppedShareMissesOnlyItsOwnRuns) {
  const std::atomic<bool> stop{true};
  ExperimentOptions options;
  options.runs = 7;
  options.rank = 2;
  options.ranks = 3;
  options.stop = &stop;
  const PlannerRuns share = RunEpisodes("direct", FakeEpisode, options);
  EXPECT_TRUE(share.runs.empty());
  EXPECT_EQ(share.missing, (std::vector<int>{2, 5}));
}

}  // namespace
}  // namespace hpomdp
