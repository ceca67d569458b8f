#pragma once

#include "hpomdp/diagrams/plant_kind.h"

namespace hpomdp {

/// Plant kind `hybrid`: the scenario's plant_model as a HybridPlant ("plant"), discrete, of step 1,
/// clamped into the scenario's walls (PlantWalls), with a GuardMonitor ("guard_monitor") that
/// watches its mode. Its noise is drawn from the run's seed; a drawn true start is its state.
class HybridPlantKind final : public PlantKind {
 public:
  std::string name() const override { return "hybrid"; }
  std::shared_ptr<const PlantFormat> format() const override { return nullptr; }
  double period(const Scenario&) const override { return 1.0; }
  PlantBlocks AddBlocks(const Scenario& scenario, double offset,
                        DiagramBuilder* builder) const override;
  void StartRun(const PlantBlocks& blocks, const Diagram& diagram, Context* root,
                uint64_t noise_seed, const Eigen::VectorXd* true_start) const override;
};

}  // namespace hpomdp
