#pragma once

// The diagram of the framework-overhead benchmark and of the steady-state
// allocation test: an accumulator x[k+1] = u[k] + 1 whose output y = x runs
// through a chain of N PassThrough blocks back into its own input, with a
// periodic discrete update of period 1. Through the loop u = x, so after k
// updates x = k (in every element).

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/systems/pass_through.h"

namespace hpomdp::test {

class Accumulator final : public LeafSystem {
 public:
  explicit Accumulator(int size) {
    DeclareVectorInputPort("u", size);
    DeclareDiscreteState(size);
    DeclareVectorOutputPort("y", size, &Accumulator::CalcY, kDiscreteStateTicket);
    DeclarePeriodicDiscreteUpdateEvent(1.0, 0.0, &Accumulator::Update);
  }

 private:
  EventStatus Update(const Context& context, DiscreteValues* next) const {
    next->get_mutable_value(0) = get_input_port().Eval(context).array() + 1.0;
    return EventStatus::Succeeded();
  }
  void CalcY(const Context& context, Eigen::VectorXd* y) const {
    *y = context.get_discrete_state(0);
  }
};

struct AccumulatorLoop {
  std::unique_ptr<Diagram> diagram;
  const Accumulator* accumulator = nullptr;
};

/// The accumulator fed back through `num_pass_through` PassThrough blocks.
inline AccumulatorLoop MakeAccumulatorLoop(int num_pass_through, int size) {
  DiagramBuilder builder;
  auto* accumulator = builder.AddNamedSystem<Accumulator>("accumulator", size);
  const System* previous = accumulator;
  for (int i = 0; i < num_pass_through; ++i) {
    std::string name = "pass";
    name += std::to_string(i);
    auto* pass = builder.AddNamedSystem<PassThrough>(name, size);
    builder.Connect(previous->get_output_port(0), pass->input());
    previous = pass;
  }
  builder.Connect(previous->get_output_port(0), accumulator->get_input_port());
  AccumulatorLoop loop;
  loop.accumulator = accumulator;
  loop.diagram = builder.Build("accumulator_loop");
  return loop;
}

}  // namespace hpomdp::test
