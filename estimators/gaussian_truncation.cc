#include "hpomdp/estimators/gaussian_truncation.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A marginal with less than this mass outside its interval is left alone.
constexpr double kOutsideTolerance = 1e-12;
// Variance (relative to max(1, mean^2)) below which a coordinate is treated as a point.
constexpr double kPointVariance = 1e-24;

bool IsPoint(double mean, double var) {
  const double scale = std::fmax(1.0, std::abs(mean));
  return !(var > kPointVariance * scale * scale);
}

// exp(y^2) erfc(y) for y >= 0. Below 10 directly (erfc has full relative accuracy there and
// exp(y^2) loses at most y^2 ulps); above, the continued fraction
// erfc(y) = exp(-y^2) / sqrt(pi) / (y + (1/2) / (y + 1 / (y + (3/2) / (y + ...)))).
double ScaledErfc(double y) {
  if (y < 10.0) return std::exp(y * y) * std::erfc(y);
  double t = y;
  for (int k = 60; k >= 1; --k) t = y + 0.5 * k / t;
  return 1.0 / (std::sqrt(std::numbers::pi) * t);
}

// Mills ratio Q(x) / phi(x) of the standard normal, x >= 0.
double MillsRatio(double x) {
  return std::sqrt(0.5 * std::numbers::pi) * ScaledErfc(x / std::numbers::sqrt2);
}

double LogPdf(double x) { return -0.5 * x * x - 0.5 * std::log(2.0 * std::numbers::pi); }

// Moments for 0 <= a < b <= inf, in the scaled form: with r = phi(b) / phi(a) and D = (Q(a) -
// Q(b)) / phi(a) = R(a) - r R(b), the mean is (1 - r) / D and the variance
// 1 + (a - b r) / D - mean^2 = 1 - mean (mean - a) - (b - a) r / D, none of which underflows.
TruncatedNormalMoments UpperTailMoments(double a, double b) {
  const bool bounded = std::isfinite(b);
  const double r = bounded ? std::exp(-0.5 * (b - a) * (b + a)) : 0.0;
  const double D = MillsRatio(a) - (bounded ? r * MillsRatio(b) : 0.0);
  TruncatedNormalMoments m;
  m.mean = (1.0 - r) / D;
  m.variance = 1.0 - m.mean * (m.mean - a) - (bounded ? (b - a) * r / D : 0.0);
  m.log_mass = LogPdf(a) + std::log(D);
  return m;
}

// Moments for a < 0 < b: the mass inside is at least Phi(b) - Phi(a) > 0 without cancellation.
TruncatedNormalMoments StraddlingMoments(double a, double b) {
  const double Z =
      1.0 - 0.5 * std::erfc(b / std::numbers::sqrt2) - 0.5 * std::erfc(-a / std::numbers::sqrt2);
  const double pa = std::isfinite(a) ? std::exp(LogPdf(a)) : 0.0;
  const double pb = std::isfinite(b) ? std::exp(LogPdf(b)) : 0.0;
  const double apa = std::isfinite(a) ? a * pa : 0.0;
  const double bpb = std::isfinite(b) ? b * pb : 0.0;
  TruncatedNormalMoments m;
  m.mean = (pa - pb) / Z;
  m.variance = 1.0 + (apa - bpb) / Z - m.mean * m.mean;
  m.log_mass = std::log(Z);
  return m;
}

// Marginal mass of coordinate i outside its interval, and the log of the mass inside.
struct Violation {
  double outside = 0.0;
  double log_inside = 0.0;
};

Violation MarginalViolation(double lower, double upper, double mean, double var) {
  const double sd = std::sqrt(var);
  const double a = (lower - mean) / sd, b = (upper - mean) / sd;
  Violation v;
  // Both bounds more than 9 standard deviations out: less than 1e-18 outside, far below the
  // tolerance, whatever erfc would say (the same decision without its cost).
  if (a < -9.0 && b > 9.0) {
    v.outside = 0.0;
    v.log_inside = 0.0;
    return v;
  }
  v.outside = 0.5 * std::erfc(b / std::numbers::sqrt2) + 0.5 * std::erfc(-a / std::numbers::sqrt2);
  v.log_inside =
      v.outside < 0.5 ? std::log1p(-v.outside) : StandardTruncatedNormalMoments(a, b).log_mass;
  return v;
}

