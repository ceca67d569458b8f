#include "hpomdp/estimators/gaussian_region_mass.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "hpomdp/estimators/normal_distribution.h"
#include "hpomdp/framework/math/cholesky.h"

namespace hpomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A uniform in (0, 1) from 53 random bits (deterministic across standard libraries).
double Uniform01(std::mt19937_64* rng) {
  return (static_cast<double>((*rng)() >> 11) + 0.5) * 0x1.0p-53;
}

// Clamps a probability away from {0, 1} before the inverse CDF (constant outside).
template <class Scalar>
Scalar ClampOpenUnit(const Scalar& p) {
  constexpr double lo = 1e-300;
  constexpr double hi = 1.0 - 1e-16;
  if (ValueOf(p) < lo) return Scalar(lo);
  if (ValueOf(p) > hi) return Scalar(hi);
  return p;
}

// P(lo <= X <= hi) for X ~ N(m, var); var may be 0 (indicator of m in [lo, hi]).
template <class Scalar>
Scalar IntervalMass(const Scalar& m, const Scalar& var, double lo, double hi) {
  using std::sqrt;
  if (!(ValueOf(var) > 0.0)) {
    const double mv = ValueOf(m);
    return Scalar(mv >= lo && mv <= hi ? 1.0 : 0.0);
  }
  const Scalar s = sqrt(var);
  if (lo > ValueOf(m)) {
    // Both limits above the mean: use the upper tail to avoid cancellation.
    const Scalar a = NormalCdf(Scalar((m - lo) / s));
    const Scalar b = hi == kInf ? Scalar(0.0) : NormalCdf(Scalar((m - hi) / s));
    return a - b;
  }
  const Scalar e = hi == kInf ? Scalar(1.0) : NormalCdf(Scalar((hi - m) / s));
  const Scalar d = lo == -kInf ? Scalar(0.0) : NormalCdf(Scalar((lo - m) / s));
  return e - d;
}

template <class Scalar>
Scalar ClampUnit(const Scalar& p) {
  if (ValueOf(p) < 0.0) return Scalar(0.0);
  if (ValueOf(p) > 1.0) return Scalar(1.0);
  return p;
}

// Bivariate rectangle probability for (X1, X2) ~ N(m, [v1 c; c v2]), v1, v2 > 0.
template <class Scalar>
Scalar RectangleMass2(const Scalar& m1, const Scalar& m2, const Scalar& v1, const Scalar& v2,
                      const Scalar& c, double lo1, double hi1, double lo2, double hi2) {
  using std::sqrt;
  const Scalar s1 = sqrt(v1), s2 = sqrt(v2);
  Scalar rho = c / (s1 * s2);
  if (ValueOf(rho) > 1.0) rho = Scalar(1.0);
  if (ValueOf(rho) < -1.0) rho = Scalar(-1.0);
  // Standardized limits; a coordinate with an infinite upper limit is flipped (x -> -x) so that
  // every upper limit is finite and only finite lower limits add inclusion-exclusion terms.
  bool a1_finite = lo1 != -kInf, a2_finite = lo2 != -kInf;
  Scalar a1{}, b1{}, a2{}, b2{};
  if (hi1 == kInf) {
    b1 = (m1 - lo1) / s1;  // -(lo - m)/s
    a1_finite = false;
    rho = -rho;
  } else {
    b1 = (hi1 - m1) / s1;
    if (a1_finite) a1 = (lo1 - m1) / s1;
  }
  if (hi2 == kInf) {
    b2 = (m2 - lo2) / s2;
    a2_finite = false;
    rho = -rho;
  } else {
    b2 = (hi2 - m2) / s2;
    if (a2_finite) a2 = (lo2 - m2) / s2;
  }
  const BivariateNormalCdfTable table(ValueOf(rho));  // shared by the corners
  Scalar p = table.Cdf(b1, b2, rho);
  if (a1_finite) p -= table.Cdf(a1, b2, rho);
  if (a2_finite) p -= table.Cdf(b1, a2, rho);
  if (a1_finite && a2_finite) p += table.Cdf(a1, a2, rho);
  return ClampUnit(p);
}

