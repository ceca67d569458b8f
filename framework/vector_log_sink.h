#pragma once

#include <Eigen/Dense>
#include <vector>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// Samples of a vector signal: times and values.
struct VectorLog {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> values;
  int num_samples() const { return static_cast<int>(times.size()); }
};

/// Records its vector input, every step (period 0) or periodically. The log
/// lives in the Context, so one sink can serve several simulations.
class VectorLogSink final : public LeafSystem {
 public:
  /// `period` 0 records at initialization and after every simulator step.
  explicit VectorLogSink(int size, double period = 0.0);

  const VectorLog& GetLog(const Context& context) const;
  VectorLog& GetMutableLog(const Context& context) const;

 private:
  EventStatus Record(const Context& context) const;

  int log_index_ = 0;
};

/// Adds a VectorLogSink fed by `port` to `builder`.
class DiagramBuilder;
class OutputPort;
VectorLogSink* LogVectorOutput(const OutputPort& port, DiagramBuilder* builder,
                               double period = 0.0);

}  // namespace hpomdp
