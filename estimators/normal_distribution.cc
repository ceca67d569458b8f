#include "hpomdp/estimators/normal_distribution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kInvSqrt2Pi = 0.39894228040143267794;  // 1 / sqrt(2 pi)

// Sum of the given derivative contributions, tolerating empty (constant) derivative vectors.
AutoDiffDerivatives Combine(double a, const AutoDiff& x, double b, const AutoDiff& y, double c,
                            const AutoDiff& z) {
  Eigen::Index size =
      std::max({x.derivatives().size(), y.derivatives().size(), z.derivatives().size()});
  AutoDiffDerivatives out = AutoDiffDerivatives::Zero(size);
  if (x.derivatives().size() == size) out += a * x.derivatives();
  if (y.derivatives().size() == size) out += b * y.derivatives();
  if (z.derivatives().size() == size) out += c * z.derivatives();
  return out;
}

// Genz's BVNU: P(X > h, Y > k) for standard bivariate normal with correlation r (after Drezner and
// Wesolowsky, 1990; A. Genz, "Numerical computation of rectangular bivariate and trivariate normal
// and t probabilities", Statistics and Computing 14, 2004). The correlation-only parts (quadrature
// nodes mapped through sin / sqrt) are precomputed in the table, so the four corners of a rectangle
// share them.
double Bvnu(double h, double k, const BivariateNormalCdfTable& t) {
  const double r = t.rho();
  if (h == kInf || k == kInf) return 0.0;
  if (h == -kInf) return k == -kInf ? 1.0 : NormalCdf(-k);
  if (k == -kInf) return NormalCdf(-h);
  if (r == 0.0) return NormalCdf(-h) * NormalCdf(-k);
  const double tp = 2.0 * std::numbers::pi;
  const double ar = std::abs(r);
  double hk = h * k;
  double bvn = 0.0;
  const int nodes = t.num_nodes();
  if (ar < 0.925) {
    const double hs = (h * h + k * k) / 2.0;
    for (int i = 0; i < nodes; ++i) {
      const double sn = t.node_a(i);
      bvn += t.weight(i) * std::exp((sn * hk - hs) / (1.0 - sn * sn));
    }
    bvn = bvn * t.asr() / tp + NormalCdf(-h) * NormalCdf(-k);
  } else {
    if (r < 0.0) {
      k = -k;
      hk = -hk;
    }
    if (ar < 1.0) {
      const double as = (1.0 - r) * (1.0 + r);
      const double a = std::sqrt(as);
      const double bs = (h - k) * (h - k);
      double asr = -(bs / as + hk) / 2.0;
      const double c = (4.0 - hk) / 8.0;
      const double d = (12.0 - hk) / 80.0;
      if (asr > -100.0)
        bvn = a * std::exp(asr) * (1.0 - c * (bs - as) * (1.0 - d * bs) / 3.0 + c * d * as * as);
      if (hk > -100.0) {
        const double b = std::sqrt(bs);
        const double sp = std::sqrt(tp) * NormalCdf(-b / a);
        bvn -= std::exp(-hk / 2.0) * sp * b * (1.0 - c * bs * (1.0 - d * bs) / 3.0);
      }
      double sum = 0.0;
      for (int i = 0; i < nodes; ++i) {
        const double xs = t.node_a(i);
        const double rs = t.node_b(i);
        asr = -(bs / xs + hk) / 2.0;
        if (asr > -100.0) {
          const double sp = 1.0 + c * xs * (1.0 + 5.0 * d * xs);
          const double ep = std::exp(-(hk / 2.0) * xs / ((1.0 + rs) * (1.0 + rs))) / rs;
          sum += t.weight(i) * std::exp(asr) * (sp - ep);
        }
      }
      bvn = (a / 2.0 * sum - bvn) / tp;
    }
    if (r > 0.0) {
      bvn += NormalCdf(-std::max(h, k));
    } else if (h >= k) {
      bvn = -bvn;
    } else {
      const double L = h < 0.0 ? NormalCdf(k) - NormalCdf(h) : NormalCdf(-h) - NormalCdf(-k);
      bvn = L - bvn;
    }
  }
  return std::clamp(bvn, 0.0, 1.0);
}

}  // namespace

