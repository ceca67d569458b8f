#include "hpomdp/systems/random_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/framework/vector_log_sink.h"

namespace hpomdp {
namespace {

// The documented polar method, written out again from its description in
// random_source.h, on the raw outputs of std::mt19937_64.
std::vector<double> PolarReference(uint64_t seed, int pairs) {
  std::mt19937_64 generator(seed);
  std::vector<double> out;
  while (static_cast<int>(out.size()) < 2 * pairs) {
    const double u1 = std::ldexp(static_cast<double>(generator() >> 11), -53);
    const double u2 = std::ldexp(static_cast<double>(generator() >> 11), -53);
    const double a = 2.0 * u1 - 1.0;
    const double b = 2.0 * u2 - 1.0;
    const double s = std::fma(a, a, b * b);
    if (!(s > 0.0 && s < 1.0)) continue;
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    out.push_back(a * f);
    out.push_back(b * f);
  }
  return out;
}

TEST(RandomSourceTest, Mt19937_64IsTheStandardGenerator) {
  // [rand.predef]: the 10000th consecutive invocation of a default-constructed
  // mt19937_64 produces 9981545732273789042.
  std::mt19937_64 generator;
  generator.discard(9999);
  EXPECT_EQ(generator(), 9981545732273789042ULL);
}

TEST(RandomSourceTest, DrawStandardNormalsFollowsThePolarMethodBitForBit) {
  const std::vector<double> reference = PolarReference(12345, 50);
  std::mt19937_64 generator(12345);
  Eigen::VectorXd even(100);
  DrawStandardNormals(&generator, even);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(even(i), reference[i]) << "i = " << i;

  // Odd sizes drop the second value of the last pair: 3 values use 2 pairs.
  std::mt19937_64 odd_generator(12345);
  Eigen::VectorXd odd(3);
  DrawStandardNormals(&odd_generator, odd);
  Eigen::VectorXd next(2);
  DrawStandardNormals(&odd_generator, next);
  EXPECT_EQ(odd(0), reference[0]);
  EXPECT_EQ(odd(1), reference[1]);
  EXPECT_EQ(odd(2), reference[2]);
  EXPECT_EQ(next(0), reference[4]);
  EXPECT_EQ(next(1), reference[5]);
}

struct NoiseLog {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> values;
};

// Simulates a RandomSource for `steps` periods and logs its output at every
// multiple of the period (publishes see the value before that time's update).
NoiseLog Simulate(int size, double period, uint64_t seed, int steps,
                  const uint64_t* reseed = nullptr) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<RandomSource>("noise", size, period, seed);
  auto* logger = LogVectorOutput(source->output(), &builder, period);
  auto diagram = builder.Build("noise_diagram");
  auto context = diagram->CreateDefaultContext();
  if (reseed != nullptr) {
    // Changing only the parameter: initialization reseeds from it.
    diagram->GetMutableSubsystemContext(*source, context.get())
        .get_mutable_abstract_parameter<uint64_t>(0) = *reseed;
  }
  Simulator simulator(*diagram, std::move(context));
  simulator.AdvanceTo(steps * period);
  const VectorLog& log =
      logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  return NoiseLog{log.times, log.values};
}

TEST(RandomSourceTest, SimulatedSequenceIsTheDrawSequenceOnePerPeriod) {
  const int steps = 20;
  const NoiseLog run = Simulate(2, 0.5, 777, steps);
  ASSERT_EQ(static_cast<int>(run.values.size()), steps + 1);
  const std::vector<double> reference = PolarReference(777, steps);
  // Log 0 (t = 0) and log 1 (t = 0.5, before that time's draw) both show
  // draw 0; log k shows draw k - 1, the sample held on [(k - 1) 0.5, k 0.5).
  EXPECT_EQ(run.values[0], run.values[1]);
  for (int k = 1; k <= steps; ++k) {
    EXPECT_EQ(run.values[k](0), reference[2 * (k - 1)]) << "k = " << k;
    EXPECT_EQ(run.values[k](1), reference[2 * (k - 1) + 1]) << "k = " << k;
  }
}

TEST(RandomSourceTest, SameSeedSameSequenceDifferentSeedsDiffer) {
  const NoiseLog a = Simulate(3, 0.1, 42, 200);
  const NoiseLog b = Simulate(3, 0.1, 42, 200);
  const NoiseLog c = Simulate(3, 0.1, 43, 200);
  ASSERT_EQ(a.values.size(), b.values.size());
  ASSERT_EQ(a.values.size(), c.values.size());
  int differing = 0;
  for (size_t k = 0; k < a.values.size(); ++k) {
    EXPECT_EQ(a.values[k], b.values[k]) << "k = " << k;
    for (int i = 0; i < 3; ++i) differing += a.values[k](i) != c.values[k](i);
  }
  EXPECT_EQ(differing, 3 * static_cast<int>(a.values.size()));
}

TEST(RandomSourceTest, SeedIsAContextParameter) {
  // Constructed with seed 1, reseeded to 99 through the context's parameter:
  // the same sequence as a source constructed with seed 99.
  const uint64_t reseed = 99;
  const NoiseLog reseeded = Simulate(2, 0.1, 1, 50, &reseed);
  const NoiseLog direct = Simulate(2, 0.1, 99, 50);
  const NoiseLog original = Simulate(2, 0.1, 1, 50);
  ASSERT_EQ(reseeded.values.size(), direct.values.size());
  for (size_t k = 0; k < direct.values.size(); ++k) {
    EXPECT_EQ(reseeded.values[k], direct.values[k]) << "k = " << k;
  }
  EXPECT_NE(reseeded.values[5], original.values[5]);
}

TEST(RandomSourceTest, SetSeedRestartsTheSequenceAndContextsAreIndependent) {
  const RandomSource source(2, 0.1, 5);
  auto a = source.CreateDefaultContext();
  auto b = source.CreateDefaultContext();
  const std::vector<double> ref5 = PolarReference(5, 3);
  const std::vector<double> ref8 = PolarReference(8, 3);
  // A fresh context holds draw 0 of its default seed.
  EXPECT_EQ(source.get_seed(*a), 5u);
  EXPECT_EQ(source.output().Eval(*a), Eigen::Vector2d(ref5[0], ref5[1]));
  source.SetSeed(a.get(), 8);
  EXPECT_EQ(source.get_seed(*a), 8u);
  EXPECT_EQ(source.output().Eval(*a), Eigen::Vector2d(ref8[0], ref8[1]));
  EXPECT_EQ(source.output().Eval(*b), Eigen::Vector2d(ref5[0], ref5[1]));

  // Advancing context a draws from a's generator only.
  Simulator simulator(source, std::move(a));
  simulator.AdvanceTo(0.25);  // draws at 0.1 and 0.2
  EXPECT_EQ(source.output().Eval(simulator.get_context()), Eigen::Vector2d(ref8[4], ref8[5]));
  EXPECT_EQ(source.output().Eval(*b), Eigen::Vector2d(ref5[0], ref5[1]));
  Simulator other(source, std::move(b));
  other.AdvanceTo(0.15);
  EXPECT_EQ(source.output().Eval(other.get_context()), Eigen::Vector2d(ref5[2], ref5[3]));
}

TEST(RandomSourceTest, TwentyThousandDrawsHaveMeanZeroVarianceOneAndNoLagCorrelation) {
  // 10000 periods of a 2-vector: 20000 draws.
  const NoiseLog run = Simulate(2, 0.01, 2024, 10000);
  std::vector<double> x;
  for (size_t k = 1; k < run.values.size(); ++k) {
    x.push_back(run.values[k](0));
    x.push_back(run.values[k](1));
  }
  const double n = static_cast<double>(x.size());
  ASSERT_EQ(x.size(), 20000u);
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= n - 1.0;
  double lag1 = 0.0;
  for (size_t i = 1; i < x.size(); ++i) lag1 += (x[i] - mean) * (x[i - 1] - mean);
  lag1 /= (n - 1.0) * var;
  // Standard errors for N(0, 1): mean 1/sqrt(n), variance sqrt(2/(n-1)),
  // lag-1 autocorrelation 1/sqrt(n).
  EXPECT_LT(std::abs(mean), 5.0 / std::sqrt(n)) << mean;
  EXPECT_LT(std::abs(var - 1.0), 5.0 * std::sqrt(2.0 / (n - 1.0))) << var;
  EXPECT_LT(std::abs(lag1), 5.0 / std::sqrt(n)) << lag1;
  // Fourth moment of N(0, 1) is 3; its standard error is sqrt(96 / n).
  double m4 = 0.0;
  for (double v : x) m4 += std::pow(v - mean, 4);
  m4 /= n;
  EXPECT_LT(std::abs(m4 - 3.0), 5.0 * std::sqrt(96.0 / n)) << m4;
}

TEST(RandomSourceTest, BadArgumentsThrow) {
  EXPECT_THROW(RandomSource(0, 0.1, 1), std::invalid_argument);
  EXPECT_THROW(RandomSource(1, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(RandomSource(1, -1.0, 1), std::invalid_argument);
  EXPECT_THROW(RandomSource(1, INFINITY, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hpomdp
