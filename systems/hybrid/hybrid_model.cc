#include "hpomdp/systems/hybrid/hybrid_model.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace hpomdp {
namespace {

std::string Size(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

std::string Prefix(const std::string& name) { return "mode '" + name + "': "; }

void CheckMatrix(const std::string& mode, const char* field, const Eigen::MatrixXd& M,
                 Eigen::Index rows, Eigen::Index cols) {
  if (M.rows() != rows || M.cols() != cols) {
    throw std::invalid_argument(Prefix(mode) + field + " is " + Size(M) + ", expected " +
                                std::to_string(rows) + "x" + std::to_string(cols));
  }
  if (!M.allFinite()) {
    throw std::invalid_argument(Prefix(mode) + field + " has a non-finite entry");
  }
}

void CheckVector(const std::string& mode, const char* field, const Eigen::VectorXd& v,
                 Eigen::Index size) {
  if (v.size() != size) {
    throw std::invalid_argument(Prefix(mode) + field + " has " + std::to_string(v.size()) +
                                " entries, expected " + std::to_string(size));
  }
  if (!v.allFinite()) {
    throw std::invalid_argument(Prefix(mode) + field + " has a non-finite entry");
  }
}

// Symmetric, and positive definite (strict) or semi-definite, with relative tolerance tol.
void CheckCovariance(const std::string& mode, const char* field, const Eigen::MatrixXd& M,
                     Eigen::Index size, bool strict, double tol) {
  CheckMatrix(mode, field, M, size, size);
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > tol * scale) {
    throw std::invalid_argument(Prefix(mode) + field + " is not symmetric");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (M + M.transpose()),
                                                           Eigen::EigenvaluesOnly);
  const double min_eig = eig.eigenvalues()(0);
  if (strict && !(min_eig > tol * scale)) {
    throw std::invalid_argument(Prefix(mode) + field +
                                " is not positive definite (smallest eigenvalue " +
                                std::to_string(min_eig) + ")");
  }
  if (!strict && min_eig < -tol * scale) {
    throw std::invalid_argument(Prefix(mode) + field +
                                " is not positive semi-definite (smallest eigenvalue " +
                                std::to_string(min_eig) + ")");
  }
}

}  // namespace

ModeSpec ModeSpec::Affine(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::VectorXd c,
                          Eigen::MatrixXd C, Eigen::VectorXd d, Eigen::MatrixXd V,
                          Eigen::MatrixXd W, std::optional<GuardSet> region) {
  ModeSpec s{std::move(name),
             AffineDynamics{std::move(A), std::move(B), std::move(c)},
             AffineObservation{std::move(C), std::move(d)},
             std::move(V),
             std::move(W),
             std::move(region)};
  return s;
}

