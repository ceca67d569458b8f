#pragma once

#include <Eigen/Dense>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// The mode of the paper's four-mode planar model that the scene's contact reading stands for:
/// input `contact` (4), the InsertionScene's [code, fx, fy, fz]; output `mode` (1), the code for
/// free, edge_x, edge_y and corner (0 to 3), and 0 (free) for kSurface, which the planar model
/// has no mode for (the top face or the hole, touched only in the insertion phase). Stateless,
/// direct feedthrough; a code that is not a whole number in [0, 4] throws
/// std::invalid_argument naming the port.
class InsertionContactMode final : public LeafSystem {
 public:
  InsertionContactMode();

  const InputPort& contact_input() const { return get_input_port(0); }
  const OutputPort& mode_output() const { return get_output_port(0); }

 private:
  void CalcMode(const Context& context, Eigen::VectorXd* mode) const;
};

}  // namespace hpomdp
