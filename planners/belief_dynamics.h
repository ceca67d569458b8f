#pragma once

#include <any>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hpomdp/planners/belief_vector.h"

namespace hpomdp {

class BeliefDynamics;

/// Results of one belief-dynamics step (Crocoddyl's "data") and the model's private buffers: made
/// once by BeliefDynamics::MakeWorkspace(), written in place by every call, a copyable value. The
/// public members are the same for every model; the buffers are whatever the model that made the
/// workspace sized for itself (BeliefDynamics::DoMakeBuffers). One workspace per thread.
class BeliefDynamicsWorkspace {
 public:
  /// b_{t+1}, size belief_size().
  Eigen::VectorXd next;
  /// d b_{t+1} / d b_t, belief_size() x belief_size().
  Eigen::MatrixXd Fb;
  /// d b_{t+1} / d u_t, belief_size() x control_size().
  Eigen::MatrixXd Fu;
  /// Mode weights b^q_{t+1} of the next belief, size num_modes(); sums to 1.
  Eigen::VectorXd mode_weights;
  /// d^2 (w' b_{t+1}) / d(b_t, u_t)^2 of the last CalcWeightedHessian, symmetric, (belief_size() +
  /// control_size()) squared; the variables in the order [b_t; u_t].
  Eigen::MatrixXd hessian;
  /// d^2 b_{t+1}(r) / d(b_t, u_t)^2 for every entry r of the next belief (belief_size() matrices,
  /// each as hessian), from the last CalcSecondOrder.
  std::vector<Eigen::MatrixXd> output_hessians;

  /// An empty workspace, to be assigned from MakeWorkspace() before use (a call with it throws
  /// std::logic_error).
  BeliefDynamicsWorkspace() = default;

 private:
  friend class BeliefDynamics;
  BeliefDynamicsWorkspace(int belief_size, int control_size, int num_modes, std::any buffers);

  std::any buffers_;  // the making model's buffers (its own type), sized by DoMakeBuffers
  // Scratch of the default DoCalcWeightedHessian (forward differences).
  Eigen::VectorXd fd_b_, fd_u_, fd_grad_, fd_center_, unit_;
};

/// One step of belief dynamics b_{t+1} = f(b_t, u_t) under the maximum-likely
/// observation assumption (Crocoddyl's "model"): immutable, so one model serves
/// many workspaces on many threads.
///
/// Belief vector layout (planners/belief_vector.h): the mean (state_size())
/// followed by the covariance's lower triangle column by column.
class BeliefDynamics {
 public:
  BeliefDynamics(const BeliefDynamics&) = delete;
  BeliefDynamics& operator=(const BeliefDynamics&) = delete;
  virtual ~BeliefDynamics() = default;

  /// Dimension n of the continuous state.
  int state_size() const { return n_; }
  /// Dimension m of the control.
  int control_size() const { return m_; }
  /// Size of the belief vector, n + n(n+1)/2.
  int belief_size() const { return nb_; }
  /// Number of discrete modes (1 for a single-mode model).
  int num_modes() const { return num_modes_; }
  /// Name of mode q (0 <= q < num_modes()).
  virtual std::string mode_name(int q) const;

  /// Makes a workspace with every member sized; nothing is allocated later.
  BeliefDynamicsWorkspace MakeWorkspace() const;

  /// Writes ws->next and ws->mode_weights for belief b and control u.
  /// Throws std::invalid_argument when b or u has the wrong size.
  void Calc(const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& u,
            BeliefDynamicsWorkspace* ws) const;

  /// Writes ws->Fb and ws->Fu, and also ws->next and ws->mode_weights (same
  /// values as Calc), so a derivative pass needs no separate Calc.
  void CalcDiff(const Eigen::Ref<const Eigen::VectorXd>& b,
                const Eigen::Ref<const Eigen::VectorXd>& u, BeliefDynamicsWorkspace* ws) const;

  /// Writes the mode weights of belief b itself (before any step) into *w.
  void CalcModeWeights(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd* w) const;

