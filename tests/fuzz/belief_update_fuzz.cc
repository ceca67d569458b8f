// libFuzzer target: HybridBeliefUpdate::Update fed arbitrary models, beliefs, controls and
// observations decoded from the fuzzer's bytes (docs/faults.md, "Fuzzing").
//
// The contract checked: a belief that passes HybridBelief::Validate, a control and an observation
// either give a finite belief (normalized weights, symmetric covariances PSD up to round-off, see
// CheckResult), or Update throws std::invalid_argument (bad input: a non-finite control or
// observation) or std::runtime_error (numerical failure, naming what failed). Anything else
// (another exception, a crash, a sanitizer report, a hang, a NaN or Inf in the result) is a bug;
// the target then aborts.
//
// Input layout (every read past the end gives zero bytes, so every input is valid):
//   byte 0      bit 0: the walled domain (paper section 5.1) or a model built from the bytes;
//               bit 1: combine with the prior mode weights; bit 2: fixed-sample region masses;
//               bit 3: the walled domain's box [-2, 15]^2 as the estimator's domain
//   model       (fuzzed models only) n, m, k in 1..3, Q in 1..3, per mode A, B, c, C, d, V, W and
//               a box region (mode 0 is the default mode)
//   belief      L in 1..3, weights, means, covariances, mode probabilities
//   steps       up to 4 updates, each a control u and an observation z; the posterior of one
//               step is the belief of the next

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/estimators/hybrid_belief_update.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"
#include "tests/estimators/walled_domain.h"

namespace hpomdp {
namespace {

// Reads typed values from the fuzzer's bytes; zero bytes past the end.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  int Int(int lo, int hi) { return lo + Byte() % (hi - lo + 1); }