// Replaces coordinate i's marginal by its truncation to [lower, upper]; the others follow as for a
// measurement of x_i. In place: the entries away from row and column i use column i before it
// changes, then row and column i scale by the variance ratio.
void TruncateCoordinate(int i, double lower, double upper, Eigen::VectorXd* mean,
                        Eigen::MatrixXd* cov) {
  const int n = static_cast<int>(mean->size());
  const double var = (*cov)(i, i), sd = std::sqrt(var);
  const TruncatedNormalMoments t =
      StandardTruncatedNormalMoments((lower - (*mean)(i)) / sd, (upper - (*mean)(i)) / sd);
  const double delta = sd * t.mean;
  const double ratio = t.variance;  // new variance / old variance
  for (int j = 0; j < n; ++j) (*mean)(j) += (*cov)(j, i) / var * delta;
  for (int k = 0; k < n; ++k) {
    if (k == i) continue;
    const double gain_k = (*cov)(k, i) / var * (1.0 - ratio);
    for (int j = 0; j < n; ++j) {
      if (j != i) (*cov)(j, k) -= gain_k * (*cov)(j, i);
    }
  }
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    (*cov)(j, i) *= ratio;
    (*cov)(i, j) = (*cov)(j, i);
  }
  (*cov)(i, i) = var * ratio;
  // The truncated mean lies inside [lower, upper]; round-off may put it an ulp outside.
  (*mean)(i) = std::fmin(std::fmax((*mean)(i), lower), upper);
}

// The most violated coordinate among those selected by `candidate` (bit i), or -1.
template <class Select>
int MostViolated(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                 const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, Select candidate) {
  int best = -1;
  double best_log_inside = kInf;
  for (int i = 0; i < mean.size(); ++i) {
    if (IsPoint(mean(i), cov(i, i)) || !candidate(i)) continue;
    const Violation v = MarginalViolation(lower(i), upper(i), mean(i), cov(i, i));
    if (v.outside > kOutsideTolerance && v.log_inside < best_log_inside) {
      best = i;
      best_log_inside = v.log_inside;
    }
  }
  return best;
}

void CheckArguments(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                    const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov) {
  const Eigen::Index n = mean.size();
  if (lower.size() != n || upper.size() != n || cov.rows() != n || cov.cols() != n) {
    throw std::invalid_argument(
        "TruncateGaussianToBox: sizes disagree (mean " + std::to_string(n) + ", lower " +
        std::to_string(lower.size()) + ", upper " + std::to_string(upper.size()) + ", covariance " +
        std::to_string(cov.rows()) + "x" + std::to_string(cov.cols()) + ")");
  }
  if (n > 64) throw std::invalid_argument("TruncateGaussianToBox: at most 64 coordinates");
  if ((lower.array() > upper.array()).any() || lower.hasNaN() || upper.hasNaN()) {
    throw std::invalid_argument("TruncateGaussianToBox: lower exceeds upper");
  }
  if (!mean.allFinite() || !cov.allFinite()) {
    throw std::runtime_error("TruncateGaussianToBox: the Gaussian has a non-finite entry");
  }
}

}  // namespace

TruncatedNormalMoments StandardTruncatedNormalMoments(double a, double b) {
  if (!(a < b)) {
    if (a == b) return {a, 0.0, -kInf};
    throw std::invalid_argument("StandardTruncatedNormalMoments: need a < b");
  }
  TruncatedNormalMoments m;
  if (b <= 0.0) {  // mirror into the upper tail
    m = UpperTailMoments(-b, -a);
    m.mean = -m.mean;
  } else if (a >= 0.0) {
    m = UpperTailMoments(a, b);
  } else {
    m = StraddlingMoments(a, b);
  }
  // Round-off guard only: the exact variance is in (0, 1) for any a < b.
  m.variance = std::fmin(std::fmax(m.variance, std::numeric_limits<double>::min()), 1.0);
  return m;
}