BivariateNormalCdfTable::BivariateNormalCdfTable(double rho) : rho_(rho) {
  if (std::isnan(rho) || rho < -1.0 || rho > 1.0) {
    throw std::invalid_argument("BivariateNormalCdf: correlation " + std::to_string(rho) +
                                " is not in [-1, 1]");
  }
  // Gauss-Legendre points and weights on [-1, 1] (positive half), n = 6, 12, 20.
  static constexpr double w6[3] = {0.1713244923791705, 0.3607615730481384, 0.4679139345726904};
  static constexpr double x6[3] = {0.9324695142031522, 0.6612093864662647, 0.2386191860831970};
  static constexpr double w12[6] = {0.04717533638651177, 0.1069393259953183, 0.1600783285433464,
                                    0.2031674267230659,  0.2334925365383547, 0.2491470458134029};
  static constexpr double x12[6] = {0.9815606342467191, 0.9041172563704750, 0.7699026741943050,
                                    0.5873179542866171, 0.3678314989981802, 0.1252334085114692};
  static constexpr double w20[10] = {0.01761400713915212, 0.04060142980038694, 0.06267204833410906,
                                     0.08327674157670475, 0.1019301198172404,  0.1181945319615184,
                                     0.1316886384491766,  0.1420961093183821,  0.1491729864726037,
                                     0.1527533871307259};
  static constexpr double x20[10] = {0.9931285991850949, 0.9639719272779138, 0.9122344282513259,
                                     0.8391169718222188, 0.7463319064601508, 0.6360536807265150,
                                     0.5108670019508271, 0.3737060887154196, 0.2277858511416451,
                                     0.07652652113349733};
  const double* w;
  const double* x;
  int ng;
  const double ar = std::abs(rho);
  if (ar < 0.3) {
    w = w6, x = x6, ng = 3;
  } else if (ar < 0.75) {
    w = w12, x = x12, ng = 6;
  } else {
    w = w20, x = x20, ng = 10;
  }
  num_nodes_ = 2 * ng;
  asr_ = std::asin(rho) / 2.0;
  const double a_half = std::sqrt((1.0 - rho) * (1.0 + rho)) / 2.0;
  for (int i = 0; i < ng; ++i) {
    for (int s = 0; s < 2; ++s) {
      const int j = 2 * i + s;
      const double xi = s == 0 ? 1.0 - x[i] : 1.0 + x[i];
      weight_[j] = w[i];
      if (ar < 0.925) {
        node_a_[j] = std::sin(asr_ * xi);
        node_b_[j] = 0.0;
      } else {
        const double xs = (a_half * xi) * (a_half * xi);
        node_a_[j] = xs;
        node_b_[j] = std::sqrt(1.0 - xs);
      }
    }
  }
}

double BivariateNormalCdfTable::Cdf(double h, double k) const {
  if (std::isnan(h) || std::isnan(k))
    throw std::invalid_argument("BivariateNormalCdf: NaN argument");
  return Bvnu(-h, -k, *this);  // P(X <= h, Y <= k) = P(-X >= -h, -Y >= -k)
}

AutoDiff BivariateNormalCdfTable::Cdf(const AutoDiff& h, const AutoDiff& k,
                                      const AutoDiff& rho) const {
  return BivariateNormalCdfWithValue(h, k, rho, Cdf(h.value(), k.value()));
}

double NormalPdf(double x) { return kInvSqrt2Pi * std::exp(-0.5 * x * x); }

AutoDiff NormalPdf(const AutoDiff& x) {
  const double v = NormalPdf(x.value());
  return ApplyChainRule(v, -x.value() * v, x);
}

double NormalCdf(double x) { return 0.5 * std::erfc(-x * std::numbers::sqrt2 / 2.0); }

AutoDiff NormalCdf(const AutoDiff& x) {
  return ApplyChainRule(NormalCdf(x.value()), NormalPdf(x.value()), x);
}

double LogNormalCdf(double x) {
  if (x > -37.0) return std::log(NormalCdf(x));
  // Asymptotic: Phi(x) = phi(x)/(-x) (1 - 1/x^2 + 3/x^4 - 15/x^6 + ...), x << 0.
  const double x2 = x * x;
  const double series = 1.0 - 1.0 / x2 + 3.0 / (x2 * x2) - 15.0 / (x2 * x2 * x2);
  return -0.5 * x2 + std::log(kInvSqrt2Pi) - std::log(-x) + std::log(series);
}

