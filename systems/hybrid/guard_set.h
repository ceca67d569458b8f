#pragma once

/// @file
/// Guard sets (regions of the continuous state space) of a hybrid model.

#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

namespace hpomdp {

/// What kind of set a GuardSet is.
enum class GuardKind {
  kBox,        ///< axis-aligned box lower <= x <= upper (bounds may be +-infinity)
  kPolytope,   ///< half-space polytope {x : A x <= b}
  kPredicate,  ///< user predicate x -> bool
};

/// A region of R^n: an axis-aligned box, a half-space polytope or a user predicate. Value type.
///
/// Boxes and polytopes are closed sets (Contains uses <=). Two regions that only share a boundary
/// do not overlap with positive volume and are not positively separated (they are adjacent).
class GuardSet {
 public:
  /// Box lower <= x <= upper. Bounds may be -inf/+inf. Throws std::invalid_argument if the sizes
  /// differ, the dimension is 0, a bound is NaN or lower(i) > upper(i) (the message names the
  /// coordinate).
  static GuardSet Box(Eigen::VectorXd lower, Eigen::VectorXd upper);

  /// Polytope {x : A x <= b}, A is r x n, b has r entries. Throws std::invalid_argument on size
  /// mismatch, r = 0, a zero row of A, or non-finite entries.
  static GuardSet Polytope(Eigen::MatrixXd A, Eigen::VectorXd b);

  /// A single half-space {x : a' x <= beta}.
  static GuardSet HalfSpace(const Eigen::VectorXd& a, double beta);

  /// A user predicate on R^dimension with a human-readable description (used in messages).
  static GuardSet Predicate(int dimension, std::function<bool(const Eigen::VectorXd&)> contains,
                            std::string description);

  GuardKind kind() const { return kind_; }
  /// Dimension n of the ambient space.
  int dimension() const { return dimension_; }

  /// True if x lies in the set. Throws std::invalid_argument if x has the wrong size.
  bool Contains(const Eigen::VectorXd& x) const;

  /// Box bounds (only for kBox; throws std::logic_error otherwise).
  const Eigen::VectorXd& lower() const;
  const Eigen::VectorXd& upper() const;
  /// Polytope data (only for kPolytope; throws std::logic_error otherwise).
  const Eigen::MatrixXd& A() const;
  const Eigen::VectorXd& b() const;
  /// The predicate (only for kPredicate; throws std::logic_error otherwise).
  const std::function<bool(const Eigen::VectorXd&)>& predicate() const;

  /// A one-line description, e.g. "box [-inf, -1.9] x [-inf, inf]".
  std::string Describe() const;

  /// True if the closures of the two sets are positively separated (distance > 0). Exact for
  /// box-box. Box-polytope and polytope-polytope: true only if one half-space of one polytope has
  /// the other set strictly outside it with a margin (exact support function for a box; for
  /// polytope-polytope a row a of one and a row -a of the other); otherwise the conservative answer
  /// false. Predicates: always false (not separated unless provable). Throws std::invalid_argument
  /// on dimension mismatch.
  bool IsPositivelySeparatedFrom(const GuardSet& other) const;

  /// True if the intersection provably has positive volume. Exact for box-box (every coordinate's
  /// intervals overlap with positive length); false for every other pair (not checked).
  bool OverlapsWithPositiveVolume(const GuardSet& other) const;

 private:
  GuardSet() = default;

  GuardKind kind_{GuardKind::kBox};
  int dimension_{0};
  Eigen::VectorXd lower_, upper_;  // kBox
  Eigen::MatrixXd A_;              // kPolytope
  Eigen::VectorXd b_;
  std::function<bool(const Eigen::VectorXd&)> predicate_;  // kPredicate
  std::string description_;
};

}  // namespace hpomdp