HybridModel::HybridModel(int num_states, int num_inputs, int num_outputs,
                         std::vector<ModeSpec> modes, HybridModelOptions options)
    : n_(num_states), m_(num_inputs), k_(num_outputs), modes_(std::move(modes)) {
  if (n_ < 1 || m_ < 1 || k_ < 1) {
    throw std::invalid_argument("HybridModel: sizes must be >= 1 (num_states " +
                                std::to_string(n_) + ", num_inputs " + std::to_string(m_) +
                                ", num_outputs " + std::to_string(k_) + ")");
  }
  if (modes_.empty()) throw std::invalid_argument("HybridModel: the mode set is empty");
  const double tol = options.covariance_tolerance;
  for (int q = 0; q < num_modes(); ++q) {
    const ModeSpec& s = modes_[q];
    if (s.name.empty()) {
      throw std::invalid_argument("HybridModel: mode " + std::to_string(q) + " has an empty name");
    }
    for (int p = 0; p < q; ++p) {
      if (modes_[p].name == s.name) {
        throw std::invalid_argument("HybridModel: duplicate mode name '" + s.name + "'");
      }
    }
    if (const auto* dyn = std::get_if<AffineDynamics>(&s.dynamics)) {
      CheckMatrix(s.name, "A", dyn->A, n_, n_);
      CheckMatrix(s.name, "B", dyn->B, n_, m_);
      CheckVector(s.name, "c", dyn->c, n_);
    } else {
      const auto& nl = std::get<NonlinearDynamics>(s.dynamics);
      if (!nl.f_double() || !nl.f_autodiff()) {
        throw std::invalid_argument(Prefix(s.name) + "dynamics callable is empty");
      }
      if (n_ + m_ > kMaxAutoDiffDirections) {
        throw std::invalid_argument(Prefix(s.name) +
                                    "nonlinear dynamics need num_states + "
                                    "num_inputs <= 32 (AutoDiff directions), got " +
                                    std::to_string(n_ + m_));
      }
    }
    if (const auto* obs = std::get_if<AffineObservation>(&s.observation)) {
      CheckMatrix(s.name, "C", obs->C, k_, n_);
      CheckVector(s.name, "d", obs->d, k_);
    } else {
      const auto& nl = std::get<NonlinearObservation>(s.observation);
      if (!nl.f_double() || !nl.f_autodiff()) {
        throw std::invalid_argument(Prefix(s.name) + "observation callable is empty");
      }
      if (n_ > kMaxAutoDiffDirections) {
        throw std::invalid_argument(Prefix(s.name) +
                                    "nonlinear observation needs num_states <= 32");
      }
    }
    CheckCovariance(s.name, "V", s.V, n_, /*strict=*/false, tol);
    CheckCovariance(s.name, "W", s.W, k_, /*strict=*/true, tol);
    if (s.region) {
      if (s.region->dimension() != n_) {
        throw std::invalid_argument(Prefix(s.name) + "region has dimension " +
                                    std::to_string(s.region->dimension()) + ", expected " +
                                    std::to_string(n_));
      }
      if (s.region->kind() == GuardKind::kPolytope) {
        max_polytope_rows_ = std::max(max_polytope_rows_, static_cast<int>(s.region->A().rows()));
      }
    } else {
      if (default_mode_ >= 0) {
        throw std::invalid_argument("HybridModel: modes '" + modes_[default_mode_].name +
                                    "' and '" + s.name +
                                    "' both have no region (at most one default mode)");
      }
      default_mode_ = q;
    }
  }
  if (options.require_disjoint_regions) {
    for (int p = 0; p < num_modes(); ++p) {
      for (int q = p + 1; q < num_modes(); ++q) {
        const auto& rp = modes_[p].region;
        const auto& rq = modes_[q].region;
        if (rp && rq && rp->OverlapsWithPositiveVolume(*rq)) {
          throw std::invalid_argument("HybridModel: regions of modes '" + modes_[p].name + "' (" +
                                      rp->Describe() + ") and '" + modes_[q].name + "' (" +
                                      rq->Describe() + ") overlap");
        }
      }
    }
  }
  const int Q = num_modes();
  adjacency_.setConstant(Q, Q, false);
  for (int i = 0; i < Q; ++i) {
    for (int j = 0; j < Q; ++j) {
      const auto& ri = modes_[i].region;
      const auto& rj = modes_[j].region;
      adjacency_(i, j) = i == j || !ri || !rj || !ri->IsPositivelySeparatedFrom(*rj);
    }
  }
}

void HybridModel::CheckMode(int q) const {
  if (q < 0 || q >= num_modes()) {
    throw std::invalid_argument("HybridModel: mode index " + std::to_string(q) +
                                " out of range [0, " + std::to_string(num_modes()) + ")");
  }
}

const std::string& HybridModel::mode_name(int q) const {
  CheckMode(q);
  return modes_[q].name;
}

const ModeSpec& HybridModel::mode(int q) const {
  CheckMode(q);
  return modes_[q];
}

int HybridModel::FindMode(std::string_view name) const {
  for (int q = 0; q < num_modes(); ++q) {
    if (modes_[q].name == name) return q;
  }
  std::string known;
  for (const auto& s : modes_) known += (known.empty() ? "'" : ", '") + s.name + "'";
  throw std::invalid_argument("HybridModel: unknown mode '" + std::string(name) +
                              "' (known: " + known + ")");
}

bool HybridModel::is_affine(int q) const {
  CheckMode(q);
  return std::holds_alternative<AffineDynamics>(modes_[q].dynamics) &&
         std::holds_alternative<AffineObservation>(modes_[q].observation);
}

bool HybridModel::all_affine() const {
  for (int q = 0; q < num_modes(); ++q) {
    if (!is_affine(q)) return false;
  }
  return true;
}

const AffineDynamics& HybridModel::affine_dynamics(int q) const {
  CheckMode(q);
  const auto* d = std::get_if<AffineDynamics>(&modes_[q].dynamics);
  if (!d) throw std::logic_error(Prefix(modes_[q].name) + "dynamics are nonlinear, not affine");
  return *d;
}

const AffineObservation& HybridModel::affine_observation(int q) const {
  CheckMode(q);
  const auto* o = std::get_if<AffineObservation>(&modes_[q].observation);
  if (!o) throw std::logic_error(Prefix(modes_[q].name) + "observation is nonlinear, not affine");
  return *o;
}

bool HybridModel::HasEdge(int from, int to) const {
  CheckMode(from);
  CheckMode(to);
  return adjacency_(from, to);
}

std::vector<std::pair<int, int>> HybridModel::edges() const {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < num_modes(); ++i) {
    for (int j = 0; j < num_modes(); ++j) {
      if (adjacency_(i, j)) out.emplace_back(i, j);
    }
  }
  return out;
}