// Richtmyer lattice point i (1-based k) in dimension j: frac(k sqrt(prime_j)), then the baker's
// (tent) transform, which makes the SOV integrand periodic-like and improves lattice accuracy.
Eigen::MatrixXd RichtmyerLattice(int dims, int points) {
  std::vector<int> primes;
  for (int c = 2; static_cast<int>(primes.size()) < dims; ++c) {
    bool prime = true;
    for (int p : primes) {
      if (p * p > c) break;
      if (c % p == 0) {
        prime = false;
        break;
      }
    }
    if (prime) primes.push_back(c);
  }
  Eigen::MatrixXd L(dims, points);
  for (int j = 0; j < dims; ++j) {
    const double alpha = std::sqrt(static_cast<double>(primes[j]));
    for (int k = 0; k < points; ++k) {
      const double v = std::fmod((k + 1) * alpha, 1.0);
      L(j, k) = 1.0 - std::abs(2.0 * v - 1.0);
    }
  }
  return L;
}

}  // namespace

GaussianRegionMass::GaussianRegionMass(int num_states, RegionMassOptions options, int max_rows)
    : n_(num_states), options_(options) {
  if (n_ < 1) throw std::invalid_argument("GaussianRegionMass: num_states must be >= 1");
  if (options_.num_samples < 1) {
    throw std::invalid_argument("GaussianRegionMass: num_samples must be >= 1, got " +
                                std::to_string(options_.num_samples));
  }
  if (options_.lattice_points < 1) {
    throw std::invalid_argument("GaussianRegionMass: lattice_points must be >= 1, got " +
                                std::to_string(options_.lattice_points));
  }
  if (max_rows < 0) throw std::invalid_argument("GaussianRegionMass: max_rows < 0");
  capacity_ = std::max(n_, max_rows);
  std::mt19937_64 rng(options_.base_seed);
  base_uniforms_.resize(capacity_, options_.num_samples);
  for (int s = 0; s < options_.num_samples; ++s) {
    for (int i = 0; i < capacity_; ++i) base_uniforms_(i, s) = Uniform01(&rng);
  }
  base_normals_.resize(n_, options_.num_samples);
  for (int s = 0; s < options_.num_samples; ++s) {
    for (int i = 0; i < n_; ++i) base_normals_(i, s) = NormalQuantile(base_uniforms_(i, s));
  }
  lattice_ = RichtmyerLattice(std::max(1, capacity_ - 1), options_.lattice_points);
}

template <class Scalar>
RegionMassWorkspace<Scalar>::RegionMassWorkspace(int n, int capacity)
    : cov_(MatrixX<Scalar>::Zero(capacity, capacity)),
      chol_(MatrixX<Scalar>::Zero(capacity, capacity)),
      mean_(VectorX<Scalar>::Zero(capacity)),
      lo_(Eigen::VectorXd::Zero(capacity)),
      hi_(Eigen::VectorXd::Zero(capacity)),
      y_(VectorX<Scalar>::Zero(capacity)),
      tmp_(VectorX<Scalar>::Zero(capacity)),
      full_mean_(VectorX<Scalar>::Zero(n)),
      full_cov_(MatrixX<Scalar>::Zero(n, n)),
      x_double_(Eigen::VectorXd::Zero(n)),
      index_(Eigen::VectorXi::Zero(capacity)),
      capacity_(capacity) {}

template <class Scalar>
RegionMassWorkspace<Scalar> GaussianRegionMass::MakeWorkspace() const {
  return RegionMassWorkspace<Scalar>(n_, capacity_);
}

