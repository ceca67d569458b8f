#pragma once

#include <vector>

#include <Eigen/Core>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// A time interval [start, end) in seconds.
struct TimeWindow {
  double start = 0.0;
  double end = 0.0;
};

/// A fault-injection block (docs/faults.md): a sensor that goes silent. Input "z" (size k) is
/// passed to output "z" except while the time lies in one of the dropout windows; then output
/// "z" is all NaN (a missing measurement, never a plausible number: a consumer that ignores
/// "valid" fails loudly) and output "valid" (size 1) is 0; otherwise "valid" is 1. No state: the
/// outputs depend only on the time and the input. Feed "valid" to
/// HybridBeliefEstimator's "z_valid" input (BeliefEstimatorOptions::has_measurement_valid_input).
class SensorDropout final : public LeafSystem {
 public:
  /// `size` >= 1; every window must have finite start < end (std::invalid_argument naming the
  /// window otherwise). Windows may overlap.
  SensorDropout(int size, std::vector<TimeWindow> windows);

  const InputPort& measurement_input() const { return get_input_port(0); }
  const OutputPort& measurement_output() const { return get_output_port(0); }
  const OutputPort& valid_output() const { return get_output_port(1); }

  const std::vector<TimeWindow>& windows() const { return windows_; }
  /// True when time t lies in a dropout window.
  bool IsDropped(double t) const;

 private:
  void CalcMeasurement(const Context& context, Eigen::VectorXd* z) const;
  void CalcValid(const Context& context, Eigen::VectorXd* valid) const;

  std::vector<TimeWindow> windows_;
};

}  // namespace hpomdp
