#pragma once

// Independent reference values for the estimators' tests: the moments of a 1-D Gaussian restricted
// to an interval, by quadrature rather than by the closed forms the code under test uses.
#include <cmath>
#include <utility>

namespace hpomdp {
namespace testing {

// Mean and variance of N(m, v) restricted to [lo, hi], by Simpson's rule on the density with 20000
// intervals (for an interval of 17 units and sigma above 0.5 the quadrature error is far below
// 1e-10).
inline std::pair<double, double> SimpsonTruncatedMoments(double m, double v, double lo, double hi) {
  const int intervals = 20000;
  const double h = (hi - lo) / intervals;
  double mass = 0, first = 0, second = 0;
  for (int i = 0; i <= intervals; ++i) {
    const double x = lo + i * h;
    const double w = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const double p = w * std::exp(-0.5 * (x - m) * (x - m) / v);
    mass += p;
    first += p * x;
    second += p * x * x;
  }
  const double mean = first / mass;
  return {mean, second / mass - mean * mean};
}

}  // namespace testing
}  // namespace hpomdp
