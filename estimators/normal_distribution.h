#pragma once

/// @file
/// Scalar normal-distribution functions with overloads for double and AutoDiff. The AutoDiff
/// overloads evaluate the value in double and apply the analytic derivative (chain rule), so they
/// can be called from code templated on the scalar type.

#include "hpomdp/framework/math/autodiff.h"

namespace hpomdp {

/// Standard normal density phi(x).
double NormalPdf(double x);
/// Standard normal density; derivative -x phi(x).
AutoDiff NormalPdf(const AutoDiff& x);
/// Standard normal density with exact first and second derivatives (-x phi, (x^2 - 1) phi).
SecondOrderAutoDiff NormalPdf(const SecondOrderAutoDiff& x);

/// Standard normal CDF Phi(x) (via std::erfc, full double accuracy, Phi(-inf) = 0, Phi(inf) = 1).
double NormalCdf(double x);
/// Standard normal CDF; derivative phi(x).
AutoDiff NormalCdf(const AutoDiff& x);
/// Standard normal CDF with exact first and second derivatives (phi, -x phi).
SecondOrderAutoDiff NormalCdf(const SecondOrderAutoDiff& x);

/// log Phi(x), accurate in the far lower tail (asymptotic series below x = -37).
double LogNormalCdf(double x);

/// Inverse standard normal CDF Phi^{-1}(p) for p in [0, 1] (Acklam's rational approximation refined
/// by one Halley step, relative error ~1e-15; returns -inf at 0 and +inf at 1; throws
/// std::invalid_argument outside [0, 1] or for NaN).
double NormalQuantile(double p);
/// Inverse normal CDF; derivative 1 / phi(Phi^{-1}(p)).
AutoDiff NormalQuantile(const AutoDiff& p);
/// Inverse normal CDF; derivatives 1 / phi(x) and x / phi(x)^2 at x = Phi^{-1}(p).
SecondOrderAutoDiff NormalQuantile(const SecondOrderAutoDiff& p);

/// Inverse normal CDF without the refinement step: Acklam's approximation, relative error 1.15e-9,
/// about 3x cheaper. Used inside the separation-of-variables integrals, whose sampling error is
/// many orders larger.
double NormalQuantileFast(double p);
/// Fast inverse normal CDF; derivative 1 / phi(x) at the returned x.
AutoDiff NormalQuantileFast(const AutoDiff& p);
/// Fast inverse normal CDF; derivatives 1 / phi(x) and x / phi(x)^2 at the returned x.
SecondOrderAutoDiff NormalQuantileFast(const SecondOrderAutoDiff& p);

/// Bivariate standard normal CDF Phi2(h, k; rho) = P(X <= h, Y <= k) for unit-variance X, Y with
/// correlation rho in [-1, 1] (Drezner-Wesolowsky as refined by Genz, Gauss-Legendre 6/12/20
/// points, absolute error ~1e-15). Infinite h or k are allowed. Throws std::invalid_argument if
/// |rho| > 1 or an argument is NaN.
double BivariateNormalCdf(double h, double k, double rho);
/// Bivariate normal CDF with analytic derivatives:
/// dPhi2/dh = phi(h) Phi((k - rho h)/sqrt(1 - rho^2)), dPhi2/dk symmetric, dPhi2/drho = phi2(h, k;
/// rho). (At |rho| = 1 the rho-derivative is taken as 0 and the h/k-derivatives as their one-sided
/// limits.)
AutoDiff BivariateNormalCdf(const AutoDiff& h, const AutoDiff& k, const AutoDiff& rho);

/// The derivative part of the AutoDiff BivariateNormalCdf with a value computed elsewhere.
AutoDiff BivariateNormalCdfWithValue(const AutoDiff& h, const AutoDiff& k, const AutoDiff& rho,
                                     double value);

/// Genz's BVN with the correlation-dependent quadrature nodes precomputed once, for several
/// evaluations with the same rho (the four corners of a rectangle). Same accuracy as
/// BivariateNormalCdf.
class BivariateNormalCdfTable {
 public:
  /// Throws std::invalid_argument if rho is NaN or |rho| > 1.
  explicit BivariateNormalCdfTable(double rho);
  double rho() const { return rho_; }
  /// Phi2(h, k; rho).
  double Cdf(double h, double k) const;
  /// Same (the rho argument is only for overload symmetry with the AutoDiff version).
  double Cdf(double h, double k, double /*rho*/) const { return Cdf(h, k); }
  /// Phi2 with analytic derivatives; rho.value() must equal rho().
  AutoDiff Cdf(const AutoDiff& h, const AutoDiff& k, const AutoDiff& rho) const;
  /// Phi2 with exact first and second derivatives in (h, k, rho) (BivariateNormalCdfHessian);
  /// rho.value() must equal rho().
  SecondOrderAutoDiff Cdf(const SecondOrderAutoDiff& h, const SecondOrderAutoDiff& k,
                          const SecondOrderAutoDiff& rho) const;

  int num_nodes() const { return num_nodes_; }
  double weight(int i) const { return weight_[i]; }
  double node_a(int i) const { return node_a_[i]; }
  double node_b(int i) const { return node_b_[i]; }
  double asr() const { return asr_; }

 private:
  double rho_;
  int num_nodes_{0};
  double asr_{0.0};
  double weight_[20] = {};
  double node_a_[20] = {};
  double node_b_[20] = {};
};

/// Bivariate standard normal density phi2(h, k; rho), |rho| < 1.
double BivariateNormalPdf(double h, double k, double rho);

/// Gradient and Hessian of Phi2(h, k; rho) in (h, k, rho): with s = sqrt(1 - rho^2),
/// a = (k - rho h) / s, c = (h - rho k) / s and phi2 = phi2(h, k; rho): d/dh = phi(h) Phi(a),
/// d/dk = phi(k) Phi(c), d/drho = phi2; d2/dh2 = -h phi(h) Phi(a) - rho phi2, d2/dk2 likewise,
/// d2/dh dk = phi2, d2/dh drho = -phi2 c / s, d2/dk drho = -phi2 a / s, d2/drho2 =
/// phi2 (rho / s^2 + a c / s^2) (with a c = (hk(1 + rho^2) - rho(h^2 + k^2)) / s^2). Infinite h
/// or k give zero rows; at |rho| = 1 the rho terms are 0 and the h/k terms their one-sided limits.
void BivariateNormalCdfDerivatives(double h, double k, double rho, double grad[3],
                                   double hess[3][3]);

}  // namespace hpomdp
