#pragma once

/// @file
/// The value readers and writers that the tables of file formats (field_table.h) are made of:
/// numbers with their range, covariances, bounds, regions; and their YAML form in the shortest
/// decimal that reads back to the same double.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>

#include "hpomdp/scenario/yaml_field.h"
#include "hpomdp/systems/hybrid/guard_set.h"

namespace hpomdp {

/// The largest state, input and output sizes and mode count a file may give: the format is for
/// problems a planner can solve, and a fuzzed file must not allocate without bound.
inline constexpr int kMaxDimension = 64;

/// A number > 0, >= 0, an integer >= least; each throws YamlFileError at `f` otherwise.
double ReadPositive(const YamlField& f);
double ReadNonNegative(const YamlField& f);
int ReadIntAtLeast(const YamlField& f, int least);
/// An integer from `least` to `most`, `most` being one of the limits of scenario_limits.h (the
/// message says so).
int ReadIntWithin(const YamlField& f, int least, int most);
/// An integer in [0, 2^53] (a seed: every such integer is a double exactly).
std::uint64_t ReadSeed(const YamlField& f);

/// Throws at `f` unless M is symmetric (to a relative 1e-10) and positive definite (`definite`)
/// or semidefinite.
void CheckCovariance(const YamlField& f, const Eigen::MatrixXd& M, bool definite);
/// An n x n covariance (YamlField::Matrix's forms), checked by CheckCovariance.
Eigen::MatrixXd ReadCovariance(const YamlField& f, int n, bool definite);

/// The map {lower: [n], upper: [n]} at `f`: infinite entries when `allow_infinite` (a missing side
/// then meaning -inf or +inf), lower <= upper (lower < upper when `strict`).
std::pair<Eigen::VectorXd, Eigen::VectorXd> ReadBounds(const YamlField& f, int n,
                                                       bool allow_infinite, bool strict);
/// A region: {box: {lower, upper}} or {half_spaces: [{a: [n], b: beta}, ...]}.
GuardSet ReadRegion(const YamlField& f, int n);

/// True when a and b are the same value: Eigen matrices and vectors of the same sizes and entries
/// (Eigen's == needs equal sizes), anything else by ==.
template <class V>
bool SameValue(const V& a, const V& b) {
  return a == b;
}
inline bool SameValue(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.size() == 0 || a == b);
}
inline bool SameValue(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.size() == 0 || a == b);
}
inline bool SameValue(const std::pair<Eigen::VectorXd, Eigen::VectorXd>& a,
                      const std::pair<Eigen::VectorXd, Eigen::VectorXd>& b) {
  return SameValue(a.first, b.first) && SameValue(a.second, b.second);
}

/// A number in the shortest form that reads back to the same double (FormatNumber).
void WriteNumber(YAML::Emitter* out, double value);
/// A flow list of numbers.
void WriteVector(YAML::Emitter* out, const Eigen::VectorXd& v);
/// A square s I as s, a square diagonal matrix as its diagonal, any other as a list of rows.
void WriteMatrix(YAML::Emitter* out, const Eigen::MatrixXd& M);
/// {lower: [..], upper: [..]}.
void WriteBounds(YAML::Emitter* out, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
/// A region's map; throws std::invalid_argument for a predicate region, which has no file form.
void WriteRegion(YAML::Emitter* out, const GuardSet& region);

}  // namespace hpomdp
