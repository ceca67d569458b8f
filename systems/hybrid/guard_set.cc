#include "hpomdp/systems/hybrid/guard_set.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hpomdp {
namespace {

std::string Num(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "inf";
  if (v == -std::numeric_limits<double>::infinity()) return "-inf";
  std::ostringstream os;
  os << v;
  return os.str();
}

// Support function of a box: max over the box of a' x (may be +inf).
double BoxSupport(const Eigen::VectorXd& a, const Eigen::VectorXd& lower,
                  const Eigen::VectorXd& upper) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (a(i) > 0.0) {
      s += a(i) * upper(i);
    } else if (a(i) < 0.0) {
      s += a(i) * lower(i);
    }
  }
  return s;
}

// True if the box lies strictly outside {x : a'x <= beta} with a positive margin: min_box a'x >
// beta.
bool BoxOutsideHalfSpace(const Eigen::VectorXd& a, double beta, const Eigen::VectorXd& lower,
                         const Eigen::VectorXd& upper) {
  const double min_val = -BoxSupport(-a, lower, upper);
  return min_val > beta;
}

bool PolytopeSeparatesBox(const GuardSet& poly, const GuardSet& box) {
  for (Eigen::Index r = 0; r < poly.A().rows(); ++r) {
    if (BoxOutsideHalfSpace(poly.A().row(r).transpose(), poly.b()(r), box.lower(), box.upper())) {
      return true;
    }
  }
  return false;
}

}  // namespace

GuardSet GuardSet::Box(Eigen::VectorXd lower, Eigen::VectorXd upper) {
  if (lower.size() != upper.size()) {
    throw std::invalid_argument("GuardSet::Box: lower has " + std::to_string(lower.size()) +
                                " entries, upper has " + std::to_string(upper.size()));
  }
  if (lower.size() == 0) throw std::invalid_argument("GuardSet::Box: dimension is 0");
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (std::isnan(lower(i)) || std::isnan(upper(i))) {
      throw std::invalid_argument("GuardSet::Box: bound of coordinate " + std::to_string(i) +
                                  " is NaN");
    }
    if (lower(i) > upper(i)) {
      throw std::invalid_argument("GuardSet::Box: coordinate " + std::to_string(i) + " has lower " +
                                  Num(lower(i)) + " > upper " + Num(upper(i)));
    }
  }
  GuardSet g;
  g.kind_ = GuardKind::kBox;
  g.dimension_ = static_cast<int>(lower.size());
  g.lower_ = std::move(lower);
  g.upper_ = std::move(upper);
  return g;
}

GuardSet GuardSet::Polytope(Eigen::MatrixXd A, Eigen::VectorXd b) {
  if (A.rows() != b.size()) {
    throw std::invalid_argument("GuardSet::Polytope: A is " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + " but b has " +
                                std::to_string(b.size()) + " entries");
  }
  if (A.rows() == 0 || A.cols() == 0) {
    throw std::invalid_argument("GuardSet::Polytope: A is empty");
  }
  if (!A.allFinite() || !b.allFinite()) {
    throw std::invalid_argument("GuardSet::Polytope: A or b has a non-finite entry");
  }
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    if (A.row(r).isZero(0.0)) {
      throw std::invalid_argument("GuardSet::Polytope: row " + std::to_string(r) + " of A is zero");
    }
  }
  GuardSet g;
  g.kind_ = GuardKind::kPolytope;
  g.dimension_ = static_cast<int>(A.cols());
  g.A_ = std::move(A);
  g.b_ = std::move(b);
  return g;
}

GuardSet GuardSet::HalfSpace(const Eigen::VectorXd& a, double beta) {
  return Polytope(a.transpose(), Eigen::VectorXd::Constant(1, beta));
}

GuardSet GuardSet::Predicate(int dimension, std::function<bool(const Eigen::VectorXd&)> contains,
                             std::string description) {
  if (dimension < 1) throw std::invalid_argument("GuardSet::Predicate: dimension < 1");
  if (!contains) throw std::invalid_argument("GuardSet::Predicate: empty predicate");
  GuardSet g;
  g.kind_ = GuardKind::kPredicate;
  g.dimension_ = dimension;
  g.predicate_ = std::move(contains);
  g.description_ = std::move(description);
  return g;
}

