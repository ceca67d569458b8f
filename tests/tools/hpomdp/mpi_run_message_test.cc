// What travels between the ranks of `mpirun -n K hpomdp run` (docs/scaling.md): a run's record
// and outputs survive EncodeRunMessage / DecodeRunMessage bit for bit, and broken bytes are an
// error naming what is wrong. No MPI launch (not labelled `mpi`).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/hpomdp/run_message.h"

namespace hpomdp {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

RunMessage Example() {
  RunMessage m;
  m.planner = 1;
  EpisodeResult& r = m.record;
  r.run = 17;
  r.seed = std::numeric_limits<uint64_t>::max() - 5;  // beyond a double's integers
  r.error = "planner: the first plan failed: Maximum_Iterations_Exceeded";
  r.terminated = true;
  r.success = false;
  r.steps = 41;
  r.replans = 6;
  r.failed_replans = 2;
  r.first_plan_time_s = 0.1 + 0.2;  // not a short decimal
  r.total_plan_time_s = 1.0 / 3.0;
  r.plan_times_s = {0.1 + 0.2, 1e-300, 5e-324};
  r.plan_cpu_times_s = {std::nextafter(1.0, 2.0), 0.0, -0.0};
  r.wall_time_s = 12.345678901234567;
  r.final_error = Eigen::Vector2d(-0.0123456789012345678, std::numeric_limits<double>::infinity());
  r.final_max_cov_eig = std::numeric_limits<double>::quiet_NaN();
  r.mode_sequence = {"free", "wall_left"};
  r.first_plan.hierarchical.mode_sequence = {"free", "wall_right", "free"};
  m.csv = "step,true_x0\n0,1.5\n";
  m.figure_svg = std::string("<svg>\0</svg>", 12);  // any bytes
  return m;
}

TEST(MpiRunMessageTest, ARunSurvivesTheTripBitForBit) {
  const RunMessage in = Example();
  const RunMessage out = DecodeRunMessage(EncodeRunMessage(in));
  const EpisodeResult &a = in.record, &b = out.record;
  EXPECT_EQ(out.planner, 1);
  EXPECT_EQ(b.run, a.run);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_EQ(b.error, a.error);
  EXPECT_EQ(b.terminated, a.terminated);
  EXPECT_EQ(b.success, a.success);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.replans, a.replans);
  EXPECT_EQ(b.failed_replans, a.failed_replans);
  EXPECT_TRUE(SameBits(b.first_plan_time_s, a.first_plan_time_s));
  EXPECT_TRUE(SameBits(b.total_plan_time_s, a.total_plan_time_s));
  EXPECT_TRUE(SameBits(b.wall_time_s, a.wall_time_s));
  ASSERT_EQ(b.plan_times_s.size(), 3u);
  ASSERT_EQ(b.plan_cpu_times_s.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(SameBits(b.plan_times_s[k], a.plan_times_s[k])) << k;
    EXPECT_TRUE(SameBits(b.plan_cpu_times_s[k], a.plan_cpu_times_s[k])) << k;
  }
  ASSERT_EQ(b.final_error.size(), 2);
  EXPECT_TRUE(SameBits(b.final_error(0), a.final_error(0)));
  EXPECT_TRUE(std::isinf(b.final_error(1)) && b.final_error(1) > 0);
  EXPECT_TRUE(std::isnan(b.final_max_cov_eig));
  EXPECT_EQ(b.mode_sequence, a.mode_sequence);
  EXPECT_EQ(b.first_plan.hierarchical.mode_sequence, a.first_plan.hierarchical.mode_sequence);
  EXPECT_EQ(out.csv, in.csv);
  EXPECT_EQ(out.figure_svg, in.figure_svg);
  EXPECT_TRUE(b.trajectory.empty());
}

TEST(MpiRunMessageTest, RecordFieldsKeepsTheRecordAndDropsTheTrajectory) {
  EpisodeResult full = Example().record;
  full.trajectory.resize(3);
  full.plans.resize(2);
  full.plan_steps = {0, 4};
  const EpisodeResult r = RecordFields(full);
  EXPECT_TRUE(r.trajectory.empty());
  EXPECT_TRUE(r.plans.empty());
  EXPECT_TRUE(r.plan_steps.empty());
  EXPECT_EQ(r.seed, full.seed);
  EXPECT_EQ(r.plan_times_s, full.plan_times_s);
  EXPECT_EQ(r.first_plan.hierarchical.mode_sequence, full.first_plan.hierarchical.mode_sequence);
}

TEST(MpiRunMessageTest, BrokenBytesAreAnErrorNamingWhatIsWrong) {
  const std::string good = EncodeRunMessage(Example());
  try {
    DecodeRunMessage(good.substr(0, good.size() / 2));  // a message cut short
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run message: not CBOR"), std::string::npos) << e.what();
  }
  try {
    DecodeRunMessage("a!");  // valid CBOR (0x61: a text of 1 byte, "!"), not a map
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a CBOR map"), std::string::npos) << e.what();
  }
  auto broken = [&](const char* field, const nlohmann::json* value) {
    nlohmann::json j = nlohmann::json::from_cbor(good);
    if (value == nullptr) {
      j.erase(field);
    } else {
      j[field] = *value;
    }
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
    return std::string(bytes.begin(), bytes.end());
  };
  try {
    DecodeRunMessage(broken("csv", nullptr));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run message: no field 'csv'"), std::string::npos)
        << e.what();
  }
  const nlohmann::json text = "many";
  try {
    DecodeRunMessage(broken("steps", &text));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run message: field 'steps'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hpomdp