// Genz's separation of variables: P(lo <= x <= hi), x ~ N(ws->mean_, ws->cov_) (leading r entries),
// averaged over the columns of points (each a point in (0,1)^(r-1)).
template <class Scalar>
Scalar GaussianRegionMass::SovMass(int r, const Eigen::MatrixXd& points,
                                   RegionMassWorkspace<Scalar>* ws) const {
  SemidefiniteCholesky(ws->cov_, r, &ws->chol_);
  const auto& L = ws->chol_;
  Scalar total(0.0);
  const Eigen::Index N = points.cols();
  // The first coordinate's limits do not depend on the sample: evaluate them once.
  Scalar d0(0.0), e0(1.0);
  {
    const Scalar& l00 = L(0, 0);
    if (ValueOf(l00) > 0.0) {
      if (ws->lo_(0) != -kInf) d0 = NormalCdf(Scalar((ws->lo_(0) - ws->mean_(0)) / l00));
      if (ws->hi_(0) != kInf) e0 = NormalCdf(Scalar((ws->hi_(0) - ws->mean_(0)) / l00));
    } else {
      const double v = ValueOf(ws->mean_(0));
      if (!(v >= ws->lo_(0) && v <= ws->hi_(0))) e0 = Scalar(0.0);
    }
  }
  const Scalar diff0 = e0 - d0;
  if (!(ValueOf(diff0) > 0.0)) return Scalar(0.0);
  for (Eigen::Index s = 0; s < N; ++s) {
    Scalar f = diff0;
    if (r > 1) {
      ws->y_(0) = ValueOf(L(0, 0)) > 0.0
                      ? NormalQuantileFast(ClampOpenUnit(Scalar(d0 + points(0, s) * diff0)))
                      : Scalar(0.0);
    }
    for (int i = 1; i < r; ++i) {
      Scalar shift = ws->mean_(i);
      for (int j = 0; j < i; ++j) {
        if (ValueOf(L(j, j)) > 0.0) shift += L(i, j) * ws->y_(j);
      }
      const double lo = ws->lo_(i), hi = ws->hi_(i);
      const Scalar& lii = L(i, i);
      Scalar d(0.0), e(1.0);
      if (ValueOf(lii) > 0.0) {
        if (lo != -kInf) d = NormalCdf(Scalar((lo - shift) / lii));
        if (hi != kInf) e = NormalCdf(Scalar((hi - shift) / lii));
      } else {
        // Degenerate coordinate: deterministic given the previous ones.
        const double v = ValueOf(shift);
        if (!(v >= lo && v <= hi)) e = Scalar(0.0);
      }
      const Scalar diff = e - d;
      f *= diff;
      if (!(ValueOf(f) > 0.0)) break;
      if (i + 1 < r) {
        if (ValueOf(lii) > 0.0) {
          ws->y_(i) = NormalQuantileFast(ClampOpenUnit(Scalar(d + points(i, s) * diff)));
        } else {
          ws->y_(i) = Scalar(0.0);
        }
      }
    }
    if (ValueOf(f) > 0.0) total += f;
  }
  return ClampUnit(Scalar(total / static_cast<double>(N)));
}

// Mass of lo <= x <= hi for the reduced problem already in ws (r active coordinates).
template <class Scalar>
Scalar GaussianRegionMass::LimitsMass(MassEstimator estimator, int r,
                                      RegionMassWorkspace<Scalar>* ws) const {
  if (r == 0) return Scalar(1.0);
  if (r == 1) return ClampUnit(IntervalMass(ws->mean_(0), ws->cov_(0, 0), ws->lo_(0), ws->hi_(0)));
  if (estimator == MassEstimator::kExact) {
    bool diagonal = true;
    for (int i = 0; i < r && diagonal; ++i) {
      for (int j = 0; j < i; ++j) {
        if (!IsExactlyZero(ws->cov_(i, j))) {
          diagonal = false;
          break;
        }
      }
    }
    // A zero variance forces zero covariances (PSD): treat that pair as independent too.
    if (!diagonal && r == 2 &&
        (!(ValueOf(ws->cov_(0, 0)) > 0.0) || !(ValueOf(ws->cov_(1, 1)) > 0.0))) {
      diagonal = true;
    }
    if (diagonal) {
      Scalar p(1.0);
      for (int i = 0; i < r; ++i) {
        p *= IntervalMass(ws->mean_(i), ws->cov_(i, i), ws->lo_(i), ws->hi_(i));
        if (!(ValueOf(p) > 0.0)) return Scalar(0.0);
      }
      return ClampUnit(p);
    }
    if (r == 2) {
      return RectangleMass2(ws->mean_(0), ws->mean_(1), ws->cov_(0, 0), ws->cov_(1, 1),
                            ws->cov_(1, 0), ws->lo_(0), ws->hi_(0), ws->lo_(1), ws->hi_(1));
    }
    return SovMass(r, lattice_, ws);
  }
  return SovMass(r, base_uniforms_, ws);
}