int TruncateGaussianToBox(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                          Eigen::VectorXd* mean, Eigen::MatrixXd* cov) {
  CheckArguments(lower, upper, *mean, *cov);
  const int n = static_cast<int>(mean->size());
  int applied = 0;
  // One sweep, most violated coordinate first, each coordinate at most once.
  uint64_t done = 0;
  for (int i; (i = MostViolated(lower, upper, *mean, *cov,
                                [&](int j) { return !(done >> j & 1u); })) >= 0;) {
    TruncateCoordinate(i, lower(i), upper(i), mean, cov);
    done |= uint64_t{1} << i;
    ++applied;
  }
  // A later coordinate's correction can push an earlier mean back out through the correlations:
  // truncate such a coordinate again (only those whose mean is outside, so that a truncated
  // coordinate's remaining Gaussian tail is not counted as information twice).
  auto outside = [&](int j) { return (*mean)(j) < lower(j) || (*mean)(j) > upper(j); };
  for (int pass = 0; pass < n; ++pass) {
    const int i = MostViolated(lower, upper, *mean, *cov, outside);
    if (i < 0) break;
    TruncateCoordinate(i, lower(i), upper(i), mean, cov);
    ++applied;
  }
  // A coordinate known to within double precision (standard deviation below 1e-12 of its size) is
  // a point: outside the box it is projected onto it (the limit of the truncated moments as the
  // variance goes to 0), without dividing by its variance.
  for (int i = 0; i < n; ++i) {
    if (!IsPoint((*mean)(i), (*cov)(i, i))) continue;
    if ((*mean)(i) < lower(i) || (*mean)(i) > upper(i)) {
      (*mean)(i) = std::fmin(std::fmax((*mean)(i), lower(i)), upper(i));
      cov->row(i).setZero();
      cov->col(i).setZero();
      ++applied;
    }
  }
  for (int j = 0; j < n; ++j) {
    if (outside(j)) {
      throw std::runtime_error("TruncateGaussianToBox: coordinate " + std::to_string(j) +
                               " is still outside the box after " + std::to_string(n) +
                               " corrective passes");
    }
  }
  return applied;
}

double TruncateGaussianToHalfSpace(const Eigen::VectorXd& a, double beta, Eigen::VectorXd* mean,
                                   Eigen::MatrixXd* cov, Eigen::VectorXd* scratch) {
  const Eigen::Index n = mean->size();
  if (a.size() != n || cov->rows() != n || cov->cols() != n) {
    throw std::invalid_argument("TruncateGaussianToHalfSpace: sizes disagree (mean " +
                                std::to_string(n) + ", normal " + std::to_string(a.size()) + ")");
  }
  scratch->resize(n);
  scratch->noalias() = cov->lazyProduct(a);  // Sigma a
  const double var = a.dot(*scratch), center = a.dot(*mean);
  const double scale = std::fmax(1.0, std::abs(center));
  if (!(var > kPointVariance * scale * scale)) {
    return center <= beta ? 0.0 : -kInf;  // a'x is known: inside or not
  }
  const double sd = std::sqrt(var);
  const TruncatedNormalMoments t = StandardTruncatedNormalMoments(-kInf, (beta - center) / sd);
  if (!std::isfinite(t.log_mass)) return t.log_mass;
  *mean += *scratch * (t.mean / sd);
  // Sigma - (Sigma a)(Sigma a)' (1 - ratio) / var, written symmetric.
  const double gain = (1.0 - t.variance) / var;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j; i < n; ++i) {
      const double v = (*cov)(i, j) - gain * (*scratch)(i) * (*scratch)(j);
      (*cov)(i, j) = v;
      (*cov)(j, i) = v;
    }
  }
  return t.log_mass;
}

void TruncateGaussianCoordinate(int i, double lower, double upper, Eigen::VectorXd* mean,
                                Eigen::MatrixXd* cov) {
  if (i < 0 || i >= mean->size() || cov->rows() != mean->size() || cov->cols() != mean->size()) {
    throw std::invalid_argument("TruncateGaussianCoordinate: coordinate " + std::to_string(i) +
                                " of a Gaussian of " + std::to_string(mean->size()) + " states");
  }
  if (!(lower < upper)) {
    throw std::invalid_argument("TruncateGaussianCoordinate: need lower < upper");
  }
  if (IsPoint((*mean)(i), (*cov)(i, i))) return;
  TruncateCoordinate(i, lower, upper, mean, cov);
}

}  // namespace hpomdp
