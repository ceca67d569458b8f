#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// The true plant of a hybrid model in continuous time: the continuous-time
/// counterpart of HybridPlant. Continuous state x (n); the active mode q is
/// kept in discrete state 0 (a 1-vector holding the index), and
///   x' = F_q(x, u)      (= A_q x + B_q u + c_q for an affine mode),
/// i.e. each mode's dynamics are read as a vector field, not as a step map
/// (a model written for discrete time, such as x+ = x + u, means something
/// else here: x' = x + u).
///
/// Mode switches are located by witness functions (CVODE's root finding), so
/// they happen at the crossing time, not at the next sample. While the
/// recorded mode is q, the plant watches every face of the regions of the
/// modes q has an edge to (entering them) and every face of q's own region
/// (leaving it); one witness per face keeps each witness monotone along
/// straight motion, so a passage through a region that fits within one
/// integration step is not stepped over. The crossing's unrestricted update
/// records the new mode: the entered region's mode (if the region contains
/// the state there; a face can also be crossed beside the region), or, when
/// leaving q, the first other mode whose region contains the state, else the
/// default mode. Regions must be boxes or polytopes (a predicate region
/// cannot be located by root finding). Transitions follow the model's mode
/// graph: a region reached without an edge is not noticed.
///
/// There is no process noise: V_q is the covariance of the discrete-time
/// planning model, and a stochastic differential equation is not what this
/// block integrates; the plant is deterministic given u.
///
/// Input "u" (m). Outputs "state" (n) and "mode" (1: the recorded mode).
class ContinuousHybridPlant final : public LeafSystem {
 public:
  /// Throws std::invalid_argument naming the field when initial_state has the
  /// wrong size or lies in no mode, or a mode's region is a predicate
  /// (naming the mode).
  ContinuousHybridPlant(HybridModel model, Eigen::VectorXd initial_state);

  const InputPort& control_input() const { return get_input_port(0); }
  const OutputPort& state_output() const { return get_output_port(0); }
  const OutputPort& mode_output() const { return get_output_port(1); }
  const HybridModel& model() const { return model_; }

  /// The recorded mode in `context`.
  int GetMode(const Context& context) const;
  /// Sets the state in `context` and records its active mode
  /// (HybridModel::ActiveMode). Throws std::invalid_argument on a wrong size
  /// or a state in no mode.
  void SetState(Context* context, const Eigen::VectorXd& x) const;

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;
  void DoGetWitnessFunctions(const Context& context,
                             std::vector<const WitnessFunction*>* witnesses) const override;
  void CalcState(const Context& context, Eigen::VectorXd* x) const;
  void CalcMode(const Context& context, Eigen::VectorXd* mode) const;
  EventStatus RecordActiveMode(const Context& context, State* state) const;
  int ModeOf(const Eigen::VectorXd& x, const char* what) const;
  // The mode just outside q at x (x on q's boundary), or -1 if there is none.
  int ModeOutside(int q, const Eigen::VectorXd& x) const;
  void AddFaceWitnesses(int q, int r);

  HybridModel model_;
  // crossings_[q]: the witnesses active while the recorded mode is q.
  std::vector<std::vector<std::unique_ptr<WitnessFunction>>> crossings_;
};

}  // namespace hpomdp