template <class Scalar>
Scalar GaussianRegionMass::ExactBoxMass(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                        const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                                        RegionMassWorkspace<Scalar>* ws, double negligible) const {
  if (lower.size() != n_ || upper.size() != n_ || mean.size() != n_ || cov.rows() != n_ ||
      cov.cols() != n_) {
    throw std::invalid_argument(
        "GaussianRegionMass::ExactBoxMass: bounds " + std::to_string(lower.size()) + " and " +
        std::to_string(upper.size()) + ", mean size " + std::to_string(mean.size()) +
        ", covariance " + std::to_string(cov.rows()) + "x" + std::to_string(cov.cols()) +
        ", expected " + std::to_string(n_));
  }
  if (ws->capacity_ < capacity_) {
    throw std::logic_error("GaussianRegionMass::ExactBoxMass: workspace made by another object");
  }
  if constexpr (std::is_same_v<Scalar, double>) {
    return RelaxedBoxMass(lower, upper, mean, cov, negligible, ws);
  }
  ws->full_mean_ = mean;
  ws->full_cov_ = cov;
  const int D = std::max(MaxDerivativeSize(mean), MaxDerivativeSize(cov));
  if (D > 0) {
    MakeCoherentAll(&ws->full_mean_, D);
    MakeCoherentAll(&ws->full_cov_, D);
  }
  return BoxLimitsMass(MassEstimator::kExact, lower, upper, ws);
}

double GaussianRegionMass::RelaxedBoxMass(const Eigen::VectorXd& lower,
                                          const Eigen::VectorXd& upper, const Eigen::VectorXd& mean,
                                          const Eigen::MatrixXd& cov, double negligible,
                                          RegionMassWorkspace<double>* ws) const {
  // A coordinate whose marginal puts less than 1e-17 beyond its bounds is taken as unbounded (the
  // mass changes by less than that), and a known one (variance 0, so its covariances are 0 too)
  // inside its bounds drops out: the correlated integral then has only the coordinates that cut.
  // Each remaining coordinate's interval mass bounds the box's: below `negligible`, it is 0.
  constexpr double kNegligible = 1e-17;
  int r = 0;
  double product = 1.0;
  for (int i = 0; i < n_; ++i) {
    const double lo = lower(i), hi = upper(i), m = mean(i), var = cov(i, i);
    if (lo == -kInf && hi == kInf) continue;
    if (!(var > 0.0)) {
      if (m < lo || m > hi) return 0.0;
      continue;
    }
    const double sd = std::sqrt(var), k = 1.0 / (sd * std::numbers::sqrt2);
    // A bound 9 sd beyond the mean cuts off less than 1e-18; an interval 9 sd out holds less.
    if (lo > m + 9.0 * sd || hi < m - 9.0 * sd) {
      if (negligible >= 1e-18) return 0.0;
    }
    const double below = lo < m - 9.0 * sd ? 0.0 : 0.5 * std::erfc((m - lo) * k);
    const double above = hi > m + 9.0 * sd ? 0.0 : 0.5 * std::erfc((hi - m) * k);
    if (below <= kNegligible && above <= kNegligible) continue;
    // The interval's mass without cancellation: a difference of the tail the interval lies in.
    double inside = 1.0 - below - above;
    if (lo > m) inside = 0.5 * std::erfc((lo - m) * k) - above;
    if (hi < m) inside = 0.5 * std::erfc((m - hi) * k) - below;
    inside = std::fmax(inside, 0.0);
    if (!(inside >= negligible) || inside == 0.0) return 0.0;
    product *= inside;
    ws->lo_(r) = inside;  // kept for the one-coordinate and diagonal cases below
    ws->index_(r++) = i;
  }
  if (r <= 1) return r == 0 ? 1.0 : ws->lo_(0);
  // Correlations below 1e-12 (round-off of a moment match) change the mass by less than that:
  // the coordinates are then independent.
  bool diagonal = true;
  for (int a = 0; a < r && diagonal; ++a) {
    const int i = ws->index_(a);
    for (int b = 0; b < a && diagonal; ++b) {
      const int j = ws->index_(b);
      diagonal = std::abs(cov(i, j)) <= 1e-12 * std::sqrt(cov(i, i) * cov(j, j));
    }
  }
  if (diagonal) return product;
  for (int a = 0; a < r; ++a) {
    const int i = ws->index_(a);
    ws->mean_(a) = mean(i);
    ws->lo_(a) = lower(i);
    ws->hi_(a) = upper(i);
    for (int b = 0; b < r; ++b) ws->cov_(a, b) = cov(i, ws->index_(b));
  }
  return LimitsMass(MassEstimator::kExact, r, ws);
}