  // A double: mostly m * 10^e with m in [-1, 1) (16 bits) and e in [-20, 20]; sometimes a special
  // value (0, +-1e-300, +-1e300, the largest double, a denormal, Inf, NaN) or a raw 8-byte double.
  double Scalar() {
    const std::uint8_t tag = Byte();
    if (tag < 16) {
      static const double kSpecial[] = {0.0,
                                        1e-300,
                                        -1e-300,
                                        1e300,
                                        -1e300,
                                        std::numeric_limits<double>::max(),
                                        std::numeric_limits<double>::denorm_min(),
                                        std::numeric_limits<double>::infinity(),
                                        -std::numeric_limits<double>::infinity(),
                                        std::numeric_limits<double>::quiet_NaN(),
                                        1.0,
                                        -1.0,
                                        1e-12,
                                        1e12,
                                        0.5,
                                        2.0};
      return kSpecial[tag];
    }
    if (tag < 24) {
      std::uint64_t bits = 0;
      for (int i = 0; i < 8; ++i) bits = (bits << 8) | Byte();
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    const int e = Int(-20, 20);
    const auto m = static_cast<std::int16_t>((Byte() << 8) | Byte());
    return m / 32768.0 * std::pow(10.0, e);
  }

  Eigen::MatrixXd Matrix(int rows, int cols) {
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = Scalar();
    return M;
  }

  // A symmetric matrix: G G' + diag(|d|) (PSD, possibly singular or huge) or, when the selector
  // byte says so, an arbitrary symmetric matrix (maybe indefinite: the validators must reject it).
  Eigen::MatrixXd Covariance(int n) {
    const bool raw = Byte() % 8 == 0;
    const Eigen::MatrixXd G = Matrix(n, n);
    if (raw) return 0.5 * (G + G.transpose());
    const Eigen::VectorXd d = Matrix(n, 1).cwiseAbs();
    return G * G.transpose() + Eigen::MatrixXd(d.asDiagonal());
  }

  // Non-negative entries normalized to sum 1 (uniform when they sum to 0 or are not finite).
  Eigen::VectorXd Distribution(int size) {
    Eigen::VectorXd p = Matrix(size, 1).cwiseAbs();
    const double total = p.sum();
    if (!(total > 0.0) || !std::isfinite(total)) return Eigen::VectorXd::Constant(size, 1.0 / size);
    return p / total;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

template <class M>
std::string Str(const M& m, const Eigen::IOFormat& f) {
  std::ostringstream out;
  out << m.format(f);
  return out.str();
}

// A model of n, m, k in 1..3 and Q in 1..3 affine modes; mode 0 is the default mode, mode q > 0
// has the box [q, q + width] in coordinate 0 (disjoint by construction), unbounded elsewhere.
HybridModel FuzzedModel(ByteReader* in) {
  const int n = in->Int(1, 3), m = in->Int(1, 3), k = in->Int(1, 3), Q = in->Int(1, 3);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<ModeSpec> modes;
  for (int q = 0; q < Q; ++q) {
    std::optional<GuardSet> region;
    if (q > 0) {
      Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, -inf),
                      hi = Eigen::VectorXd::Constant(n, inf);
      lo(0) = 2.0 * q;
      hi(0) = 2.0 * q + std::fabs(std::tanh(in->Scalar())) + 1e-3;
      region = GuardSet::Box(lo, hi);
    }
    Eigen::MatrixXd A = in->Matrix(n, n), B = in->Matrix(n, m), C = in->Matrix(k, n);
    Eigen::VectorXd c = in->Matrix(n, 1), d = in->Matrix(k, 1);
    Eigen::MatrixXd V = in->Covariance(n), W = in->Covariance(k);
    modes.push_back(ModeSpec::Affine("mode" + std::to_string(q), A, B, c, C, d, V, W, region));
  }
  return HybridModel(n, m, k, std::move(modes));
}

HybridBelief FuzzedBelief(const HybridModel& model, ByteReader* in) {
  const int L = in->Int(1, 3), n = model.num_states();
  Eigen::VectorXd weights = in->Distribution(L);
  std::vector<Eigen::VectorXd> means;
  std::vector<Eigen::MatrixXd> covs;
  for (int l = 0; l < L; ++l) {
    means.push_back(in->Matrix(n, 1));
    covs.push_back(in->Covariance(n));
  }
  return HybridBelief(weights, means, covs, in->Distribution(model.num_modes()));
}

// With HPOMDP_FUZZ_VERBOSE set, the model's affine modes are printed.
void PrintModel(const HybridModel& model) {
  Eigen::IOFormat f(Eigen::FullPrecision, 0, ", ", "; ", "", "", "[", "]");
  for (int q = 0; q < model.num_modes(); ++q) {
    if (!model.is_affine(q)) continue;
    const AffineDynamics& dyn = model.affine_dynamics(q);
    const AffineObservation& obs = model.affine_observation(q);
    std::fprintf(stderr, "mode %d: A %s, B %s, c %s\n  C %s, d %s, V %s, W %s\n", q,
                 Str(dyn.A, f).c_str(), Str(dyn.B, f).c_str(), Str(dyn.c.transpose(), f).c_str(),
                 Str(obs.C, f).c_str(), Str(obs.d.transpose(), f).c_str(),
                 Str(model.mode(q).V, f).c_str(), Str(model.mode(q).W, f).c_str());
  }
}

// With HPOMDP_FUZZ_VERBOSE set, every update's input is printed (to reproduce a failure:
// HPOMDP_FUZZ_VERBOSE=1 belief_update_fuzz ARTIFACT).
void Print(const char* what, const HybridBelief& b, const Eigen::VectorXd& u,
           const Eigen::VectorXd& z) {
  Eigen::IOFormat f(Eigen::FullPrecision, 0, ", ", "; ", "", "", "[", "]");
  std::fprintf(stderr, "%s: weights %s, mode probabilities %s\n", what,
               Str(b.weights().transpose(), f).c_str(),
               Str(b.mode_probabilities().transpose(), f).c_str());
  for (int l = 0; l < b.num_components(); ++l) {
    std::fprintf(stderr, "  mean %d %s, covariance %s\n", l, Str(b.mean(l).transpose(), f).c_str(),
                 Str(b.covariance(l), f).c_str());
  }
  std::fprintf(stderr, "  u %s, z %s\n", Str(u.transpose(), f).c_str(),
               Str(z.transpose(), f).c_str());
}

[[noreturn]] void Fail(const char* what, const HybridBelief& b) {
  std::fprintf(stderr, "belief_update_fuzz: %s\n", what);
  for (int l = 0; l < b.num_components(); ++l) {
    std::fprintf(stderr, "component %d: weight %g\n", l, b.weight(l));
    for (Eigen::Index i = 0; i < b.mean(l).size(); ++i) {
      std::fprintf(stderr, "  mean %g, variance %g\n", b.mean(l)(i), b.covariance(l)(i, i));
    }
  }
  std::abort();
}

// Largest absolute covariance entry of a belief.
double CovarianceScale(const HybridBelief& b) {
  double scale = 0.0;
  for (int l = 0; l < b.num_components(); ++l) {
    scale = std::max(scale, b.covariance(l).cwiseAbs().maxCoeff());
  }
  return scale;
}

// The contract on a successful update's result: finite; weights and mode probabilities are
// distributions (within 1e-6); every covariance is symmetric and PSD up to 1e-6 of `scale`, the
// largest covariance entry the update saw (input, prior, result; at least 1). Round-off is relative
// to that: an input passes HybridBelief::Validate with a smallest eigenvalue down to -1e-9 of its
// own scale, and the update cannot make such a direction better than absolute round-off.
void CheckResult(const HybridBelief& b, double scale) {
  if (!b.weights().allFinite() || !b.mode_probabilities().allFinite()) Fail("non-finite weight", b);
  for (int l = 0; l < b.num_components(); ++l) {
    if (!b.mean(l).allFinite() || !b.covariance(l).allFinite()) {
      Fail("non-finite mean or covariance", b);
    }
  }
  const double tol = 1e-6;
  for (const Eigen::VectorXd* p : {&b.weights(), &b.mode_probabilities()}) {
    if ((p->array() < 0.0).any() || std::fabs(p->sum() - 1.0) > tol) {
      Fail("weights or mode probabilities are not a distribution", b);
    }
  }
  scale = std::max({1.0, scale, CovarianceScale(b)});
  for (int l = 0; l < b.num_components(); ++l) {
    const Eigen::MatrixXd& S = b.covariance(l);
    if ((S - S.transpose()).cwiseAbs().maxCoeff() > tol * scale) Fail("asymmetric covariance", b);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S, Eigen::EigenvaluesOnly);
    if (eig.eigenvalues()(0) < -tol * scale) Fail("indefinite covariance", b);
  }
}

int RunOne(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const std::uint8_t flags = in.Byte();
  BeliefUpdateOptions options;
  if (flags & 2) options.combine = BeliefUpdateOptions::Combine::kPriorModeWeights;
  if (flags & 4) {
    options.transition.mass.estimator = MassEstimator::kFixedSamples;
    options.transition.mass.lattice_points = 64;
  }
  std::optional<HybridModel> model;
  try {
    model = (flags & 1) ? testing::MakeWalledModel() : FuzzedModel(&in);
  } catch (const std::invalid_argument&) {
    return 0;  // the model's validation rejected it: not the update's business
  }
  if ((flags & 8) && model->num_states() == 2) {
    options.domain_lower = Eigen::Vector2d(-2.0, -2.0);
    options.domain_upper = Eigen::Vector2d(15.0, 15.0);
  }
  std::optional<HybridBelief> belief;
  try {
    belief = FuzzedBelief(*model, &in);
  } catch (const std::invalid_argument&) {
    return 0;  // HybridBelief's validation rejected it
  }
  if (std::getenv("HPOMDP_FUZZ_VERBOSE") != nullptr) PrintModel(*model);
  const HybridBeliefUpdate update(*model, options);
  auto ws = update.MakeWorkspace(belief->num_components());
  const int steps = in.Int(1, 4);
  for (int t = 0; t < steps; ++t) {
    const Eigen::VectorXd u = in.Matrix(model->num_inputs(), 1);
    const Eigen::VectorXd z = in.Matrix(model->num_outputs(), 1);
    if (std::getenv("HPOMDP_FUZZ_VERBOSE") != nullptr) Print("before an update", *belief, u, z);
    const double input_scale = CovarianceScale(*belief);
    try {
      update.Update(*belief, u, z, &ws, &*belief);
    } catch (const std::invalid_argument&) {
      return 0;  // documented: bad input
    } catch (const std::runtime_error&) {
      return 0;  // documented: numerical failure, reported
    }
    CheckResult(*belief, std::max(input_scale, CovarianceScale(ws.prior)));
  }
  return 0;
}

}  // namespace
}  // namespace hpomdp

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hpomdp::RunOne(data, size);
}
