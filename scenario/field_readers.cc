#include "hpomdp/scenario/field_readers.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hpomdp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

YAML::Emitter& Number(YAML::Emitter& out, double v) { return out << FormatNumber(v); }

YAML::Emitter& Vector(YAML::Emitter& out, const Eigen::VectorXd& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) Number(out, v(i));
  return out << YAML::EndSeq;
}

// A square s I as s, a square diagonal matrix as its diagonal, any other as a list of rows.
YAML::Emitter& Matrix(YAML::Emitter& out, const Eigen::MatrixXd& M) {
  const bool square = M.rows() == M.cols() && M.rows() > 0;
  const Eigen::MatrixXd diagonal = square ? M.diagonal().asDiagonal().toDenseMatrix() : M;
  if (square && M == diagonal) {
    if ((M.diagonal().array() == M(0, 0)).all()) return Number(out, M(0, 0));
    return Vector(out, M.diagonal());
  }
  out << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < M.rows(); ++i) Vector(out, M.row(i).transpose());
  return out << YAML::EndSeq;
}

}  // namespace

// A symmetric matrix, positive definite (`definite`) or semidefinite, to the relative tolerance of
// HybridModel's own check.
void CheckCovariance(const YamlField& f, const Eigen::MatrixXd& M, bool definite) {
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  const double asymmetry = (M - M.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-10 * scale) {
    f.Fail("not symmetric (largest |M - M'| entry " + FormatNumber(asymmetry) + ")");
  }
  const double smallest =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (definite ? !(smallest > 1e-10 * scale) : smallest < -1e-10 * scale) {
    f.Fail(std::string(definite ? "not positive definite" : "not positive semidefinite") +
           " (smallest eigenvalue " + FormatNumber(smallest) + ")");
  }
}

Eigen::MatrixXd ReadCovariance(const YamlField& f, int n, bool definite) {
  const Eigen::MatrixXd M = f.Matrix(n, n);
  CheckCovariance(f, M, definite);
  return M;
}

double ReadPositive(const YamlField& f) {
  const double v = f.Double();
  if (!(v > 0)) f.Fail("must be > 0, got " + FormatNumber(v));
  return v;
}

double ReadNonNegative(const YamlField& f) {
  const double v = f.Double();
  if (v < 0) f.Fail("must be >= 0, got " + FormatNumber(v));
  return v;
}

int ReadIntAtLeast(const YamlField& f, int least) {
  const int v = f.Int();
  if (v < least) f.Fail("must be >= " + std::to_string(least) + ", got " + std::to_string(v));
  return v;
}

int ReadIntWithin(const YamlField& f, int least, int most) {
  const int v = ReadIntAtLeast(f, least);
  if (v > most) {
    f.Fail("at most " + std::to_string(most) + " (the limit of what plan and run can do, " +
           "docs/scenario-format.md), got " + std::to_string(v));
  }
  return v;
}

std::uint64_t ReadSeed(const YamlField& f) {
  const double v = f.Double();
  if (v < 0 || v != std::floor(v) || v > 9007199254740992.0) {
    f.Fail("expected an integer in [0, 2^53], got " + f.String());
  }
  return static_cast<std::uint64_t>(v);
}

// A pair of bounds `lower`, `upper` of size n (infinite entries when `allow_infinite`, a missing
// side then meaning -inf or +inf); lower <= upper (lower < upper when `strict`).
std::pair<Eigen::VectorXd, Eigen::VectorXd> ReadBounds(const YamlField& f, int n,
                                                       bool allow_infinite, bool strict) {
  f.ExpectKeys({"lower", "upper"});
  auto side = [&](const char* key, double missing) {
    if (!allow_infinite || f.Has(key)) return f.Get(key).Vector(n, allow_infinite);
    return Eigen::VectorXd::Constant(n, missing).eval();
  };
  const Eigen::VectorXd lower = side("lower", -kInf), upper = side("upper", kInf);
  for (int i = 0; i < n; ++i) {
    if (strict ? !(lower(i) < upper(i)) : !(lower(i) <= upper(i))) {
      (f.Has("upper") ? f.Get("upper") : f)
          .Fail("upper[" + std::to_string(i) + "] = " + FormatNumber(upper(i)) +
                (strict ? " is not above" : " is below") + " lower[" + std::to_string(i) +
                "] = " + FormatNumber(lower(i)));
    }
    if ((lower(i) == kInf) || (upper(i) == -kInf)) {
      f.Fail("bound " + std::to_string(i) + " leaves the set empty");
    }
  }
  return {lower, upper};
}

GuardSet ReadRegion(const YamlField& f, int n) {
  f.ExpectKeys({"box", "half_spaces"});
  if (f.Has("box") == f.Has("half_spaces")) f.Fail("give exactly one of box or half_spaces");
  if (f.Has("box")) {
    auto [lower, upper] = ReadBounds(f.Get("box"), n, /*allow_infinite=*/true, /*strict=*/false);
    return GuardSet::Box(lower, upper);
  }
  const YamlField list = f.Get("half_spaces");
  const int r = list.Size();
  if (r < 1 || r > 4 * kMaxDimension) {
    list.Fail("expected 1 to " + std::to_string(4 * kMaxDimension) + " half-spaces, got " +
              std::to_string(r));
  }
  Eigen::MatrixXd A(r, n);
  Eigen::VectorXd b(r);
  for (int i = 0; i < r; ++i) {
    const YamlField h = list.Item(i);
    h.ExpectKeys({"a", "b"});
    A.row(i) = h.Get("a").Vector(n).transpose();
    if (A.row(i).isZero(0)) h.Get("a").Fail("the normal a of a half-space a'x <= b must not be 0");
    b(i) = h.Get("b").Double();
  }
  return GuardSet::Polytope(A, b);
}

void WriteNumber(YAML::Emitter* out, double value) { Number(*out, value); }
void WriteVector(YAML::Emitter* out, const Eigen::VectorXd& v) { Vector(*out, v); }
void WriteMatrix(YAML::Emitter* out, const Eigen::MatrixXd& M) { Matrix(*out, M); }

void WriteBounds(YAML::Emitter* out, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  *out << YAML::BeginMap << YAML::Key << "lower" << YAML::Value;
  Vector(*out, lower) << YAML::Key << "upper" << YAML::Value;
  Vector(*out, upper) << YAML::EndMap;
}

void WriteRegion(YAML::Emitter* out, const GuardSet& g) {
  *out << YAML::BeginMap;
  if (g.kind() == GuardKind::kBox) {
    *out << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap;
    *out << YAML::Key << "lower" << YAML::Value;
    Vector(*out, g.lower()) << YAML::Key << "upper" << YAML::Value;
    Vector(*out, g.upper()) << YAML::EndMap;
  } else if (g.kind() == GuardKind::kPolytope) {
    *out << YAML::Key << "half_spaces" << YAML::Value << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < g.A().rows(); ++i) {
      *out << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value;
      Vector(*out, g.A().row(i).transpose()) << YAML::Key << "b" << YAML::Value;
      Number(*out, g.b()(i)) << YAML::EndMap;
    }
    *out << YAML::EndSeq;
  } else {
    throw std::invalid_argument("WriteScenario: a predicate region (" + g.Describe() +
                                ") has no file form");
  }
  *out << YAML::EndMap;
}

}  // namespace hpomdp