namespace {

// P. J. Acklam's rational approximation of Phi^{-1} (relative error 1.15e-9), p in (0, 1).
double AcklamQuantile(double p) {
  static constexpr double a[6] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                  -2.759285104469687e+02, 1.383577518672690e+02,
                                  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[5] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                  -1.556989798598866e+02, 6.680131188771972e+01,
                                  -1.328068155288572e+01};
  static constexpr double c[6] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                  -2.400758277161838e+00, -2.549732539343734e+00,
                                  4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[4] = {7.784695709041462e-03, 3.224671290700398e-01,
                                  2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  if (p < p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  if (p <= 1.0 - p_low) {
    const double q = p - 0.5;
    const double r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double q = std::sqrt(-2.0 * std::log1p(-p));
  return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
         ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
}

void CheckProbability(double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument("NormalQuantile: probability " + std::to_string(p) +
                                " is not in [0, 1]");
  }
}

}  // namespace

double NormalQuantile(double p) {
  CheckProbability(p);
  if (p == 0.0) return -kInf;
  if (p == 1.0) return kInf;
  double x = AcklamQuantile(p);
  // One Halley step on Phi(x) - p (full double precision in the body; in the upper tail the error
  // is that of 1 - p itself). Lower tail uses Phi(x) directly, upper tail Phi(-x) = 1 - p.
  if (p < 0.5) {
    const double e = NormalCdf(x) - p;
    const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
    x -= u / (1.0 + 0.5 * x * u);
  } else {
    const double e = NormalCdf(-x) - (1.0 - p);
    const double u = -e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
    x -= u / (1.0 + 0.5 * x * u);
  }
  return x;
}

double NormalQuantileFast(double p) {
  CheckProbability(p);
  if (p == 0.0) return -kInf;
  if (p == 1.0) return kInf;
  return AcklamQuantile(p);
}

AutoDiff NormalQuantileFast(const AutoDiff& p) {
  const double x = NormalQuantileFast(p.value());
  const double pdf = std::isfinite(x) ? NormalPdf(x) : 0.0;
  return ApplyChainRule(x, pdf > 0.0 ? 1.0 / pdf : 0.0, p);
}

AutoDiff NormalQuantile(const AutoDiff& p) {
  const double x = NormalQuantile(p.value());
  const double pdf = std::isfinite(x) ? NormalPdf(x) : 0.0;
  // d/dp Phi^{-1}(p) = 1 / phi(x); infinite at p in {0, 1}: derivative taken as 0 there (callers
  // clamp p away from the ends).
  const double deriv = pdf > 0.0 ? 1.0 / pdf : 0.0;
  return ApplyChainRule(x, deriv, p);
}

double BivariateNormalCdf(double h, double k, double rho) {
  if (std::isnan(h) || std::isnan(k) || std::isnan(rho)) {
    throw std::invalid_argument("BivariateNormalCdf: NaN argument");
  }
  return BivariateNormalCdfTable(rho).Cdf(h, k);
}

double BivariateNormalPdf(double h, double k, double rho) {
  const double om = (1.0 - rho) * (1.0 + rho);
  return std::exp(-(h * h - 2.0 * rho * h * k + k * k) / (2.0 * om)) /
         (2.0 * std::numbers::pi * std::sqrt(om));
}

AutoDiff BivariateNormalCdf(const AutoDiff& h, const AutoDiff& k, const AutoDiff& rho) {
  return BivariateNormalCdfWithValue(h, k, rho,
                                     BivariateNormalCdf(h.value(), k.value(), rho.value()));
}

AutoDiff BivariateNormalCdfWithValue(const AutoDiff& h, const AutoDiff& k, const AutoDiff& rho,
                                     double value) {
  const double hv = h.value(), kv = k.value(), rv = rho.value();
  const double om = (1.0 - rv) * (1.0 + rv);
  const double s = om > 0.0 ? std::sqrt(om) : 0.0;
  // Conditional CDF Phi((k - rho h)/sqrt(1 - rho^2)), with its limit at |rho| = 1.
  auto conditional = [s](double num) {
    if (s > 0.0) return NormalCdf(num / s);
    return num > 0.0 ? 1.0 : (num < 0.0 ? 0.0 : 0.5);
  };
  const double dh = std::isfinite(hv) ? NormalPdf(hv) * conditional(kv - rv * hv) : 0.0;
  const double dk = std::isfinite(kv) ? NormalPdf(kv) * conditional(hv - rv * kv) : 0.0;
  const double dr =
      (s > 0.0 && std::isfinite(hv) && std::isfinite(kv)) ? BivariateNormalPdf(hv, kv, rv) : 0.0;
  return AutoDiff(value, Combine(dh, h, dk, k, dr, rho));
}

}  // namespace hpomdp

