#include "hpomdp/estimators/censored_region_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/estimators/gaussian_truncation.h"
#include "hpomdp/estimators/normal_distribution.h"
#include "hpomdp/systems/random_source.h"
#include "tests/estimators/scripted_sequences.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A 1-D model: free (default) and a contact band x <= -1.9 beside the wall at -2.
HybridModel OneDimensionalBand() {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  std::vector<ModeSpec> modes;
  modes.push_back(
      ModeSpec::Affine("free", one, one, zero, one, zero, 0 * one, 15 * one, std::nullopt));
  modes.push_back(ModeSpec::Affine(
      "band", one, one, zero, one, zero, 0 * one, 0.01 * one,
      GuardSet::Box(Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, -1.9))));
  return HybridModel(1, 1, 1, std::move(modes));
}

// The part of `ws` in `mode` with the given pinned sets (nullptr if none).
const CensoredPart* FindPart(const CensoredSplitWorkspace& ws, int mode, uint64_t low,
                             uint64_t high) {
  for (int p = 0; p < ws.num_parts; ++p) {
    const CensoredPart& part = ws.parts[p];
    if (part.mode == mode && part.pinned_low == low && part.pinned_high == high) return &part;
  }
  return nullptr;
}

// The moments of a part's Gaussian on its box.
std::pair<Eigen::VectorXd, Eigen::MatrixXd> Moments(const CensoredPart& part) {
  Eigen::VectorXd m = part.mean;
  Eigen::MatrixXd P = part.covariance;
  TruncateGaussianToBox(part.lower, part.upper, &m, &P);
  return {m, P};
}

TEST(CensoredRegionSplitTest, OneDimensionalPileOnTheWallHasTheClosedFormMasses) {
  // X ~ N(-1.5, 0.6^2) against the wall at -2: P(pinned) = Phi((-2 + 1.5) / 0.6), the band part
  // Phi((-1.9 + 1.5) / 0.6) - that, free the rest.
  const HybridModel model = OneDimensionalBand();
  const CensoredRegionSplit split(model, Eigen::VectorXd::Constant(1, -2),
                                  Eigen::VectorXd::Constant(1, 15));
  CensoredSplitWorkspace ws = split.MakeWorkspace();
  const Eigen::VectorXd mean = Eigen::VectorXd::Constant(1, -1.5);
  const Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(1, 1, 0.36);
  split.Split(mean, cov, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, kInf),
              &ws);
  const double pinned = NormalCdf((-2 + 1.5) / 0.6);
  const double band = NormalCdf((-1.9 + 1.5) / 0.6) - pinned;
  const double free = 1.0 - NormalCdf((-1.9 + 1.5) / 0.6) - (1.0 - NormalCdf((15 + 1.5) / 0.6));
  const CensoredPart* on_wall = FindPart(ws, 1, 1, 0);
  const CensoredPart* in_band = FindPart(ws, 1, 0, 0);
  const CensoredPart* in_free = FindPart(ws, 0, 0, 0);
  ASSERT_NE(on_wall, nullptr);
  ASSERT_NE(in_band, nullptr);
  ASSERT_NE(in_free, nullptr);
  EXPECT_NEAR(on_wall->mass, pinned, 1e-14);
  EXPECT_NEAR(in_band->mass, band, 1e-14);
  EXPECT_NEAR(in_free->mass, free, 1e-14);
  EXPECT_NEAR(ws.masses(1), pinned + band, 1e-14);
  // The pile sits on the wall, exactly; the band part is the Gaussian on [-2, -1.9].
  EXPECT_EQ(on_wall->mean(0), -2.0);
  EXPECT_EQ(on_wall->covariance(0, 0), 0.0);
  EXPECT_EQ(on_wall->fixed, 1u);
  EXPECT_EQ(in_band->lower(0), -2.0);
  EXPECT_EQ(in_band->upper(0), -1.9);
  EXPECT_EQ(in_band->mean(0), -1.5);
  EXPECT_EQ(in_free->lower(0), -1.9);
}

TEST(CensoredRegionSplitTest, APinnedCoordinateConditionsTheOtherByTheGaussianRegression) {
  // A correlated 2-D Gaussian pushed into the left wall: given x < -2, y's mean and variance are
  // the exact regression mu_y + c / v_x (E[x | x < -2] - mu_x) and
  // v_y - c^2 / v_x (1 - Var[x | x < -2] / v_x) (y | x is Gaussian with a mean linear in x).
  const HybridModel model = testing::MakeShippedWalledModel(0.0);
  const auto [lo, hi] = testing::WalledDomain();
  const CensoredRegionSplit split(model, lo, hi);
  CensoredSplitWorkspace ws = split.MakeWorkspace();
  const Eigen::Vector2d mean(-2.3, 6.0);  // y's walls over 11 sd away
  Eigen::Matrix2d cov;
  cov << 0.25, 0.3, 0.3, 0.5;
  const Eigen::Vector2d inf(kInf, kInf);
  split.Split(mean, cov, -inf, inf, &ws);
  const CensoredPart* pile = FindPart(ws, 1, 1, 0);  // wall_left, x on its wall
  ASSERT_NE(pile, nullptr);
  const double sd = 0.5, a = (-2 - mean(0)) / sd;
  const TruncatedNormalMoments t = StandardTruncatedNormalMoments(-kInf, a);
  const double ex = mean(0) + sd * t.mean, vx = 0.25 * t.variance;
  EXPECT_NEAR(pile->mass, NormalCdf(a), 1e-14);
  EXPECT_EQ(pile->mean(0), -2.0);
  EXPECT_NEAR(pile->mean(1), mean(1) + 0.3 / 0.25 * (ex - mean(0)), 1e-12);
  EXPECT_NEAR(pile->covariance(1, 1), 0.5 - 0.09 / 0.25 * (1.0 - vx / 0.25), 1e-12);
  EXPECT_EQ(pile->covariance(0, 1), 0.0);
}

