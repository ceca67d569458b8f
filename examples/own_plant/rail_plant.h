#pragma once

// A user's own true plant, run by hpomdp's closed loop from a scenario file (docs/design.md,
// "Adding a plant"): a cart on a rail, driven by a motor that moves it by motor_gain times the
// command, and not at all for a command below its deadband (the planning model believes the cart
// moves by the command). Three parts: the block (RailPlant, a LeafSystem like any), its fields in
// a scenario file (RailConfig and RailFormat: plant: {kind: rail, motor_gain: ..., deadband: ...})
// and the plant kind that adds the block to the loop (RailPlantKind). main.cc registers the kind.

#include <Eigen/Dense>
#include <any>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "hpomdp/diagrams/plant_kind.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/plant_format.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace own_plant {

/// The rail's own fields in a scenario file.
struct RailConfig {
  double motor_gain = 1.0;  ///< the cart moves by motor_gain u per step ...
  double deadband = 0.0;    ///< ... and not at all when |u| < deadband
};

/// The cart: input "u" (1), outputs "state" (1, its position) and "mode" (1, the mode of the
/// scenario's model whose region holds it); its position is the discrete state, updated at
/// t = offset + k period and kept between the rail's ends.
class RailPlant final : public hpomdp::LeafSystem {
 public:
  RailPlant(hpomdp::HybridModel model, double start, RailConfig config, double period,
            double offset, double lower, double upper)
      : model_(std::move(model)), config_(config), lower_(lower), upper_(upper) {
    DeclareVectorInputPort("u", 1);
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, start));
    DeclareVectorOutputPort("state", 1, &RailPlant::CalcState, hpomdp::kDiscreteStateTicket);
    DeclareVectorOutputPort("mode", 1, &RailPlant::CalcMode, hpomdp::kDiscreteStateTicket);
    DeclarePeriodicDiscreteUpdateEvent(period, offset, &RailPlant::Step);
  }

  const hpomdp::InputPort& control_input() const { return get_input_port(0); }
  const hpomdp::OutputPort& state_output() const { return get_output_port(0); }
  const hpomdp::OutputPort& mode_output() const { return get_output_port(1); }

  void SetPosition(hpomdp::Context* context, double x) const {
    context->get_mutable_discrete_state(0)(0) = x;
  }

 private:
  hpomdp::EventStatus Step(const hpomdp::Context& context, hpomdp::DiscreteValues* next) const {
    const double u = control_input().Eval(context)(0);
    const double moved = std::abs(u) < config_.deadband ? 0.0 : config_.motor_gain * u;
    const double x = context.get_discrete_state(0)(0) + moved;
    next->get_mutable_value(0)(0) = std::min(std::max(x, lower_), upper_);
    return hpomdp::EventStatus::Succeeded();
  }
  void CalcState(const hpomdp::Context& context, Eigen::VectorXd* x) const {
    *x = context.get_discrete_state(0);
  }
  void CalcMode(const hpomdp::Context& context, Eigen::VectorXd* mode) const {
    (*mode)(0) = model_.ActiveMode(context.get_discrete_state(0));
  }

  hpomdp::HybridModel model_;
  RailConfig config_;
  double lower_, upper_;
};

/// `plant: {kind: rail, motor_gain: g, deadband: d}`, each field checked where it is read.
inline std::shared_ptr<const hpomdp::TablePlantFormat<RailConfig>> RailFormat() {
  using Table = hpomdp::TablePlantFormat<RailConfig>::Table;
  return std::make_shared<const hpomdp::TablePlantFormat<RailConfig>>(
      "rail", "a cart on a rail, its motor's gain and deadband unknown to the planner",
      Table({hpomdp::NumberField<Table>(
                 {"motor_gain", "the cart moves by motor_gain u per step", "1", "0.8"},
                 [](auto& c) -> auto& { return c.motor_gain; }, hpomdp::ReadPositive),
             hpomdp::NumberField<Table>(
                 {"deadband", "commands below this do not move the cart", "0", "0.1"},
                 [](auto& c) -> auto& { return c.deadband; }, hpomdp::ReadNonNegative)}),
      [](const hpomdp::YamlField& plant, const hpomdp::ScenarioReading& scenario) {
        if (scenario.states != 1 || scenario.inputs != 1) {
          plant.Get("kind").Fail("a rail has 1 state and 1 input");
        }
      });
}

/// Plant kind `rail`: the RailPlant ("plant") between the scenario's walls, of step 1.
class RailPlantKind final : public hpomdp::PlantKind {
 public:
  std::string name() const override { return "rail"; }
  std::shared_ptr<const hpomdp::PlantFormat> format() const override { return format_; }
  double period(const hpomdp::Scenario&) const override { return 1.0; }

  hpomdp::PlantBlocks AddBlocks(const hpomdp::Scenario& scenario, double offset,
                                hpomdp::DiagramBuilder* builder) const override {
    const auto& config = std::any_cast<const RailConfig&>(scenario.plant.config);
    const auto [lower, upper] = hpomdp::PlantWalls(scenario);
    auto* rail = builder->AddSystem(std::make_unique<RailPlant>(
        scenario.plant_model, scenario.true_start(0), config, 1.0, offset, lower(0), upper(0)));
    rail->set_name("plant");
    return {rail, &rail->control_input(), &rail->state_output(), &rail->mode_output()};
  }

  // No noise of its own; a drawn true start is its position.
  void StartRun(const hpomdp::PlantBlocks& blocks, const hpomdp::Diagram& diagram,
                hpomdp::Context* root, uint64_t, const Eigen::VectorXd* true_start) const override {
    if (true_start == nullptr) return;
    const auto& rail = dynamic_cast<const RailPlant&>(*blocks.block);
    rail.SetPosition(&diagram.GetMutableSubsystemContext(rail, root), (*true_start)(0));
  }

 private:
  std::shared_ptr<const hpomdp::PlantFormat> format_ = RailFormat();
};

}  // namespace own_plant
