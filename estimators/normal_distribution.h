#pragma once

/// @file
/// Scalar normal-distribution functions with overloads for double and AutoDiff. The AutoDiff overloads
/// evaluate the value in double and apply the analytic derivative (chain rule), so they can be called from
/// code templated on the scalar type.

#include "estimators/autodiff.h"

namespace hpomdp {

/// Standard normal density phi(x).
double NormalPdf(double x);
/// Standard normal density; derivative -x phi(x).
AutoDiff NormalPdf(const AutoDiff& x);

/// Standard normal CDF Phi(x) (via std::erfc, full double accuracy, Phi(-inf) = 0, Phi(inf) = 1).
double NormalCdf(double x);
/// Standard normal CDF; derivative phi(x).
AutoDiff NormalCdf(const AutoDiff& x);

/// log Phi(x), accurate in the far lower tail (asymptotic series below x = -37).
double LogNormalCdf(double x);

/// Inverse standard normal CDF Phi^{-1}(p) for p in [0, 1] (Acklam's rational approximation refined by
/// one Halley step, relative error ~1e-15; returns -inf at 0 and +inf at 1; throws
/// std::invalid_argument outside [0, 1] or for NaN).
double NormalQuantile(double p);
/// Inverse normal CDF; derivative 1 / phi(Phi^{-1}(p)).
AutoDiff NormalQuantile(const AutoDiff& p);

/// Bivariate standard normal CDF Phi2(h, k; rho) = P(X <= h, Y <= k) for unit-variance X, Y with
/// correlation rho in [-1, 1] (Drezner-Wesolowsky as refined by Genz, Gauss-Legendre 6/12/20 points,
/// absolute error ~1e-15). Infinite h or k are allowed. Throws std::invalid_argument if |rho| > 1 or an
/// argument is NaN.
double BivariateNormalCdf(double h, double k, double rho);
/// Bivariate normal CDF with analytic derivatives:
/// dPhi2/dh = phi(h) Phi((k - rho h)/sqrt(1 - rho^2)), dPhi2/dk symmetric, dPhi2/drho = phi2(h, k; rho).
/// (At |rho| = 1 the rho-derivative is taken as 0 and the h/k-derivatives as their one-sided limits.)
AutoDiff BivariateNormalCdf(const AutoDiff& h, const AutoDiff& k, const AutoDiff& rho);

/// Bivariate standard normal density phi2(h, k; rho), |rho| < 1.
double BivariateNormalPdf(double h, double k, double rho);

}  // namespace hpomdp
