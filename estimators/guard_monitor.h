#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "hpomdp/estimators/mode_transition.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Watches the guards of a hybrid model.
///
/// - With a state input ("state", size n): output "mode" is the active mode
///   of the true state (a 1-vector holding the index). The monitor keeps the
///   mode it last saw in its discrete state and declares witness functions
///   for the guards of that mode's outgoing edges (entering a neighbor's
///   box) and for leaving its own box, so a continuous-time simulation stops
///   exactly on a crossing; the crossing's reset records the new mode. Box
///   regions get witnesses; other kinds are only checked by the output.
/// - With a belief input ("belief", abstract HybridBelief): output
///   "confidence" is the probability of the continuous belief in each mode's
///   region (the paper's confidence), by the exact or fixed-sample estimator
///   of `options`.
class GuardMonitor final : public LeafSystem {
 public:
  enum class Input { kState, kBelief };

  GuardMonitor(HybridModel model, Input input, TransitionOptions options = {});

  Input input_kind() const { return input_; }
  const InputPort& state_input() const;
  const InputPort& belief_input() const;
  /// "mode" (state input) or "confidence" (belief input).
  const OutputPort& output() const { return get_output_port(0); }

  /// The mode recorded at the last guard crossing (state input).
  int GetRecordedMode(const Context& context) const;

  /// Signed distance-like witness of a box: <= 0 inside, > 0 outside (the
  /// largest violation of a bound).
  static double BoxWitness(const GuardSet& box, const Eigen::VectorXd& x);

 private:
  void CalcMode(const Context& context, Eigen::VectorXd* mode) const;
  void CalcConfidence(const Context& context, Eigen::VectorXd* confidence) const;
  void DoGetWitnessFunctions(const Context& context,
                             std::vector<const WitnessFunction*>* witnesses) const override;
  EventStatus RecordMode(const Context& context, State* state) const;
  int ModeOutside(int q, const Eigen::VectorXd& x) const;
  EventStatus Initialize(const Context& context, State* state) const;

  HybridModel model_;
  Input input_;
  ModeTransition transition_;
  int workspace_index_ = -1;
  // crossings_[q]: the witnesses active while the recorded mode is q.
  std::vector<std::vector<std::unique_ptr<WitnessFunction>>> crossings_;
};

}  // namespace hpomdp