template <class Scalar>
Scalar GaussianRegionMass::BoxLimitsMass(MassEstimator estimator, const Eigen::VectorXd& lower,
                                         const Eigen::VectorXd& upper,
                                         RegionMassWorkspace<Scalar>* ws) const {
  const VectorX<Scalar>& mean = ws->full_mean_;
  const MatrixX<Scalar>& cov = ws->full_cov_;
  // Coordinates unbounded on both sides are marginalized out (exact).
  int r = 0;
  for (int i = 0; i < n_; ++i) {
    if (lower(i) != -kInf || upper(i) != kInf) ws->index_(r++) = i;
  }
  for (int a = 0; a < r; ++a) {
    const int i = ws->index_(a);
    ws->mean_(a) = mean(i);
    ws->lo_(a) = lower(i);
    ws->hi_(a) = upper(i);
    for (int b = 0; b < r; ++b) ws->cov_(a, b) = cov(i, ws->index_(b));
  }
  return LimitsMass(estimator, r, ws);
}

template <class Scalar>
Scalar GaussianRegionMass::FixedSampleIndicatorMass(const GuardSet& region,
                                                    const VectorX<Scalar>& mean,
                                                    const MatrixX<Scalar>& cov,
                                                    RegionMassWorkspace<Scalar>* ws) const {
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) ws->cov_(i, j) = cov(i, j);
  SemidefiniteCholesky(ws->cov_, n_, &ws->chol_);
  int inside = 0;
  const int N = options_.num_samples;
  for (int s = 0; s < N; ++s) {
    for (int i = 0; i < n_; ++i) {
      double v = ValueOf(mean(i));
      for (int j = 0; j <= i; ++j) v += ValueOf(ws->chol_(i, j)) * base_normals_(j, s);
      ws->x_double_(i) = v;
    }
    if (region.Contains(ws->x_double_)) ++inside;
  }
  return Scalar(static_cast<double>(inside) / N);
}

template <class Scalar>
Scalar GaussianRegionMass::Mass(const GuardSet& region, const VectorX<Scalar>& mean,
                                const MatrixX<Scalar>& cov, RegionMassWorkspace<Scalar>* ws) const {
  if (options_.estimator == MassEstimator::kMonteCarlo) {
    throw std::logic_error(
        "GaussianRegionMass::Mass: the Monte-Carlo estimator needs a generator; "
        "call MonteCarloMasses");
  }
  return Mass(options_.estimator, region, mean, cov, ws);
}

template <class Scalar>
Scalar GaussianRegionMass::Mass(MassEstimator estimator, const GuardSet& region,
                                const VectorX<Scalar>& mean, const MatrixX<Scalar>& cov,
                                RegionMassWorkspace<Scalar>* ws) const {
  if (estimator == MassEstimator::kMonteCarlo) {
    throw std::logic_error(
        "GaussianRegionMass::Mass: kMonteCarlo is not deterministic; call "
        "MonteCarloMasses");
  }
  if (region.dimension() != n_ || mean.size() != n_ || cov.rows() != n_ || cov.cols() != n_) {
    throw std::invalid_argument("GaussianRegionMass::Mass: region dimension " +
                                std::to_string(region.dimension()) + ", mean size " +
                                std::to_string(mean.size()) + ", covariance " +
                                std::to_string(cov.rows()) + "x" + std::to_string(cov.cols()) +
                                ", expected " + std::to_string(n_));
  }
  if (ws->capacity_ < capacity_) {
    throw std::logic_error("GaussianRegionMass::Mass: workspace made by another object");
  }
  // Coherent derivative sizes (AutoDiff): every entry gets the same number of directions.
  const int D = std::max(MaxDerivativeSize(mean), MaxDerivativeSize(cov));
  ws->full_mean_ = mean;
  ws->full_cov_ = cov;
  if (D > 0) {
    MakeCoherentAll(&ws->full_mean_, D);
    MakeCoherentAll(&ws->full_cov_, D);
  }
  return CoherentMass(estimator, region, ws);
}