bool GuardSet::Contains(const Eigen::VectorXd& x) const {
  if (x.size() != dimension_) {
    throw std::invalid_argument("GuardSet::Contains: x has " + std::to_string(x.size()) +
                                " entries, the set has dimension " + std::to_string(dimension_));
  }
  switch (kind_) {
    case GuardKind::kBox:
      return (x.array() >= lower_.array()).all() && (x.array() <= upper_.array()).all();
    case GuardKind::kPolytope:
      for (Eigen::Index r = 0; r < A_.rows(); ++r) {
        if (A_.row(r).dot(x) > b_(r)) return false;
      }
      return true;
    case GuardKind::kPredicate:
      return predicate_(x);
  }
  return false;
}

const Eigen::VectorXd& GuardSet::lower() const {
  if (kind_ != GuardKind::kBox) throw std::logic_error("GuardSet::lower: not a box");
  return lower_;
}
const Eigen::VectorXd& GuardSet::upper() const {
  if (kind_ != GuardKind::kBox) throw std::logic_error("GuardSet::upper: not a box");
  return upper_;
}
const Eigen::MatrixXd& GuardSet::A() const {
  if (kind_ != GuardKind::kPolytope) throw std::logic_error("GuardSet::A: not a polytope");
  return A_;
}
const Eigen::VectorXd& GuardSet::b() const {
  if (kind_ != GuardKind::kPolytope) throw std::logic_error("GuardSet::b: not a polytope");
  return b_;
}
const std::function<bool(const Eigen::VectorXd&)>& GuardSet::predicate() const {
  if (kind_ != GuardKind::kPredicate)
    throw std::logic_error("GuardSet::predicate: not a predicate");
  return predicate_;
}

std::string GuardSet::Describe() const {
  std::ostringstream os;
  switch (kind_) {
    case GuardKind::kBox:
      os << "box ";
      for (int i = 0; i < dimension_; ++i) {
        if (i > 0) os << " x ";
        os << "[" << Num(lower_(i)) << ", " << Num(upper_(i)) << "]";
      }
      break;
    case GuardKind::kPolytope:
      os << "polytope with " << A_.rows() << (A_.rows() == 1 ? " half-space" : " half-spaces")
         << " in R^" << dimension_;
      break;
    case GuardKind::kPredicate:
      os << "predicate '" << description_ << "' in R^" << dimension_;
      break;
  }
  return os.str();
}

bool GuardSet::IsPositivelySeparatedFrom(const GuardSet& other) const {
  if (other.dimension_ != dimension_) {
    throw std::invalid_argument("GuardSet::IsPositivelySeparatedFrom: dimensions " +
                                std::to_string(dimension_) + " and " +
                                std::to_string(other.dimension_) + " differ");
  }
  if (kind_ == GuardKind::kPredicate || other.kind_ == GuardKind::kPredicate) return false;
  if (kind_ == GuardKind::kBox && other.kind_ == GuardKind::kBox) {
    for (int i = 0; i < dimension_; ++i) {
      if (lower_(i) > other.upper_(i) || other.lower_(i) > upper_(i)) return true;
    }
    return false;
  }
  if (kind_ == GuardKind::kPolytope && other.kind_ == GuardKind::kBox) {
    return PolytopeSeparatesBox(*this, other);
  }
  if (kind_ == GuardKind::kBox && other.kind_ == GuardKind::kPolytope) {
    return PolytopeSeparatesBox(other, *this);
  }
  // Polytope-polytope: a row a'x <= b1 of one and a row -c a'x <= b2 (c > 0) of the other bound a'x
  // from both sides; they are separated if b1 < -b2 / c.
  for (Eigen::Index r = 0; r < A_.rows(); ++r) {
    const Eigen::VectorXd a = A_.row(r).transpose();
    for (Eigen::Index s = 0; s < other.A_.rows(); ++s) {
      const Eigen::VectorXd o = other.A_.row(s).transpose();
      const double c = -o.dot(a) / a.squaredNorm();
      if (c > 0.0 && (o + c * a).norm() <= 1e-12 * o.norm()) {
        // other: -c a'x <= b2  <=>  a'x >= -b2 / c
        if (b_(r) < -other.b_(s) / c) return true;
      }
    }
  }
  return false;
}

bool GuardSet::OverlapsWithPositiveVolume(const GuardSet& other) const {
  if (other.dimension_ != dimension_) {
    throw std::invalid_argument("GuardSet::OverlapsWithPositiveVolume: dimensions " +
                                std::to_string(dimension_) + " and " +
                                std::to_string(other.dimension_) + " differ");
  }
  if (kind_ != GuardKind::kBox || other.kind_ != GuardKind::kBox) return false;
  for (int i = 0; i < dimension_; ++i) {
    const double lo = std::max(lower_(i), other.lower_(i));
    const double hi = std::min(upper_(i), other.upper_(i));
    if (!(hi > lo)) return false;
  }
  return true;
}

}  // namespace hpomdp