// The clamped law by sampling: part frequencies and, per part, the clamped samples' mean.
struct SampledPart {
  int count = 0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
};

TEST(CensoredRegionSplitTest, PartsMatchTheSampledClampOfTheGaussianInWalledsCorner) {
  // 400000 samples of X, clamped into [-2, 15]^2 and sorted by the mode ActiveMode gives and the
  // walls they rest on: every part's mass within 5 standard errors of its frequency, every part's
  // mean within 5 standard errors of its samples' mean, and the masses summing to 1.
  const HybridModel model = testing::MakeShippedWalledModel(0.0);
  const auto [lo, hi] = testing::WalledDomain();
  const CensoredRegionSplit split(model, lo, hi);
  CensoredSplitWorkspace ws = split.MakeWorkspace();
  const Eigen::Vector2d mean(-1.7, -1.4);
  Eigen::Matrix2d cov;
  cov << 0.5, 0.2, 0.2, 0.4;
  const Eigen::Vector2d inf(kInf, kInf);
  split.Split(mean, cov, -inf, inf, &ws);
  std::map<std::tuple<int, uint64_t, uint64_t>, SampledPart> sampled;
  std::mt19937_64 rng(7);
  const Eigen::Matrix2d L = cov.llt().matrixL();
  const int N = 400000;
  Eigen::VectorXd e(2);
  for (int s = 0; s < N; ++s) {
    DrawStandardNormals(&rng, e);
    const Eigen::Vector2d x = mean + L * e;
    const Eigen::Vector2d y = x.cwiseMax(lo).cwiseMin(hi);
    uint64_t low = 0, high = 0;
    for (int k = 0; k < 2; ++k) {
      if (x(k) < lo(k)) low |= uint64_t{1} << k;
      if (x(k) > hi(k)) high |= uint64_t{1} << k;
    }
    SampledPart& p = sampled[{model.ActiveMode(y), low, high}];
    ++p.count;
    p.sum += y;
  }
  double total = 0.0;
  for (int i = 0; i < ws.num_parts; ++i) total += ws.parts[i].mass;
  EXPECT_NEAR(total, 1.0, 1e-12);
  for (const auto& [key, p] : sampled) {
    const auto [mode, low, high] = key;
    double mass = 0.0;
    Eigen::Vector2d first = Eigen::Vector2d::Zero();
    for (int i = 0; i < ws.num_parts; ++i) {  // the default mode may have several cells
      const CensoredPart& part = ws.parts[i];
      if (part.mode != mode || part.pinned_low != low || part.pinned_high != high) continue;
      mass += part.mass;
      first += part.mass * Moments(part).first;
    }
    const double f = static_cast<double>(p.count) / N;
    EXPECT_NEAR(mass, f, 5 * std::sqrt(f * (1 - f) / N) + 1e-12)
        << model.mode_name(mode) << " pinned " << low << "/" << high;
    if (p.count < 1000) continue;
    const Eigen::Vector2d sample_mean = p.sum / p.count;
    EXPECT_LT((first / mass - sample_mean).lpNorm<Eigen::Infinity>(), 5 * 0.8 / std::sqrt(p.count))
        << model.mode_name(mode) << " pinned " << low << "/" << high;
  }
}

TEST(CensoredRegionSplitTest, TheDefaultModesRegionIsTiledByTheSlabsAroundTheOtherBoxes) {
  // Walled: the walls' box less wall_left and wall_bottom is [-1.9, 15]^2; the goal box inside it
  // leaves four slabs (left, right, below, above it), whose areas add up to the free region's.
  const HybridModel model = testing::MakeShippedWalledModel(0.0);
  const auto [lo, hi] = testing::WalledDomain();
  const CensoredRegionSplit split(model, lo, hi);
  ASSERT_EQ(split.cells().size(), 4u);
  double area = 0.0;
  for (const GuardSet& cell : split.cells()) {
    area += (cell.upper() - cell.lower()).prod();
    EXPECT_TRUE((cell.lower().array() >= -1.9).all()) << cell.Describe();
    const Eigen::Vector2d center = 0.5 * (cell.lower() + cell.upper());
    EXPECT_EQ(model.ActiveMode(center), 0) << cell.Describe();
  }
  EXPECT_NEAR(area, 16.9 * 16.9 - 0.4 * 0.4, 1e-9);
}

TEST(CensoredRegionSplitTest, ASupportBoxTruncatesTheLawAndItsMassesAreOfTheTruncatedLaw) {
  // X ~ N(0, 1) truncated to [0.5, inf) in 1-D, walls far away: all of it is free, in one part
  // on the box [0.5, 15] (the free region starts at -1.9).
  const HybridModel model = OneDimensionalBand();
  const CensoredRegionSplit split(model, Eigen::VectorXd::Constant(1, -2),
                                  Eigen::VectorXd::Constant(1, 15));
  CensoredSplitWorkspace ws = split.MakeWorkspace();
  split.Split(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1),
              Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, kInf), &ws);
  ASSERT_EQ(ws.num_parts, 1);
  EXPECT_EQ(ws.parts[0].mode, 0);
  EXPECT_NEAR(ws.parts[0].mass, 1.0, 1e-12);
  EXPECT_EQ(ws.parts[0].lower(0), 0.5);
  EXPECT_EQ(ws.parts[0].upper(0), 15.0);
  EXPECT_EQ(ws.masses(1), 0.0);
}

}  // namespace
}  // namespace hpomdp
