#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// A ball dropped under gravity onto the ground at height 0. Continuous
/// state [height (m), velocity (m/s)]; a witness function on the height
/// (positive to non-positive) locates each impact, whose reset sets
/// v <- -e v. The impact times are kept in the context (abstract state 0)
/// so a run can be checked against the closed form
///   t_1 = sqrt(2 h0 / g),  t_{k+1} = t_k + 2 e^k t_1.
class BouncingBall final : public LeafSystem {
 public:
  /// height > 0 (m), 0 <= restitution < 1, gravity > 0 (m/s^2).
  BouncingBall(double height, double restitution, double gravity = 9.81);

  const OutputPort& state_output() const { return get_output_port(0); }
  const std::vector<double>& impact_times(const Context& context) const;

  /// The closed-form times of the first `count` impacts.
  std::vector<double> AnalyticImpactTimes(int count) const;

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override;
  void DoGetWitnessFunctions(const Context& context,
                             std::vector<const WitnessFunction*>* witnesses) const override;
  void CalcState(const Context& context, Eigen::VectorXd* x) const;
  double Height(const Context& context) const;
  EventStatus Bounce(const Context& context, State* state) const;

  double height_, restitution_, gravity_;
  std::unique_ptr<WitnessFunction> touchdown_;
};

}  // namespace hpomdp