  /// Writes ws->hessian = d^2 (w' f(b, u)) / d(b, u)^2 for a weight w of size belief_size() (the
  /// second derivatives the direct planner's Hessian of the Lagrangian needs). Leaves ws->next,
  /// ws->Fb, ws->Fu and ws->mode_weights unspecified. Throws std::invalid_argument on bad sizes.
  void CalcWeightedHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                           const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& w,
                           BeliefDynamicsWorkspace* ws) const;

  /// One pass for everything a Newton step needs: what CalcDiff writes (ws->next, ws->Fb, ws->Fu,
  /// ws->mode_weights) and ws->output_hessians, the Hessian of every entry of the next belief (so
  /// that any weighted Hessian is a sum of them, without another call). Leaves ws->hessian
  /// unspecified. Throws std::invalid_argument on bad sizes.
  void CalcSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                       const Eigen::Ref<const Eigen::VectorXd>& u,
                       BeliefDynamicsWorkspace* ws) const;

  /// True when CalcWeightedHessian is exact to round-off (a closed form); false when it is the
  /// default, forward differences of the exact Jacobians (see DoCalcWeightedHessian).
  virtual bool has_exact_hessian() const { return false; }

 protected:
  BeliefDynamics(int state_size, int control_size, int num_modes);

  /// The model's own buffers, every member sized (a copyable value); stored in the workspace and
  /// read back with buffers<T>(ws). The default is none.
  virtual std::any DoMakeBuffers() const;

  /// The buffers DoMakeBuffers put in ws, as T. Throws std::logic_error when ws was made by a model
  /// of another type (its buffers are not a T).
  template <class T>
  static T& buffers(BeliefDynamicsWorkspace* ws) {
    T* b = std::any_cast<T>(&ws->buffers_);
    if (b == nullptr) {
      throw std::logic_error(
          "BeliefDynamics: workspace made by a belief-dynamics model of another "
          "type");
    }
    return *b;
  }

  virtual void DoCalc(const Eigen::Ref<const Eigen::VectorXd>& b,
                      const Eigen::Ref<const Eigen::VectorXd>& u,
                      BeliefDynamicsWorkspace* ws) const = 0;
  virtual void DoCalcDiff(const Eigen::Ref<const Eigen::VectorXd>& b,
                          const Eigen::Ref<const Eigen::VectorXd>& u,
                          BeliefDynamicsWorkspace* ws) const = 0;
  virtual void DoCalcModeWeights(const Eigen::Ref<const Eigen::VectorXd>& b,
                                 Eigen::VectorXd* w) const = 0;
  /// Default: forward differences of the exact gradient [Fb' w; Fu' w] from CalcDiff, one extra
  /// CalcDiff per variable (nb + m + 1 in all), step h = 1e-7 (1 + |z_k|) upward (so a perturbed
  /// variance only grows), symmetrized. Error O(h) + O(eps / h): about 1e-7 relative on smooth
  /// dynamics. A model with a closed form overrides it.
  virtual void DoCalcWeightedHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                                     const Eigen::Ref<const Eigen::VectorXd>& u,
                                     const Eigen::Ref<const Eigen::VectorXd>& w,
                                     BeliefDynamicsWorkspace* ws) const;
  /// Default: DoCalcWeightedHessian with each unit weight (belief_size() calls), then DoCalcDiff. A
  /// model with a one-pass second-order evaluation overrides it.
  virtual void DoCalcSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                                 const Eigen::Ref<const Eigen::VectorXd>& u,
                                 BeliefDynamicsWorkspace* ws) const;

 private:
  void CheckSizes(const char* what, const Eigen::Ref<const Eigen::VectorXd>& b,
                  const Eigen::Ref<const Eigen::VectorXd>& u,
                  const BeliefDynamicsWorkspace* ws) const;

  int n_;
  int m_;
  int nb_;
  int num_modes_;
};

}  // namespace hpomdp
