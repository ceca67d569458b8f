#pragma once

/// @file
/// HybridModel: named modes with affine or nonlinear dynamics and observations, guard regions and
/// the derived mode graph (paper section 4.1).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "hpomdp/framework/math/autodiff.h"
#include "hpomdp/systems/hybrid/guard_set.h"

namespace hpomdp {

/// Affine mean dynamics x+ = A x + B u + c (A n x n, B n x m, c n).
struct AffineDynamics {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  Eigen::VectorXd c;
};

/// Affine mean observation z = C x + d (C k x n, d k).
struct AffineObservation {
  Eigen::MatrixXd C;
  Eigen::VectorXd d;
};

/// Nonlinear mean dynamics x+ = f(x, u). Built from a generic callable (e.g. a lambda taking
/// `const auto& x, const auto& u`) that is instantiated for double and for AutoDiff; Jacobians come
/// from AutoDiff (needs n + m <= 32). The callable must return a vector of size n.
class NonlinearDynamics {
 public:
  using DoubleFn = std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&)>;
  using AutoDiffFn =
      std::function<VectorX<AutoDiff>(const VectorX<AutoDiff>&, const VectorX<AutoDiff>&)>;

  /// Type-erases f for double and AutoDiff.
  template <class F>
  explicit NonlinearDynamics(F f)
      : f_double_([f](const Eigen::VectorXd& x, const Eigen::VectorXd& u) -> Eigen::VectorXd {
          return f(x, u);
        }),
        f_autodiff_([f](const VectorX<AutoDiff>& x,
                        const VectorX<AutoDiff>& u) -> VectorX<AutoDiff> { return f(x, u); }) {}

  /// Explicit double and AutoDiff versions (they must compute the same function).
  NonlinearDynamics(DoubleFn f_double, AutoDiffFn f_autodiff)
      : f_double_(std::move(f_double)), f_autodiff_(std::move(f_autodiff)) {}

  const DoubleFn& f_double() const { return f_double_; }
  const AutoDiffFn& f_autodiff() const { return f_autodiff_; }

 private:
  DoubleFn f_double_;
  AutoDiffFn f_autodiff_;
};

/// Nonlinear mean observation z = h(x); see NonlinearDynamics (needs n <= 32).
class NonlinearObservation {
 public:
  using DoubleFn = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
  using AutoDiffFn = std::function<VectorX<AutoDiff>(const VectorX<AutoDiff>&)>;

  template <class F>
  explicit NonlinearObservation(F f)
      : f_double_([f](const Eigen::VectorXd& x) -> Eigen::VectorXd { return f(x); }),
        f_autodiff_([f](const VectorX<AutoDiff>& x) -> VectorX<AutoDiff> { return f(x); }) {}

  NonlinearObservation(DoubleFn f_double, AutoDiffFn f_autodiff)
      : f_double_(std::move(f_double)), f_autodiff_(std::move(f_autodiff)) {}

  const DoubleFn& f_double() const { return f_double_; }
  const AutoDiffFn& f_autodiff() const { return f_autodiff_; }

 private:
  DoubleFn f_double_;
  AutoDiffFn f_autodiff_;
};

/// One mode q of a hybrid model: x+ = F_q(x, u) + v, v ~ N(0, V); z = H_q(x) + w, w ~ N(0, W); the
/// mode is active in `region` (nullopt: the default mode, active wherever no other region contains
/// x).
struct ModeSpec {
  std::string name;
  std::variant<AffineDynamics, NonlinearDynamics> dynamics;
  std::variant<AffineObservation, NonlinearObservation> observation;
  /// Process noise covariance (n x n), symmetric positive SEMI-definite (V = 0 is allowed).
  Eigen::MatrixXd V;
  /// Observation noise covariance (k x k), symmetric positive definite.
  Eigen::MatrixXd W;
  /// Region of the mode; G(q, q') = region(q'). nullopt = default mode.
  std::optional<GuardSet> region;

  /// Convenience: an affine mode.
  static ModeSpec Affine(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::VectorXd c,
                         Eigen::MatrixXd C, Eigen::VectorXd d, Eigen::MatrixXd V, Eigen::MatrixXd W,
                         std::optional<GuardSet> region);
};