template <class Scalar>
Scalar GaussianRegionMass::CoherentMass(MassEstimator estimator, const GuardSet& region,
                                        RegionMassWorkspace<Scalar>* ws) const {
  const VectorX<Scalar>& mean = ws->full_mean_;
  const MatrixX<Scalar>& cov = ws->full_cov_;
  switch (region.kind()) {
    case GuardKind::kBox:
      return BoxLimitsMass(estimator, region.lower(), region.upper(), ws);
    case GuardKind::kPolytope: {
      const Eigen::MatrixXd& A = region.A();
      const int r = static_cast<int>(A.rows());
      if (r > capacity_) {
        throw std::invalid_argument("GaussianRegionMass::Mass: polytope has " + std::to_string(r) +
                                    " rows, more than max_rows " + std::to_string(capacity_));
      }
      // y = A x ~ N(A mean, A cov A'), limits -inf <= y <= b.
      for (int a = 0; a < r; ++a) {
        Scalar v(0.0);
        for (int j = 0; j < n_; ++j) v += A(a, j) * mean(j);
        ws->mean_(a) = v;
        ws->lo_(a) = -kInf;
        ws->hi_(a) = region.b()(a);
        for (int j = 0; j < n_; ++j) {
          Scalar t(0.0);
          for (int l = 0; l < n_; ++l) t += A(a, l) * cov(l, j);
          ws->tmp_(j) = t;  // row a of A cov (n <= capacity)
        }
        for (int b = 0; b <= a; ++b) {
          Scalar t(0.0);
          for (int j = 0; j < n_; ++j) t += ws->tmp_(j) * A(b, j);
          ws->cov_(a, b) = t;
          ws->cov_(b, a) = t;
        }
      }
      return LimitsMass(estimator, r, ws);
    }
    case GuardKind::kPredicate:
      return FixedSampleIndicatorMass(region, mean, cov, ws);
  }
  return Scalar(0.0);
}

void GaussianRegionMass::MonteCarloMasses(const std::vector<std::optional<GuardSet>>& regions,
                                          const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov,
                                          std::mt19937_64* rng, RegionMassWorkspace<double>* ws,
                                          Eigen::VectorXd* masses) const {
  if (rng == nullptr) {
    throw std::invalid_argument(
        "GaussianRegionMass::MonteCarloMasses: the Monte-Carlo estimator "
        "needs a seeded generator (rng is null)");
  }
  if (mean.size() != n_ || cov.rows() != n_ || cov.cols() != n_ ||
      masses->size() != static_cast<Eigen::Index>(regions.size())) {
    throw std::invalid_argument("GaussianRegionMass::MonteCarloMasses: size mismatch");
  }
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) ws->cov_(i, j) = cov(i, j);
  SemidefiniteCholesky(ws->cov_, n_, &ws->chol_);
  masses->setZero();
  std::normal_distribution<double> normal(0.0, 1.0);
  const int N = options_.num_samples;
  for (int s = 0; s < N; ++s) {
    for (int i = 0; i < n_; ++i) ws->tmp_(i) = normal(*rng);
    for (int i = 0; i < n_; ++i) {
      double v = mean(i);
      for (int j = 0; j <= i; ++j) v += ws->chol_(i, j) * ws->tmp_(j);
      ws->x_double_(i) = v;
    }
    for (size_t r = 0; r < regions.size(); ++r) {
      if (regions[r] && regions[r]->Contains(ws->x_double_)) (*masses)(r) += 1.0;
    }
  }
  *masses /= static_cast<double>(N);
}

#define HPOMDP_INSTANTIATE(S)                                                                    \
  template RegionMassWorkspace<S> GaussianRegionMass::MakeWorkspace<S>() const;                  \
  template S GaussianRegionMass::Mass<S>(const GuardSet&, const VectorX<S>&, const MatrixX<S>&,  \
                                         RegionMassWorkspace<S>*) const;                         \
  template S GaussianRegionMass::Mass<S>(MassEstimator, const GuardSet&, const VectorX<S>&,      \
                                         const MatrixX<S>&, RegionMassWorkspace<S>*) const;      \
  template S GaussianRegionMass::ExactBoxMass<S>(const Eigen::VectorXd&, const Eigen::VectorXd&, \
                                                 const VectorX<S>&, const MatrixX<S>&,           \
                                                 RegionMassWorkspace<S>*, double) const;

HPOMDP_INSTANTIATE(double)
HPOMDP_INSTANTIATE(AutoDiff)
HPOMDP_INSTANTIATE(SecondOrderAutoDiff)
#undef HPOMDP_INSTANTIATE

}  // namespace hpomdp
