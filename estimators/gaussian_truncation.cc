#include "hpomdp/estimators/gaussian_truncation.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hpomdp {

namespace {

constexpr int kMaxStates = 32;
using StackVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;

double Pdf(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi); }
double Cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

int TruncateGaussianToBox(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                          Eigen::VectorXd* mean, Eigen::MatrixXd* cov) {
  const int n = static_cast<int>(mean->size());
  if (lower.size() != n || upper.size() != n || cov->rows() != n || cov->cols() != n) {
    throw std::invalid_argument("TruncateGaussianToBox: sizes disagree");
  }
  if (n > kMaxStates) {
    throw std::invalid_argument("TruncateGaussianToBox: at most 32 states, got " +
                                std::to_string(n));
  }
  if ((lower.array() > upper.array()).any()) {
    throw std::invalid_argument("TruncateGaussianToBox: lower exceeds upper");
  }
  int changed = 0;
  for (int i = 0; i < n; ++i) {
    const double var = (*cov)(i, i);
    if (!(var > 0.0)) continue;
    const double sd = std::sqrt(var);
    const double a = (lower(i) - (*mean)(i)) / sd;
    const double b = (upper(i) - (*mean)(i)) / sd;
    const double Fa = std::isfinite(a) ? Cdf(a) : (a < 0 ? 0.0 : 1.0);
    const double Fb = std::isfinite(b) ? Cdf(b) : (b < 0 ? 0.0 : 1.0);
    const double inside = Fb - Fa;
    if (1.0 - inside < 1e-12) continue;
    double m, v;  // standardized truncated mean and variance
    if (inside > 1e-300) {
      const double pa = std::isfinite(a) ? Pdf(a) : 0.0;
      const double pb = std::isfinite(b) ? Pdf(b) : 0.0;
      const double aa = std::isfinite(a) ? a * pa : 0.0;
      const double bb = std::isfinite(b) ? b * pb : 0.0;
      m = (pa - pb) / inside;
      v = std::max(0.0, 1.0 + (aa - bb) / inside - m * m);
    } else {
      // All the mass is outside: the belief sits on the nearer bound.
      m = (a > 0) ? a : b;
      v = 0.0;
    }
    const double new_mean = (*mean)(i) + sd * m;
    const double new_var = var * v;
    // The truncation as a measurement of x_i: the other coordinates move
    // through their covariance with x_i.
    // Both vectors live on the stack (at most kMaxStates entries): no heap in a step.
    const StackVector gain = cov->col(i) / var;
    *mean += gain * (new_mean - (*mean)(i));
    const StackVector column = cov->col(i);
    *cov -= (1.0 - new_var / var) * (column * column.transpose()) / var;
    *cov = 0.5 * (*cov + cov->transpose());  // round-off only
    ++changed;
  }
  return changed;
}

}  // namespace hpomdp