/// Options of HybridModel construction.
struct HybridModelOptions {
  /// Require the mode regions to be pairwise disjoint up to boundaries (checked exactly for box
  /// pairs, not checkable for other kinds). Overlap -> std::invalid_argument naming both modes.
  bool require_disjoint_regions = true;
  /// Relative tolerance of the symmetry and (semi)definiteness checks of V and W.
  double covariance_tolerance = 1e-10;
};

/// A hybrid model: sizes, named modes, guards and the mode graph. Value type (copyable); immutable
/// except for explicit edge edits.
///
/// Mode graph: edge q -> q' iff the closures of region(q) and region(q') are not positively
/// separated (GuardSet::IsPositivelySeparatedFrom); self-loops always; the default mode is adjacent
/// to every mode.
class HybridModel {
 public:
  /// An empty model: no modes, sizes 0. A value to assign a model to (a scenario being read); no
  /// query but the sizes and num_modes() is meaningful.
  HybridModel() = default;

  /// Validates everything. Throws std::invalid_argument naming the mode and the field on: no modes,
  /// empty or duplicate names, n/m/k < 1, wrong matrix sizes ("mode 'wall_left': B is 2x3, expected
  /// 2x2"), non-finite entries, V not symmetric PSD, W not symmetric PD, region of the wrong
  /// dimension, more than one default mode, overlapping regions (when required disjoint), nonlinear
  /// modes with n + m > 32.
  HybridModel(int num_states, int num_inputs, int num_outputs, std::vector<ModeSpec> modes,
              HybridModelOptions options = {});

  int num_states() const { return n_; }
  int num_inputs() const { return m_; }
  int num_outputs() const { return k_; }
  int num_modes() const { return static_cast<int>(modes_.size()); }

  const std::string& mode_name(int q) const;
  const ModeSpec& mode(int q) const;
  /// Index of the mode with this name; throws std::invalid_argument naming the unknown name and
  /// listing the known ones.
  int FindMode(std::string_view name) const;
  /// Index of the default mode, or -1 if there is none.
  int default_mode() const { return default_mode_; }

  bool is_affine(int q) const;
  /// True if every mode has affine dynamics and observation.
  bool all_affine() const;
  /// Affine parts (throw std::logic_error naming the mode if the mode is nonlinear).
  const AffineDynamics& affine_dynamics(int q) const;
  const AffineObservation& affine_observation(int q) const;

  /// The mode graph.
  bool HasEdge(int from, int to) const;
  /// All edges (from, to), self-loops included, in row-major order.
  std::vector<std::pair<int, int>> edges() const;
  /// Adds or removes an edge explicitly. Self-loops cannot be removed (std::invalid_argument).
  void SetEdge(int from, int to, bool present);

  /// The mode active at the true state x: the first mode (in declaration order) whose region
  /// contains x, otherwise the default mode; throws std::runtime_error if there is no default mode
  /// and no region contains x.
  int ActiveMode(const Eigen::VectorXd& x) const;

  /// Mean dynamics F_q(x, u) into *x_next (size n).
  void CalcDynamics(int q, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                    Eigen::VectorXd* x_next) const;
  /// Jacobians dF_q/dx (n x n) and dF_q/du (n x m) at (x, u) (AutoDiff for nonlinear modes).
  void CalcDynamicsJacobians(int q, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                             Eigen::MatrixXd* Fx, Eigen::MatrixXd* Fu) const;
  /// Mean observation H_q(x) into *z (size k).
  void CalcObservation(int q, const Eigen::VectorXd& x, Eigen::VectorXd* z) const;
  /// Observation Jacobian dH_q/dx (k x n) at x.
  void CalcObservationJacobian(int q, const Eigen::VectorXd& x, Eigen::MatrixXd* H) const;

  /// Largest number of half-space rows of any polytope region (0 if none).
  int max_polytope_rows() const { return max_polytope_rows_; }

 private:
  void CheckMode(int q) const;

  int n_{0}, m_{0}, k_{0};
  std::vector<ModeSpec> modes_;
  int default_mode_{-1};
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> adjacency_;
  int max_polytope_rows_{0};
};

}  // namespace hpomdp