void HybridModel::SetEdge(int from, int to, bool present) {
  CheckMode(from);
  CheckMode(to);
  if (from == to && !present) {
    throw std::invalid_argument("HybridModel::SetEdge: the self-loop of mode '" +
                                modes_[from].name + "' cannot be removed");
  }
  adjacency_(from, to) = present;
}

int HybridModel::ActiveMode(const Eigen::VectorXd& x) const {
  if (x.size() != n_) {
    throw std::invalid_argument("HybridModel::ActiveMode: x has " + std::to_string(x.size()) +
                                " entries, expected " + std::to_string(n_));
  }
  for (int q = 0; q < num_modes(); ++q) {
    if (modes_[q].region && modes_[q].region->Contains(x)) return q;
  }
  if (default_mode_ < 0) {
    throw std::runtime_error(
        "HybridModel::ActiveMode: no region contains the state and there is "
        "no default mode");
  }
  return default_mode_;
}

void HybridModel::CalcDynamics(int q, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                               Eigen::VectorXd* x_next) const {
  CheckMode(q);
  if (const auto* d = std::get_if<AffineDynamics>(&modes_[q].dynamics)) {
    x_next->noalias() = d->A * x;
    x_next->noalias() += d->B * u;
    *x_next += d->c;
  } else {
    *x_next = std::get<NonlinearDynamics>(modes_[q].dynamics).f_double()(x, u);
    if (x_next->size() != n_) {
      throw std::invalid_argument(Prefix(modes_[q].name) + "dynamics returned " +
                                  std::to_string(x_next->size()) + " entries, expected " +
                                  std::to_string(n_));
    }
  }
}

void HybridModel::CalcDynamicsJacobians(int q, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        Eigen::MatrixXd* Fx, Eigen::MatrixXd* Fu) const {
  CheckMode(q);
  if (const auto* d = std::get_if<AffineDynamics>(&modes_[q].dynamics)) {
    *Fx = d->A;
    *Fu = d->B;
    return;
  }
  const int dirs = n_ + m_;
  VectorX<AutoDiff> xa(n_), ua(m_);
  for (int i = 0; i < n_; ++i) xa(i) = AutoDiff(x(i), dirs, i);
  for (int i = 0; i < m_; ++i) ua(i) = AutoDiff(u(i), dirs, n_ + i);
  const VectorX<AutoDiff> f = std::get<NonlinearDynamics>(modes_[q].dynamics).f_autodiff()(xa, ua);
  if (f.size() != n_) {
    throw std::invalid_argument(Prefix(modes_[q].name) + "dynamics returned " +
                                std::to_string(f.size()) + " entries, expected " +
                                std::to_string(n_));
  }
  Fx->resize(n_, n_);
  Fu->resize(n_, m_);
  for (int i = 0; i < n_; ++i) {
    const auto& g = f(i).derivatives();
    for (int j = 0; j < n_; ++j) (*Fx)(i, j) = g.size() ? g(j) : 0.0;
    for (int j = 0; j < m_; ++j) (*Fu)(i, j) = g.size() ? g(n_ + j) : 0.0;
  }
}

void HybridModel::CalcObservation(int q, const Eigen::VectorXd& x, Eigen::VectorXd* z) const {
  CheckMode(q);
  if (const auto* o = std::get_if<AffineObservation>(&modes_[q].observation)) {
    z->noalias() = o->C * x;
    *z += o->d;
  } else {
    *z = std::get<NonlinearObservation>(modes_[q].observation).f_double()(x);
    if (z->size() != k_) {
      throw std::invalid_argument(Prefix(modes_[q].name) + "observation returned " +
                                  std::to_string(z->size()) + " entries, expected " +
                                  std::to_string(k_));
    }
  }
}

void HybridModel::CalcObservationJacobian(int q, const Eigen::VectorXd& x,
                                          Eigen::MatrixXd* H) const {
  CheckMode(q);
  if (const auto* o = std::get_if<AffineObservation>(&modes_[q].observation)) {
    *H = o->C;
    return;
  }
  VectorX<AutoDiff> xa(n_);
  for (int i = 0; i < n_; ++i) xa(i) = AutoDiff(x(i), n_, i);
  const VectorX<AutoDiff> h =
      std::get<NonlinearObservation>(modes_[q].observation).f_autodiff()(xa);
  if (h.size() != k_) {
    throw std::invalid_argument(Prefix(modes_[q].name) + "observation returned " +
                                std::to_string(h.size()) + " entries, expected " +
                                std::to_string(k_));
  }
  H->resize(k_, n_);
  for (int i = 0; i < k_; ++i) {
    const auto& g = h(i).derivatives();
    for (int j = 0; j < n_; ++j) (*H)(i, j) = g.size() ? g(j) : 0.0;
  }
}

}  // namespace hpomdp
