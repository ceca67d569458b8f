#include "hpomdp/scenario/scenario_regions.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace hpomdp {

namespace {

constexpr double kGridPoints = 20000;
// The points of a domain too high-dimensional for a grid of 2 per axis: uniform draws from this
// fixed seed, the same for every file.
constexpr std::uint64_t kHighDimensionSeed = 20180101;

// x strictly inside the set (the boundary of a closed set is shared by its neighbours).
bool InInterior(const GuardSet& g, const Eigen::VectorXd& x) {
  if (g.kind() == GuardKind::kBox) {
    return (x.array() > g.lower().array()).all() && (x.array() < g.upper().array()).all();
  }
  if (g.kind() == GuardKind::kPolytope) return ((g.A() * x).array() < g.b().array()).all();
  return false;
}

std::string Name(const std::vector<ModeSpec>& modes, int q) {
  return "modes[" + std::to_string(q) + "] ('" + modes[q].name + "')";
}

void CheckBoxPairs(const std::vector<ModeSpec>& modes, const std::vector<YamlField>& fields) {
  for (std::size_t j = 0; j < modes.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (modes[i].region && modes[j].region &&
          modes[i].region->OverlapsWithPositiveVolume(*modes[j].region)) {
        fields[j].Fail("the region overlaps " + Name(modes, static_cast<int>(i)) +
                       "'s with positive volume (regions may share only boundaries)");
      }
    }
  }
}

// Overlaps and (without a default mode) gaps at the point x.
void CheckPoint(const YamlField& list, const std::vector<ModeSpec>& modes,
                const std::vector<YamlField>& fields, bool has_default, const Eigen::VectorXd& x) {
  int inside = -1;
  bool covered = has_default;
  for (std::size_t q = 0; q < modes.size(); ++q) {
    if (!modes[q].region) continue;
    covered = covered || modes[q].region->Contains(x);
    if (!InInterior(*modes[q].region, x)) continue;
    if (inside >= 0) {
      fields[q].Fail("the region overlaps " + Name(modes, inside) + "'s, e.g. at " +
                     FormatVector(x) + " (regions may share only boundaries)");
    }
    inside = static_cast<int>(q);
  }
  if (!covered) {
    list.Fail("the point " + FormatVector(x) +
              " of the domain is in no mode's region and no mode is the default one "
              "(a mode without a region)");
  }
}

}  // namespace

int RegionGridPointsPerAxis(int dimension) {
  return static_cast<int>(std::floor(std::pow(kGridPoints, 1.0 / dimension) + 1e-9));
}

void CheckRegions(const YamlField& list, const std::vector<ModeSpec>& modes,
                  const std::vector<YamlField>& fields, const Eigen::VectorXd& lower,
                  const Eigen::VectorXd& upper) {
  CheckBoxPairs(modes, fields);
  bool has_default = false;
  for (const ModeSpec& m : modes) has_default = has_default || !m.region;
  const int n = static_cast<int>(lower.size());
  const int per_axis = RegionGridPointsPerAxis(n);
  const Eigen::VectorXd width = upper - lower;
  Eigen::VectorXd x(n);
  if (per_axis < 2) {
    std::mt19937_64 rng(kHighDimensionSeed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int s = 0; s < static_cast<int>(kGridPoints); ++s) {
      for (int i = 0; i < n; ++i) x(i) = lower(i) + unit(rng) * width(i);
      CheckPoint(list, modes, fields, has_default, x);
    }
    return;
  }
  // Cell centres, the index counting in base per_axis.
  std::vector<int> index(n, 0);
  for (bool more = true; more;) {
    for (int i = 0; i < n; ++i) x(i) = lower(i) + (index[i] + 0.5) * width(i) / per_axis;
    CheckPoint(list, modes, fields, has_default, x);
    more = false;
    for (int i = 0; i < n && !more; ++i) {
      if (++index[i] < per_axis) {
        more = true;
      } else {
        index[i] = 0;
      }
    }
  }
}

}  // namespace hpomdp
