#include "hpomdp/diagrams/hybrid_plant_kind.h"

#include <memory>
#include <stdexcept>
#include <tuple>

#include "hpomdp/estimators/guard_monitor.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/systems/hybrid_plant.h"

namespace hpomdp {

namespace {

const HybridPlant& Plant(const PlantBlocks& blocks) {
  const auto* plant = dynamic_cast<const HybridPlant*>(blocks.block);
  if (plant == nullptr) throw std::logic_error("HybridPlantKind: the blocks are not its own");
  return *plant;
}

}  // namespace

PlantBlocks HybridPlantKind::AddBlocks(const Scenario& scenario, double offset,
                                       DiagramBuilder* builder) const {
  HybridPlantOptions options;
  options.period = period(scenario);
  options.offset = offset;
  std::tie(options.domain_lower, options.domain_upper) = PlantWalls(scenario);
  auto* plant = builder->AddSystem(
      std::make_unique<HybridPlant>(scenario.plant_model, scenario.true_start, options));
  plant->set_name("plant");
  auto* monitor = builder->AddSystem(
      std::make_unique<GuardMonitor>(scenario.plant_model, GuardMonitor::Input::kState));
  monitor->set_name("guard_monitor");
  builder->Connect(plant->state_output(), monitor->state_input());
  return {plant, &plant->control_input(), &plant->state_output(), &plant->mode_output()};
}

void HybridPlantKind::StartRun(const PlantBlocks& blocks, const Diagram& diagram, Context* root,
                               uint64_t noise_seed, const Eigen::VectorXd* true_start) const {
  const HybridPlant& plant = Plant(blocks);
  Context& context = diagram.GetMutableSubsystemContext(plant, root);
  plant.SetSeed(&context, noise_seed);
  if (true_start != nullptr) plant.SetState(&context, *true_start);
}

}  // namespace hpomdp
