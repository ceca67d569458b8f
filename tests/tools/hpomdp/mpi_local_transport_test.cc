// The one-process transport of a build without MPI (diagrams/run_distribution_local.cc, linked
// into this test whatever HPOMDP_WITH_MPI says): it is rank 0 of 1, and refuses to be one of
// K > 1 processes of a launcher, which `hpomdp run` reports as bad input (status 2). No MPI
// launch: the launcher's environment is set by hand.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "tools/hpomdp/run_distribution.h"

namespace hpomdp {
namespace {

// Sets an environment variable for one test's scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(name_); }

 private:
  const char* name_;
};

TEST(MpiLocalTransportTest, OnItsOwnItIsRankZeroOfOne) {
  unsetenv("OMPI_COMM_WORLD_SIZE");
  unsetenv("PMI_SIZE");
  unsetenv("SLURM_STEP_NUM_TASKS");
  EXPECT_EQ(LaunchSize(), 1);
  RunDistribution d;
  EXPECT_EQ(d.rank(), 0);
  EXPECT_EQ(d.size(), 1);
  EXPECT_TRUE(d.Agree(true));
  RunDistribution::Message m;
  EXPECT_FALSE(d.Receive(&m));
}

TEST(MpiLocalTransportTest, OneProcessOfOneIsFine) {
  const ScopedEnv size("OMPI_COMM_WORLD_SIZE", "1");
  RunDistribution d;
  EXPECT_EQ(d.size(), 1);
}

TEST(MpiLocalTransportTest, LaunchedAsOneOfSeveralItRefusesNamingTheCount) {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    const ScopedEnv size(variable, "3");
    EXPECT_EQ(LaunchSize(), 3) << variable;
    try {
      RunDistribution d;
      FAIL() << variable << ": no error";
    } catch (const std::invalid_argument& e) {
      const std::string text = e.what();
      EXPECT_NE(text.find("launched as one of 3 processes"), std::string::npos) << text;
      EXPECT_NE(text.find("built without MPI"), std::string::npos) << text;
    }
  }
}

TEST(MpiLocalTransportTest, TheLaunchersRankIsRead) {
  const ScopedEnv rank("OMPI_COMM_WORLD_RANK", "2");
  EXPECT_EQ(LaunchRank(), 2);
}

}  // namespace
}  // namespace hpomdp
