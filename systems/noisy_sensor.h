#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Options of NoisySensor.
struct NoisySensorOptions {
  double period = 1.0;
  double offset = 0.0;
  uint64_t seed = 0;
};

/// A sensor of a hybrid model: at t = offset + k T it samples
///   z = H_q(x) + w,  w ~ N(0, W_q),
/// with q the true mode (from the plant's "mode" output), and holds z until
/// the next sample. The sample and its generator live in the Context.
class NoisySensor final : public LeafSystem {
 public:
  explicit NoisySensor(HybridModel model, NoisySensorOptions options = {});

  const InputPort& state_input() const { return get_input_port(0); }
  const InputPort& mode_input() const { return get_input_port(1); }
  const OutputPort& measurement_output() const { return get_output_port(0); }

  void SetSeed(Context* context, uint64_t seed) const;

 private:
  EventStatus Sample(const Context& context, State* state) const;
  void CalcMeasurement(const Context& context, Eigen::VectorXd* z) const;

  HybridModel model_;
  NoisySensorOptions options_;
  std::vector<Eigen::LLT<Eigen::MatrixXd>> noise_factors_;  // W_q = L L'
  // Per-context scratch: the standard normal draws and their product with L.
  int noise_index_ = 0;
  int correlated_noise_index_ = 0;
};

}  // namespace hpomdp