namespace hpomdp {

SecondOrderAutoDiff NormalPdf(const SecondOrderAutoDiff& x) {
  const double v = NormalPdf(x.value()), xv = x.value();
  return SecondOrderAutoDiff::Chain(v, -xv * v, (xv * xv - 1.0) * v, x);
}

SecondOrderAutoDiff NormalCdf(const SecondOrderAutoDiff& x) {
  const double pdf = NormalPdf(x.value());
  return SecondOrderAutoDiff::Chain(NormalCdf(x.value()), pdf, -x.value() * pdf, x);
}

namespace {

// x = Phi^{-1}(p) with d x / dp = 1 / phi(x), d2 x / dp2 = x / phi(x)^2 (0 where phi(x) = 0: the
// callers clamp p away from {0, 1}).
SecondOrderAutoDiff QuantileChain(double x, const SecondOrderAutoDiff& p) {
  const double pdf = std::isfinite(x) ? NormalPdf(x) : 0.0;
  if (!(pdf > 0.0)) return SecondOrderAutoDiff::Chain(x, 0.0, 0.0, p);
  const double inv = 1.0 / pdf;
  return SecondOrderAutoDiff::Chain(x, inv, x * inv * inv, p);
}

}  // namespace

SecondOrderAutoDiff NormalQuantileFast(const SecondOrderAutoDiff& p) {
  return QuantileChain(NormalQuantileFast(p.value()), p);
}

SecondOrderAutoDiff NormalQuantile(const SecondOrderAutoDiff& p) {
  return QuantileChain(NormalQuantile(p.value()), p);
}

void BivariateNormalCdfDerivatives(double h, double k, double rho, double grad[3],
                                   double hess[3][3]) {
  const double om = (1.0 - rho) * (1.0 + rho);
  const double s = om > 0.0 ? std::sqrt(om) : 0.0;
  auto conditional = [s](double num) {  // Phi(num / s), with its limit at s = 0
    if (s > 0.0) return NormalCdf(num / s);
    return num > 0.0 ? 1.0 : (num < 0.0 ? 0.0 : 0.5);
  };
  const bool h_finite = std::isfinite(h), k_finite = std::isfinite(k);
  const double ph = h_finite ? NormalPdf(h) : 0.0, pk = k_finite ? NormalPdf(k) : 0.0;
  const double cdf_a = h_finite ? conditional(k - rho * h) : 0.0;
  const double cdf_c = k_finite ? conditional(h - rho * k) : 0.0;
  const double p2 = (s > 0.0 && h_finite && k_finite) ? BivariateNormalPdf(h, k, rho) : 0.0;
  const double a = p2 > 0.0 ? (k - rho * h) / s : 0.0;
  const double c = p2 > 0.0 ? (h - rho * k) / s : 0.0;
  grad[0] = ph * cdf_a;
  grad[1] = pk * cdf_c;
  grad[2] = p2;
  hess[0][0] = h_finite ? -h * ph * cdf_a - rho * p2 : 0.0;
  hess[1][1] = k_finite ? -k * pk * cdf_c - rho * p2 : 0.0;
  hess[0][1] = hess[1][0] = p2;
  hess[0][2] = hess[2][0] = p2 > 0.0 ? -p2 * c / s : 0.0;
  hess[1][2] = hess[2][1] = p2 > 0.0 ? -p2 * a / s : 0.0;
  hess[2][2] = p2 > 0.0 ? p2 * (rho + a * c) / om : 0.0;
}

SecondOrderAutoDiff BivariateNormalCdfTable::Cdf(const SecondOrderAutoDiff& h,
                                                 const SecondOrderAutoDiff& k,
                                                 const SecondOrderAutoDiff& rho) const {
  double grad[3], hess[3][3];
  BivariateNormalCdfDerivatives(h.value(), k.value(), rho.value(), grad, hess);
  return SecondOrderAutoDiff::Chain3(Cdf(h.value(), k.value()), grad, hess, h, k, rho);
}

}  // namespace hpomdp
